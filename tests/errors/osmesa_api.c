/* osmesa_api.c — the OSMesa entry points: argument errors, OSMesaGetIntegerv,
 * the color and depth buffers as client memory, context switching, and two
 * contexts current on two threads at once. */
#define _POSIX_C_SOURCE 200809L /* pthread_barrier_t */
#include "check.h"

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

enum { ROW = T_W + 16 }; /* a padded row, in pixels, for OSMESA_ROW_LENGTH */
static unsigned char buf_a[ROW * T_H * 4], buf_b[ROW * T_H * 4];

static const unsigned char *pixel(const unsigned char *buf, int row_len, int x, int y)
{
    return buf + ((size_t)y * (size_t)row_len + (size_t)x) * 4;
}

static int is_rgba(const unsigned char *p, int r, int g, int b, int a)
{
    return p[0] == r && p[1] == g && p[2] == b && p[3] == a;
}

static void create_errors(void)
{
    /* No such format. */
    CHECK(OSMesaCreateContextExt(0x1234, 24, 8, 0, NULL) == NULL);
    CHECK(OSMesaCreateContext(0x1234, NULL) == NULL);
    CHECK(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, NULL) == NULL);
    /* Other formats and plain OSMesaCreateContext work. */
    OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(c != NULL);
    OSMesaDestroyContext(c);
    c = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, NULL);
    CHECK(c != NULL);
    OSMesaDestroyContext(c);
}

static void make_current_errors(OSMesaContext ctx)
{
    /* Each failure prints a message on stderr from Mesa; only the result matters. */
    CHECK(OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, T_W, T_H) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_INT, T_W, T_H) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_BYTE, T_W, T_H) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, 0, T_H) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, T_W, 0) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, -4, T_H) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(NULL, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_FALSE);
    /* Releasing: NULL context and NULL buffer succeeds and leaves none current. */
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == NULL);
}

static void queries(OSMesaContext ctx)
{
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == ctx);
    /* The viewport and scissor box take the buffer size at the first MakeCurrent. */
    CHECK_GETI(GL_VIEWPORT, 0, 0, T_W, T_H);
    CHECK_GETI(GL_SCISSOR_BOX, 0, 0, T_W, T_H);

    GLint v = -1;
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    CHECK(v == T_W);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    CHECK(v == T_H);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    CHECK(v == OSMESA_RGBA);
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    CHECK(v == GL_UNSIGNED_BYTE);
    /* 0 means "rows are the width long" until OSMesaPixelStore sets it. */
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    CHECK(v == 0);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    CHECK(v == 1);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
    CHECK(v >= T_W);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v);
    CHECK(v >= T_H);

    GLint w = 0, h = 0, fmt = 0;
    void *p = NULL;
    CHECK(OSMesaGetColorBuffer(ctx, &w, &h, &fmt, &p) == GL_TRUE);
    CHECK(w == T_W && h == T_H && fmt == OSMESA_RGBA && p == buf_a);

    /* OSMesaGetProcAddress finds core entry points, and they work. */
    typedef void (*enable_fn)(GLenum);
    enable_fn en = (enable_fn)OSMesaGetProcAddress("glEnable");
    CHECK(en != NULL);
    if (en) {
        en(GL_CULL_FACE);
        CHECK_ENABLED(GL_CULL_FACE, GL_TRUE);
        glDisable(GL_CULL_FACE);
    }
}

/* The color buffer is the client's memory: RGBA bytes, row 0 at the bottom
 * (OSMESA_Y_UP = 1) or the top (0); OSMESA_ROW_LENGTH pads the rows. */
static void color_buffer(OSMesaContext ctx)
{
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
    /* Red everywhere, then green in the bottom-left pixel (window y = 0 is
     * the bottom row in GL). */
    memset(buf_a, 0, sizeof buf_a);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(is_rgba(pixel(buf_a, T_W, 0, 0), 0, 255, 0, 255));
    CHECK(is_rgba(pixel(buf_a, T_W, 1, 0), 255, 0, 0, 255));
    CHECK(is_rgba(pixel(buf_a, T_W, 0, T_H - 1), 255, 0, 0, 255));

    OSMesaPixelStore(OSMESA_Y_UP, 0);
    GLint v = -1;
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    CHECK(v == 0);
    memset(buf_a, 0, sizeof buf_a);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(is_rgba(pixel(buf_a, T_W, 0, T_H - 1), 0, 255, 0, 255));
    CHECK(is_rgba(pixel(buf_a, T_W, 0, 0), 255, 0, 0, 255));
    OSMesaPixelStore(OSMESA_Y_UP, 1);

    /* Rows of ROW pixels: the T_W pixels of each row are written, the
     * padding after them is not. */
    OSMesaPixelStore(OSMESA_ROW_LENGTH, ROW);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    CHECK(v == ROW);
    memset(buf_a, 0, sizeof buf_a);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(is_rgba(pixel(buf_a, ROW, T_W - 1, 0), 0, 0, 255, 255));
    CHECK(is_rgba(pixel(buf_a, ROW, T_W, 0), 0, 0, 0, 0));
    CHECK(is_rgba(pixel(buf_a, ROW, 0, 1), 0, 0, 255, 255));
    CHECK(is_rgba(pixel(buf_a, ROW, T_W - 1, T_H - 1), 0, 0, 255, 255));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    glScissor(0, 0, T_W, T_H);
    glClearColor(0, 0, 0, 0);
}

static void depth_buffer(OSMesaContext ctx)
{
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
    GLint bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    GLint w = 0, h = 0, bpv = 0;
    void *p = NULL;
    CHECK(OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p) == GL_TRUE);
    CHECK(w == T_W && h == T_H && p != NULL);
    /* 24 depth bits (plus 8 stencil) are held in 4-byte values. */
    CHECK(bpv == 4 && bits == 24);
    if (p && bpv == 4 && bits == 24) {
        glClearDepth(0.5);
        glClearStencil(0);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glFinish();
        /* 0.5 * (2^24 - 1) = 8388607.5, which rounds to 0x800000; allow
         * one step either way for truncation.  Depth sits in the low 24
         * bits, the stencil (cleared to 0) above it. */
        const uint32_t *d = p;
        uint32_t first = d[0], last = d[(size_t)T_W * T_H - 1];
        CHECK(first >= 0x7FFFFF && first <= 0x800001);
        CHECK(last == first);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glFinish();
        CHECK((d[0] & 0xFFFFFF) == 0xFFFFFF);
    }

    /* A 16-bit depth buffer uses 2-byte values. */
    OSMesaContext c16 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    CHECK(c16 != NULL);
    if (c16) {
        CHECK(OSMesaMakeCurrent(c16, buf_b, GL_UNSIGNED_BYTE, 8, 8) == GL_TRUE);
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        CHECK(OSMesaGetDepthBuffer(c16, &w, &h, &bpv, &p) == GL_TRUE);
        CHECK(bits == 16 && bpv == 2 && w == 8 && h == 8);
        OSMesaDestroyContext(c16);
    }
    /* Without a depth buffer the query fails and zeroes its outputs. */
    OSMesaContext c0 = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c0 != NULL);
    if (c0) {
        CHECK(OSMesaMakeCurrent(c0, buf_b, GL_UNSIGNED_BYTE, 8, 8) == GL_TRUE);
        p = buf_b;
        w = h = bpv = 7;
        CHECK(OSMesaGetDepthBuffer(c0, &w, &h, &bpv, &p) == GL_FALSE);
        CHECK(w == 0 && h == 0 && bpv == 0 && p == NULL);
        OSMesaDestroyContext(c0);
    }
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
}

/* State belongs to the context: switching back and forth keeps each one's
 * own; making a context current on a new buffer size keeps its viewport. */
static void switching(OSMesaContext a)
{
    OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(b != NULL);
    if (!b)
        return;
    CHECK(OSMesaMakeCurrent(a, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
    glShadeModel(GL_FLAT);
    glEnable(0xFFFF); /* leaves INVALID_ENUM pending in a */
    CHECK(OSMesaMakeCurrent(b, buf_b, GL_UNSIGNED_BYTE, 16, 8) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == b);
    CHECK_GETI(GL_SHADE_MODEL, GL_SMOOTH); /* also: no error pending in b */
    CHECK_GETI(GL_VIEWPORT, 0, 0, 16, 8);
    glDepthFunc(GL_GEQUAL);
    CHECK(OSMesaMakeCurrent(a, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
    CHECK(glGetError() == GL_INVALID_ENUM); /* the error flag is per context */
    CHECK_GETI(GL_SHADE_MODEL, GL_FLAT);
    CHECK_GETI(GL_DEPTH_FUNC, GL_LESS);
    glShadeModel(GL_SMOOTH);
    /* Second MakeCurrent of b, with a smaller size: the viewport stays the
     * one set on first use. */
    CHECK(OSMesaMakeCurrent(b, buf_b, GL_UNSIGNED_BYTE, 8, 4) == GL_TRUE);
    CHECK_GETI(GL_VIEWPORT, 0, 0, 16, 8);
    CHECK_GETI(GL_DEPTH_FUNC, GL_GEQUAL);
    GLint v = 0;
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    CHECK(v == 8);
    CHECK(OSMesaMakeCurrent(a, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
    OSMesaDestroyContext(b);
}

/* Two threads, each with its own context current: per-thread current
 * context, independent state, and each clear lands in its own buffer.
 * Threads record failures in their struct; the main thread reports them,
 * since the harness counters are not thread-safe. */
enum { ROUNDS = 20 };
struct worker {
    OSMesaContext ctx;
    unsigned char *buf;
    int index; /* 0 or 1 */
    int failures;
    char first_failure[128];
};
static pthread_barrier_t barrier;

static void worker_fail(struct worker *w, const char *what, int round)
{
    if (w->failures++ == 0)
        snprintf(w->first_failure, sizeof w->first_failure, "%s (round %d)", what, round);
}

static void *worker_main(void *arg)
{
    struct worker *w = arg;
    if (!OSMesaMakeCurrent(w->ctx, w->buf, GL_UNSIGNED_BYTE, T_W, T_H)) {
        worker_fail(w, "OSMesaMakeCurrent", -1);
        /* Still meet the barriers so the other thread is not stranded. */
        for (int r = 0; r < ROUNDS; r++) {
            pthread_barrier_wait(&barrier);
            pthread_barrier_wait(&barrier);
        }
        return NULL;
    }
    /* Thread 0 draws red and keeps depth test off, thread 1 blue and on. */
    const float c = (float)w->index;
    for (int r = 0; r < ROUNDS; r++) {
        glClearColor(1 - c, 0, c, 1);
        if (w->index)
            glEnable(GL_DEPTH_TEST);
        else
            glDisable(GL_DEPTH_TEST);
        glViewport(w->index, r, T_W / 2, T_H / 2);
        /* Both threads have set their state before either reads it back. */
        pthread_barrier_wait(&barrier);
        if (OSMesaGetCurrentContext() != w->ctx)
            worker_fail(w, "OSMesaGetCurrentContext", r);
        if (glIsEnabled(GL_DEPTH_TEST) != (w->index ? GL_TRUE : GL_FALSE))
            worker_fail(w, "GL_DEPTH_TEST", r);
        GLint vp[4] = { 0 };
        glGetIntegerv(GL_VIEWPORT, vp);
        if (vp[0] != w->index || vp[1] != r)
            worker_fail(w, "GL_VIEWPORT", r);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        const unsigned char *p = pixel(w->buf, T_W, T_W / 2, T_H / 2);
        if (!is_rgba(p, w->index ? 0 : 255, 0, w->index ? 255 : 0, 255))
            worker_fail(w, "buffer contents", r);
        if (glGetError() != GL_NO_ERROR)
            worker_fail(w, "glGetError", r);
        pthread_barrier_wait(&barrier);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    return NULL;
}

static void threads(void)
{
    struct worker w[2];
    unsigned char *bufs[2] = { buf_a, buf_b };
    /* The main thread must not hold a context the workers use. */
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    pthread_barrier_init(&barrier, NULL, 2);
    for (int i = 0; i < 2; i++) {
        memset(&w[i], 0, sizeof w[i]);
        w[i].ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
        w[i].buf = bufs[i];
        w[i].index = i;
    }
    CHECK(w[0].ctx != NULL && w[1].ctx != NULL);
    if (!w[0].ctx || !w[1].ctx)
        return;
    pthread_t tid[2];
    int started[2];
    for (int i = 0; i < 2; i++)
        started[i] = pthread_create(&tid[i], NULL, worker_main, &w[i]) == 0;
    CHECK(started[0] && started[1]);
    if (!started[0] || !started[1]) {
        /* One worker would wait at the barrier forever: give up here. */
        printf("FATAL: pthread_create failed\n");
        return;
    }
    for (int i = 0; i < 2; i++)
        pthread_join(tid[i], NULL);
    for (int i = 0; i < 2; i++) {
        t_item = i;
        t_result(__FILE__, __LINE__, w[i].failures == 0, "thread state", "%d failures, first: %s",
                 w[i].failures, w[i].first_failure);
        OSMesaDestroyContext(w[i].ctx);
    }
    t_item = T_NO_ITEM;
    pthread_barrier_destroy(&barrier);
    /* The main thread has no context current. */
    CHECK(OSMesaGetCurrentContext() == NULL);
}

/* OSMesaMakeCurrent with every format x type pair. The "mesa" column is what Mesa 22.3's
 * OSMesaMakeCurrent answers (probed, and proven again by this file's Mesa build); softgl
 * answers the same except that it also takes OSMESA_BGR with the three channel types, which
 * Mesa refuses (README). For each accepted pair: GL_*_BITS, OSMESA_TYPE, OSMesaGetColorBuffer
 * and what a clear stores, at the buffer's precision. */
static void buffer_types(void)
{
    static float mem[4 * 4 * 4]; /* 4x4 pixels of up to 16 bytes */
    static const GLenum types[4] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT,
                                    GL_UNSIGNED_SHORT_5_6_5};
    static const struct {
        GLenum format;
        int mesa[4], softgl[4]; /* accepted with types[0..3] */
        int channels;           /* stored channels */
        int order[4];           /* element of R, G, B, A in softgl's buffer (-1 none) */
    } formats[] = {
        {OSMESA_RGBA, {1, 1, 1, 0}, {1, 1, 1, 0}, 4, {0, 1, 2, 3}},
        {OSMESA_BGRA, {1, 1, 1, 0}, {1, 1, 1, 0}, 4, {2, 1, 0, 3}},
        {OSMESA_ARGB, {1, 1, 1, 0}, {1, 1, 1, 0}, 4, {1, 2, 3, 0}},
        {OSMESA_RGB, {1, 1, 1, 0}, {1, 1, 1, 0}, 3, {0, 1, 2, -1}},
        {OSMESA_BGR, {0, 0, 0, 0}, {1, 1, 1, 0}, 3, {2, 1, 0, -1}},
        {OSMESA_RGB_565, {0, 0, 0, 1}, {0, 0, 0, 1}, 3, {-1, -1, -1, -1}},
    };
    for (size_t f = 0; f < T_COUNT(formats); f++)
        for (int t = 0; t < 4; t++) {
            t_item = (long)(f * 4 + (size_t)t);
            OSMesaContext c = OSMesaCreateContextExt(formats[f].format, 16, 0, 0, NULL);
            CHECK(c != NULL);
            if (!c)
                continue;
            int want = T_MESA ? formats[f].mesa[t] : formats[f].softgl[t];
            GLboolean ok = OSMesaMakeCurrent(c, mem, types[t], 4, 4);
            CHECK(ok == (want ? GL_TRUE : GL_FALSE));
            if (!ok) {
                OSMesaDestroyContext(c);
                continue;
            }
            int bits = types[t] == GL_UNSIGNED_SHORT ? 16 : types[t] == GL_FLOAT ? 32 : 8;
            int a = formats[f].channels == 4 ? bits : 0;
            if (types[t] == GL_UNSIGNED_SHORT_5_6_5) {
                CHECK_GETI(GL_RED_BITS, 5);
                CHECK_GETI(GL_GREEN_BITS, 6);
                CHECK_GETI(GL_BLUE_BITS, 5);
            } else {
                CHECK_GETI(GL_RED_BITS, bits);
                CHECK_GETI(GL_GREEN_BITS, bits);
                CHECK_GETI(GL_BLUE_BITS, bits);
            }
            CHECK_GETI(GL_ALPHA_BITS, a);
            GLint v = 0;
            OSMesaGetIntegerv(OSMESA_TYPE, &v);
            CHECK(v == (GLint)types[t]);
            OSMesaGetIntegerv(OSMESA_FORMAT, &v);
            CHECK(v == (GLint)formats[f].format);
            GLint w = 0, h = 0, fmt = 0;
            void *p = NULL;
            CHECK(OSMesaGetColorBuffer(c, &w, &h, &fmt, &p) == GL_TRUE);
            CHECK(w == 4 && h == 4 && fmt == (GLint)formats[f].format && p == (void *)mem);
            /* A clear to (0.3, 0.6, 0.9, 0.5). Mesa 22.3 stores BGRA and ARGB 16-bit and float
             * buffers in RGBA order and does not clear RGB 16-bit buffers at all; softgl keeps
             * the format's order and clears them (README). */
            int wide = types[t] == GL_UNSIGNED_SHORT || types[t] == GL_FLOAT;
            int rgba_order = T_MESA && wide && formats[f].channels == 4;
            int skip = T_MESA && formats[f].format == OSMESA_RGB && types[t] == GL_UNSIGNED_SHORT;
            memset(mem, 0, sizeof mem);
            glClearColor(0.3f, 0.6f, 0.9f, 0.5f);
            glClear(GL_COLOR_BUFFER_BIT);
            glFinish();
            /* 16 bits: the float product 0.3f * 65535 = 19660.5 rounds up in Mesa's clear. */
            static const unsigned short want16[4] = {19661, 39321, 58982, 32768};
            static const float wantf[4] = {0.3f, 0.6f, 0.9f, 0.5f};
            static const unsigned char want8[4] = {76, 153, 230, 128};
            for (int k = 0; k < 4 && wide && !skip; k++) {
                int e = rgba_order ? k : formats[f].order[k];
                if (e < 0)
                    continue;
                if (types[t] == GL_UNSIGNED_SHORT)
                    CHECK(((unsigned short *)mem)[e] == want16[k]);
                else
                    CHECK(mem[e] == wantf[k]);
            }
            for (int k = 0; k < 4 && types[t] == GL_UNSIGNED_BYTE; k++)
                if (formats[f].order[k] >= 0)
                    CHECK(((unsigned char *)mem)[formats[f].order[k]] == want8[k]);
            t_drain(__FILE__, __LINE__);
            OSMesaDestroyContext(c);
        }
    t_item = T_NO_ITEM;
}

/* Float and 16-bit buffers at work (Mesa 22.3 llvmpipe, probed): a float buffer keeps clears
 * and blend results outside [0,1] (fragment colours themselves are clamped), reads them back
 * clamped through glReadPixels and GL_COLOR_CLEAR_VALUE, and ignores the logic op; a 16-bit
 * buffer does logic ops bitwise on the 16-bit values and reads back exactly. */
static void buffer_precision(OSMesaContext ctx)
{
    static float mem[8 * 8 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, mem, GL_FLOAT, 8, 8));
    glClearColor(1.5f, -0.5f, 0.3f, 2.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(mem[0] == 1.5f && mem[1] == -0.5f && mem[2] == 0.3f && mem[3] == 2.0f);
    CHECK_GETF(GL_COLOR_CLEAR_VALUE, 1.0f, 0.0f, 0.3f, 1.0f);
    float rp[4] = {0};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, rp);
    CHECK(rp[0] == 1.0f && rp[1] == 0.0f && t_close(rp[2], 0.3f) && rp[3] == 1.0f);
    /* GL_ONE, GL_ONE: 0.7 + (0.6, 0.2, 1 (1.5 clamped), 0.6) is not clamped. */
    glClearColor(0.7f, 0.7f, 0.7f, 0.7f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.6f, 0.2f, 1.5f, 0.6f);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_BLEND);
    glFinish();
    CHECK(t_close(mem[0], 1.3f) && t_close(mem[1], 0.9f) && t_close(mem[2], 1.7f) &&
          t_close(mem[3], 1.3f));
    /* A colour above 1 is clamped before it is written. */
    glColor4f(1.7f, -0.3f, 0.25f, 3.0f);
    glRectf(-1, -1, 1, 1);
    glFinish();
    CHECK(mem[0] == 1.0f && mem[1] == 0.0f && mem[2] == 0.25f && mem[3] == 1.0f);
    /* The logic op does nothing to a float buffer: the source is written. */
    glClearColor(0.5f, 0.25f, 0.125f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4f(0.25f, 0.25f, 0.25f, 0.25f);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_COLOR_LOGIC_OP);
    glFinish();
    CHECK(mem[0] == 0.25f && mem[1] == 0.25f && mem[2] == 0.25f && mem[3] == 0.25f);
    t_drain(__FILE__, __LINE__);
    OSMesaDestroyContext(c);

    unsigned short *m16 = (unsigned short *)mem;
    c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, mem, GL_UNSIGNED_SHORT, 8, 8));
    /* Colours are written as round(c * 65535), ties to even on the float product. */
    glColor4f(1.0f / 3, 2.0f / 3, 0.1f, 0.9f);
    glRectf(-1, -1, 1, 1);
    glFinish();
    CHECK(m16[0] == 21845 && m16[1] == 43690 && m16[2] == 6554 && m16[3] == 58982);
    unsigned short us[4] = {0};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
    CHECK(us[0] == 21845 && us[1] == 43690 && us[2] == 6554 && us[3] == 58982);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, rp);
    CHECK(rp[0] == 21845.0f / 65535.0f && t_close(rp[2], 6554.0f / 65535.0f));
    unsigned char ub[4] = {0};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ub);
    CHECK(ub[0] == 85 && ub[1] == 170 && ub[2] == 26 && ub[3] == 230);
    /* XOR on the 16-bit values: 0.25 (16384) on 0.5 (32768) gives 49152. */
    glClearColor(0.5f, 0.25f, 0.125f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4f(0.25f, 0.25f, 0.25f, 0.25f);
    glRectf(-1, -1, 1, 1);
    glFinish();
    CHECK(m16[0] == 49152 && m16[1] == 0 && m16[2] == 24576 && m16[3] == 49151);
    glLogicOp(GL_INVERT);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_COLOR_LOGIC_OP);
    glFinish();
    CHECK(m16[0] == 16383 && m16[1] == 65535 && m16[2] == 40959 && m16[3] == 16384);
    /* Colour mask: red and blue only. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glColor4f(0.1f, 0.1f, 0.1f, 0.1f);
    glRectf(-1, -1, 1, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glFinish();
    CHECK(m16[0] == 6554 && m16[1] == 65535 && m16[2] == 6554 && m16[3] == 16384);
    t_drain(__FILE__, __LINE__);
    OSMesaDestroyContext(c);
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
}

/* OSMesaCreateContextAttribs: version and profile requests. Mesa 22.3 (probed) answers every
 * request up to 4.5 in either profile with a 4.5 context and fails above 4.5, for a major
 * version below 1, a negative minor version, an unknown profile or an unknown attribute.
 * softgl fails the same, and also any request above the version it implements
 * (glGetString(GL_VERSION)) and any core-profile request (README). */
static void context_attribs(void)
{
    enum { UNSET = -100 };
    static const struct {
        int major, minor, profile; /* UNSET: attribute not given */
        int mesa, softgl;          /* a context is returned */
    } req[] = {
        {UNSET, UNSET, UNSET, 1, 1},
        {1, 0, UNSET, 1, 1},
        {1, 0, OSMESA_COMPAT_PROFILE, 1, 1},
        {1, 1, OSMESA_COMPAT_PROFILE, 1, 1},
        {UNSET, 1, UNSET, 1, 1},
        {1, 9, UNSET, 1, 0},
        {2, 1, OSMESA_COMPAT_PROFILE, 1, 0},
        {3, 3, OSMESA_COMPAT_PROFILE, 1, 0},
        {4, 5, OSMESA_COMPAT_PROFILE, 1, 0},
        {4, 6, OSMESA_COMPAT_PROFILE, 0, 0},
        {1, 0, OSMESA_CORE_PROFILE, 1, 0},
        {3, 2, OSMESA_CORE_PROFILE, 1, 0},
        {3, 3, OSMESA_CORE_PROFILE, 1, 0},
        {4, 5, OSMESA_CORE_PROFILE, 1, 0},
        {4, 6, OSMESA_CORE_PROFILE, 0, 0},
        {5, 0, OSMESA_CORE_PROFILE, 0, 0},
        {0, 0, UNSET, 0, 0},
        {-1, 0, UNSET, 0, 0},
        {1, -1, UNSET, 0, 0},
        {1, 0, 0x1234, 0, 0},
    };
    for (size_t i = 0; i < T_COUNT(req); i++) {
        t_item = (long)i;
        int a[16], n = 0;
        a[n++] = OSMESA_FORMAT;
        a[n++] = OSMESA_RGBA;
        if (req[i].major != UNSET) {
            a[n++] = OSMESA_CONTEXT_MAJOR_VERSION;
            a[n++] = req[i].major;
        }
        if (req[i].minor != UNSET) {
            a[n++] = OSMESA_CONTEXT_MINOR_VERSION;
            a[n++] = req[i].minor;
        }
        if (req[i].profile != UNSET) {
            a[n++] = OSMESA_PROFILE;
            a[n++] = req[i].profile;
        }
        a[n] = 0;
        OSMesaContext c = OSMesaCreateContextAttribs(a, NULL);
        CHECK((c != NULL) == (T_MESA ? req[i].mesa : req[i].softgl));
        OSMesaDestroyContext(c);
    }
    t_item = T_NO_ITEM;
    /* softgl accepts exactly its own version: GL_VERSION starts with "major.minor". */
    SPEC_ONLY({
        OSMesaContext cur = OSMesaGetCurrentContext();
        const char *ver = (const char *)glGetString(GL_VERSION);
        int major = 0, minor = 0;
        CHECK(ver && sscanf(ver, "%d.%d", &major, &minor) == 2);
        int own[] = {OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
        int above[] = {OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION,
                       minor + 1, 0};
        OSMesaContext c = OSMesaCreateContextAttribs(own, NULL);
        CHECK(c != NULL);
        OSMesaDestroyContext(c);
        CHECK(OSMesaCreateContextAttribs(above, NULL) == NULL);
        CHECK(OSMesaGetCurrentContext() == cur);
    });
    int bad[] = {0x9999, 1, 0};
    CHECK(OSMesaCreateContextAttribs(bad, NULL) == NULL);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    create_errors();
    make_current_errors(ctx);
    queries(ctx);
    color_buffer(ctx);
    depth_buffer(ctx);
    switching(ctx);
    buffer_types();
    buffer_precision(ctx);
    CHECK(OSMesaMakeCurrent(ctx, buf_a, GL_UNSIGNED_BYTE, T_W, T_H) == GL_TRUE);
    context_attribs();
    threads();
    t_teardown(ctx);
    return t_finish();
}
