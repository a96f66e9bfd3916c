/* fragops.c - the per-fragment operations' definitions written the way the specification states
 * them (OpenGL 1.5 sections 4.1.5, 4.1.7, 4.1.10): stencil operations, blend factors and
 * equations, logic ops. fragment.c builds its table-driven and branch-free variants from the
 * stencil operation here at validate; the unit tests check those variants against the rest. */
#include "fragops.h"

static float clamp01(float x)
{
    return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

float sgl_blend_factor(GLenum f, int c, const float s[4], const float d[4], const float k[4])
{
    switch (f) {
    case GL_ZERO: return 0.0f;
    case GL_ONE: return 1.0f;
    case GL_SRC_COLOR: return s[c];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - s[c];
    case GL_DST_COLOR: return d[c];
    case GL_ONE_MINUS_DST_COLOR: return 1.0f - d[c];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1.0f - d[3];
    case GL_CONSTANT_COLOR: return k[c];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1.0f - k[c];
    case GL_CONSTANT_ALPHA: return k[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1.0f - k[3];
    case GL_SRC_ALPHA_SATURATE:
        if (c == 3)
            return 1.0f;
        return s[3] < 1.0f - d[3] ? s[3] : 1.0f - d[3];
    default: return 0.0f;
    }
}

float sgl_blend_equation(GLenum e, float s, float d, float a, float b)
{
    switch (e) {
    case GL_FUNC_ADD: return clamp01(a + b);
    case GL_FUNC_SUBTRACT: return clamp01(a - b);
    case GL_FUNC_REVERSE_SUBTRACT: return clamp01(b - a);
    case GL_MIN: return s < d ? s : d;
    case GL_MAX: return s > d ? s : d;
    default: return 0.0f;
    }
}

uint32_t sgl_logic_op(GLenum op, uint32_t s, uint32_t d)
{
    uint32_t r;
    switch (op) {
    case GL_CLEAR: r = 0; break;
    case GL_AND: r = s & d; break;
    case GL_AND_REVERSE: r = s & ~d; break;
    case GL_COPY: r = s; break;
    case GL_AND_INVERTED: r = ~s & d; break;
    case GL_NOOP: r = d; break;
    case GL_XOR: r = s ^ d; break;
    case GL_OR: r = s | d; break;
    case GL_NOR: r = ~(s | d); break;
    case GL_EQUIV: r = ~(s ^ d); break;
    case GL_INVERT: r = ~d; break;
    case GL_OR_REVERSE: r = s | ~d; break;
    case GL_COPY_INVERTED: r = ~s; break;
    case GL_OR_INVERTED: r = ~s | d; break;
    case GL_NAND: r = ~(s & d); break;
    case GL_SET: r = ~0u; break;
    default: r = s; break;
    }
    return r & 0xffu;
}

/* GL_INCR / GL_DECR saturate at 0 and 2^s - 1; the _WRAP forms (GL 1.4) wrap modulo 2^s. */
uint8_t sgl_stencil_op(GLenum op, uint8_t v, uint8_t ref)
{
    switch (op) {
    case GL_KEEP: return v;
    case GL_ZERO: return 0;
    case GL_REPLACE: return ref;
    case GL_INCR: return v == 255 ? 255 : (uint8_t)(v + 1);
    case GL_DECR: return v == 0 ? 0 : (uint8_t)(v - 1);
    case GL_INVERT: return (uint8_t)~v;
    case GL_INCR_WRAP: return (uint8_t)(v + 1);
    case GL_DECR_WRAP: return (uint8_t)(v - 1);
    default: return v;
    }
}
