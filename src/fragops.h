/* fragops.h - the per-fragment operations after texturing (fog, alpha test, stencil, blending,
 * logic op) and the polygon stipple: their kernels as pure functions (tested one by one in
 * tests/unit/test_fragops.c), the glGet hook and the attribute-group snapshots of their state. */
#ifndef SGL_FRAGOPS_H
#define SGL_FRAGOPS_H

#include "context.h"

/* ---- glGet ------------------------------------------------------------------------------------
 * Value classes, in the order of api_get.c's conversion classes (bool, integer/enum, general
 * float, normalized colour). */
enum { SGL_GET_BOOL, SGL_GET_INT, SGL_GET_FLOAT, SGL_GET_NORM };
/* Values of a per-fragment state variable (GL_FOG_*, GL_ALPHA_TEST_*, GL_STENCIL_FUNC/REF/
 * VALUE_MASK/FAIL/PASS_*, GL_BLEND_*, GL_LOGIC_OP_MODE) into v, their class into *kind; returns
 * how many, 0 when pname is none of them. */
int sgl_fragops_get(const sgl_context *ctx, GLenum pname, double *v, int *kind);

/* ---- glPushAttrib / glPopAttrib (api_attrib.c) ------------------------------------------------
 * The per-fragment part of GL_COLOR_BUFFER_BIT (alpha test, blend, logic op) and of
 * GL_STENCIL_BUFFER_BIT (function, reference, masks, operations); the whole of GL_FOG_BIT (but
 * its enables, kept by enable_extra) and of GL_POLYGON_STIPPLE_BIT. Restores set the dirty bits. */
typedef struct sgl_fragops_color_attr {
    GLenum alpha_func;
    float alpha_ref;
    GLenum src_rgb, src_alpha, dst_rgb, dst_alpha, eq_rgb, eq_alpha;
    float blend_color[4];
    GLenum logic_op;
} sgl_fragops_color_attr;
typedef struct sgl_fragops_stencil_attr {
    GLenum func;
    GLint ref;
    GLuint value_mask;
    GLenum fail, zfail, zpass;
} sgl_fragops_stencil_attr;
void sgl_fragops_save_color(const sgl_context *ctx, sgl_fragops_color_attr *s);
void sgl_fragops_restore_color(sgl_context *ctx, const sgl_fragops_color_attr *s);
void sgl_fragops_save_stencil(const sgl_context *ctx, sgl_fragops_stencil_attr *s);
void sgl_fragops_restore_stencil(sgl_context *ctx, const sgl_fragops_stencil_attr *s);
/* Whole-group rows (table entries of their own): snapshot of ctx->fog and of the stipple. */
#define SGL_FRAGOPS_FOG_ATTR_SIZE (sizeof(((sgl_context *)0)->fog))
#define SGL_FRAGOPS_STIPPLE_ATTR_SIZE (sizeof(((sgl_context *)0)->polygon_stipple_pattern))
void sgl_fragops_save_fog(const sgl_context *ctx, void *out);
bool sgl_fragops_restore_fog(sgl_context *ctx, const void *in);
void sgl_fragops_save_stipple(const sgl_context *ctx, void *out);
bool sgl_fragops_restore_stipple(sgl_context *ctx, const void *in);

/* ---- Kernels (the slow, obvious definitions the unit tests check the fast paths against) ---- */
/* Blend factor f (GL_ZERO ... GL_ONE_MINUS_CONSTANT_ALPHA) for channel c (0..3) given source s,
 * destination d and constant colour k, all in [0,1] (spec 4.1.7, table 4.2). */
float sgl_blend_factor(GLenum f, int c, const float s[4], const float d[4], const float k[4]);
/* Equation e applied to source term a (= s * sf) and destination term b (= d * df), or for
 * GL_MIN / GL_MAX to s and d themselves; clamped to [0,1]. */
float sgl_blend_equation(GLenum e, float s, float d, float a, float b);
/* Logic op on 8-bit values (spec table 4.3). */
uint32_t sgl_logic_op(GLenum op, uint32_t s, uint32_t d);
/* Stencil operation on an 8-bit value with reference ref (spec 4.1.5). */
uint8_t sgl_stencil_op(GLenum op, uint8_t v, uint8_t ref);

/* glPolygonStipple's pattern: the 32x32 bitmap mask read through the unpack pixel store into
 * rows[j] (bit i = window x mod 32 == i), and installed (api_fragment.c). Display lists unpack
 * at compile time and install at replay (spec 5.4). */
void sgl_polygon_stipple_unpack(const sgl_context *ctx, const GLubyte *mask, uint32_t rows[32]);
void sgl_polygon_stipple_set(sgl_context *ctx, const uint32_t rows[32]);

#endif
