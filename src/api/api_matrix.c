/* api_matrix.c - matrix stacks and transformation entry points (spec 2.11.2). */
#include "../context.h"
#include "../dlist.h"
#include "../matrix.h"

#include <math.h>
#include <string.h>

static sgl_matrix_stack *current_stack(sgl_context *ctx, uint32_t *dirty)
{
    switch (ctx->matrix_mode) {
    case GL_PROJECTION:
        *dirty = SGL_DIRTY_PROJECTION | SGL_DIRTY_CLIP;
        return &ctx->projection;
    case GL_TEXTURE:
        *dirty = SGL_DIRTY_TEXTURE;
        return &ctx->texture[ctx->active_texture];
    default:
        *dirty = SGL_DIRTY_MODELVIEW;
        return &ctx->modelview;
    }
}

/* Replace (load) or post-multiply (mult) the top of the current stack by m. */
static void apply(sgl_context *ctx, const float m[16], bool load)
{
    uint32_t dirty;
    sgl_matrix_stack *s = current_stack(ctx, &dirty);
    float *top = s->m[s->depth];
    if (load)
        memcpy(top, m, 16 * sizeof(float));
    else
        sgl_mat4_mul(top, top, m);
    ctx->dirty |= dirty;
}

#define MATRIX_PRELUDE(ctx)                                                                       \
    SGL_GET_CONTEXT(ctx);                                                                         \
    SGL_CHECK_OUTSIDE_BEGIN_END(ctx)

void GLAPIENTRY glMatrixMode(GLenum mode)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, MatrixMode, mode);
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
        sgl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->matrix_mode = mode;
}

void GLAPIENTRY glLoadIdentity(void)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE0(ctx, LoadIdentity);
    float m[16];
    sgl_mat4_identity(m);
    apply(ctx, m, true);
}

static void to_float(float out[16], const GLdouble *m)
{
    for (int i = 0; i < 16; i++)
        out[i] = (float)m[i];
}

void GLAPIENTRY glLoadMatrixf(const GLfloat *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, LoadMatrixf, m);
    apply(ctx, m, true);
}

void GLAPIENTRY glLoadMatrixd(const GLdouble *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, LoadMatrixd, m);
    float f[16];
    to_float(f, m);
    apply(ctx, f, true);
}

void GLAPIENTRY glMultMatrixf(const GLfloat *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, MultMatrixf, m);
    apply(ctx, m, false);
}

void GLAPIENTRY glMultMatrixd(const GLdouble *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, MultMatrixd, m);
    float f[16];
    to_float(f, m);
    apply(ctx, f, false);
}

void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, LoadTransposeMatrixf, m);
    float t[16];
    sgl_mat4_transpose(t, m);
    apply(ctx, t, true);
}

void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, LoadTransposeMatrixd, m);
    float f[16];
    to_float(f, m);
    sgl_mat4_transpose(f, f);
    apply(ctx, f, true);
}

void GLAPIENTRY glMultTransposeMatrixf(const GLfloat *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, MultTransposeMatrixf, m);
    float t[16];
    sgl_mat4_transpose(t, m);
    apply(ctx, t, false);
}

void GLAPIENTRY glMultTransposeMatrixd(const GLdouble *m)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, MultTransposeMatrixd, m);
    float f[16];
    to_float(f, m);
    sgl_mat4_transpose(f, f);
    apply(ctx, f, false);
}

static void translate(sgl_context *ctx, float x, float y, float z)
{
    float m[16];
    sgl_mat4_identity(m);
    m[12] = x;
    m[13] = y;
    m[14] = z;
    apply(ctx, m, false);
}

void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Translatef, x, y, z);
    translate(ctx, x, y, z);
}

void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Translatef, (GLfloat)x, (GLfloat)y, (GLfloat)z); /* as Mesa */
    translate(ctx, (float)x, (float)y, (float)z);
}

static void scale(sgl_context *ctx, float x, float y, float z)
{
    float m[16];
    sgl_mat4_identity(m);
    m[0] = x;
    m[5] = y;
    m[10] = z;
    apply(ctx, m, false);
}

void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Scalef, x, y, z);
    scale(ctx, x, y, z);
}

void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Scalef, (GLfloat)x, (GLfloat)y, (GLfloat)z); /* as Mesa */
    scale(ctx, (float)x, (float)y, (float)z);
}

/* Rotation by angle degrees about (x, y, z), normalized (spec 2.11.2). A zero axis leaves the
 * matrix unchanged, as Mesa does. Computed in double for accuracy at the common angles. */
static void rotate(sgl_context *ctx, double angle, double x, double y, double z)
{
    double len = sqrt(x * x + y * y + z * z);
    if (len == 0.0)
        return;
    x /= len;
    y /= len;
    z /= len;
    double rad = angle * (3.14159265358979323846 / 180.0);
    double c = cos(rad), s = sin(rad), t = 1.0 - c;
    float m[16];
    m[0] = (float)(x * x * t + c);
    m[1] = (float)(y * x * t + z * s);
    m[2] = (float)(x * z * t - y * s);
    m[3] = 0.0f;
    m[4] = (float)(x * y * t - z * s);
    m[5] = (float)(y * y * t + c);
    m[6] = (float)(y * z * t + x * s);
    m[7] = 0.0f;
    m[8] = (float)(x * z * t + y * s);
    m[9] = (float)(y * z * t - x * s);
    m[10] = (float)(z * z * t + c);
    m[11] = 0.0f;
    m[12] = m[13] = m[14] = 0.0f;
    m[15] = 1.0f;
    apply(ctx, m, false);
}

void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Rotatef, angle, x, y, z);
    rotate(ctx, angle, x, y, z);
}

void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Rotatef, (GLfloat)angle, (GLfloat)x, (GLfloat)y, (GLfloat)z); /* as Mesa */
    rotate(ctx, angle, x, y, z);
}

void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Frustum, l, r, b, t, n, f);
    if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) {
        sgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    float m[16] = {0};
    m[0] = (float)(2.0 * n / (r - l));
    m[5] = (float)(2.0 * n / (t - b));
    m[8] = (float)((r + l) / (r - l));
    m[9] = (float)((t + b) / (t - b));
    m[10] = (float)(-(f + n) / (f - n));
    m[11] = -1.0f;
    m[14] = (float)(-2.0 * f * n / (f - n));
    apply(ctx, m, false);
}

void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE(ctx, Ortho, l, r, b, t, n, f);
    if (l == r || b == t || n == f) {
        sgl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    float m[16] = {0};
    m[0] = (float)(2.0 / (r - l));
    m[5] = (float)(2.0 / (t - b));
    m[10] = (float)(-2.0 / (f - n));
    m[12] = (float)(-(r + l) / (r - l));
    m[13] = (float)(-(t + b) / (t - b));
    m[14] = (float)(-(f + n) / (f - n));
    m[15] = 1.0f;
    apply(ctx, m, false);
}

void GLAPIENTRY glPushMatrix(void)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE0(ctx, PushMatrix);
    uint32_t dirty;
    sgl_matrix_stack *s = current_stack(ctx, &dirty);
    if (s->depth + 1 >= s->max_depth) {
        sgl_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    memcpy(s->m[s->depth + 1], s->m[s->depth], sizeof s->m[0]);
    s->depth++;
}

void GLAPIENTRY glPopMatrix(void)
{
    MATRIX_PRELUDE(ctx);
    SGL_SAVE0(ctx, PopMatrix);
    uint32_t dirty;
    sgl_matrix_stack *s = current_stack(ctx, &dirty);
    if (s->depth == 0) {
        sgl_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    s->depth--;
    ctx->dirty |= dirty;
}
