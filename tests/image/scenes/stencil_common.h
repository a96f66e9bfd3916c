/* stencil_common.h - shared by the stencil scenes: shapes and a visualization
 * of the stencil buffer (one colour per stencil value of interest). */
#include "harness.h"
#include "scene_util.h"

static void st_tri(float cx, float cy, float r)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(cx - r, cy - 0.8f * r);
    glVertex2f(cx + r, cy - 0.6f * r);
    glVertex2f(cx - 0.1f * r, cy + r);
    glEnd();
}

static void st_rect(float x0, float y0, float x1, float y1)
{
    glRectf(x0, y0, x1, y1);
}

/* Paint value values[i] in colour i (palette below) through glStencilFunc(GL_EQUAL). */
static void st_show(int w, int h, const int *values, int n)
{
    static const float pal[16][3] = {
        {0.1f, 0.1f, 0.1f}, {0.9f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.1f}, {0.1f, 0.2f, 0.9f},
        {0.9f, 0.9f, 0.1f}, {0.9f, 0.1f, 0.9f}, {0.1f, 0.9f, 0.9f}, {0.9f, 0.5f, 0.1f},
        {0.5f, 0.1f, 0.9f}, {0.5f, 0.9f, 0.5f}, {0.6f, 0.3f, 0.2f}, {0.9f, 0.6f, 0.7f},
        {0.3f, 0.5f, 0.3f}, {0.7f, 0.7f, 0.7f}, {0.2f, 0.3f, 0.5f}, {1.0f, 1.0f, 1.0f},
    };
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilMask(0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (int i = 0; i < n; i++) {
        glStencilFunc(GL_EQUAL, values[i], 0xff);
        glColor3fv(pal[i % 16]);
        st_rect(0, 0, (float)w, (float)h);
    }
}
