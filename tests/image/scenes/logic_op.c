/* logic_op.c - GL_COLOR_LOGIC_OP with all sixteen glLogicOp ops: a 4 x 4 grid,
 * op i in cell i (GL_CLEAR bottom-left ... GL_SET top-right); each cell gets
 * a destination colour ramp drawn with the logic op off, then a source ramp
 * crossing it drawn with the op on. Blending is enabled too (with a factor
 * pair that would change the result): the logic op must replace it. */
#include "harness.h"
#include "scene_util.h"

static void ramp(float x0, float y0, float x1, float y1, const float a[3], const float b[3],
                 int vertical)
{
    glBegin(GL_TRIANGLES);
    glColor3fv(a); glVertex2f(x0, y0);
    glColor3fv(vertical ? a : b); glVertex2f(x1, y0);
    glColor3fv(b); glVertex2f(x1, y1);
    glColor3fv(a); glVertex2f(x0, y0);
    glColor3fv(b); glVertex2f(x1, y1);
    glColor3fv(vertical ? b : a); glVertex2f(x0, y1);
    glEnd();
}

static void draw(int w, int h)
{
    static const float d0[3] = {0.9f, 0.2f, 0.1f}, d1[3] = {0.1f, 0.6f, 1.0f};
    static const float s0[3] = {0.2f, 1.0f, 0.4f}, s1[3] = {0.7f, 0.1f, 0.9f};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glBlendFunc(GL_ONE, GL_ONE);
    float cw = (float)w / 4, ch = (float)h / 4;
    for (int i = 0; i < 16; i++) {
        float x0 = (i % 4) * cw + 2, y0 = (i / 4) * ch + 2, x1 = x0 + cw - 4, y1 = y0 + ch - 4;
        glDisable(GL_COLOR_LOGIC_OP);
        glDisable(GL_BLEND);
        ramp(x0, y0, x1, y1, d0, d1, 0);
        glEnable(GL_COLOR_LOGIC_OP);
        glEnable(GL_BLEND);
        glLogicOp(GL_CLEAR + i);
        ramp(x0 + 6, y0 + 6, x1 - 6, y1 - 6, s0, s1, 1);
    }
}

const struct scene_desc scene = {.draw = draw};
