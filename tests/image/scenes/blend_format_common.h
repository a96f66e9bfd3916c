/* blend_format_common.h - blending and logic ops in one framebuffer format (the scene files
 * blend_format_*.c set FORMAT): a 6 x 5 grid of factor pairs and equations over a smooth
 * destination, then a row of logic ops. Destination alpha is drawn as 1, so formats without
 * alpha (which read destination alpha as 1) render the same as the RGBA reference that Mesa
 * uses for them. */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"
#include "scene_util.h"

static void ramp(float x0, float y0, float x1, float y1, const float a[4], const float b[4],
                 int vertical)
{
    glBegin(GL_TRIANGLES);
    glColor4fv(a); glVertex2f(x0, y0);
    glColor4fv(vertical ? a : b); glVertex2f(x1, y0);
    glColor4fv(b); glVertex2f(x1, y1);
    glColor4fv(a); glVertex2f(x0, y0);
    glColor4fv(b); glVertex2f(x1, y1);
    glColor4fv(vertical ? b : a); glVertex2f(x0, y1);
    glEnd();
}

static void draw(int w, int h)
{
    static const GLenum pairs[6][2] = {
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_ONE, GL_ONE}, {GL_DST_COLOR, GL_ZERO},
        {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA}, {GL_CONSTANT_COLOR, GL_ONE_MINUS_SRC_COLOR},
        {GL_SRC_ALPHA_SATURATE, GL_ONE},
    };
    static const GLenum eqs[4] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                  GL_MAX};
    static const float d0[4] = {0.9f, 0.2f, 0.1f, 1}, d1[4] = {0.1f, 0.6f, 0.9f, 1};
    static const float s0[4] = {0.2f, 0.9f, 0.4f, 0.9f}, s1[4] = {0.8f, 0.3f, 0.7f, 0.2f};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glBlendColor(0.7f, 0.4f, 0.2f, 0.5f);
    float cw = (float)w / 6, ch = (float)h / 5;
    for (int r = 0; r < 5; r++)
        for (int c = 0; c < 6; c++) {
            float x0 = c * cw + 2, y0 = r * ch + 2, x1 = x0 + cw - 4, y1 = y0 + ch - 4;
            glDisable(GL_BLEND);
            glDisable(GL_COLOR_LOGIC_OP);
            ramp(x0, y0, x1, y1, d0, d1, 0);
            if (r < 4) {
                glEnable(GL_BLEND);
                glBlendEquation(eqs[r]);
                glBlendFunc(pairs[c][0], pairs[c][1]);
            } else {
                glEnable(GL_COLOR_LOGIC_OP);
                glLogicOp(GL_AND + (GLenum)c * 2); /* AND, COPY, NOOP, OR, EQUIV, OR_REVERSE */
            }
            ramp(x0 + 4, y0 + 4, x1 - 4, y1 - 4, s0, s1, 1);
        }
}

const struct scene_desc scene = {.draw = draw, .format = FORMAT, .mesa_format = MESA_FORMAT};
