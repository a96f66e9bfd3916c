/* stencil_wrap.c - GL_INCR_WRAP / GL_DECR_WRAP (GL 1.4) against the saturating
 * GL_INCR / GL_DECR at both ends of the 8-bit range: four quadrants cleared
 * to 254, 1, 254, 1 (through the scissor box), three overlapping triangles
 * drawn over all of them with the quadrant's operation, then the values
 * 251..255 and 0..4 painted in their own colours. */
#include "stencil_common.h"

static void draw(int w, int h)
{
    static const GLenum ops[4] = {GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR, GL_DECR};
    static const int clear[4] = {254, 1, 254, 1};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glEnable(GL_SCISSOR_TEST);
    for (int q = 0; q < 4; q++) {
        int x = (q % 2) * w / 2, y = (q / 2) * h / 2;
        glScissor(x, y, w / 2, h / 2);
        glClearStencil(clear[q]);
        glClear(GL_STENCIL_BUFFER_BIT);
    }
    glEnable(GL_STENCIL_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    for (int q = 0; q < 4; q++) {
        float x = (float)((q % 2) * w / 2), y = (float)((q / 2) * h / 2);
        glScissor((int)x, (int)y, w / 2, h / 2);
        glStencilOp(GL_KEEP, GL_KEEP, ops[q]);
        st_tri(x + 50, y + 50, 40);
        st_tri(x + 75, y + 70, 40);
        st_tri(x + 60, y + 85, 35);
    }
    glDisable(GL_SCISSOR_TEST);
    static const int values[10] = {0, 1, 2, 3, 4, 251, 252, 253, 254, 255};
    st_show(w, h, values, 10);
}

const struct scene_desc scene = {.draw = draw};
