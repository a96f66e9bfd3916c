/* copypixels.c - glCopyPixels (spec 4.3.3): a source picture (smooth triangle, an F, a depth
 * ramp and a stencil pattern) copied as GL_COLOR to a disjoint place, to an overlapping place
 * up-right and down-left of itself (the source must be read before anything is written), with
 * zoom (2, 2) and (-1, 1), with pixel transfer (red scale 0.5, blue bias 0.3), from a source
 * rectangle partly outside the window (clipped: the destination moves with it), as GL_DEPTH
 * (the copy of a depth ramp, visualised by a depth-tested quad drawn afterwards) and as
 * GL_STENCIL (the copied stencil pattern then selects where a quad is drawn). */
#include "harness.h"
#include "scene_util.h"

static void source(int x, int y)
{
    glBegin(GL_TRIANGLES);
    /* Vertices off the pixel grid, so no edge passes exactly through a pixel centre (where
     * llvmpipe and softpipe may decide differently). */
    glColor3f(1, 0, 0);
    glVertex2f(x + 0.2f, y + 0.3f);
    glColor3f(0, 1, 0);
    glVertex2f(x + 40.1f, y + 0.45f);
    glColor3f(0, 0, 1);
    glVertex2f(x + 10.35f, y + 30.1f);
    glEnd();
    glColor3f(1, 1, 0.3f);
    su_letter_F(x + 25, y + 8, 20);
}

static void copy_to(float x, float y, int sx, int sy, int sw, int sh, GLenum type)
{
    glRasterPos2f(x, y);
    glCopyPixels(sx, sy, sw, sh, type);
}

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    su_pixel_space(w, h);
    source(5, 215);

    copy_to(60.3f, 215.6f, 5, 215, 42, 32, GL_COLOR);          /* plain copy */
    source(110, 210);
    copy_to(118, 218, 110, 210, 42, 32, GL_COLOR);             /* overlap, up-right */
    source(180, 214);
    copy_to(172, 208, 180, 214, 42, 32, GL_COLOR);             /* overlap, down-left */
    glPixelZoom(2, 2);
    copy_to(5, 140, 5, 215, 42, 32, GL_COLOR);
    glPixelZoom(-1, 1);
    copy_to(140, 140, 5, 215, 42, 32, GL_COLOR);               /* mirrored, left of x 140 */
    glPixelZoom(1, 1);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.3f);
    copy_to(150, 140, 5, 215, 42, 32, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    /* Source partly left of and above the window: only the inside part is copied, shifted. */
    copy_to(205, 140, -10, 230, 42, 40, GL_COLOR);

    /* GL_DEPTH: a depth ramp (z from -1 at the left to 1 at the right) in a scratch area,
     * copied 70 pixels right; then a flat quad at window z 0.5 drawn with GL_LESS over both
     * shows where the copied depth is farther than 0.5. */
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(10, 20, 0.9f);
    glVertex3f(70, 20, -0.9f);
    glVertex3f(10, 100, 0.9f);
    glVertex3f(70, 100, -0.9f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_ALWAYS);
    copy_to(80, 20, 10, 20, 60, 80, GL_DEPTH); /* writes depth with the raster colour */
    glDepthFunc(GL_LESS);
    glColor3f(0.9f, 0.5f, 0.1f);
    glRectf(5, 15, 145, 105);
    glDisable(GL_DEPTH_TEST);

    /* GL_STENCIL: a stencil pattern drawn with glStencilOp-free clears (scissored clears of
     * stencil 1 in a checker of 10x10 squares), copied with zoom 2 and a write mask. */
    glEnable(GL_SCISSOR_TEST);
    glClearStencil(1);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            if ((i + j) % 2 == 0) {
                glScissor(160 + 10 * i, 20 + 10 * j, 10, 10);
                glClear(GL_STENCIL_BUFFER_BIT);
            }
    glDisable(GL_SCISSOR_TEST);
    glPixelZoom(2, 4.0f / 3.0f); /* no pixel centre on a boundary between image pixels */
    copy_to(160, 65, 160, 20, 40, 40, GL_STENCIL);
    glPixelZoom(1, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(0.3f, 0.9f, 0.6f);
    glRectf(150, 10, 250, 135);
    glDisable(GL_STENCIL_TEST);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 256};
