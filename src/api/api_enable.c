/* api_enable.c - glEnable/glDisable/glIsEnabled and the client-state enables: which bool each
 * capability names, and the home of the capabilities whose stage does not exist yet. */
#include "attrib.h"
#include "dlist.h"
#include "light.h"

#include <assert.h>
#include <stdlib.h>

/* ---- Capabilities with a field in sgl_context --------------------------------------------------
 * The one place that maps a cap to its bool and to the dirty bit its change needs. NULL for a cap
 * without a field. GL_NORMALIZE and GL_RESCALE_NORMAL mark the modelview dirty because the
 * derived normal matrix and rescale factor are recomputed with it. */
bool *sgl_enable_field(sgl_context *ctx, GLenum cap, uint32_t *dirty)
{
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + SGL_MAX_LIGHTS) {
        *dirty = SGL_DIRTY_LIGHT;
        return &ctx->light[cap - GL_LIGHT0].enabled;
    }
    if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + SGL_MAX_CLIP_PLANES) {
        *dirty = SGL_DIRTY_CLIP;
        return &ctx->clip_plane_enabled[cap - GL_CLIP_PLANE0];
    }
    *dirty = SGL_DIRTY_RASTER;
    switch (cap) {
    case GL_LIGHTING: *dirty = SGL_DIRTY_LIGHT; return &ctx->lighting;
    case GL_COLOR_MATERIAL: *dirty = SGL_DIRTY_LIGHT; return &ctx->color_material;
    case GL_NORMALIZE: *dirty = SGL_DIRTY_MODELVIEW; return &ctx->normalize;
    case GL_RESCALE_NORMAL: *dirty = SGL_DIRTY_MODELVIEW; return &ctx->rescale_normal;
    case GL_CULL_FACE: return &ctx->cull_face;
    case GL_DEPTH_TEST: return &ctx->depth_test;
    case GL_SCISSOR_TEST: return &ctx->scissor_test;
    case GL_POLYGON_OFFSET_FILL: return &ctx->polygon_offset_fill;
    case GL_POLYGON_OFFSET_LINE: return &ctx->polygon_offset_line;
    case GL_POLYGON_OFFSET_POINT: return &ctx->polygon_offset_point;
    case GL_POLYGON_SMOOTH: return &ctx->polygon_smooth;
    case GL_POLYGON_STIPPLE: return &ctx->polygon_stipple;
    case GL_LINE_SMOOTH: return &ctx->line_smooth;
    case GL_LINE_STIPPLE: return &ctx->line_stipple;
    case GL_POINT_SMOOTH: return &ctx->point_smooth;
    case GL_DITHER: return &ctx->dither;
    default: return NULL;
    }
}

/* Client-side arrays (glEnableClientState); the texture coordinate array is the one of the client
 * active texture unit. */
static bool *client_field(sgl_context *ctx, GLenum cap)
{
    sgl_vertex_arrays *a = &ctx->arrays;
    switch (cap) {
    case GL_VERTEX_ARRAY: return &a->vertex.enabled;
    case GL_NORMAL_ARRAY: return &a->normal.enabled;
    case GL_COLOR_ARRAY: return &a->color.enabled;
    case GL_SECONDARY_COLOR_ARRAY: return &a->secondary_color.enabled;
    case GL_FOG_COORD_ARRAY: return &a->fog_coord.enabled;
    case GL_INDEX_ARRAY: return &a->index.enabled;
    case GL_EDGE_FLAG_ARRAY: return &a->edge_flag.enabled;
    case GL_TEXTURE_COORD_ARRAY: return &a->texcoord[a->client_active_texture].enabled;
    default: return NULL;
    }
}

/* ---- Capabilities whose stage comes later (see attrib.h) ---------------------------------------
 * Bit i of sgl_enable_extra.global is global_caps[i]; bit i of .unit[u] is unit_caps[i]. */
static const GLenum global_caps[] = {
    GL_FOG, GL_BLEND, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_COLOR_LOGIC_OP,
    GL_INDEX_LOGIC_OP, GL_COLOR_SUM, GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_AUTO_NORMAL,
    GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
};
static const GLenum unit_caps[] = {
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q,
};
_Static_assert(sizeof global_caps / sizeof global_caps[0] <= 32, "global bits fit a uint32_t");
_Static_assert(sizeof unit_caps / sizeof unit_caps[0] <= 8, "unit bits fit a uint8_t");

/* GL_MULTISAMPLE is the one of them that starts enabled (spec table 6.13; Mesa agrees). */
#define GLOBAL_INITIAL (1u << 7)

static int find_cap(const GLenum *list, size_t n, GLenum cap)
{
    for (size_t i = 0; i < n; i++)
        if (list[i] == cap)
            return (int)i;
    return -1;
}
#define GLOBAL_BIT(cap) find_cap(global_caps, sizeof global_caps / sizeof global_caps[0], (cap))
#define UNIT_BIT(cap) find_cap(unit_caps, sizeof unit_caps / sizeof unit_caps[0], (cap))

/* ctx->enable_extra holds each cap's difference from its initial value (value XOR initial), so
 * the zeroed new context starts with every cap at its initial value. */
static sgl_enable_extra extra_read(const sgl_context *ctx)
{
    sgl_enable_extra v = ctx->enable_extra;
    v.global ^= GLOBAL_INITIAL;
    return v;
}

static bool extra_write(sgl_context *ctx, const sgl_enable_extra *v)
{
    ctx->enable_extra = *v;
    ctx->enable_extra.global ^= GLOBAL_INITIAL;
    return true;
}

bool sgl_enable_extra_unit_get(const sgl_context *ctx, GLenum cap, unsigned unit)
{
    assert(unit < SGL_MAX_TEXTURE_UNITS);
    sgl_enable_extra v = extra_read(ctx);
    int bit = GLOBAL_BIT(cap);
    if (bit >= 0)
        return (v.global >> bit) & 1u;
    bit = UNIT_BIT(cap);
    return bit >= 0 && ((v.unit[unit] >> bit) & 1u);
}

unsigned sgl_enable_extra_eval_maps(const sgl_context *ctx, int dims)
{
    /* global_caps lists each dimension's nine map caps in enum order, one after the other. */
    const GLenum first = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
    const int bit = GLOBAL_BIT(first);
    assert(bit >= 0 && GLOBAL_BIT(first + 8) == bit + 8);
    _Static_assert(SGL_EVAL_MAPS == 9, "nine map caps per dimension");
    return (extra_read(ctx).global >> bit) & ((1u << SGL_EVAL_MAPS) - 1);
}

bool sgl_enable_extra_get(const sgl_context *ctx, GLenum cap)
{
    return sgl_enable_extra_unit_get(ctx, cap, ctx->active_texture);
}

void sgl_enable_extra_save(const sgl_context *ctx, sgl_enable_extra *out)
{
    *out = extra_read(ctx);
}

bool sgl_enable_extra_restore(sgl_context *ctx, const sgl_enable_extra *in, const GLenum *caps,
                              int ncaps)
{
    sgl_enable_extra v = *in;
    if (caps) {
        /* Start from the current values and take the listed caps' bits from the saved ones. */
        uint32_t gmask = 0;
        uint8_t umask = 0;
        for (int i = 0; i < ncaps; i++) {
            int bit = GLOBAL_BIT(caps[i]);
            if (bit >= 0)
                gmask |= 1u << bit;
            bit = UNIT_BIT(caps[i]);
            if (bit >= 0)
                umask = (uint8_t)(umask | (1u << bit));
        }
        v = extra_read(ctx);
        v.global = (v.global & ~gmask) | (in->global & gmask);
        for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
            v.unit[u] = (uint8_t)((v.unit[u] & ~umask) | (in->unit[u] & umask));
    }
    if (!extra_write(ctx, &v))
        return false;
    ctx->dirty |= SGL_DIRTY_RASTER | SGL_DIRTY_TEXTURE;
    return true;
}

/* Set an extra cap; returns false for a cap not in the lists, records GL_OUT_OF_MEMORY (and
 * returns true: the enum was valid) when its storage could not be allocated. */
static bool extra_set(sgl_context *ctx, GLenum cap, bool on)
{
    int gbit = GLOBAL_BIT(cap), ubit = UNIT_BIT(cap);
    if (gbit < 0 && ubit < 0)
        return false;
    sgl_enable_extra v = extra_read(ctx);
    sgl_enable_extra old = v;
    if (gbit >= 0)
        v.global = on ? v.global | (1u << gbit) : v.global & ~(1u << gbit);
    else {
        uint8_t *u = &v.unit[ctx->active_texture];
        *u = (uint8_t)(on ? *u | (1u << ubit) : *u & ~(1u << ubit));
    }
    bool same = v.global == old.global;
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++)
        same = same && v.unit[u] == old.unit[u];
    if (same)
        return true;
    if (!extra_write(ctx, &v)) {
        sgl_error(ctx, GL_OUT_OF_MEMORY);
        return true;
    }
    /* The fragment stage and texturing specialize on these once they exist. */
    ctx->dirty |= SGL_DIRTY_RASTER | SGL_DIRTY_TEXTURE;
    return true;
}

bool sgl_enable_query(const sgl_context *ctx, GLenum cap, bool *out)
{
    /* sgl_enable_field/client_field only compute addresses; nothing is written through them here. */
    sgl_context *mut = (sgl_context *)ctx;
    uint32_t dirty;
    const bool *f = sgl_enable_field(mut, cap, &dirty);
    if (!f)
        f = client_field(mut, cap);
    if (f) {
        *out = *f;
        return true;
    }
    if (GLOBAL_BIT(cap) < 0 && UNIT_BIT(cap) < 0)
        return false;
    *out = sgl_enable_extra_get(ctx, cap);
    return true;
}

/* ---- The API ----------------------------------------------------------------------------------- */

static void set_cap(GLenum cap, bool on)
{
    SGL_GET_CONTEXT(ctx);
    SGL_CHECK_OUTSIDE_BEGIN_END(ctx);
    uint32_t dirty;
    bool *f = sgl_enable_field(ctx, cap, &dirty);
    if (!f) {
        /* Client arrays go through glEnableClientState only (spec 2.8); Mesa's compatibility
         * profile also takes them here, the 1.5 specification does not. */
        if (!extra_set(ctx, cap, on))
            sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (*f == on)
        return;
    *f = on;
    ctx->dirty |= dirty;
    /* Spec 2.14.3: while enabled, the material follows the current colour, starting at once. */
    if (cap == GL_COLOR_MATERIAL && on)
        sgl_color_material_apply(ctx, ctx->current.color);
}

void GLAPIENTRY glEnable(GLenum cap)
{
    SGL_GET_CONTEXT(ctx);
    SGL_SAVE(ctx, Enable, cap);
    set_cap(cap, true);
}

void GLAPIENTRY glDisable(GLenum cap)
{
    SGL_GET_CONTEXT(ctx);
    SGL_SAVE(ctx, Disable, cap);
    set_cap(cap, false);
}

GLboolean GLAPIENTRY glIsEnabled(GLenum cap)
{
    SGL_GET_CONTEXT_RET(ctx, GL_FALSE);
    if (SGL_INSIDE_BEGIN_END(ctx)) {
        sgl_error(ctx, GL_INVALID_OPERATION);
        return GL_FALSE;
    }
    bool on;
    if (!sgl_enable_query(ctx, cap, &on)) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return GL_FALSE;
    }
    return on ? GL_TRUE : GL_FALSE;
}

static void set_client(GLenum cap, bool on)
{
    SGL_GET_CONTEXT(ctx);
    /* Not among the commands allowed between Begin and End (spec 2.6.3); Mesa agrees. */
    SGL_CHECK_OUTSIDE_BEGIN_END(ctx);
    bool *f = client_field(ctx, cap);
    if (!f) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* Array enables are read at draw time; nothing derived depends on them. */
    *f = on;
}

void GLAPIENTRY glEnableClientState(GLenum array)
{
    set_client(array, true);
}

void GLAPIENTRY glDisableClientState(GLenum array)
{
    set_client(array, false);
}
