/* errors_pixels.c — glReadPixels, glDrawPixels, glCopyPixels and glBitmap format/type/size
 * errors, glPixelStore, glPixelTransfer, glPixelZoom, glAccum and glClearAccum errors and
 * state (with GL_PIXEL_MODE_BIT and GL_ACCUM_BUFFER_BIT), and that pack state places read
 * pixels as specified. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#include <string.h>

/* Enough for the largest read below (8 x 8 RGBA floats = 1024 bytes) with
 * room for pack skips. */
static unsigned char out[4096];

/* No byte written on failure: fill with a marker first and check it survives. */
#define MARK 0xA5
static int untouched(void)
{
    for (size_t i = 0; i < sizeof out; i++)
        if (out[i] != MARK)
            return 0;
    return 1;
}

static void read_errors(void)
{
    static const GLenum bad_formats[] = { 0, GL_FRONT, GL_UNSIGNED_BYTE, 0xFFFF };
    static const GLenum bad_types[] = { 0, GL_RGBA, GL_FRONT, 0xFFFF };
    memset(out, MARK, sizeof out);
    for (size_t i = 0; i < T_COUNT(bad_formats); i++) {
        t_item = (long)bad_formats[i];
        CHECK_ERR(GL_INVALID_ENUM, glReadPixels(0, 0, 2, 2, bad_formats[i], GL_UNSIGNED_BYTE, out));
    }
    for (size_t i = 0; i < T_COUNT(bad_types); i++) {
        t_item = (long)bad_types[i];
        CHECK_ERR(GL_INVALID_ENUM, glReadPixels(0, 0, 2, 2, GL_RGBA, bad_types[i], out));
    }
    t_item = T_NO_ITEM;
    /* GL_BITMAP is only for index formats (4.3.2). */
    CHECK_ERR(GL_INVALID_ENUM, glReadPixels(0, 0, 2, 2, GL_RGBA, GL_BITMAP, out));
    /* Negative sizes (4.3.2 by reference to DrawPixels). */
    CHECK_ERR(GL_INVALID_VALUE, glReadPixels(0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK_ERR(GL_INVALID_VALUE, glReadPixels(0, 0, 2, -1, GL_RGBA, GL_UNSIGNED_BYTE, out));
    /* "If format is COLOR_INDEX and the GL is in RGBA mode, INVALID_OPERATION"
     * (Mesa prints an internal warning on stderr here, but reports the error). */
    CHECK_ERR(GL_INVALID_OPERATION, glReadPixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out));
    /* Packed types must match the number of components (GL 1.2, 3.6.4):
     * 5_6_5 is for RGB only, 4_4_4_4 for RGBA/BGRA only. */
    CHECK_ERR(GL_INVALID_OPERATION, glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, out));
    CHECK_ERR(GL_INVALID_OPERATION, glReadPixels(0, 0, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, out));
    CHECK_ERR(GL_INVALID_OPERATION,
              glBegin(GL_POINTS); glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, out); glEnd());
    CHECK(untouched());

    /* Valid reads: zero size, outside the window, other formats. */
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(untouched());
    CHECK_ERR(GL_NO_ERROR, glReadPixels(-10, -10, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, out));
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 2, 2, GL_BGRA, GL_UNSIGNED_BYTE, out));
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 2, 2, GL_LUMINANCE_ALPHA, GL_FLOAT, out));
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, out));
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out));
    /* GL_STENCIL_INDEX with GL_BITMAP is valid by the spec but left out:
     * Mesa 22.3.6 loops forever on it. */
}

static void draw_errors(void)
{
    static const GLubyte px[16] = { 0 };
    CHECK_ERR(GL_INVALID_ENUM, glDrawPixels(1, 1, GL_FRONT, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_ENUM, glDrawPixels(1, 1, GL_RGBA, GL_RGBA, px));
    CHECK_ERR(GL_INVALID_VALUE, glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glDrawPixels(1, -1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_OPERATION, glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); glEnd());
    /* Size before enums; a packed type makes even a non-format an operation error (Mesa). */
    CHECK_ERR(GL_INVALID_VALUE, glDrawPixels(-1, 1, GL_FRONT, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_OPERATION, glDrawPixels(1, 1, GL_FRONT, GL_UNSIGNED_SHORT_5_6_5, px));
    CHECK_ERR(GL_INVALID_ENUM, glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, px));
    /* Colour indices are drawn in RGBA mode (through the index-to-RGBA maps). */
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(1, 1, GL_COLOR_INDEX, GL_BITMAP, px));
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(2, 2, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, px));

    /* glCopyPixels: size, then type, then buffers. */
    CHECK_ERR(GL_INVALID_VALUE, glCopyPixels(0, 0, -1, 1, GL_COLOR));
    CHECK_ERR(GL_INVALID_VALUE, glCopyPixels(0, 0, 1, -1, GL_RGBA));
    CHECK_ERR(GL_INVALID_ENUM, glCopyPixels(0, 0, 1, 1, GL_RGBA));
    CHECK_ERR(GL_INVALID_ENUM, glCopyPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glCopyPixels(0, 0, 1, 1, GL_COLOR); glEnd());
    CHECK_ERR(GL_NO_ERROR, glCopyPixels(0, 0, 1, 1, GL_COLOR));
    CHECK_ERR(GL_NO_ERROR, glCopyPixels(0, 0, 1, 1, GL_DEPTH));
    CHECK_ERR(GL_NO_ERROR, glCopyPixels(0, 0, 1, 1, GL_STENCIL));
    CHECK_ERR(GL_NO_ERROR, glCopyPixels(-5, -5, 100, 100, GL_COLOR));

    /* glBitmap */
    CHECK_ERR(GL_INVALID_VALUE, glBitmap(-1, 1, 0, 0, 0, 0, px));
    CHECK_ERR(GL_INVALID_VALUE, glBitmap(1, -1, 0, 0, 0, 0, NULL));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glBitmap(0, 0, 0, 0, 0, 0, NULL); glEnd());
    /* A NULL bitmap still moves the raster position (spec 3.7). */
    glWindowPos2f(1, 2);
    CHECK_ERR(GL_NO_ERROR, glBitmap(0, 0, 0, 0, 2.5f, 1.25f, NULL));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 3.5f, 3.25f, 0, 1);
    CHECK_ERR(GL_NO_ERROR, glBitmap(8, 2, 0, 0, -1, 0, px));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 2.5f, 3.25f, 0, 1);
    /* An invalid raster position: no move. */
    glRasterPos3f(0, 0, 2);
    CHECK_ERR(GL_NO_ERROR, glBitmap(0, 0, 0, 0, 5, 5, NULL));
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_FALSE);
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    glRasterPos2f(0, 0);
}

/* glPixelTransfer, glPixelZoom and their queries; GL_PIXEL_MODE_BIT. */
static void transfer_zoom(void)
{
    CHECK_ERR(GL_INVALID_ENUM, glPixelTransferf(GL_FRONT, 2));
    CHECK_ERR(GL_INVALID_ENUM, glPixelTransferi(GL_ZOOM_X, 2));
    CHECK_ERR(GL_INVALID_ENUM, glPixelTransferf(GL_UNPACK_ALIGNMENT, 2));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPixelTransferf(GL_RED_SCALE, 2); glEnd());
    CHECK_GETF(GL_RED_SCALE, 1);
    CHECK_ERR(GL_NO_ERROR, glPixelTransferf(GL_RED_SCALE, 2));
    CHECK_ERR(GL_NO_ERROR, glPixelTransferf(GL_ALPHA_BIAS, -0.5f));
    CHECK_ERR(GL_NO_ERROR, glPixelTransferf(GL_DEPTH_SCALE, 0.25f));
    CHECK_ERR(GL_NO_ERROR, glPixelTransferf(GL_INDEX_OFFSET, 2.7f)); /* truncated, as Mesa */
    CHECK_ERR(GL_NO_ERROR, glPixelTransferi(GL_INDEX_SHIFT, -3));
    CHECK_ERR(GL_NO_ERROR, glPixelTransferf(GL_MAP_COLOR, 0.3f));
    CHECK_GETF(GL_RED_SCALE, 2);
    CHECK_GETF(GL_ALPHA_BIAS, -0.5f);
    CHECK_GETF(GL_DEPTH_SCALE, 0.25f);
    CHECK_GETI(GL_INDEX_OFFSET, 2);
    CHECK_GETI(GL_INDEX_SHIFT, -3);
    CHECK_GETI(GL_MAP_COLOR, GL_TRUE);
    CHECK_GETI(GL_MAP_STENCIL, GL_FALSE);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPixelZoom(2, 2); glEnd());
    CHECK_ERR(GL_NO_ERROR, glPixelZoom(-2, 0));
    CHECK_GETF(GL_ZOOM_X, -2);
    CHECK_GETF(GL_ZOOM_Y, 0);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_PIXEL_MODE_BIT));
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_INDEX_OFFSET, 0);
    glPixelZoom(1, 1);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_RED_SCALE, 2);
    CHECK_GETI(GL_INDEX_OFFSET, 2);
    CHECK_GETF(GL_ZOOM_X, -2);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_ALPHA_BIAS, 0);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_INDEX_OFFSET, 0);
    glPixelTransferf(GL_INDEX_SHIFT, 0);
    glPixelTransferf(GL_MAP_COLOR, 0);
    glPixelZoom(1, 1);
    CHECK_GETI(GL_PIXEL_MAP_I_TO_R_SIZE, 1);
    CHECK_GETI(GL_MAX_PIXEL_MAP_TABLE, 256);
}

/* Scale and bias apply to glReadPixels (4.3.2), then the result is clamped. */
static void read_transfer(void)
{
    glClearColor(0.4f, 0.4f, 0.4f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelTransferf(GL_RED_SCALE, 2);
    glPixelTransferf(GL_GREEN_BIAS, 0.8f);
    GLubyte p[4] = { 0 };
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    CHECK(p[0] == 204 && p[1] == 255 && p[2] == 102 && p[3] == 102);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* Index arithmetic applies to stencil images drawn and copied (spec 3.6.5 "Arithmetic on
 * Indices", 4.3.3) and read (4.3.2). Mesa 22.3.6 applies GL_INDEX_OFFSET / GL_INDEX_SHIFT in
 * glReadPixels only. */
static void stencil_transfer(void)
{
    static const GLubyte v[2] = { 3, 250 };
    GLubyte got[2] = { 0, 0 };
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glWindowPos2i(0, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 2);
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v);
    glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got); /* offset applies here */
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    SPEC_ONLY(CHECK(got[0] == 7 && got[1] == 254)); /* 3 + 2 + 2; 250 + 2 + 2 */
    glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    SPEC_ONLY(CHECK(got[0] == 5 && got[1] == 252));
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    SPEC_ONLY(CHECK(got[0] == 10 && got[1] == 248)); /* 252 << 1 = 504, stored as 504 & 255 */
    /* Without index arithmetic both agree; the stencil write mask applies. */
    glStencilMask(0x0f);
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v);
    glStencilMask(0xff);
    glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    CHECK(got[0] == 3 && got[1] == 250); /* spec 0x05 -> 0x03, 0xFC -> 0xFA; Mesa keeps them */
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilMask(0x0f);
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v);
    glStencilMask(0xff);
    glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    CHECK(got[0] == 3 && got[1] == 10);
    glRasterPos2f(0, 0);
}

/* glAccum without an accumulation buffer (t_setup makes none): the enum is checked first. */
static void accum_errors(void)
{
    CHECK_ERR(GL_INVALID_ENUM, glAccum(GL_FRONT, 1));
    CHECK_ERR(GL_INVALID_OPERATION, glAccum(GL_LOAD, 1));
    CHECK_ERR(GL_INVALID_OPERATION, glAccum(GL_RETURN, 1));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glAccum(GL_LOAD, 1); glEnd());
    CHECK_ERR(GL_NO_ERROR, glClear(GL_ACCUM_BUFFER_BIT)); /* no buffer: nothing to clear */
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glClearAccum(1, 1, 1, 1); glEnd());
    CHECK_GETF(GL_ACCUM_CLEAR_VALUE, 0, 0, 0, 0);
    /* Clamped to [-1, 1] when set. */
    CHECK_ERR(GL_NO_ERROR, glClearAccum(2, -3, 0.5f, 0.1f));
    CHECK_GETF(GL_ACCUM_CLEAR_VALUE, 1, -1, 0.5f, 0.1f);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_ACCUM_BUFFER_BIT));
    glClearAccum(0, 0, 0, 0);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_ACCUM_CLEAR_VALUE, 1, -1, 0.5f, 0.1f);
    glClearAccum(0, 0, 0, 0);
    CHECK_GETI(GL_ACCUM_RED_BITS, 0);
}

static void pixel_store(void)
{
    CHECK_ERR(GL_INVALID_ENUM, glPixelStorei(GL_LIGHTING, 1));
    CHECK_ERR(GL_INVALID_ENUM, glPixelStorei(0xFFFF, 1));
    /* Alignment is 1, 2, 4 or 8 (4.3.2 / 3.6.1). */
    static const int bad_align[] = { -1, 0, 3, 5, 16 };
    for (size_t i = 0; i < T_COUNT(bad_align); i++) {
        t_item = bad_align[i];
        CHECK_ERR(GL_INVALID_VALUE, glPixelStorei(GL_PACK_ALIGNMENT, bad_align[i]));
        CHECK_ERR(GL_INVALID_VALUE, glPixelStorei(GL_UNPACK_ALIGNMENT, bad_align[i]));
    }
    t_item = T_NO_ITEM;
    CHECK_GETI(GL_PACK_ALIGNMENT, 4);
    CHECK_GETI(GL_UNPACK_ALIGNMENT, 4);
    /* Negative lengths and skips are INVALID_VALUE. */
    static const GLenum counts[] = { GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
                                     GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
                                     GL_UNPACK_SKIP_PIXELS };
    for (size_t i = 0; i < T_COUNT(counts); i++) {
        t_item = (long)counts[i];
        CHECK_ERR(GL_INVALID_VALUE, glPixelStorei(counts[i], -1));
        CHECK_GETI(counts[i], 0);
    }
    t_item = T_NO_ITEM;
    /* The float form rounds to integer; booleans take any nonzero as TRUE. */
    CHECK_ERR(GL_NO_ERROR, glPixelStoref(GL_PACK_ALIGNMENT, 2.0f));
    CHECK_GETI(GL_PACK_ALIGNMENT, 2);
    CHECK_ERR(GL_NO_ERROR, glPixelStoref(GL_PACK_SWAP_BYTES, 0.5f));
    CHECK_GETI(GL_PACK_SWAP_BYTES, GL_TRUE);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPixelStorei(GL_PACK_ALIGNMENT, 1); glEnd());
    CHECK_GETI(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

/* Pack state places the pixels: rows start on PACK_ALIGNMENT boundaries,
 * ROW_LENGTH overrides the width, SKIP_* offset the first pixel (4.3.2). */
static void pack_layout(void)
{
    /* 0.2, 0.4, 0.6, 0.8 are 51, 102, 153, 204 of 255 exactly. */
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    memset(out, MARK, sizeof out);
    /* 3 RGB pixels = 9 bytes, padded to 12 by the default alignment of 4. */
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, out));
    CHECK(out[0] == 51 && out[1] == 102 && out[2] == 153 && out[8] == 153);
    CHECK(out[9] == MARK && out[11] == MARK && out[12] == 51 && out[20] == 153);
    CHECK(out[21] == MARK);

    memset(out, MARK, sizeof out);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    /* Rows of 5 RGBA pixels = 20 bytes; skip one row and one pixel: the
     * first written byte is 20 + 4 = 24, two pixels per row. */
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(out[23] == MARK && out[24] == 51 && out[27] == 204 && out[31] == 204 && out[32] == MARK);
    CHECK(out[43] == MARK && out[44] == 51 && out[51] == 204 && out[52] == MARK);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);

    float f[4] = { 0 };
    CHECK_ERR(GL_NO_ERROR, glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, f));
    CHECK(t_close(f[0], 0.2f) && t_close(f[1], 0.4f) && t_close(f[2], 0.6f) && t_close(f[3], 0.8f));
    glClearColor(0, 0, 0, 0);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    read_errors();
    draw_errors();
    transfer_zoom();
    read_transfer();
    accum_errors();
    stencil_transfer();
    pixel_store();
    pack_layout();
    t_teardown(ctx);
    return t_finish();
}
