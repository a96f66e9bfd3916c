/* tex_copyteximage.c - glCopyTexImage2D / glCopyTexSubImage2D / glCopyTexImage1D from the
 * colour buffer: a small picture (a red "F" and a smooth triangle on a dark background) is
 * drawn into the bottom-left 32x32 pixels, copied into a texture, partly overwritten by a copy
 * of a second picture (green bars), then the window is cleared and the texture drawn
 * magnified with GL_NEAREST in two places: as RGB and as a GL_LUMINANCE copy. A 1D copy of
 * one framebuffer row is drawn as a band at the bottom. */
#include "harness.h"
#include "scene_util.h"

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
    su_pixel_space(w, h);
    glClearColor(0.1f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* The picture: a smooth triangle and an F, pixel-aligned rectangles for the F. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0); glVertex2f(14, 2);
    glColor3f(0, 1, 0.5f); glVertex2f(31, 6);
    glColor3f(0.5f, 0, 1); glVertex2f(24, 30);
    glEnd();
    glColor3f(1, 0, 0);
    glRectf(3, 4, 6, 28);
    glRectf(6, 25, 14, 28);
    glRectf(6, 15, 12, 18);
    GLuint t[3];
    glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 32, 32, 0);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 32, 32, 0);
    glBindTexture(GL_TEXTURE_1D, t[2]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 5, 32, 0);

    /* Second picture: green bars, 12x10 of it copied to texel (18, 20) of the first texture;
     * the source rectangle reaches past the left edge of the window, which reads as 0. */
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 6; i++) {
        glColor3f(0, 0.4f + 0.1f * (float)i, 0.2f);
        glRectf((float)(2 * i), 0, (float)(2 * i + 1), 12);
    }
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 18, 20, -2, 0, 12, 10);

    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    rect(8, 64, 136, 192);        /* 4 pixels a texel */
    glBindTexture(GL_TEXTURE_2D, t[1]);
    rect(152, 104, 248, 200);     /* 3 pixels a texel */
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    rect(8, 8, 248, 40);
    glDisable(GL_TEXTURE_1D);
    glDeleteTextures(3, t);
}

const struct scene_desc scene = {.draw = draw};
