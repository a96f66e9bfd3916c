/* blend_equation.c - glBlendEquation and glBlendColor: five bands, one per
 * equation (GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
 * GL_MAX), each with three factor pairs that use the constant colour
 * (GL_CONSTANT_COLOR / GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA /
 * GL_ONE_MINUS_CONSTANT_ALPHA, GL_ONE / GL_ONE), over a smooth-shaded
 * destination; glBlendFuncSeparate sets a different alpha pair in the last
 * row, and the blend colour changes per band. */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"
#include "scene_util.h"

static void quad(float x0, float y0, float x1, float y1, const float a[4], const float b[4])
{
    glBegin(GL_TRIANGLES);
    glColor4fv(a); glVertex2f(x0, y0);
    glColor4fv(b); glVertex2f(x1, y0);
    glColor4fv(b); glVertex2f(x1, y1);
    glColor4fv(a); glVertex2f(x0, y0);
    glColor4fv(b); glVertex2f(x1, y1);
    glColor4fv(a); glVertex2f(x0, y1);
    glEnd();
}

static void draw(int w, int h)
{
    static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
                                  GL_MAX};
    static const GLenum pairs[4][4] = {
        {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_COLOR,
         GL_ONE_MINUS_CONSTANT_COLOR},
        {GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA,
         GL_ONE_MINUS_CONSTANT_ALPHA},
        {GL_ONE, GL_ONE, GL_ONE, GL_ONE},
        {GL_SRC_ALPHA, GL_ONE, GL_ZERO, GL_DST_ALPHA},
    };
    static const float da[4] = {0.8f, 0.1f, 0.3f, 0.6f}, db[4] = {0.2f, 0.7f, 0.9f, 0.3f};
    static const float sa[4] = {0.1f, 0.9f, 0.5f, 0.8f}, sb[4] = {0.9f, 0.4f, 0.1f, 0.2f};
    glClearColor(0.05f, 0.05f, 0.05f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    float bw = (float)w / 5, rh = (float)h / 4;
    for (int e = 0; e < 5; e++) {
        glBlendColor(0.2f + 0.15f * e, 0.8f - 0.1f * e, 0.5f, 0.25f + 0.1f * e);
        glBlendEquation(eqs[e]);
        for (int r = 0; r < 4; r++) {
            float x0 = e * bw + 2, x1 = (e + 1) * bw - 2, y0 = r * rh + 2, y1 = (r + 1) * rh - 2;
            glDisable(GL_BLEND);
            quad(x0, y0, x1, y1, da, db);
            glEnable(GL_BLEND);
            glBlendFuncSeparate(pairs[r][0], pairs[r][1], pairs[r][2], pairs[r][3]);
            /* The source ramps vertically: swap the corners' roles. */
            glBegin(GL_TRIANGLES);
            glColor4fv(sa); glVertex2f(x0, y0);
            glColor4fv(sa); glVertex2f(x1, y0);
            glColor4fv(sb); glVertex2f(x1, y1);
            glColor4fv(sa); glVertex2f(x0, y0);
            glColor4fv(sb); glVertex2f(x1, y1);
            glColor4fv(sb); glVertex2f(x0, y1);
            glEnd();
        }
    }
}

const struct scene_desc scene = {.draw = draw};
