/* blend_factors.c - every blend factor pair: a 15 x 14 grid of 16-pixel cells,
 * source factor by row (all 15, GL_SRC_ALPHA_SATURATE last), destination
 * factor by column (all 14). Each cell first gets a destination drawn without
 * blending (a colour and alpha ramp, so destination alpha varies), then a
 * source quad with another colour and alpha ramp blended over it, with a
 * constant colour set by glBlendColor for the CONSTANT factors. */
#include "harness.h"
#include "scene_util.h"

static const GLenum factors[] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
    GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA,
    GL_SRC_ALPHA_SATURATE,
};

static void cell(float x, float y, float s, const float c0[4], const float c1[4])
{
    /* Two triangles, colours ramping along x (c0 -> c1) and alpha along y. */
    glBegin(GL_TRIANGLES);
    glColor4f(c0[0], c0[1], c0[2], c0[3]); glVertex2f(x, y);
    glColor4f(c1[0], c1[1], c1[2], c0[3]); glVertex2f(x + s, y);
    glColor4f(c1[0], c1[1], c1[2], c1[3]); glVertex2f(x + s, y + s);
    glColor4f(c0[0], c0[1], c0[2], c0[3]); glVertex2f(x, y);
    glColor4f(c1[0], c1[1], c1[2], c1[3]); glVertex2f(x + s, y + s);
    glColor4f(c0[0], c0[1], c0[2], c1[3]); glVertex2f(x, y + s);
    glEnd();
}

static void draw(int w, int h)
{
    static const float d0[4] = {0.9f, 0.2f, 0.1f, 0.1f}, d1[4] = {0.1f, 0.5f, 0.9f, 0.9f};
    static const float s0[4] = {0.2f, 0.9f, 0.3f, 0.95f}, s1[4] = {0.8f, 0.7f, 0.1f, 0.15f};
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glBlendColor(0.3f, 0.6f, 0.9f, 0.4f);
    const float s = 16;
    for (int r = 0; r < 15; r++)
        for (int c = 0; c < 14; c++) {
            float x = 8 + c * s, y = 8 + r * s;
            glDisable(GL_BLEND);
            cell(x, y, s, d0, d1);
            glEnable(GL_BLEND);
            glBlendFunc(factors[r], factors[c]);
            cell(x, y, s, s0, s1);
        }
}

const struct scene_desc scene = {.draw = draw};
