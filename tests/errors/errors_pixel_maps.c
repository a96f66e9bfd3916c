/* errors_pixel_maps.c — glPixelMap and glGetPixelMap (errors, sizes, the three value types and
 * their conversions), and the maps at work: GL_MAP_COLOR's R_TO_R ... A_TO_A lookup in
 * glReadPixels, glDrawPixels, glCopyPixels and glTexImage, colour-index images through I_TO_*
 * (with index shift and offset), stencil indices through S_TO_S with GL_MAP_STENCIL, display
 * lists, and the attribute stack (the maps are in no group).
 *
 * Mesa 22.3's llvmpipe draws pixel rectangles through a shader that gets several of these
 * wrong (measured): with GL_MAP_COLOR, glDrawPixels and glCopyPixels of RGBA mix up channels
 * (red looked up with alpha, alpha replaced by green); glDrawPixels of GL_COLOR_INDEX ignores
 * GL_INDEX_SHIFT and GL_INDEX_OFFSET; glDrawPixels and glCopyPixels of stencil ignore
 * GL_MAP_STENCIL. Its glReadPixels and glTexImage paths follow the specification. Those checks
 * are SPEC_ONLY. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#include <string.h>

static void map_errors(void)
{
    static const GLfloat v[4] = { 0.25f, 0.5f, 0.75f, 1.0f };
    CHECK_GETI(GL_MAX_PIXEL_MAP_TABLE, 256);
    static const GLenum maps[] = {
        GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G,
        GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G,
        GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A,
    };
    /* Every map starts as one entry of 0 (table 3.3). */
    for (size_t i = 0; i < T_COUNT(maps); i++) {
        t_item = (long)maps[i];
        CHECK_GETI(maps[i] + (GL_PIXEL_MAP_I_TO_I_SIZE - GL_PIXEL_MAP_I_TO_I), 1);
        GLfloat f[2] = { -7, -7 };
        GLuint u[2] = { 7, 7 };
        GLushort us[2] = { 7, 7 };
        CHECK_ERR(GL_NO_ERROR, glGetPixelMapfv(maps[i], f); glGetPixelMapuiv(maps[i], u);
                  glGetPixelMapusv(maps[i], us));
        CHECK(f[0] == 0 && u[0] == 0 && us[0] == 0);
        CHECK(f[1] == -7 && u[1] == 7 && us[1] == 7); /* one entry written */
    }
    t_item = T_NO_ITEM;
    /* Size first (0, negative, above GL_MAX_PIXEL_MAP_TABLE), then the map, then powers of two
     * for the index-addressed maps (spec 3.6.3). */
    CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, v));
    CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, v));
    CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, v));
    CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_RED, -1, v));
    CHECK_ERR(GL_INVALID_ENUM, glPixelMapfv(GL_RED, 4, v));
    CHECK_ERR(GL_INVALID_ENUM, glPixelMapuiv(GL_PIXEL_MAP_I_TO_R_SIZE, 4, (const GLuint *)v));
    CHECK_ERR(GL_INVALID_ENUM, glPixelMapusv(GL_PIXEL_MAP_I_TO_I - 1, 1, (const GLushort *)v));
    CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, v));
    CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, v));
    /* "If map is I_TO_I ... and mapsize is not a power of two": Mesa 22.3 lets I_TO_I pass. */
    SPEC_ONLY(CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, v)));
    CHECK_ERR(GL_INVALID_OPERATION,
              glBegin(GL_POINTS); glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, v); glEnd());
    GLfloat f[4];
    CHECK_ERR(GL_INVALID_ENUM, glGetPixelMapfv(GL_RED, f));
    CHECK_ERR(GL_INVALID_OPERATION,
              glBegin(GL_POINTS); glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f); glEnd());
    CHECK_GETI(GL_PIXEL_MAP_R_TO_R_SIZE, 1);
    CHECK_GETI(GL_PIXEL_MAP_I_TO_R_SIZE, 1);
    /* Valid: any size up to 256 for component maps, powers of two for index maps. */
    CHECK_ERR(GL_NO_ERROR, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, v));
    CHECK_GETI(GL_PIXEL_MAP_R_TO_R_SIZE, 3);
    CHECK_GETF(GL_PIXEL_MAP_R_TO_R_SIZE, 3);
    static GLfloat big[256];
    CHECK_ERR(GL_NO_ERROR, glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 256, big));
    CHECK_GETI(GL_PIXEL_MAP_I_TO_A_SIZE, 256);
    CHECK_ERR(GL_INVALID_VALUE, glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 512, big));
    CHECK_GETI(GL_PIXEL_MAP_I_TO_A_SIZE, 256);
}

/* Values and their conversions (spec 3.6.3 on specification, 6.1.3 with table 4.7 on query). */
static void map_values(void)
{
    GLfloat f[4];
    GLuint u[4];
    GLushort us[4];
    static const GLfloat cv[4] = { -0.5f, 0.25f, 2.0f, 0.75f };
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, cv);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f);
    /* The specification converts colour entries on specification without clamping them (they
     * are clamped when used); Mesa 22.3 clamps them to [0,1] as it stores them. */
    SPEC_ONLY(CHECK(f[0] == -0.5f && f[2] == 2.0f));
    CHECK(f[1] == 0.25f && f[3] == 0.75f);
    glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, u);
    CHECK(u[0] == 0 && u[1] == 1073741823u && u[2] == 4294967295u && u[3] == 3221225471u);
    glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us);
    CHECK(us[0] == 0 && us[1] == 16384 && us[2] == 65535 && us[3] == 49151);

    /* Integer colour entries are normalized: u / (2^32 - 1), us / 65535. */
    static const GLuint uv[4] = { 0, 0x80000000u, 0xffffffffu, 0x40000000u };
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_G, 4, uv);
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_G, f);
    CHECK(f[0] == 0 && t_close(f[1], 0.5f) && f[2] == 1 && t_close(f[3], 0.25f));
    static const GLushort sv[4] = { 0, 1, 32768, 65535 };
    glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 4, sv);
    glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, f);
    CHECK(f[0] == 0 && t_close(f[1], 1.0f / 65535) && t_close(f[2], 32768.0f / 65535) &&
          f[3] == 1);
    glGetPixelMapusv(GL_PIXEL_MAP_B_TO_B, us);
    CHECK(us[0] == 0 && us[1] == 1 && us[2] == 32768 && us[3] == 65535);

    /* Stencil entries are integers: floats rounded to nearest when specified. */
    static const GLfloat iv[4] = { 1.7f, -3.2f, 70000.6f, 2.5f };
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, iv);
    glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, f);
    CHECK(f[0] == 2 && f[1] == -3 && f[2] == 70001 && f[3] == 3);
    glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
    CHECK(us[0] == 2 && us[1] == 0 && us[2] == 65535 && us[3] == 3);
    /* Mesa 22.3 returns the stored floats' bits here. */
    glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, u);
    SPEC_ONLY(CHECK(u[0] == 2 && u[1] == 0 && u[2] == 70001 && u[3] == 3));
    /* Colour-index entries keep their fraction (fixed point); integer queries round them. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, iv);
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f);
    CHECK(f[0] == 1.7f && f[1] == -3.2f && f[2] == 70000.6f && f[3] == 2.5f);
    /* Mesa 22.3 converts index entries as if they were colours here. */
    glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, u);
    SPEC_ONLY(CHECK(u[0] == 2 && u[1] == 0 && u[2] == 70001 && u[3] == 3));
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 4, uv);
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f);
    CHECK(f[0] == 0 && f[1] == 2147483648.0f && f[2] == 4294967295.0f);
    glGetPixelMapusv(GL_PIXEL_MAP_I_TO_I, us);
    CHECK(us[0] == 0 && us[1] == 65535 && us[3] == 65535);
}

static void reset_maps(void)
{
    static const GLfloat zero[1] = { 0 };
    for (GLenum m = GL_PIXEL_MAP_I_TO_I; m <= GL_PIXEL_MAP_A_TO_A; m++)
        glPixelMapfv(m, 1, zero);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
}

/* The component maps used below: R_TO_R of 3 entries, G_TO_G of 2 (an inversion), B_TO_B of 5,
 * A_TO_A of 1 (a constant). Lookups address round(c * (size - 1)) (spec 3.6.5). */
static void set_component_maps(void)
{
    static const GLfloat rr[3] = { 0.0f, 1.0f, 0.5f };
    static const GLfloat gg[2] = { 1.0f, 0.0f };
    static const GLfloat bb[5] = { 0.0f, 0.25f, 0.5f, 0.75f, 1.0f };
    static const GLfloat aa[1] = { 0.5f };
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, rr);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, gg);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 5, bb);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 1, aa);
}

static const GLubyte src_rgba[16] = {
    0, 0, 0, 0, 64, 64, 64, 64, 128, 128, 128, 128, 191, 200, 220, 255,
};
/* What the maps make of src_rgba: r 0.251 -> entry 1 (1.0), 0.749 -> entry 1; g inverts at
 * 0.5; b 0.863 -> entry 3 (0.75); alpha always 0.5. */
static const GLubyte mapped_rgba[16] = {
    0, 255, 0, 128, 255, 255, 64, 128, 255, 0, 128, 128, 255, 0, 191, 128,
};

/* Row y's first n (at most 8) pixels equal want. */
static int row_is(int y, const GLubyte *want, int n)
{
    GLubyte got[32];
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glReadPixels(0, y, n, 1, GL_RGBA, GL_UNSIGNED_BYTE, got);
    for (int i = 0; i < 4 * n; i++)
        if (got[i] != want[i]) {
            t_result(__FILE__, __LINE__, 0, "pixel row", "row %d byte %d: got %d, want %d", y, i,
                     got[i], want[i]);
            return 0;
        }
    return 1;
}

static void map_color(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    set_component_maps();
    /* glReadPixels: scale and bias, then the maps. */
    glWindowPos2i(0, 0);
    glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, src_rgba);
    GLubyte got[16];
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    CHECK_GETI(GL_MAP_COLOR, GL_TRUE);
    glReadPixels(0, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, got);
    CHECK(memcmp(got, mapped_rgba, 16) == 0);
    GLfloat fg[4];
    glReadPixels(3, 0, 1, 1, GL_RGBA, GL_FLOAT, fg);
    CHECK(fg[0] == 1 && fg[1] == 0 && fg[2] == 0.75f && fg[3] == 0.5f);
    /* Bias 0.6 before the lookup: red 0 -> 0.6 -> entry 1; 0.251 -> 0.851 -> entry 2. */
    glPixelTransferf(GL_RED_BIAS, 0.6f);
    glReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, got);
    glPixelTransferf(GL_RED_BIAS, 0);
    CHECK(got[0] == 255 && got[4] == 128);

    /* glDrawPixels and glCopyPixels (Mesa's llvmpipe mixes the channels up). */
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glWindowPos2i(0, 1);
    glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, src_rgba);
    SPEC_ONLY(CHECK(row_is(1, mapped_rgba, 4)));
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glWindowPos2i(0, 2);
    glCopyPixels(0, 0, 4, 1, GL_COLOR);
    SPEC_ONLY(CHECK(row_is(2, mapped_rgba, 4)));

    /* glTexImage and glCopyTexImage (spec 3.8.1, 3.8.2: the pixel transfer of glDrawPixels). */
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, src_rgba);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    CHECK(memcmp(got, mapped_rgba, 16) == 0);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 1, 0);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    CHECK(memcmp(got, mapped_rgba, 16) == 0);
    glDeleteTextures(1, &t);
    /* Off: no lookup. */
    glReadPixels(0, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, got);
    CHECK(memcmp(got, src_rgba, 16) == 0);
    reset_maps();
    glClear(GL_COLOR_BUFFER_BIT);
}

/* Colour-index images become RGBA through I_TO_R/G/B/A (spec 3.6.5), whatever GL_MAP_COLOR
 * says; the index is shifted and offset first and masked to the table size; scale and bias do
 * not apply. */
static const GLfloat ir[4] = { 0.2f, 0.6f, 1.0f, 0.4f };
static const GLfloat ig[4] = { 1.0f, 0.2f, 0.0f, 0.6f };
static const GLfloat ib[4] = { 0.4f, 0.8f, 0.2f, 1.0f };
static const GLfloat ia[4] = { 1.0f, 1.0f, 0.6f, 1.0f };

static void set_index_maps(void)
{
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, ib);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, ia);
}

static void entry_rgba(int e, GLubyte *out)
{
    out[0] = (GLubyte)(ir[e] * 255.0f + 0.5f);
    out[1] = (GLubyte)(ig[e] * 255.0f + 0.5f);
    out[2] = (GLubyte)(ib[e] * 255.0f + 0.5f);
    out[3] = (GLubyte)(ia[e] * 255.0f + 0.5f);
}

static void color_index_images(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    set_index_maps();
    static const GLubyte idx[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    GLubyte want[32];
    for (int i = 0; i < 8; i++)
        entry_rgba(i & 3, want + 4 * i);
    glWindowPos2i(0, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5f); /* no effect on index groups */
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(8, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx));
    glPixelTransferf(GL_RED_SCALE, 1);
    CHECK(row_is(0, want, 8));
    /* Float indices lose their fraction; negative ones wrap: -1 & 3 = 3. */
    static const GLfloat fidx[4] = { 0.6f, 1.5f, 2.49f, -1.0f };
    glWindowPos2i(0, 1);
    glDrawPixels(4, 1, GL_COLOR_INDEX, GL_FLOAT, fidx);
    CHECK(row_is(1, want, 4));
    /* GL_BITMAP: 1 bit per index, 0xA0 = 1 0 1 0. */
    static const GLubyte bm[1] = { 0xA0 };
    glWindowPos2i(0, 2);
    CHECK_ERR(GL_NO_ERROR, glDrawPixels(4, 1, GL_COLOR_INDEX, GL_BITMAP, bm));
    GLubyte want_bits[16];
    for (int i = 0; i < 4; i++)
        entry_rgba(i % 2 == 0, want_bits + 4 * i);
    CHECK(row_is(2, want_bits, 4));
    /* Shift 1, offset 1: index i becomes 2i + 1 (Mesa's llvmpipe ignores both here). */
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    glWindowPos2i(0, 3);
    glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    GLubyte want_shift[16];
    for (int i = 0; i < 4; i++)
        entry_rgba((2 * i + 1) & 3, want_shift + 4 * i);
    SPEC_ONLY(CHECK(row_is(3, want_shift, 4)));
    /* Textures: the same conversion (offset 1: index i uses entry i + 1). */
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    CHECK_ERR(GL_NO_ERROR,
              glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE,
                           idx));
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    GLubyte got[16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    GLubyte want_tex[16];
    for (int i = 0; i < 4; i++)
        entry_rgba((i + 1) & 3, want_tex + 4 * i);
    CHECK(memcmp(got, want_tex, 16) == 0);
    CHECK_ERR(GL_NO_ERROR,
              glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE,
                              idx));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    entry_rgba(0, want_tex + 4);
    entry_rgba(1, want_tex + 8);
    CHECK(memcmp(got, want_tex, 16) == 0);
    /* A colour-index image matches no depth texture; glGetTexImage cannot return indices. */
    CHECK_ERR(GL_INVALID_OPERATION,
              glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 1, 0, GL_COLOR_INDEX,
                           GL_UNSIGNED_BYTE, idx));
    SPEC_ONLY(CHECK_ERR(GL_INVALID_ENUM,
                        glGetTexImage(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, got)));
    glDeleteTextures(1, &t);
    /* glReadPixels of colour indices from an RGBA buffer. */
    CHECK_ERR(GL_INVALID_OPERATION, glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_FLOAT, got));
    reset_maps();
    glClear(GL_COLOR_BUFFER_BIT);
}

/* GL_MAP_STENCIL: S_TO_S looks up the shifted and offset index, masked to the table size. */
static void map_stencil(void)
{
    static const GLuint ss[4] = { 7, 3, 200, 1 };
    static const GLubyte sidx[4] = { 0, 1, 2, 3 };
    GLubyte got[4];
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glWindowPos2i(0, 0);
    glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sidx);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, ss);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    CHECK_GETI(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    CHECK(got[0] == 7 && got[1] == 3 && got[2] == 200 && got[3] == 1);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    CHECK(got[0] == 3 && got[1] == 200 && got[2] == 1 && got[3] == 7);
    /* Drawn and copied (Mesa's llvmpipe skips the map in both). */
    glWindowPos2i(0, 1);
    glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sidx);
    glWindowPos2i(0, 2);
    glCopyPixels(0, 0, 4, 1, GL_STENCIL);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glReadPixels(0, 1, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    SPEC_ONLY(CHECK(got[0] == 7 && got[1] == 3 && got[2] == 200 && got[3] == 1));
    glReadPixels(0, 2, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    SPEC_ONLY(CHECK(got[0] == 7 && got[1] == 3 && got[2] == 200 && got[3] == 1));
    /* Negative and large entries are masked to the 8 stencil bits: -3 -> 253, 300 -> 44. */
    static const GLfloat sneg[2] = { -3.0f, 300.0f };
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, sneg);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, got);
    CHECK(got[0] == 253 && got[1] == 44);
    /* As GL_UNSIGNED_INT nothing masks them (4.3.2 "Final conversion": an index is masked to
     * the type's width only); Mesa 22.3 masks them to the buffer's 8 bits (253, 44). */
    GLuint gu[2];
    glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, gu);
    SPEC_ONLY(CHECK(gu[0] == 0xfffffffdu && gu[1] == 300));
    reset_maps();
    glClear(GL_STENCIL_BUFFER_BIT);
}

/* glPixelMap is recorded with a copy of its values (spec 5.4); the maps are in no attribute
 * group (the state tables list them in none). */
static void lists_and_attribs(void)
{
    GLfloat lv[3] = { 0.1f, 0.9f, 0.5f };
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, lv);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, lv); /* the error is raised when the list runs */
    glEndList();
    lv[0] = 0.5f;
    CHECK_GETI(GL_PIXEL_MAP_G_TO_G_SIZE, 1);
    CHECK_ERR(GL_INVALID_VALUE, glCallList(l));
    CHECK_GETI(GL_PIXEL_MAP_G_TO_G_SIZE, 2);
    CHECK_GETI(GL_PIXEL_MAP_I_TO_R_SIZE, 1);
    GLfloat f[4];
    glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, f);
    CHECK(t_close(f[0], 0.1f) && t_close(f[1], 0.9f));
    static const GLuint uv[2] = { 5, 9 };
    static const GLushort usv[4] = { 0, 65535, 0, 65535 };
    glNewList(l, GL_COMPILE_AND_EXECUTE);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 2, uv);
    glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 4, usv);
    glEndList();
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 1, lv);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 1, lv);
    glCallList(l);
    GLuint u[4];
    glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, u); /* Mesa: the stored floats' bits (map_values) */
    SPEC_ONLY(CHECK(u[0] == 5 && u[1] == 9));
    glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, f);
    CHECK(f[0] == 5 && f[1] == 9);
    glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, f);
    CHECK(f[0] == 0 && f[1] == 1);
    CHECK_GETI(GL_PIXEL_MAP_A_TO_A_SIZE, 4);
    glDeleteLists(l, 1);

    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 1, lv);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPopAttrib();
    CHECK_GETI(GL_PIXEL_MAP_G_TO_G_SIZE, 1); /* not restored */
    CHECK_GETI(GL_MAP_COLOR, GL_FALSE);      /* GL_PIXEL_MODE_BIT */
    reset_maps();
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    map_errors();
    map_values();
    reset_maps();
    map_color();
    color_index_images();
    map_stencil();
    lists_and_attribs();
    t_teardown(ctx);
    return t_finish();
}
