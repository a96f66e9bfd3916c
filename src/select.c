/* select.c - the GL_SELECT and GL_FEEDBACK render modes (OpenGL 1.5 specification, sections 5.2
 * and 5.3): primitives that survive clipping and culling are not rasterized but recorded, as hit
 * records (name stack and window z range) or as feedback tokens with their window-space
 * vertices.
 *
 * Both write into client memory through one rule: values are stored while they fit and counted
 * regardless, so a buffer that is too small holds every value that fitted and glRenderMode
 * reports the overflow with -1 (as the specification and Mesa do). */
#include "select.h"

/* ---- Selection ------------------------------------------------------------------------------ */

static void select_write(sgl_context *ctx, GLuint v)
{
    struct sgl_select_state *s = &ctx->select;
    if (s->count < s->size)
        s->buffer[s->count] = v;
    if (s->count < INT32_MAX) /* saturates: past the size, only "overflowed" matters */
        s->count++;
}

/* Window z in [0,1] to the hit record's unsigned integer: z * 2^32 truncated, which is what Mesa
 * 22.3 computes (measured: z = 0.5 -> 0x80000000, 0.25 -> 0x40000000, float z), except at z = 1,
 * which Mesa wraps to 0 (its float product 2^32 does not fit); we give the largest value,
 * 2^32 - 1, as the specification's scaling to [0, 2^32 - 1] intends. */
static GLuint depth_to_uint(float z)
{
    if (!(z > 0.0f)) /* also NaN, which a degenerate vertex can carry */
        return 0u;
    if (z >= 1.0f)
        return 0xffffffffu;
    double v = (double)z * 4294967296.0;
    return v >= 4294967295.0 ? 0xffffffffu : (GLuint)v;
}

void sgl_select_flush_hit(sgl_context *ctx)
{
    struct sgl_select_state *s = &ctx->select;
    if (!s->hit)
        return;
    /* Record: name count, min z, max z, the names from the bottom of the stack (spec 5.2). */
    select_write(ctx, (GLuint)s->depth);
    select_write(ctx, depth_to_uint(s->min_z));
    select_write(ctx, depth_to_uint(s->max_z));
    for (int i = 0; i < s->depth; i++)
        select_write(ctx, s->names[i]);
    s->hits++;
    s->hit = false;
}

void sgl_select_hit(sgl_context *ctx, float z)
{
    struct sgl_select_state *s = &ctx->select;
    if (!s->hit) {
        s->hit = true;
        s->min_z = s->max_z = z;
        return;
    }
    if (z < s->min_z)
        s->min_z = z;
    if (z > s->max_z)
        s->max_z = z;
}

void sgl_select_init_names(sgl_context *ctx)
{
    sgl_select_flush_hit(ctx);
    ctx->select.depth = 0;
}

void sgl_select_load_name(sgl_context *ctx, GLuint name)
{
    sgl_select_flush_hit(ctx);
    ctx->select.names[ctx->select.depth - 1] = name;
}

void sgl_select_push_name(sgl_context *ctx, GLuint name)
{
    sgl_select_flush_hit(ctx);
    ctx->select.names[ctx->select.depth++] = name;
}

void sgl_select_pop_name(sgl_context *ctx)
{
    sgl_select_flush_hit(ctx);
    ctx->select.depth--;
}

/* ---- Feedback ------------------------------------------------------------------------------- */

static void feedback_write(sgl_context *ctx, GLfloat v)
{
    struct sgl_feedback_state *f = &ctx->feedback;
    if (f->count < f->size)
        f->buffer[f->count] = v;
    if (f->count < INT32_MAX) /* saturates, as select_write */
        f->count++;
}

/* One vertex in the buffer's type (spec table 5.2): window x, y (z, w); the vertex's colour for
 * the primitive's face, in [0,1]; texture unit 0's coordinates after the texture matrix, not
 * divided by q. w is the clip-space w. The colour is each vertex's own even with GL_FLAT, as Mesa
 * 22.3 writes it (measured: a flat-shaded line keeps both vertex colours), which the
 * specification's feedback section does not rule out. */
static void feedback_vertex(sgl_context *ctx, const sgl_vertex *v, int face)
{
    GLenum type = ctx->feedback.type;
    feedback_write(ctx, v->win[0]);
    feedback_write(ctx, v->win[1]);
    if (type == GL_2D)
        return;
    feedback_write(ctx, v->win[2]);
    if (type == GL_4D_COLOR_TEXTURE)
        feedback_write(ctx, v->win[3] != 0.0f ? 1.0f / v->win[3] : 0.0f); /* win[3] = 1 / w */
    if (type == GL_3D)
        return;
    for (int c = 0; c < 4; c++)
        feedback_write(ctx, v->color[face][c]);
    if (type == GL_3D_COLOR)
        return;
    for (int c = 0; c < 4; c++)
        feedback_write(ctx, v->tex[0][c]);
}

/* ---- The primitive hooks -------------------------------------------------------------------- */

void sgl_select_triangle(sgl_context *ctx, const sgl_vertex *v0, const sgl_vertex *v1,
                         const sgl_vertex *v2, const sgl_prim_attr *pa)
{
    if (ctx->render_mode == GL_SELECT) {
        /* Polygon offset does not reach the hit's z (measured: Mesa records the plain z). */
        sgl_select_hit(ctx, v0->win[2]);
        sgl_select_hit(ctx, v1->win[2]);
        sgl_select_hit(ctx, v2->win[2]);
        return;
    }
    feedback_write(ctx, (GLfloat)GL_POLYGON_TOKEN);
    feedback_write(ctx, 3.0f);
    feedback_vertex(ctx, v0, pa->face);
    feedback_vertex(ctx, v1, pa->face);
    feedback_vertex(ctx, v2, pa->face);
}

void sgl_select_line(sgl_context *ctx, const sgl_vertex *v0, const sgl_vertex *v1,
                     const sgl_prim_attr *pa)
{
    if (ctx->render_mode == GL_SELECT) {
        sgl_select_hit(ctx, v0->win[2]);
        sgl_select_hit(ctx, v1->win[2]);
        return;
    }
    /* Every segment is a GL_LINE_TOKEN: Mesa 22.3 writes no GL_LINE_RESET_TOKEN (measured on
     * the line strips of GLU's wireframe quadrics), and tests/glu compares with its output. */
    feedback_write(ctx, (GLfloat)GL_LINE_TOKEN);
    feedback_vertex(ctx, v0, pa->face);
    feedback_vertex(ctx, v1, pa->face);
}

void sgl_select_point(sgl_context *ctx, const sgl_vertex *v, const sgl_prim_attr *pa)
{
    if (ctx->render_mode == GL_SELECT) {
        sgl_select_hit(ctx, v->win[2]);
        return;
    }
    feedback_write(ctx, (GLfloat)GL_POINT_TOKEN);
    feedback_vertex(ctx, v, pa->face);
}

void sgl_select_raster_hit(sgl_context *ctx, GLenum token)
{
    const struct sgl_raster_pos *rp = &ctx->raster_pos;
    if (ctx->render_mode == GL_RENDER || !rp->valid)
        return;
    if (ctx->render_mode == GL_SELECT) {
        sgl_select_hit(ctx, rp->win[2]);
        return;
    }
    if (!token)
        return;
    feedback_write(ctx, (GLfloat)token);
    sgl_vertex v = {0};
    for (int c = 0; c < 4; c++) {
        v.win[c] = rp->win[c];
        v.color[0][c] = rp->color[c];
        v.tex[0][c] = rp->tex[0][c];
    }
    /* The raster position holds clip w itself; sgl_vertex.win[3] is its reciprocal. */
    v.win[3] = rp->win[3] != 0.0f ? 1.0f / rp->win[3] : 0.0f;
    feedback_vertex(ctx, &v, 0);
}

void sgl_feedback_pass_through(sgl_context *ctx, GLfloat token)
{
    feedback_write(ctx, (GLfloat)GL_PASS_THROUGH_TOKEN);
    feedback_write(ctx, token);
}

/* ---- Mode changes and queries --------------------------------------------------------------- */

GLint sgl_select_render_mode(sgl_context *ctx, GLenum mode)
{
    GLint result = 0;
    switch (ctx->render_mode) {
    case GL_SELECT: {
        struct sgl_select_state *s = &ctx->select;
        sgl_select_flush_hit(ctx);
        result = s->count > s->size ? -1 : s->hits;
        s->count = 0;
        s->hits = 0;
        s->depth = 0;
        break;
    }
    case GL_FEEDBACK: {
        struct sgl_feedback_state *f = &ctx->feedback;
        result = f->count > f->size ? -1 : f->count;
        f->count = 0;
        break;
    }
    default:
        break;
    }
    ctx->render_mode = mode;
    return result;
}

int sgl_select_get(const sgl_context *ctx, GLenum pname, double *v)
{
    switch (pname) {
    case GL_RENDER_MODE: *v = (double)ctx->render_mode; return 1;
    case GL_NAME_STACK_DEPTH: *v = ctx->select.depth; return 1;
    case GL_MAX_NAME_STACK_DEPTH: *v = SGL_MAX_NAME_STACK_DEPTH; return 1;
    case GL_SELECTION_BUFFER_SIZE: *v = ctx->select.size; return 1;
    case GL_FEEDBACK_BUFFER_SIZE: *v = ctx->feedback.size; return 1;
    case GL_FEEDBACK_BUFFER_TYPE: *v = (double)ctx->feedback.type; return 1;
    default: return 0;
    }
}
