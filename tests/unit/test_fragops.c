/* test_fragops.c - the specialized per-fragment operations of fragment.c (integer blending,
 * table-driven stencil, logic ops) against the slow definitions of fragops.c: one pixel is
 * drawn through the real pipeline for every combination and read back.
 *   blending: every source x destination factor pair, every equation, several colours;
 *             the result must be within 1/255 of the float formula on the 8-bit inputs
 *             (products rounded once each, then summed);
 *   logic ops: all 16 ops on many 8-bit pairs, exact;
 *   stencil: every operation on every value 0..255 with a reference and a write mask, for
 *            the stencil-fail, depth-fail and depth-pass cases, exact. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fragops.h"
#include "unit.h"

enum { W = 16, H = 16 };
static uint8_t buf[W * H * 4];

static void pixel_space(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A point at pixel (x, y) with colour c (exactly representable as k / 255). */
static void point(int x, int y, const float c[4])
{
    glBegin(GL_POINTS);
    glColor4fv(c);
    glVertex2f((float)x + 0.5f, (float)y + 0.5f);
    glEnd();
}

static float q8(float v)
{
    return (float)(int)(v * 255.0f + 0.5f) / 255.0f;
}

static void blend_tests(void)
{
    static const GLenum factors[] = {
        GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
        GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
        GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
        GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE,
    };
    static const GLenum eqs[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                 GL_MIN, GL_MAX};
    /* Source, destination, constant colours: edge values 0 and 1 and values in between. */
    static const float cols[4][4] = {
        {200 / 255.0f, 17 / 255.0f, 1.0f, 128 / 255.0f},
        {0.0f, 1.0f, 99 / 255.0f, 1.0f},
        {60 / 255.0f, 250 / 255.0f, 3 / 255.0f, 40 / 255.0f},
        {1.0f, 0.0f, 0.5f, 0.0f},
    };
    static const float k[4] = {77 / 255.0f, 1.0f, 0.0f, 150 / 255.0f};
    glBlendColor(k[0], k[1], k[2], k[3]);
    float kq[4];
    for (int c = 0; c < 4; c++)
        kq[c] = q8(k[c]);
    glEnable(GL_BLEND);
    int bad = 0;
    for (size_t e = 0; e < sizeof eqs / sizeof eqs[0]; e++)
        for (size_t sf = 0; sf < 15; sf++)
            for (size_t df = 0; df < 14; df++)
                for (int si = 0; si < 4; si++)
                    for (int di = 0; di < 4; di++) {
                        const float *s = cols[si], *d = cols[di];
                        glDisable(GL_BLEND);
                        point(3, 4, d);
                        glEnable(GL_BLEND);
                        glBlendEquation(eqs[e]);
                        glBlendFunc(factors[sf], factors[df]);
                        point(3, 4, s);
                        glFinish();
                        const uint8_t *px = &buf[(4 * W + 3) * 4];
                        for (int c = 0; c < 4; c++) {
                            float fs = sgl_blend_factor(factors[sf], c, s, d, kq);
                            float fd = sgl_blend_factor(factors[df], c, s, d, kq);
                            float want = sgl_blend_equation(eqs[e], s[c], d[c], s[c] * fs,
                                                            d[c] * fd);
                            float got = px[c] / 255.0f;
                            if (fabsf(got - want) > 1.01f / 255.0f) {
                                if (bad++ < 10)
                                    fprintf(stderr, "blend eq %#x %#x %#x s%d d%d c%d: got %d, "
                                            "want %.2f\n", eqs[e], factors[sf], factors[df], si,
                                            di, c, px[c], want * 255.0f);
                            }
                        }
                    }
    CHECKF(bad == 0, "%d blend results off by more than 1/255", bad);
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
}

static void logic_tests(void)
{
    glEnable(GL_COLOR_LOGIC_OP);
    int bad = 0;
    for (GLenum op = GL_CLEAR; op <= GL_SET; op++)
        for (int v = 0; v < 64; v++) {
            uint32_t sv = (uint32_t)(v * 53 + 7) & 0xff, dv = (uint32_t)(v * 91 + 200) & 0xff;
            float s[4] = {sv / 255.0f, (255 - sv) / 255.0f, (sv ^ 0x5a) / 255.0f, 1.0f};
            float d[4] = {dv / 255.0f, (dv ^ 0xff) / 255.0f, (dv ^ 0x33) / 255.0f, 0.0f};
            glLogicOp(GL_COPY);
            point(5, 6, d);
            glLogicOp(op);
            point(5, 6, s);
            glFinish();
            const uint8_t *px = &buf[(6 * W + 5) * 4];
            for (int c = 0; c < 4; c++) {
                uint32_t want = sgl_logic_op(op, (uint32_t)(s[c] * 255.0f + 0.5f),
                                             (uint32_t)(d[c] * 255.0f + 0.5f));
                if (px[c] != want && bad++ < 10)
                    fprintf(stderr, "logic %#x v%d c%d: got %d want %u\n", op, v, c, px[c], want);
            }
        }
    CHECKF(bad == 0, "%d logic op results differ", bad);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
}

static void stencil_tests(void)
{
    static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
                                  GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
    const uint8_t ref = 0x5c, wmask = 0xf3;
    glEnable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(0.5);
    int bad = 0;
    /* case 0: stencil fails (NEVER); 1: passes, depth fails; 2: both pass. */
    for (int kase = 0; kase < 3; kase++)
        for (int o = 0; o < 8; o++)
            for (int v = 0; v < 256; v++) {
                glDisable(GL_SCISSOR_TEST);
                glStencilMask(0xff);
                glClearStencil(v);
                glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                glStencilMask(wmask);
                glStencilFunc(kase == 0 ? GL_NEVER : GL_ALWAYS, ref, 0xff);
                GLenum op = ops[o];
                glStencilOp(kase == 0 ? op : GL_KEEP, kase == 1 ? op : GL_KEEP,
                            kase == 2 ? op : GL_KEEP);
                static const float c[4] = {1, 1, 1, 1};
                glBegin(GL_POINTS);
                glColor4fv(c);
                /* z = 0.8 fails GL_LESS against 0.5 (case 1); -0.8 (window 0.1) passes. */
                glVertex3f(7.5f, 2.5f, kase == 1 ? -0.8f : 0.8f);
                glEnd();
                GLubyte got = 0;
                glReadPixels(7, 2, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &got);
                uint8_t nv = sgl_stencil_op(op, (uint8_t)v, ref);
                uint8_t want = (uint8_t)((v & ~wmask) | (nv & wmask));
                if (got != want && bad++ < 10)
                    fprintf(stderr, "stencil case %d op %#x v %d: got %d want %d\n", kase, op, v,
                            got, want);
            }
    CHECKF(bad == 0, "%d stencil results differ", bad);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
}

/* The slow kernels themselves on edge values. */
static void kernel_tests(void)
{
    CHECK(sgl_stencil_op(GL_INCR, 255, 0) == 255);
    CHECK(sgl_stencil_op(GL_INCR_WRAP, 255, 0) == 0);
    CHECK(sgl_stencil_op(GL_DECR, 0, 0) == 0);
    CHECK(sgl_stencil_op(GL_DECR_WRAP, 0, 0) == 255);
    CHECK(sgl_stencil_op(GL_INVERT, 0x0f, 0) == 0xf0);
    CHECK(sgl_stencil_op(GL_REPLACE, 3, 9) == 9);
    CHECK(sgl_logic_op(GL_NOR, 0x0f, 0x30) == 0xc0);
    CHECK(sgl_logic_op(GL_EQUIV, 0xff, 0x0f) == 0x0f);
    CHECK(sgl_logic_op(GL_SET, 0, 0) == 0xff);
    const float s[4] = {0.2f, 0.4f, 0.6f, 0.7f}, d[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    const float k[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    CHECK_NEAR(sgl_blend_factor(GL_SRC_ALPHA_SATURATE, 0, s, d, k), 0.5f, 1e-6);
    CHECK_NEAR(sgl_blend_factor(GL_SRC_ALPHA_SATURATE, 3, s, d, k), 1.0f, 1e-6);
    CHECK_NEAR(sgl_blend_factor(GL_ONE_MINUS_CONSTANT_ALPHA, 1, s, d, k), 0.6f, 1e-6);
    CHECK_NEAR(sgl_blend_equation(GL_FUNC_SUBTRACT, 0, 0, 0.2f, 0.5f), 0.0f, 0);
    CHECK_NEAR(sgl_blend_equation(GL_FUNC_ADD, 0, 0, 0.7f, 0.5f), 1.0f, 0);
    CHECK_NEAR(sgl_blend_equation(GL_MIN, 0.3f, 0.2f, 9, 9), 0.2f, 0);
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    pixel_space();
    kernel_tests();
    blend_tests();
    logic_tests();
    stencil_tests();
    OSMesaDestroyContext(ctx);
    return UNIT_DONE();
}
