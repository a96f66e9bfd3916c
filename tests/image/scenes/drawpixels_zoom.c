/* drawpixels_zoom.c - glPixelZoom (spec 3.6.5): a 16x12 asymmetric RGBA image drawn with nine
 * zoom factors, one per tile of a 3x3 grid (reading order): (1, 1), (2, 2), (0.6, 0.6),
 * (-1, 1) (mirrored left of the raster position), (1, -1) (below it), (-2, -4/3), (2.2, 0.8),
 * (4/3, 7/3) and (0.2, 3.4). Pixels whose centres fall into a zoomed image pixel's rectangle take
 * its colour. The raster positions have fractional parts x + 0.25, y + 0.75 (Mesa rounds them
 * to the nearest pixel first). The zooms are fractions with odd denominators, so no pixel
 * centre lies exactly on a boundary between two image pixels: which side such a tie falls on
 * depends on llvmpipe's texture coordinate arithmetic, an implementation freedom. The 2.2 zoom
 * image runs off the right edge and is clipped, not wrapped. */
#include "harness.h"
#include "scene_util.h"

#include <stdint.h>

#define IW 16
#define IH 12

static void draw(int w, int h)
{
    static uint8_t img[IH][IW][4];
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            uint8_t *p = img[y][x];
            p[0] = (uint8_t)(x * 255 / (IW - 1));
            p[1] = (uint8_t)(y * 255 / (IH - 1));
            p[2] = ((x + y) % 2) ? 200 : 40;
            p[3] = 255;
            if (x < 2 || (y >= IH - 2 && x < 10) || (y == 6 && x < 7)) { /* an F */
                p[0] = 255;
                p[1] = 255;
                p[2] = 255;
            }
        }
    glClearColor(0.1f, 0.1f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    static const float zoom[9][2] = {
        {1, 1}, {2, 2}, {0.6f, 0.6f}, {-1, 1}, {1, -1}, {-2, -4.0f / 3.0f}, {2.2f, 0.8f},
        {4.0f / 3.0f, 7.0f / 3.0f}, {0.2f, 3.4f},
    };
    int tw = w / 3, th = h / 3;
    for (int i = 0; i < 9; i++) {
        int tx = (i % 3) * tw, ty = h - th - (i / 3) * th;
        float rx = (float)tx + (zoom[i][0] < 0 ? tw - 10 : 10) + 0.25f;
        float ry = (float)ty + (zoom[i][1] < 0 ? th - 10 : 10) + 0.75f;
        if (i == 6)
            rx = (float)w - 30.25f; /* runs off the right edge */
        glRasterPos2f(rx, ry);
        glPixelZoom(zoom[i][0], zoom[i][1]);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glPixelZoom(1, 1);
}

const struct scene_desc scene = {.draw = draw, .width = 240, .height = 210};
