/* tex_subimage.c - glTexSubImage2D and glTexSubImage1D: a 16x16 texture built from a blue
 * background by sub-images of several sizes, formats and types (an RGB "F" of bytes, an RGBA
 * block of floats, BGRA bytes, a luminance stripe into an RGB texture, a GL_UNSIGNED_SHORT_5_6_5
 * patch at the top right edge, a 1-texel dot at the origin), then one texel row overwritten
 * by a zero-sized call (nothing changes); a 1D texture patched in its middle drawn as a band
 * below. GL_NEAREST, GL_REPLACE, texel boundaries between pixel centres. */
#include "harness.h"
#include "scene_util.h"

#include <string.h>

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex2f(x0, y0);
    glTexCoord2f(1, 0); glVertex2f(x1, y0);
    glTexCoord2f(1, 1); glVertex2f(x1, y1);
    glTexCoord2f(0, 0); glVertex2f(x0, y0);
    glTexCoord2f(1, 1); glVertex2f(x1, y1);
    glTexCoord2f(0, 1); glVertex2f(x0, y1);
    glEnd();
}

static void draw(int w, int h)
{
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    su_pixel_space(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    static GLubyte base[16][16][3];
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            base[j][i][0] = (GLubyte)(10 + 4 * i);
            base[j][i][1] = (GLubyte)(10 + 4 * j);
            base[j][i][2] = 160;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, base);

    /* A red "F" 4 wide, 6 high at (2, 5). */
    GLubyte f[6][4][3];
    memset(f, 40, sizeof f);
    for (int j = 0; j < 6; j++)
        f[j][0][0] = 255;
    for (int i = 0; i < 4; i++)
        f[5][i][0] = 255;
    for (int i = 0; i < 3; i++)
        f[3][i][0] = 255;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 5, 4, 6, GL_RGB, GL_UNSIGNED_BYTE, f);
    /* Floats, RGBA (alpha dropped by the RGB texture), 3x2 at (9, 1). */
    GLfloat fl[2][3][4];
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 3; i++) {
            fl[j][i][0] = 0.9f;
            fl[j][i][1] = 0.3f * (float)i;
            fl[j][i][2] = 0.5f * (float)j;
            fl[j][i][3] = 0.1f;
        }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 9, 1, 3, 2, GL_RGBA, GL_FLOAT, fl);
    /* BGRA bytes, 2x2 at (12, 7). */
    static const GLubyte bgra[2][2][4] = {{{255, 0, 0, 255}, {0, 255, 0, 255}},
                                          {{0, 0, 255, 255}, {255, 255, 255, 255}}};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 12, 7, 2, 2, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
    /* A luminance stripe along row 13, columns 1..14. */
    GLubyte lum[14];
    for (int i = 0; i < 14; i++)
        lum[i] = (GLubyte)(i * 18);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 13, 14, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    /* 5_6_5 patch in the top right corner (touching both edges). */
    GLushort p565[2][3];
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 3; i++)
            p565[j][i] = (GLushort)((31 - 10 * i) << 11 | (j * 40) << 5 | (i * 12));
    glTexSubImage2D(GL_TEXTURE_2D, 0, 13, 14, 3, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565);
    static const GLubyte dot[3] = {255, 255, 0};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, dot);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 5, 0, 3, GL_RGB, GL_UNSIGNED_BYTE, dot);
    /* 16 texels over 224 pixels: 14 pixels a texel. */
    rect(16, 24, 240, 248);

    /* 1D: 12 texels, 4 replaced in the middle. */
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLubyte line[12][3];
    for (int i = 0; i < 12; i++) {
        line[i][0] = (GLubyte)(i * 20);
        line[i][1] = 80;
        line[i][2] = (GLubyte)(240 - i * 20);
    }
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 12, 0, GL_RGB, GL_UNSIGNED_BYTE, line);
    static const GLubyte mid[4][3] = {{255, 255, 255}, {0, 0, 0}, {255, 255, 255}, {0, 0, 0}};
    glTexSubImage1D(GL_TEXTURE_1D, 0, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, mid);
    rect(16, 4, 244, 18);
    glDisable(GL_TEXTURE_1D);
}

const struct scene_desc scene = {.draw = draw};
