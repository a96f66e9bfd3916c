/* build_mipmaps.c - gluBuild2DMipmaps of a non-power-of-two image (45 x 23, scaled by GLU to
 * 32 x 16 and box-filtered down to 1 x 1) on a plane receding to the horizon, sampled with
 * GL_LINEAR_MIPMAP_LINEAR so every level shows from near to far; and gluBuild1DMipmaps of a
 * 13-texel colour ramp (to 16) on a second, flat strip with GL_NEAREST_MIPMAP_NEAREST. The image
 * is asymmetric (an "F" of dark texels over a gradient) so a flipped or shifted level shows. */
#include <GL/glu.h>

#include "harness.h"

enum { IW = 45, IH = 23 };

static void draw(int w, int h)
{
    static GLubyte img[IH][IW][4];
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            GLubyte *p = img[y][x];
            p[0] = (GLubyte)(40 + 200 * x / (IW - 1));
            p[1] = (GLubyte)(220 - 180 * y / (IH - 1));
            p[2] = (GLubyte)((x / 5 + y / 5) % 2 ? 200 : 70);
            p[3] = 255;
            int in_f = (x >= 6 && x < 10 && y >= 3 && y < 20) || (x >= 6 && x < 24 && y >= 16 && y < 20) ||
                       (x >= 6 && x < 18 && y >= 9 && y < 12);
            if (in_f)
                p[0] = p[1] = p[2] = 10;
        }
    static GLubyte ramp[13][3];
    for (int i = 0; i < 13; i++) {
        ramp[i][0] = (GLubyte)(i * 20);
        ramp[i][1] = (GLubyte)(255 - i * 15);
        ramp[i][2] = (GLubyte)(i % 3 * 120);
    }
    glClearColor(0.5f, 0.6f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(50.0, (double)w / h, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.0, 1.2, 3.0, 0.0, 0.8, -4.0, 0.0, 1.0, 0.0);

    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    GLint r = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    if (r != 0)
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f); /* shows as a failure in the image */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLE_STRIP); /* the ground, 40 repeats deep */
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-4.0f, 0.0f, 2.0f);
    glTexCoord2f(4.0f, 0.0f);
    glVertex3f(4.0f, 0.0f, 2.0f);
    glTexCoord2f(0.0f, 40.0f);
    glVertex3f(-4.0f, 0.0f, -60.0f);
    glTexCoord2f(4.0f, 40.0f);
    glVertex3f(4.0f, 0.0f, -60.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    glBindTexture(GL_TEXTURE_1D, tex[1]);
    r = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 13, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    if (r != 0)
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_TRIANGLE_STRIP); /* a sign in the sky: the ramp once near its left, 6 times far */
    glTexCoord1f(0.0f);
    glVertex3f(-2.5f, 1.9f, -1.0f);
    glTexCoord1f(0.0f);
    glVertex3f(-2.5f, 2.3f, -1.0f);
    glTexCoord1f(6.0f);
    glVertex3f(2.5f, 1.9f, -12.0f);
    glTexCoord1f(6.0f);
    glVertex3f(2.5f, 2.3f, -12.0f);
    glEnd();
    glDisable(GL_TEXTURE_1D);
    glDeleteTextures(2, tex);
}

const struct scene_desc scene = {.draw = draw, .width = 320, .height = 240};
