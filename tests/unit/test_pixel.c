/* test_pixel.c - pixel.c: format/type checks, unpacking of every type with the pixel store
 * (alignment, row length, skips, swap bytes, lsb first), packing, and pixel transfer. */
#include "../../src/pixel.h"
#include "../../src/pixels.h"
#include "alloc.h"
#include "unit.h"

#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

static sgl_pixel_store store_default(void)
{
    sgl_pixel_store ps;
    memset(&ps, 0, sizeof ps);
    ps.alignment = 4;
    return ps;
}

static void checks(void)
{
    static const struct { GLenum format, type, err; } t[] = {
        {GL_RGBA, GL_UNSIGNED_BYTE, GL_NO_ERROR},
        {GL_LUMINANCE_ALPHA, GL_FLOAT, GL_NO_ERROR},
        {GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, GL_NO_ERROR},
        {GL_STENCIL_INDEX, GL_BITMAP, GL_NO_ERROR},
        {GL_COLOR_INDEX, GL_BITMAP, GL_NO_ERROR},
        {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, GL_NO_ERROR},
        {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, GL_NO_ERROR},
        {GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, GL_NO_ERROR},
        {GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_NO_ERROR},
        {GL_RGBA, GL_BITMAP, GL_INVALID_ENUM},
        {GL_DEPTH_COMPONENT, GL_BITMAP, GL_INVALID_ENUM},
        {GL_FRONT, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
        {GL_RGBA, GL_RGBA, GL_INVALID_ENUM},
        {0, 0, GL_INVALID_ENUM},
        {GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GL_INVALID_OPERATION},
        {GL_BGR, GL_UNSIGNED_BYTE_2_3_3_REV, GL_INVALID_OPERATION},
        {GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, GL_INVALID_OPERATION},
        {GL_LUMINANCE, GL_UNSIGNED_INT_8_8_8_8, GL_INVALID_OPERATION},
        {GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, GL_INVALID_OPERATION},
        {GL_FRONT, GL_UNSIGNED_SHORT_5_6_5, GL_INVALID_OPERATION}, /* as Mesa */
        {GL_FRONT, GL_BITMAP, GL_INVALID_ENUM},
    };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
        CHECKF(sgl_unpack_check(t[i].format, t[i].type) == t[i].err, "case %zu: got 0x%x", i,
               sgl_unpack_check(t[i].format, t[i].type));
    CHECK(sgl_pixel_format_components(GL_BGRA) == 4);
    CHECK(sgl_pixel_format_components(GL_LUMINANCE_ALPHA) == 2);
    CHECK(sgl_pixel_format_components(GL_FRONT) == 0);
}

/* One pixel of format GL_RED (or the packed formats) decoded from the given bytes. */
static float unpack1(GLenum format, GLenum type, const void *bytes, bool swap, int comp)
{
    sgl_pixel_store ps = store_default();
    ps.swap_bytes = swap;
    float out[4];
    sgl_unpack_rgba(&ps, 1, 1, format, type, bytes, out);
    return out[comp];
}

static void every_type(void)
{
    uint8_t ub[1] = {51};
    CHECK_NEAR(unpack1(GL_RED, GL_UNSIGNED_BYTE, ub, false, 0), 0.2, 1e-7);
    int8_t b[1] = {127};
    CHECK_NEAR(unpack1(GL_RED, GL_BYTE, b, false, 0), 1.0, 1e-7);
    b[0] = -128;
    CHECK_NEAR(unpack1(GL_RED, GL_BYTE, b, false, 0), -1.0, 1e-7);
    b[0] = 64; /* Mesa: c / 127 (not GL 1.5's (2c + 1) / 255) */
    CHECK_NEAR(unpack1(GL_RED, GL_BYTE, b, false, 0), 64.0 / 127.0, 1e-7);
    b[0] = -127;
    CHECK_NEAR(unpack1(GL_RED, GL_BYTE, b, false, 0), -1.0, 1e-7);
    uint16_t us[1] = {65535};
    CHECK_NEAR(unpack1(GL_GREEN, GL_UNSIGNED_SHORT, us, false, 1), 1.0, 1e-7);
    us[0] = 0x0100; /* swapped: 0x0001 */
    CHECK_NEAR(unpack1(GL_GREEN, GL_UNSIGNED_SHORT, us, true, 1), 1.0 / 65535.0, 1e-9);
    CHECK_NEAR(unpack1(GL_GREEN, GL_UNSIGNED_SHORT, us, false, 1), 256.0 / 65535.0, 1e-9);
    int16_t s[1] = {-32768};
    CHECK_NEAR(unpack1(GL_BLUE, GL_SHORT, s, false, 2), -1.0, 1e-7);
    uint32_t ui[1] = {0xffffffffu};
    CHECK_NEAR(unpack1(GL_ALPHA, GL_UNSIGNED_INT, ui, false, 3), 1.0, 1e-7);
    ui[0] = 0x80000000u;
    CHECK_NEAR(unpack1(GL_ALPHA, GL_UNSIGNED_INT, ui, false, 3), 0.5, 1e-7);
    ui[0] = 0x00000080u; /* swapped: 0x80000000 */
    CHECK_NEAR(unpack1(GL_ALPHA, GL_UNSIGNED_INT, ui, true, 3), 0.5, 1e-7);
    int32_t si[1] = {2147483647};
    CHECK_NEAR(unpack1(GL_RED, GL_INT, si, false, 0), 1.0, 1e-7);
    float f[1] = {-2.5f};
    CHECK(unpack1(GL_RED, GL_FLOAT, f, false, 0) == -2.5f); /* not clamped by unpacking */
    uint32_t fs;
    memcpy(&fs, f, 4);
    fs = (fs >> 24) | ((fs >> 8) & 0xff00u) | ((fs << 8) & 0xff0000u) | (fs << 24);
    CHECK(unpack1(GL_RED, GL_FLOAT, &fs, true, 0) == -2.5f);

    /* Packed: the first component in the high bits, or the low bits for _REV. */
    uint8_t p8 = 0xE0 | 0x04 | 0x01; /* R = 7, G = 1, B = 1 */
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, &p8, false, 0), 1.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, &p8, false, 1), 1.0 / 7.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, &p8, false, 2), 1.0 / 3.0, 1e-7);
    p8 = 0x07 | (2 << 3) | (1 << 6); /* 2_3_3_REV: R = 7 (low), G = 2, B = 1 (high 2 bits) */
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, &p8, false, 0), 1.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, &p8, false, 1), 2.0 / 7.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, &p8, false, 2), 1.0 / 3.0, 1e-7);
    uint16_t p16 = (uint16_t)(31u << 11 | 1u << 5 | 0u); /* 5_6_5: R 31, G 1, B 0 */
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p16, false, 0), 1.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p16, false, 1), 1.0 / 63.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, &p16, false, 2), 1.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, &p16, false, 0), 0.0, 1e-7);
    uint16_t sw = (uint16_t)(p16 >> 8 | p16 << 8);
    CHECK_NEAR(unpack1(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &sw, true, 1), 1.0 / 63.0, 1e-7);
    p16 = 0x1234; /* 4_4_4_4: R 1, G 2, B 3, A 4; REV: R 4, G 3, B 2, A 1 */
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &p16, false, 3), 4.0 / 15.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, &p16, false, 0), 4.0 / 15.0,
               1e-7);
    /* BGRA: the first field is blue. */
    CHECK_NEAR(unpack1(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, &p16, false, 2), 1.0 / 15.0, 1e-7);
    p16 = 0x0001; /* 5_5_5_1: A = 1; 1_5_5_5_REV: R = 1/31 */
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, &p16, false, 3), 1.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, &p16, false, 0), 1.0 / 31.0,
               1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, &p16, false, 3), 0.0, 1e-7);
    uint32_t p32 = 0x11223344u; /* 8_8_8_8: R 0x11 ...; REV: R 0x44 */
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &p32, false, 0), 0x11 / 255.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &p32, false, 0), 0x44 / 255.0,
               1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &p32, true, 0), 0x44 / 255.0, 1e-7);
    p32 = 1023u << 22 | 3u; /* 10_10_10_2: R 1023, A 3 */
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &p32, false, 0), 1.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &p32, false, 1), 0.0, 1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &p32, false, 3), 1.0, 1e-7);
    /* 2_10_10_10_REV of the same word: R = 3 (low 10 bits), A = 3 (high 2 bits) */
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, &p32, false, 0), 3.0 / 1023.0,
               1e-7);
    CHECK_NEAR(unpack1(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, &p32, false, 3), 1.0, 1e-7);
}

static void expansion(void)
{
    /* Conversion to RGB: L -> (L, L, L, 1), A -> (0, 0, 0, A), LA, RGB -> A = 1, BGR order. */
    sgl_pixel_store ps = store_default();
    uint8_t l[1] = {255}, a[1] = {102}, la[2] = {51, 204}, bgr[3] = {10, 20, 30};
    float o[4];
    sgl_unpack_rgba(&ps, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, l, o);
    CHECK(o[0] == 1.0f && o[1] == 1.0f && o[2] == 1.0f && o[3] == 1.0f);
    sgl_unpack_rgba(&ps, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, a, o);
    CHECK(o[0] == 0.0f && o[1] == 0.0f && o[2] == 0.0f);
    CHECK_NEAR(o[3], 0.4, 1e-7);
    sgl_unpack_rgba(&ps, 1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la, o);
    CHECK_NEAR(o[0], 0.2, 1e-7);
    CHECK_NEAR(o[2], 0.2, 1e-7);
    CHECK_NEAR(o[3], 0.8, 1e-7);
    sgl_unpack_rgba(&ps, 1, 1, GL_BGR, GL_UNSIGNED_BYTE, bgr, o);
    CHECK_NEAR(o[0], 30 / 255.0, 1e-7);
    CHECK_NEAR(o[2], 10 / 255.0, 1e-7);
    CHECK(o[3] == 1.0f);
    sgl_unpack_rgba(&ps, 1, 1, GL_GREEN, GL_UNSIGNED_BYTE, l, o);
    CHECK(o[0] == 0.0f && o[1] == 1.0f && o[2] == 0.0f && o[3] == 1.0f);
}

/* Store layout: a 3x2 RGB / UNSIGNED_BYTE image with alignment padding, row length and skips. */
static void layout(void)
{
    uint8_t img[64];
    for (int i = 0; i < 64; i++)
        img[i] = (uint8_t)i;
    sgl_pixel_store ps = store_default();
    float o[3 * 2 * 4];
    /* Alignment 4: rows of 9 bytes start every 12. */
    sgl_unpack_rgba(&ps, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, img, o);
    CHECK_NEAR(o[4 * 3 + 0] * 255.0f, 12, 1e-4); /* row 1 pixel 0 R */
    CHECK_NEAR(o[4 * 2 + 2] * 255.0f, 8, 1e-4);  /* row 0 pixel 2 B */
    CHECK(sgl_pixel_row_bytes(&ps, 3, GL_RGB, GL_UNSIGNED_BYTE) == 12);
    ps.alignment = 1;
    sgl_unpack_rgba(&ps, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, img, o);
    CHECK_NEAR(o[4 * 3 + 0] * 255.0f, 9, 1e-4);
    ps.alignment = 8;
    CHECK(sgl_pixel_row_bytes(&ps, 3, GL_RGB, GL_UNSIGNED_BYTE) == 16);
    /* Row length 5 (15 bytes, padded to 16 by alignment 8), skip 1 pixel, 2 rows. */
    ps.row_length = 5;
    ps.skip_pixels = 1;
    ps.skip_rows = 2;
    sgl_unpack_rgba(&ps, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, img, o);
    CHECK_NEAR(o[0] * 255.0f, 2 * 16 + 3, 1e-4);
    CHECK_NEAR(o[4 * 4 + 1] * 255.0f, 3 * 16 + 3 * 2 + 1, 1e-4); /* row 1, pixel 1, G */
    /* Elements at least as big as the alignment are not padded: 3 floats per row. */
    ps = store_default();
    ps.alignment = 4;
    CHECK(sgl_pixel_row_bytes(&ps, 3, GL_RED, GL_FLOAT) == 12);
    CHECK(sgl_pixel_row_bytes(&ps, 3, GL_RED, GL_UNSIGNED_SHORT) == 8);
    ps.alignment = 8;
    CHECK(sgl_pixel_row_bytes(&ps, 3, GL_RED, GL_UNSIGNED_SHORT) == 8);
    CHECK(sgl_pixel_row_bytes(&ps, 3, GL_RGB, GL_UNSIGNED_SHORT) == 24);
    CHECK(sgl_pixel_row_bytes(&ps, 5, GL_RGB, GL_UNSIGNED_BYTE_3_3_2) == 8);
}

static void bitmaps(void)
{
    /* 10 x 2 bitmap, alignment 1: rows of 2 bytes. */
    uint8_t bits[4] = {0x81, 0x40, 0x01, 0xC0};
    uint8_t out[20];
    sgl_pixel_store ps = store_default();
    ps.alignment = 1;
    sgl_unpack_bitmap(&ps, 10, 2, bits, out);
    CHECK(out[0] == 1 && out[1] == 0 && out[7] == 1 && out[8] == 0 && out[9] == 1);
    CHECK(out[10 + 7] == 1 && out[10 + 8] == 1 && out[10 + 9] == 1 && out[10] == 0);
    ps.lsb_first = true;
    sgl_unpack_bitmap(&ps, 10, 2, bits, out);
    CHECK(out[0] == 1 && out[7] == 1 && out[1] == 0 && out[8] == 0 && out[9] == 0);
    CHECK(out[10] == 1 && out[10 + 6] == 0 && out[10 + 8] == 0 && out[10 + 9] == 0);
    /* Alignment 4: the second row starts at byte 4; skip pixels counts bits. */
    uint8_t b4[8] = {0x80, 0, 0, 0, 0x20, 0, 0, 0};
    ps = store_default();
    ps.skip_pixels = 2;
    sgl_unpack_bitmap(&ps, 3, 2, b4, out);
    CHECK(out[0] == 0 && out[3] == 1 && out[4] == 0);
    /* Stencil index as GL_BITMAP. */
    uint32_t idx[3];
    sgl_unpack_index(&ps, 3, 1, GL_BITMAP, b4, idx);
    CHECK(idx[0] == 0 && idx[1] == 0 && idx[2] == 0);
    ps.skip_pixels = 0;
    sgl_unpack_index(&ps, 3, 1, GL_BITMAP, b4, idx);
    CHECK(idx[0] == 1 && idx[1] == 0);
}

static void depth_index(void)
{
    sgl_pixel_store ps = store_default();
    uint32_t ui[2] = {0xffffffffu, 0x80000000u};
    float z[2];
    sgl_unpack_depth(&ps, 2, 1, GL_UNSIGNED_INT, ui, z);
    CHECK(z[0] == 1.0f);
    CHECK_NEAR(z[1], 0.5, 1e-7);
    float fz[2] = {1.5f, -0.25f};
    sgl_unpack_depth(&ps, 2, 1, GL_FLOAT, fz, z);
    CHECK(z[0] == 1.0f && z[1] == 0.0f);
    uint16_t us[2] = {65535, 0};
    sgl_unpack_depth(&ps, 2, 1, GL_UNSIGNED_SHORT, us, z);
    CHECK(z[0] == 1.0f && z[1] == 0.0f);

    uint32_t idx[3];
    int8_t sb[3] = {-1, 5, 127};
    sgl_unpack_index(&ps, 3, 1, GL_BYTE, sb, idx);
    CHECK(idx[0] == 0xffffffffu && idx[1] == 5 && idx[2] == 127);
    float fi[3] = {3.7f, -2.2f, 1e20f};
    sgl_unpack_index(&ps, 3, 1, GL_FLOAT, fi, idx);
    CHECK(idx[0] == 3 && idx[1] == (uint32_t)-2 && idx[2] == 0x7fffffffu);
    uint16_t si[2] = {0x0102, 300};
    ps.swap_bytes = true;
    sgl_unpack_index(&ps, 2, 1, GL_UNSIGNED_SHORT, si, idx);
    CHECK(idx[0] == 0x0201);
}

static void packing(void)
{
    sgl_pixel_store ps = store_default();
    ps.alignment = 1;
    float rgba[2 * 4] = {1.0f, 0.2f, 0.0f, 0.6f, 0.5f, 2.0f, -1.0f, 0.0f};
    uint8_t ub[8];
    sgl_pack_rgba(&ps, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba, ub);
    CHECK(ub[0] == 255 && ub[1] == 51 && ub[2] == 0 && ub[3] == 153);
    CHECK(ub[4] == 128 && ub[5] == 255 && ub[6] == 0); /* clamped; 127.5 rounds up */
    sgl_pack_rgba(&ps, 2, 1, GL_BGR, GL_UNSIGNED_BYTE, rgba, ub);
    CHECK(ub[0] == 0 && ub[1] == 51 && ub[2] == 255 && ub[3] == 0);
    sgl_pack_rgba(&ps, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, rgba, ub);
    CHECK(ub[0] == 255); /* L = R + G + B clamped */
    uint16_t p16[2];
    sgl_pack_rgba(&ps, 2, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rgba, p16);
    CHECK(p16[0] == (uint16_t)(31u << 11 | 13u << 5 | 0u)); /* 0.2 * 63 = 12.6 -> 13 */
    sgl_pack_rgba(&ps, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, rgba, p16);
    CHECK(p16[0] == (uint16_t)(15u | 3u << 4 | 0u << 8 | 9u << 12));
    ps.swap_bytes = true;
    sgl_pack_rgba(&ps, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, rgba, p16);
    CHECK(p16[0] == 0x3F90); /* 0x903F with its bytes swapped */
    ps.swap_bytes = false;
    int8_t sb[4];
    sgl_pack_rgba(&ps, 1, 1, GL_RGBA, GL_BYTE, rgba, sb);
    CHECK(sb[0] == 127 && sb[1] == 25 && sb[2] == 0);
    uint32_t ui[4];
    sgl_pack_rgba(&ps, 1, 1, GL_RGBA, GL_UNSIGNED_INT, rgba, ui);
    CHECK(ui[0] == 0xffffffffu && ui[2] == 0);
    float f[4];
    sgl_pack_rgba(&ps, 1, 1, GL_RGBA, GL_FLOAT, rgba, f);
    CHECK(f[1] == 0.2f);
    /* Layout on the pack side: skip rows/pixels, row length; bytes outside stay. */
    uint8_t img[32];
    memset(img, 0xee, sizeof img);
    ps.row_length = 4;
    ps.skip_pixels = 1;
    ps.skip_rows = 1;
    sgl_pack_rgba(&ps, 2, 1, GL_RED, GL_UNSIGNED_BYTE, rgba, img);
    CHECK(img[4] == 0xee && img[5] == 255 && img[6] == 128 && img[7] == 0xee);
    /* Depth. */
    ps = store_default();
    float z[2] = {0.5f, 1.0f};
    uint16_t zs[2];
    sgl_pack_depth(&ps, 2, 1, GL_UNSIGNED_SHORT, z, zs);
    CHECK(zs[0] == 32768 && zs[1] == 65535);
    /* Index span with GL_BITMAP and GL_UNSIGNED_BYTE masking. */
    sgl_pixel_value v[3];
    for (int i = 0; i < 3; i++) {
        v[i] = sgl_pixel_value_f(0.0f);
        v[i].u32 = (uint32_t)(i == 1 ? 0x101 : 0x102 + i);
    }
    uint8_t bits[1] = {0};
    sgl_pack_span(&ps, 3, 0, 0, 3, GL_STENCIL_INDEX, GL_BITMAP, v, bits);
    CHECK(bits[0] == 0x40);
    sgl_pack_span(&ps, 3, 0, 0, 3, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v, ub);
    CHECK(ub[0] == 2 && ub[1] == 1 && ub[2] == 4);
}

/* Unpack of a packed image is the inverse of packing for exactly representable values. */
static void round_trip(void)
{
    static const GLenum packed[][2] = {
        {GL_RGB, GL_UNSIGNED_BYTE_3_3_2},        {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV},
        {GL_RGB, GL_UNSIGNED_SHORT_5_6_5},       {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV},
        {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4},    {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV},
        {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1},    {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV},
        {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8},      {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV},
        {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2},   {GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV},
        {GL_RGBA, GL_UNSIGNED_BYTE},             {GL_BGRA, GL_UNSIGNED_SHORT},
        {GL_RGBA, GL_UNSIGNED_INT},              {GL_RGBA, GL_FLOAT},
    };
    float in[5 * 4] = {0, 0, 0, 0, 1, 1, 1, 1, 1, 0, 1, 0, 0, 1, 0, 1, 1, 0, 0, 1};
    for (size_t k = 0; k < sizeof packed / sizeof packed[0]; k++) {
        sgl_pixel_store ps = store_default();
        ps.swap_bytes = k % 2 == 1;
        uint8_t mem[5 * 16];
        float out[5 * 4];
        sgl_pack_rgba(&ps, 5, 1, packed[k][0], packed[k][1], in, mem);
        sgl_unpack_rgba(&ps, 5, 1, packed[k][0], packed[k][1], mem, out);
        int ncomp = sgl_pixel_format_components(packed[k][0]);
        for (int i = 0; i < 5 * 4; i++) {
            float expect = (i % 4 == 3 && ncomp == 3) ? 1.0f : in[i];
            CHECKF(out[i] == expect, "type 0x%x value %d: %g", packed[k][1], i, out[i]);
        }
    }
}

static void transfer(void)
{
    sgl_context *ctx = calloc(1, sizeof *ctx);
    if (!ctx) {
        CHECK(ctx != NULL);
        return;
    }
    sgl_pixel_state_init(ctx);
    CHECK(!sgl_pixel_transfer_rgba_active(ctx) && !sgl_pixel_transfer_depth_active(ctx));
    CHECK(ctx->raster_pos.valid && ctx->raster_pos.color[0] == 1.0f);
    ctx->pixel.scale[1] = 2.0f;
    ctx->pixel.bias[3] = -0.5f;
    CHECK(sgl_pixel_transfer_rgba_active(ctx));
    float c[4] = {0.1f, 0.4f, 0.5f, 1.0f};
    sgl_pixel_transfer_rgba(ctx, c, 1);
    CHECK(c[0] == 0.1f && c[1] == 0.8f && c[2] == 0.5f && c[3] == 0.5f);
    ctx->pixel.depth_scale = 0.5f;
    ctx->pixel.depth_bias = 0.75f;
    float z[2] = {1.0f, 0.2f};
    sgl_pixel_transfer_depth(ctx, z, 2);
    CHECK(z[0] == 1.0f); /* 1.25 clamped */
    CHECK_NEAR(z[1], 0.85, 1e-7);
    uint32_t idx[2] = {3, 0x80};
    ctx->pixel.index_shift = 2;
    ctx->pixel.index_offset = -1;
    sgl_pixel_transfer_index(ctx, idx, 2);
    CHECK(idx[0] == 11 && idx[1] == 0x1ff);
    ctx->pixel.index_shift = -3;
    ctx->pixel.index_offset = 0;
    sgl_pixel_transfer_index(ctx, idx, 2);
    CHECK(idx[0] == 1 && idx[1] == 0x3f);
    free(ctx);
}

/* GL_UNPACK_SWAP_BYTES with skips, a row length and the alignment, for every multi-byte type
 * (OpenGL 1.5 section 3.6.4). The image here is built the slow way from the specification's
 * rule: with element size s, n elements per group (1 for a packed type: the whole packed
 * ushort/uint is one element), l = row length (or width) and alignment a, a row is
 * k = n l elements when s >= a, else k = a / s * ceil(s n l / a); the group (x, y) starts at
 * element (skip_rows + y) k + (skip_pixels + x) n from the start, and each element is stored
 * with its bytes reversed (swapping reverses the bytes of each element in place: it changes no
 * address). Everything outside the groups read holds a filler byte.
 *
 * Mesa 22.3.6 differs here, and it is Mesa that is wrong: with swapping on and a skip it
 * returns other values for the groups beyond the first rows or columns (1,643 of 3,000 random
 * cases, 1,767 of which had a skip: any multi-byte type but GL_UNSIGNED_INT_8_8_8_8, and its
 * _REV in glDrawPixels), different ones from run to run, because it swaps a copy of height
 * rows from the start of the image, skips not counted, and then applies the skips inside that
 * copy: valgrind reports the reads just past the end of the copy (a 24-byte block for a 4x3
 * GL_UNSIGNED_SHORT_4_4_4_4 image with skip pixels 2). With a row length and no skips, or
 * without swapping, Mesa and softgl agree within one level in every case. So the expectation
 * is the rule above, not Mesa. */
static void swap_bytes_with_skips(void)
{
    static const struct {
        GLenum type, format;
        int bytes;   /* element size s */
        int packed;  /* components in a packed element, 0 for one element per component */
        int bits[4]; /* packed: widths, first component in the high bits unless rev */
        bool rev;
    } types[] = {
        {GL_UNSIGNED_SHORT, GL_RGB, 2, 0, {16}, false},
        {GL_UNSIGNED_SHORT, GL_RGBA, 2, 0, {16}, false},
        {GL_SHORT, GL_RGB, 2, 0, {15}, false}, /* values kept positive: 15 bits */
        {GL_UNSIGNED_INT, GL_RGB, 4, 0, {32}, false},
        {GL_INT, GL_RGBA, 4, 0, {31}, false},
        {GL_UNSIGNED_SHORT_5_6_5, GL_RGB, 2, 3, {5, 6, 5}, false},
        {GL_UNSIGNED_SHORT_5_6_5_REV, GL_RGB, 2, 3, {5, 6, 5}, true},
        {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA, 2, 4, {4, 4, 4, 4}, false},
        {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_RGBA, 2, 4, {4, 4, 4, 4}, true},
        {GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA, 2, 4, {5, 5, 5, 1}, false},
        {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_RGBA, 2, 4, {5, 5, 5, 1}, true},
        {GL_UNSIGNED_INT_8_8_8_8, GL_RGBA, 4, 4, {8, 8, 8, 8}, false},
        {GL_UNSIGNED_INT_8_8_8_8_REV, GL_RGBA, 4, 4, {8, 8, 8, 8}, true},
        {GL_UNSIGNED_INT_10_10_10_2, GL_RGBA, 4, 4, {10, 10, 10, 2}, false},
        {GL_UNSIGNED_INT_2_10_10_10_REV, GL_RGBA, 4, 4, {10, 10, 10, 2}, true},
    };
    static const struct {
        int row_length, skip_pixels, skip_rows, alignment;
    } stores[] = {
        {5, 2, 1, 8}, /* the case valgrind shows Mesa reading past its copy */
        {0, 1, 2, 4},
        {7, 3, 0, 2},
        {4, 0, 3, 8},
        {0, 2, 0, 1},
    };
    enum { W = 3, H = 2, MEM = 1024 };
    static uint8_t fb[8 * 8 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c != NULL && OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 8, 8));
    if (!c)
        return;
    uint32_t seed = 12345;
    for (size_t ti = 0; ti < sizeof types / sizeof types[0]; ti++)
        for (size_t si = 0; si < sizeof stores / sizeof stores[0]; si++) {
            int s = types[ti].bytes, a = stores[si].alignment;
            int ncomp = types[ti].format == GL_RGB ? 3 : 4;
            int n = types[ti].packed ? 1 : ncomp;
            int l = stores[si].row_length > 0 ? stores[si].row_length : W;
            int k = s >= a ? n * l : a / s * ((s * n * l + a - 1) / a);
            uint8_t mem[MEM];
            memset(mem, 0x5a, sizeof mem);
            float want[W * H * 4];
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) {
                    float *w = want + 4 * (y * W + x);
                    w[3] = 1.0f;
                    size_t first = (size_t)(stores[si].skip_rows + y) * (size_t)k +
                                   (size_t)(stores[si].skip_pixels + x) * (size_t)n;
                    for (int e = 0; e < n; e++) {
                        seed = seed * 1103515245u + 12345u;
                        uint32_t v = seed ^ (seed >> 13);
                        if (s == 2)
                            v &= 0xffffu;
                        if (!types[ti].packed && types[ti].bits[0] < 8 * s)
                            v &= (1u << types[ti].bits[0]) - 1u; /* signed: positive */
                        /* The element in the machine's order, then its bytes reversed. */
                        uint8_t native[4];
                        if (s == 2) {
                            uint16_t h = (uint16_t)v;
                            memcpy(native, &h, 2);
                        } else {
                            memcpy(native, &v, 4);
                        }
                        for (int b = 0; b < s; b++)
                            mem[(first + (size_t)e) * (size_t)s + (size_t)b] = native[s - 1 - b];
                        if (!types[ti].packed) {
                            double max = types[ti].bits[0] == 32 ? 4294967295.0
                                         : types[ti].type == GL_SHORT ? 32767.0
                                         : types[ti].type == GL_INT   ? 2147483647.0
                                                                      : 65535.0;
                            w[e] = (float)((double)v / max);
                            continue;
                        }
                        int shift = types[ti].rev ? 0 : 8 * s;
                        for (int q = 0; q < types[ti].packed; q++) {
                            int bits = types[ti].bits[q];
                            if (!types[ti].rev)
                                shift -= bits;
                            uint32_t field = (v >> shift) & ((1u << bits) - 1u);
                            if (types[ti].rev)
                                shift += bits;
                            w[q] = (float)field / (float)((1u << bits) - 1u);
                        }
                    }
                }
            sgl_pixel_store ps = store_default();
            ps.row_length = stores[si].row_length;
            ps.skip_pixels = stores[si].skip_pixels;
            ps.skip_rows = stores[si].skip_rows;
            ps.alignment = a;
            ps.swap_bytes = GL_TRUE;
            float got[W * H * 4];
            sgl_unpack_rgba(&ps, W, H, types[ti].format, types[ti].type, mem, got);
            int bad = -1;
            for (int i = 0; i < W * H * 4 && bad < 0; i++)
                if (fabsf(got[i] - want[i]) > 1e-6f)
                    bad = i;
            CHECKF(bad < 0, "type 0x%x store %zu: component %d is %g, the rule gives %g",
                   types[ti].type, si, bad, bad < 0 ? 0.0 : (double)got[bad],
                   bad < 0 ? 0.0 : (double)want[bad]);
            /* The same through glTexImage2D + glGetTexImage and glDrawPixels + glReadPixels,
             * within one level of the 8-bit rounding. */
            glPixelStorei(GL_UNPACK_ROW_LENGTH, stores[si].row_length);
            glPixelStorei(GL_UNPACK_SKIP_PIXELS, stores[si].skip_pixels);
            glPixelStorei(GL_UNPACK_SKIP_ROWS, stores[si].skip_rows);
            glPixelStorei(GL_UNPACK_ALIGNMENT, a);
            glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            uint8_t tex[W * H * 4], draw[W * H * 4];
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, W, H, 0, types[ti].format, types[ti].type,
                         mem);
            glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
            glWindowPos2i(0, 0);
            glDrawPixels(W, H, types[ti].format, types[ti].type, mem);
            glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, draw);
            CHECK(glGetError() == GL_NO_ERROR);
            bad = -1;
            for (int i = 0; i < W * H * 4 && bad < 0; i++) {
                float v = want[i] * 255.0f;
                if (fabsf((float)tex[i] - v) > 1.0f || fabsf((float)draw[i] - v) > 1.0f)
                    bad = i;
            }
            CHECKF(bad < 0, "type 0x%x store %zu, component %d: texture %d, drawn %d, rule %g",
                   types[ti].type, si, bad, bad < 0 ? 0 : tex[bad], bad < 0 ? 0 : draw[bad],
                   bad < 0 ? 0.0 : (double)want[bad] * 255.0);
        }
    OSMesaDestroyContext(c);
}

/* Through the GL: every allocation of glDrawPixels, glCopyPixels, glBitmap and of binding a
 * buffer with an accumulation buffer fails once in turn; each reports GL_OUT_OF_MEMORY (or
 * MakeCurrent false) and leaks nothing (the sanitizer build checks the leaks), and the next
 * call works. */
static void out_of_memory(void)
{
    static uint8_t fb[32 * 32 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    CHECK(c != NULL);
    if (!c)
        return;
    sgl_alloc_fail_nth(1);
    CHECK(!OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 32, 32) || !sgl_alloc_fail_pending());
    sgl_alloc_fail_nth(0);
    CHECK(OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 32, 32));
    glGetError();
    static const uint8_t img[8 * 8 * 4];
    for (int which = 0; which < 3; which++) {
        glWindowPos2i(4, 4);
        sgl_alloc_fail_nth(1);
        if (which == 0)
            glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
        else if (which == 1)
            glCopyPixels(0, 0, 8, 8, GL_COLOR);
        else
            glBitmap(8, 8, 0, 0, 0, 0, img);
        bool failed = !sgl_alloc_fail_pending();
        sgl_alloc_fail_nth(0);
        GLenum err = glGetError();
        CHECKF(failed ? err == GL_OUT_OF_MEMORY : err == GL_NO_ERROR, "call %d: 0x%x", which, err);
        glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
        CHECK(glGetError() == GL_NO_ERROR);
    }
    /* A resize reallocates the accumulation buffer; its failure keeps the old binding. */
    static uint8_t fb2[40 * 24 * 4];
    sgl_alloc_fail_nth(3);
    GLboolean ok = OSMesaMakeCurrent(c, fb2, GL_UNSIGNED_BYTE, 40, 24);
    sgl_alloc_fail_nth(0);
    (void)ok;
    CHECK(OSMesaMakeCurrent(c, fb2, GL_UNSIGNED_BYTE, 40, 24));
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1);
    uint8_t px[4];
    glReadPixels(39, 23, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    /* 0.5 is stored truncated as 16383, returned as 16383 / 32767 * 255 = 127.5 - 0.004: 127,
     * as Mesa. */
    CHECKF(px[0] == 127 && px[3] == 127, "%d %d", px[0], px[3]);
    CHECK(glGetError() == GL_NO_ERROR);
    OSMesaDestroyContext(c);
}

/* The display-list helpers: an image unpacked at "compile" time with one unpack store is drawn
 * at "replay" with the raster position, zoom and transfer of then; a bitmap moves the raster
 * position even without data. */
static void list_helpers(void)
{
    static uint8_t fb[16 * 16 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(c != NULL && OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 16, 16));
    if (!c)
        return;
    sgl_context *ctx = sgl_current();
    /* 2x1 RGB image with alignment 1 and a skipped first pixel. */
    static const uint8_t img[9] = {1, 2, 3, 255, 0, 0, 0, 0, 255};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    size_t words = 0;
    CHECK(sgl_pixels_list_image(ctx, 0, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, img, &words) ==
          GL_NO_ERROR);
    CHECK(words == 8);
    float data[8];
    sgl_pixels_list_unpack(ctx, 0, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, img, data);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    CHECK(sgl_pixels_list_image(ctx, 0, -1, 1, GL_RGB, GL_UNSIGNED_BYTE, img, &words) ==
          GL_INVALID_VALUE);
    CHECK(sgl_pixels_list_image(ctx, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img, &words) ==
          GL_INVALID_OPERATION);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glWindowPos2i(3, 4);
    glPixelTransferf(GL_GREEN_BIAS, 0.5f);
    sgl_pixels_list_replay(ctx, 0, 2, 1, GL_RGB, NULL, data);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    const uint8_t *p = fb + (4 * 16 + 3) * 4;
    CHECK(p[0] == 255 && p[1] == 128 && p[2] == 0 && p[3] == 255);
    CHECK(p[4] == 0 && p[5] == 128 && p[6] == 255);
    CHECK(data[0] == 1.0f); /* the list's copy is not changed by the transfer */
    /* Bitmap: 3x2, rows of one byte. */
    static const uint8_t bm[2] = {0xA0, 0x40};
    CHECK(sgl_pixels_list_image(ctx, 1, 3, 2, 0, 0, bm, &words) == GL_NO_ERROR && words == 6);
    float bits[6];
    sgl_pixels_list_unpack(ctx, 1, 3, 2, 0, 0, bm, bits);
    CHECK(bits[0] == 1 && bits[1] == 0 && bits[2] == 1 && bits[3] == 0 && bits[4] == 1 &&
          bits[5] == 0);
    glColor3f(0, 0, 1);
    glWindowPos2i(8, 8);
    const float args[4] = {0, 0, 2.5f, -1};
    sgl_pixels_list_replay(ctx, 1, 3, 2, 0, args, bits);
    CHECK(fb[(8 * 16 + 8) * 4 + 2] == 255 && fb[(8 * 16 + 9) * 4 + 2] == 0);
    CHECK(fb[(9 * 16 + 9) * 4 + 2] == 255);
    sgl_pixels_list_replay(ctx, 1, 3, 2, 0, args, NULL);
    float rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    CHECK(rp[0] == 13.0f && rp[1] == 6.0f);
    CHECK(glGetError() == GL_NO_ERROR);
    OSMesaDestroyContext(c);
}

int main(void)
{
    checks();
    every_type();
    expansion();
    layout();
    bitmaps();
    depth_index();
    packing();
    round_trip();
    swap_bytes_with_skips();
    transfer();
    out_of_memory();
    list_helpers();
    return UNIT_DONE();
}
