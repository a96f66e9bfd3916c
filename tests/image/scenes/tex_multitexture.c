/* tex_multitexture.c - two texture units, each with its own texture, texture matrix and
 * environment. Unit 0: a 2D 8x8 colour checker with an "F", GL_MODULATE with the smooth
 * primary colour, texture matrix rotating by 20 degrees and tiling twice (GL_REPEAT). Unit 1:
 * a 1D 8-texel stripe texture with alpha (GL_TEXTURE_1D), texture matrix shifting by 0.3 and
 * repeating 3 times. Tiles (reading order) give unit 1 the environments MODULATE, ADD, DECAL
 * and BLEND; the planes are in perspective, with LINEAR filtering on both units. */
#include "harness.h"
#include "scene_util.h"

static void draw(int w, int h)
{
    static const GLenum envs[4] = {GL_MODULATE, GL_ADD, GL_DECAL, GL_BLEND};
    static const GLfloat env_color[4] = {0.95f, 0.85f, 0.1f, 1};
    GLubyte img[8][8][4], stripe[8][4];
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            int on = (i + j) & 1;
            img[j][i][0] = (GLubyte)(on ? 220 : 60);
            img[j][i][1] = (GLubyte)(on ? 200 : 90);
            img[j][i][2] = (GLubyte)(on ? 120 : 230);
            img[j][i][3] = 255;
        }
    for (int j = 1; j < 7; j++)
        img[j][2][0] = img[j][2][1] = img[j][2][2] = 10;
    img[6][3][0] = img[6][3][1] = img[6][3][2] = 10;
    img[6][4][0] = img[6][4][1] = img[6][4][2] = 10;
    img[4][3][0] = img[4][3][1] = img[4][3][2] = 10;
    for (int i = 0; i < 8; i++) {
        stripe[i][0] = (GLubyte)(i * 32);
        stripe[i][1] = (GLubyte)(255 - i * 30);
        stripe[i][2] = (GLubyte)((i & 1) ? 255 : 0);
        stripe[i][3] = (GLubyte)(40 + 25 * i);
    }
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(2, 2, 1);
    glRotatef(20, 0, 0, 1);

    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_1D, 2);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_1D);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(3, 1, 1);
    glTranslatef(0.3f, 0, 0);

    for (int k = 0; k < 4; k++) {
        int tw, th;
        su_tile(k, 2, 2, w, h, &tw, &th);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)envs[k]);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslated(0, 0, -2.2);
        glRotated(-40, 1, 0, 0);
        glRotated(15, 0, 1, 0);
        glBegin(GL_TRIANGLE_STRIP);
        glColor3f(1, 1, 1);
        glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord1f(GL_TEXTURE1, 0);
        glVertex2f(-0.9f, -0.9f);
        glColor3f(1, 0.5f, 0.5f);
        glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glMultiTexCoord1f(GL_TEXTURE1, 1);
        glVertex2f(0.9f, -0.9f);
        glColor3f(0.5f, 1, 0.6f);
        glMultiTexCoord2f(GL_TEXTURE0, 0, 1); glMultiTexCoord1f(GL_TEXTURE1, 0);
        glVertex2f(-0.9f, 0.9f);
        glColor3f(0.6f, 0.7f, 1);
        glMultiTexCoord2f(GL_TEXTURE0, 1, 1); glMultiTexCoord1f(GL_TEXTURE1, 1);
        glVertex2f(0.9f, 0.9f);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw};
