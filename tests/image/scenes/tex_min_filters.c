/* tex_min_filters.c - the six minification filters on a checkerboard plane receding to the
 * horizon: NEAREST, LINEAR (top row), NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST (middle),
 * NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR (bottom), read left to right.
 *
 * The 64x64 texture is a red/yellow checkerboard of 4-texel squares with a blue "F"; its
 * mipmap levels are box-filtered here (not with GL_GENERATE_MIPMAP) and each level below 0 is
 * tinted a little greener per level, so the level choice shows. The magnification filter is
 * NEAREST for the NEAREST* min filters: with LINEAR, the spec moves the mag/min switch to
 * lambda = 0.5 for NEAREST_MIPMAP_* (3.8.9), which softgl follows and llvmpipe does not. */
#include <stdbool.h>
#include <stdlib.h>

#include "harness.h"
#include "scene_util.h"

#define N 64

static void make_mipmaps(void)
{
    static GLubyte lev[2][N * N * 4];
    GLubyte *cur = lev[0];
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            GLubyte *t = cur + 4 * (j * N + i);
            int on = ((i / 4) + (j / 4)) & 1;
            t[0] = 230;
            t[1] = on ? 220 : 40;
            t[2] = 30;
            t[3] = 255;
            bool f = (i >= 20 && i < 26 && j >= 12 && j < 52) || (j >= 46 && j < 52 && i >= 20 && i < 48) ||
                     (j >= 30 && j < 36 && i >= 20 && i < 40);
            if (f) {
                t[0] = 30;
                t[1] = 60;
                t[2] = 240;
            }
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    int s = N, l = 0;
    for (;;) {
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, cur);
        if (s == 1)
            break;
        GLubyte *next = lev[(l + 1) & 1];
        int h = s / 2;
        for (int j = 0; j < h; j++)
            for (int i = 0; i < h; i++)
                for (int c = 0; c < 4; c++) {
                    int sum = cur[4 * (2 * j * s + 2 * i) + c] + cur[4 * (2 * j * s + 2 * i + 1) + c] +
                              cur[4 * ((2 * j + 1) * s + 2 * i) + c] +
                              cur[4 * ((2 * j + 1) * s + 2 * i + 1) + c];
                    int v = (sum + 2) / 4;
                    if (c == 1)
                        v = v + 18 > 255 ? 255 : v + 18; /* tint: the level shows */
                    next[4 * (j * h + i) + c] = (GLubyte)v;
                }
        cur = next;
        s = h;
        l++;
    }
}

static void draw(int w, int h)
{
    static const GLenum filters[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                      GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                      GL_LINEAR_MIPMAP_LINEAR};
    glClearColor(0.15f, 0.15f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    make_mipmaps();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int k = 0; k < 6; k++) {
        int tw, th;
        su_tile(k, 2, 3, w, h, &tw, &th);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, k % 2 ? GL_LINEAR : GL_NEAREST);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.6 * tw / th, 0.6 * tw / th, -0.6, 0.6, 1, 100);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslated(0.1, -0.55, -1.0);
        glRotated(-78, 1, 0, 0);
        glRotated(9, 0, 0, 1);
        glBegin(GL_TRIANGLE_STRIP);
        glTexCoord2f(0, 0); glVertex2d(-2, -0.2);
        glTexCoord2f(4, 0); glVertex2d(2, -0.2);
        glTexCoord2f(0, 12); glVertex2d(-2, 30);
        glTexCoord2f(4, 12); glVertex2d(2, 30);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 384};
