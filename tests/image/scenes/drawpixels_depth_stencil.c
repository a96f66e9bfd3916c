/* drawpixels_depth_stencil.c - glDrawPixels of GL_DEPTH_COMPONENT and GL_STENCIL_INDEX images
 * (spec 3.6.4): a depth image (a radial bump, GL_UNSIGNED_SHORT, then a ramp as GL_FLOAT with
 * GL_DEPTH_SCALE / GL_DEPTH_BIAS) is written with the raster colour through the depth test,
 * and a quad drawn afterwards at a fixed depth shows the written depth as its visible part;
 * a stencil image (GL_UNSIGNED_BYTE rings of 2 and 3, and a GL_SHORT checker of 2 and 0x200,
 * which the 8-bit stencil buffer keeps as 0, written through a stencil write mask of 0x02,
 * once with zoom (1, -0.5)) then selects, through the stencil test, where later quads are
 * drawn; the zoom applies to both, and the stencil write ignores the colour mask.
 * Left out, as Mesa 22.3.6 deviates from the spec there: GL_STENCIL_INDEX with GL_BITMAP (it
 * prints "Unsupported format/type" per pixel), and GL_INDEX_SHIFT / GL_INDEX_OFFSET on stencil
 * images (it ignores them in glDrawPixels and glCopyPixels, applies them in glReadPixels). */
#include "harness.h"
#include "scene_util.h"

#include <math.h>
#include <stdint.h>

#define DW 64
#define DH 48

static void draw(int w, int h)
{
    static uint16_t bump[DH][DW];
    static float ramp[DH][DW];
    static uint8_t rings[DH][DW];
    static int16_t checker[DH][DW];
    for (int y = 0; y < DH; y++)
        for (int x = 0; x < DW; x++) {
            double dx = (x - DW / 2 + 0.5) / (DW / 2), dy = (y - DH / 2 + 0.5) / (DH / 2);
            double r2 = dx * dx + dy * dy;
            bump[y][x] = (uint16_t)(65535.0 * (r2 < 1 ? 0.2 + 0.6 * r2 : 1.0));
            ramp[y][x] = (float)x / (DW - 1);
            rings[y][x] = (uint8_t)(2 + (int)(sqrt(r2) * 4) % 2);
            checker[y][x] = (int16_t)(((y / 6 + x / 4) % 2) ? 2 : 0x200);
        }
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    su_pixel_space(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    /* Depth bump at 1:1, written in red (raster colour). */
    glColor3f(0.9f, 0.2f, 0.2f);
    glRasterPos2i(10, 190);
    glDrawPixels(DW, DH, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, bump);
    /* The same with zoom 4/3 x 1 in green (no pixel centre on an image pixel boundary). */
    glColor3f(0.2f, 0.9f, 0.2f);
    glRasterPos2i(90, 190);
    glPixelZoom(4.0f / 3.0f, 1);
    glDrawPixels(DW, DH, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, bump);
    glPixelZoom(1, 1);
    /* Ramp through scale 0.5 bias 0.25 (z from 0.25 to 0.75), in blue. */
    glColor3f(0.3f, 0.4f, 1);
    glRasterPos2i(10, 130);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glDrawPixels(DW, DH, GL_DEPTH_COMPONENT, GL_FLOAT, ramp);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    /* A grey plane at window z 0.45 over all three: visible where the written depth is
     * farther (GL_LEQUAL). */
    glColor3f(0.6f, 0.6f, 0.6f);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(0, 120, 0.1f);
    glVertex3f(200, 120, 0.1f);
    glVertex3f(0, 250, 0.1f);
    glVertex3f(200, 250, 0.1f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* Stencil: the rings at zoom 2 with the colour mask off, then the checker through write
     * mask 0x02 (bit 1 set where the checker is 2, cleared where it is 0). */
    glRasterPos2i(10, 10);
    glPixelZoom(2, 2);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDrawPixels(DW, DH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, rings);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPixelZoom(1, 1);
    glStencilMask(0x02);
    glRasterPos2i(150, 10);
    glDrawPixels(DW, DH, GL_STENCIL_INDEX, GL_SHORT, checker);
    glRasterPos2i(150, 60);
    glPixelZoom(1, -0.5f);
    glDrawPixels(DW, DH, GL_STENCIL_INDEX, GL_SHORT, checker);
    glPixelZoom(1, 1);
    glStencilMask(0xff);
    glEnable(GL_STENCIL_TEST);
    static const struct { int ref; float c[3]; } pass[] = {
        {3, {1, 0.8f, 0.2f}}, {2, {0.2f, 0.5f, 0.9f}}, {0, {0.3f, 0.3f, 0.3f}},
    };
    for (int i = 0; i < 3; i++) {
        glStencilFunc(GL_EQUAL, pass[i].ref, 0xff);
        glColor3fv(pass[i].c);
        glRectf(0, 0, (float)w, 115);
    }
    glDisable(GL_STENCIL_TEST);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 256};
