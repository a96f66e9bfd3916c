/* drawpixels_formats.c - glDrawPixels of one 37x29 pattern in 16 format/type/unpack-store
 * combinations, one per 64x64 tile (reading order):
 *  0 RGBA/UNSIGNED_BYTE          1 RGB/UNSIGNED_BYTE, alignment 1 (odd rows of 111 bytes)
 *  2 BGRA/UNSIGNED_BYTE          3 RGB/UNSIGNED_BYTE, default alignment 4 (rows padded)
 *  4 LUMINANCE/UNSIGNED_BYTE     5 LUMINANCE_ALPHA/UNSIGNED_BYTE (alpha ignored: no blend)
 *  6 RED, GREEN and BLUE planes drawn separately with colour masks (missing components 0)
 *  7 RGBA/FLOAT                  8 RGB/UNSIGNED_SHORT_5_6_5      9 RGBA/UNSIGNED_SHORT_4_4_4_4
 * 10 BGRA/UNSIGNED_SHORT_1_5_5_5_REV  11 RGBA/UNSIGNED_INT_10_10_10_2 with swap bytes
 * 12 RGB/UNSIGNED_BYTE_3_3_2    13 RGBA/SHORT with row length 50, skip pixels 4, skip rows 3
 * 14 RGBA/UNSIGNED_INT_8_8_8_8_REV  15 RGBA/UNSIGNED_BYTE with pixel transfer scale and bias.
 * Raster positions have fractional parts (x + 0.3, y + 0.6) and the image is asymmetric (an F
 * in the corner), so offsets, flips and channel swaps all show. Images are packed here by hand
 * from the float pattern, independently of the library's packing code. */
#include "harness.h"
#include "scene_util.h"

#include <stdint.h>
#include <string.h>

#define IW 37
#define IH 29

static float pat[IH][IW][4];

static void make_pattern(void)
{
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            float *p = pat[y][x];
            p[0] = (float)x / (IW - 1);
            p[1] = (float)y / (IH - 1);
            p[2] = ((x / 4 + y / 4) % 2) ? 0.9f : 0.2f;
            p[3] = 1.0f - 0.5f * (float)x / (IW - 1);
            /* An F in the lower-left: stem x 2..4, y 2..20; bars at y 18..20 and 11..13. */
            int stem = x >= 2 && x <= 4 && y >= 2 && y <= 20;
            int top = y >= 18 && y <= 20 && x >= 2 && x <= 14;
            int mid = y >= 11 && y <= 13 && x >= 2 && x <= 10;
            if (stem || top || mid) {
                p[0] = 1.0f;
                p[1] = 1.0f;
                p[2] = 0.0f;
            }
        }
}

static unsigned q(float v, unsigned max)
{
    return (unsigned)(v * (float)max + 0.5f);
}

static uint8_t buf[64 * 64 * 16];

static void at_tile(int i, int w, int h)
{
    int tw = w / 4, th = h / 4;
    int tx = (i % 4) * tw, ty = h - th - (i / 4) * th;
    glRasterPos2f((float)tx + 10.3f, (float)ty + 12.6f);
}

static void draw(int w, int h)
{
    make_pattern();
    glClearColor(0.15f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* 0 RGBA / UNSIGNED_BYTE */
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++)
            for (int c = 0; c < 4; c++)
                buf[(y * IW + x) * 4 + c] = (uint8_t)q(pat[y][x][c], 255);
    at_tile(0, w, h);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    /* 2 BGRA */
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            uint8_t *b = &buf[(y * IW + x) * 4];
            uint8_t t = b[0];
            b[0] = b[2];
            b[2] = t;
        }
    at_tile(2, w, h);
    glDrawPixels(IW, IH, GL_BGRA, GL_UNSIGNED_BYTE, buf);

    /* 1 RGB alignment 1 and 3 RGB alignment 4 (rows of 111 bytes padded to 112) */
    for (int pass = 0; pass < 2; pass++) {
        size_t stride = pass ? 112 : 111;
        memset(buf, 0x55, sizeof buf);
        for (int y = 0; y < IH; y++)
            for (int x = 0; x < IW; x++)
                for (int c = 0; c < 3; c++)
                    buf[(size_t)y * stride + (size_t)x * 3 + (size_t)c] =
                        (uint8_t)q(pat[y][x][c], 255);
        glPixelStorei(GL_UNPACK_ALIGNMENT, pass ? 4 : 1);
        at_tile(pass ? 3 : 1, w, h);
        glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE, buf);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* 4 LUMINANCE (the red ramp plus blue), 5 LUMINANCE_ALPHA */
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            float l = 0.7f * pat[y][x][0] + 0.3f * pat[y][x][2];
            buf[y * IW + x] = (uint8_t)q(l, 255);
            buf[4096 + (y * IW + x) * 2] = (uint8_t)q(pat[y][x][1], 255);
            buf[4096 + (y * IW + x) * 2 + 1] = (uint8_t)q(pat[y][x][3], 255);
        }
    at_tile(4, w, h);
    glDrawPixels(IW, IH, GL_LUMINANCE, GL_UNSIGNED_BYTE, buf);
    at_tile(5, w, h);
    glDrawPixels(IW, IH, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, buf + 4096);

    /* 6 RED, GREEN, BLUE planes through colour masks */
    static const GLenum planes[3] = {GL_RED, GL_GREEN, GL_BLUE};
    for (int c = 0; c < 3; c++) {
        for (int y = 0; y < IH; y++)
            for (int x = 0; x < IW; x++)
                buf[y * IW + x] = (uint8_t)q(pat[y][x][c], 255);
        glColorMask(c == 0, c == 1, c == 2, GL_TRUE);
        at_tile(6, w, h);
        glDrawPixels(IW, IH, planes[c], GL_UNSIGNED_BYTE, buf);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* 7 FLOAT */
    at_tile(7, w, h);
    glDrawPixels(IW, IH, GL_RGBA, GL_FLOAT, pat);

    /* 8 5_6_5, 9 4_4_4_4, 10 BGRA 1_5_5_5_REV */
    uint16_t *s16 = (uint16_t *)buf;
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            const float *p = pat[y][x];
            s16[y * IW + x] = (uint16_t)(q(p[0], 31) << 11 | q(p[1], 63) << 5 | q(p[2], 31));
        }
    at_tile(8, w, h);
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, buf);
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            const float *p = pat[y][x];
            s16[y * IW + x] =
                (uint16_t)(q(p[0], 15) << 12 | q(p[1], 15) << 8 | q(p[2], 15) << 4 | q(p[3], 15));
        }
    at_tile(9, w, h);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, buf);
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            const float *p = pat[y][x];
            /* BGRA order, first component (B) in the low bits. */
            s16[y * IW + x] = (uint16_t)(q(p[2], 31) | q(p[1], 31) << 5 | q(p[0], 31) << 10 |
                                         q(p[3], 1) << 15);
        }
    at_tile(10, w, h);
    glDrawPixels(IW, IH, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, buf);

    /* 11 10_10_10_2 with swapped bytes */
    uint32_t *s32 = (uint32_t *)buf;
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            const float *p = pat[y][x];
            uint32_t v = q(p[0], 1023) << 22 | q(p[1], 1023) << 12 | q(p[2], 1023) << 2 |
                         q(p[3], 3);
            s32[y * IW + x] = v >> 24 | (v >> 8 & 0xff00u) | (v << 8 & 0xff0000u) | v << 24;
        }
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    at_tile(11, w, h);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, buf);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);

    /* 12 3_3_2 */
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            const float *p = pat[y][x];
            buf[y * IW + x] = (uint8_t)(q(p[0], 7) << 5 | q(p[1], 7) << 2 | q(p[2], 3));
        }
    at_tile(12, w, h);
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, buf);

    /* 13 SHORT inside a 50-pixel-wide image, skipping 4 pixels and 3 rows */
    int16_t *ss = (int16_t *)buf;
    memset(buf, 0, sizeof buf);
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++)
            for (int c = 0; c < 4; c++)
                ss[((y + 3) * 50 + x + 4) * 4 + c] = (int16_t)q(pat[y][x][c], 32767);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 50);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    at_tile(13, w, h);
    glDrawPixels(IW, IH, GL_RGBA, GL_SHORT, buf);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);

    /* 14 8_8_8_8_REV (R in the low byte) */
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            const float *p = pat[y][x];
            s32[y * IW + x] = q(p[0], 255) | q(p[1], 255) << 8 | q(p[2], 255) << 16 |
                              q(p[3], 255) << 24;
        }
    at_tile(14, w, h);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, buf);

    /* 15 pixel transfer: red halved, green inverted by scale -1 bias 1, blue biased */
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++)
            for (int c = 0; c < 4; c++)
                buf[(y * IW + x) * 4 + c] = (uint8_t)q(pat[y][x][c], 255);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_SCALE, -1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.25f);
    at_tile(15, w, h);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
}

const struct scene_desc scene = {.draw = draw};
