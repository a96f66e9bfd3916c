/* tex_mipmap_generate.c - GL_GENERATE_MIPMAP with non-power-of-two sizes: a 60x36 and a
 * 45x27 picture (an "F" over a coloured checkerboard) get their mipmap chains generated
 * (60x36, 30x18, 15x9, 7x4, 3x2, 1x1 and 45x27, 22x13, 11x6, 5x3, 2x1, 1x1), then each level
 * is shown 1:1 by drawing it at its own size with GL_NEAREST_MIPMAP_NEAREST and
 * GL_TEXTURE_BASE_LEVEL / MAX_LEVEL pinning the level (so only the generated texels are
 * compared, not the LOD choice); a glTexSubImage2D on the base level (a white bar) regenerates
 * the chain of the first texture, shown again in the bottom row. */
#include "harness.h"
#include "scene_util.h"

#include <stdbool.h>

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

static void picture(GLubyte *img, int w, int h)
{
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            GLubyte *p = img + 4 * (j * w + i);
            int check = ((i / 3) + (j / 3)) & 1;
            p[0] = (GLubyte)(check ? 230 : 30 + 3 * i);
            p[1] = (GLubyte)(check ? 40 + 5 * j : 200);
            p[2] = (GLubyte)((i * 7 + j * 13) & 255);
            p[3] = 255;
            bool f = (i >= w / 6 && i < w / 6 + w / 10 && j >= h / 6 && j < h - h / 6) ||
                     (j >= h - h / 6 - h / 8 && j < h - h / 6 && i >= w / 6 && i < w / 2) ||
                     (j >= h / 2 && j < h / 2 + h / 10 && i >= w / 6 && i < w / 2 - w / 12);
            if (f)
                p[0] = p[1] = p[2] = 255;
        }
}

/* Every level of the bound texture, 1:1, left to right from (x, y). */
static void show_levels(int levels, float x, float y)
{
    for (int l = 0; l < levels; l++) {
        GLint lw = 0, lh = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &lw);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &lh);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, l);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, l);
        rect(x, y, x + (float)lw, y + (float)lh);
        x += (float)lw + 4;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
}

static void draw(int w, int h)
{
    static GLubyte a[36][60][4], b[27][45][4];
    picture(&a[0][0][0], 60, 36);
    picture(&b[0][0][0], 45, 27);
    glClearColor(0.15f, 0.15f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    su_pixel_space(w, h);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLuint t[2];
    glGenTextures(2, t);
    for (int k = 0; k < 2; k++) {
        glBindTexture(GL_TEXTURE_2D, t[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    }
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 60, 36, 0, GL_RGBA, GL_UNSIGNED_BYTE, a);
    show_levels(6, 4, 200);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 45, 27, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);
    show_levels(6, 4, 150);

    /* The base level changes: levels 1.. follow. */
    glBindTexture(GL_TEXTURE_2D, t[0]);
    static GLubyte bar[5][40][4];
    for (int j = 0; j < 5; j++)
        for (int i = 0; i < 40; i++) {
            bar[j][i][0] = bar[j][i][1] = bar[j][i][2] = (GLubyte)(i * 6);
            bar[j][i][3] = 255;
        }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 10, 3, 40, 5, GL_RGBA, GL_UNSIGNED_BYTE, bar);
    show_levels(6, 4, 100);

    /* The chains minified in use, trilinear, as a check that they are complete. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    rect(4, 10, 34, 28);   /* 60x36 over 30x18: level 1 */
    rect(40, 10, 55, 19);  /* 15x9: level 2 */
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(2, t);
}

const struct scene_desc scene = {.draw = draw};
