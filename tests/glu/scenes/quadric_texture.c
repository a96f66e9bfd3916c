/* quadric_texture.c - gluQuadricTexture: a sphere, a cylinder and a disk carrying a texture of
 * coloured stripes with a marker corner (so the s and t directions and their origins show),
 * GL_MODULATE over smooth lighting. Exercises the texture coordinates GLU generates (s from 1
 * at angle 0 down to 0 around, t along the stacks or radius) and the sphere drawn as quad strips
 * to its poles when texturing. */
#include <GL/glu.h>

#include "harness.h"

enum { TW = 32, TH = 16 };

static void make_texture(void)
{
    static GLubyte tex[TH][TW][3];
    for (int y = 0; y < TH; y++)
        for (int x = 0; x < TW; x++) {
            int band = x / 4; /* eight vertical bands along s */
            GLubyte *p = tex[y][x];
            p[0] = (GLubyte)(band & 1 ? 230 : 40);
            p[1] = (GLubyte)(band & 2 ? 220 : 50);
            p[2] = (GLubyte)(band & 4 ? 240 : 60);
            if (y < 4) { /* a dark strip at t = 0 */
                p[0] /= 4;
                p[1] /= 4;
                p[2] /= 4;
            }
            if (x < 6 && y >= TH - 5) /* white marker at s = 0, t = 1 */
                p[0] = p[1] = p[2] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, TW, TH, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

static void draw(int w, int h)
{
    static const GLfloat pos[4] = {-1.0f, 2.0f, 3.0f, 0.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    make_texture();
    glMatrixMode(GL_PROJECTION);
    gluPerspective(38.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    gluLookAt(0.0, 1.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    GLUquadric *q = gluNewQuadric();
    gluQuadricTexture(q, GL_TRUE);
    glPushMatrix();
    glTranslatef(-1.7f, 0.2f, 0.0f);
    glRotatef(-75.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    gluSphere(q, 1.1, 16, 10);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.3f, -0.9f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-40.0f, 0.0f, 0.0f, 1.0f);
    gluCylinder(q, 0.8, 0.5, 2.0, 16, 2);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.1f, 1.5f, -1.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    gluDisk(q, 0.2, 0.9, 16, 2);
    glPopMatrix();
    gluDeleteQuadric(q);
}

const struct scene_desc scene = {.draw = draw, .width = 320, .height = 240};
