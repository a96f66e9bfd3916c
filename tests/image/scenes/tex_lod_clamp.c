/* tex_lod_clamp.c - level-of-detail controls on a receding plane whose 64x64 texture has one
 * flat colour per mipmap level (0 red, 1 green, 2 blue, 3 yellow, 4 cyan, 5 magenta, 6 white),
 * so the colour is the level, and with LINEAR_MIPMAP_LINEAR the blend shows frac(lambda).
 * Tiles in reading order: defaults; GL_TEXTURE_MIN_LOD 1.5; GL_TEXTURE_MAX_LOD 2.3;
 * GL_TEXTURE_BASE_LEVEL 2; GL_TEXTURE_MAX_LEVEL 1; GL_TEXTURE_LOD_BIAS +1.5;
 * LOD bias -1; NEAREST_MIPMAP_NEAREST (level rounding, spec 3.8.8: d = ceil(lambda + 1/2) - 1). */
#include "harness.h"
#include "scene_util.h"

static void draw(int w, int h)
{
    static const GLubyte colors[7][3] = {{230, 40, 40}, {40, 210, 60},  {50, 70, 230},
                                         {230, 220, 40}, {40, 220, 220}, {220, 50, 220},
                                         {250, 250, 250}};
    static GLubyte img[64 * 64 * 4];
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0, s = 64; s >= 1; l++, s /= 2) {
        for (int i = 0; i < s * s; i++) {
            img[4 * i] = colors[l][0];
            img[4 * i + 1] = colors[l][1];
            img[4 * i + 2] = colors[l][2];
            img[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (int k = 0; k < 8; k++) {
        int tw, th;
        su_tile(k, 2, 4, w, h, &tw, &th);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        k == 7 ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, k == 1 ? 1.5f : -1000.0f);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, k == 2 ? 2.3f : 1000.0f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, k == 3 ? 2 : 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, k == 4 ? 1 : 1000);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS,
                  k == 5 ? 1.5f : k == 6 ? -1.0f : 0.0f);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.6 * tw / th, 0.6 * tw / th, -0.6, 0.6, 1, 100);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslated(0, -0.5, -1.0);
        glRotated(-75, 1, 0, 0);
        glBegin(GL_TRIANGLE_STRIP);
        glTexCoord2f(0, 0); glVertex2d(-1.5, 0);
        glTexCoord2f(3, 0); glVertex2d(1.5, 0);
        glTexCoord2f(0, 20); glVertex2d(-1.5, 20);
        glTexCoord2f(3, 20); glVertex2d(1.5, 20);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 320};
