/* test_osmesa.c - OSMesaMakeCurrent rebinding: a context moved to a new, larger buffer renders
 * into it whole (depth buffer reallocated to the new size), leaves the old buffer alone, and
 * moving back to a smaller one works too. Then 16-bit and float buffers: rendering at their
 * precision (a gradient with more than 256 levels, read back, copied and drawn without losing
 * bits) and their pixel sizes under OSMESA_ROW_LENGTH and OSMESA_Y_UP. */
#include "unit.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

static void fill_quad(float r, float g, float b, float z)
{
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-1, -1, z);
    glVertex3f(1, -1, z);
    glVertex3f(-1, 1, z);
    glVertex3f(1, 1, z);
    glEnd();
}

/* Every pixel of an RGBA buffer equals (r, g, b). */
static bool all_pixels(const unsigned char *p, int w, int h, int r, int g, int b)
{
    for (int i = 0; i < w * h; i++)
        if (p[4 * i] != r || p[4 * i + 1] != g || p[4 * i + 2] != b)
            return false;
    return true;
}

/* A red gradient across a w-pixel-wide buffer: red (x + 0.5) / w at pixel x, by smooth
 * shading from 0 at the left edge to 1 at the right. */
static void red_gradient(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0, 0.5f, 0.25f);
    glVertex2f(0, 0);
    glVertex2f(0, (float)h);
    glColor3f(1, 0.5f, 0.25f);
    glVertex2f((float)w, 0);
    glVertex2f((float)w, (float)h);
    glEnd();
    glFinish();
}

enum { GW = 1024, GH = 4 };

static void sixteen_bit(void)
{
    static unsigned short buf[GW * GH * 4], out[GW * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT, GW, GH));
    red_gradient(GW, GH);
    /* 1024 pixels across: every pixel its own 16-bit level, each within 2/65535 of exact (float
     * interpolation), not 8-bit values times 257. */
    static unsigned char seen[65536];
    int levels = 0, worst = 0, not257 = 0;
    for (int x = 0; x < GW; x++) {
        int r = buf[4 * x];
        int want = (int)lrint((x + 0.5) / GW * 65535.0);
        int d = abs(r - want);
        worst = d > worst ? d : worst;
        levels += !seen[r];
        seen[r] = 1;
        not257 += r % 257 != 0;
    }
    CHECKF(levels > 1000, "%d distinct red levels\n", levels);
    CHECKF(worst <= 2, "red off by %d/65535\n", worst);
    CHECK(not257 > 900);
    CHECK(buf[1] == 32768 && buf[2] == 16384 && buf[3] == 65535);
    /* glReadPixels GL_UNSIGNED_SHORT gives the stored values back exactly. */
    glReadPixels(0, 0, GW, 1, GL_RGBA, GL_UNSIGNED_SHORT, out);
    CHECK(memcmp(out, buf, sizeof out) == 0);
    /* glCopyPixels row 0 to row 2 and glDrawPixels of the read values to row 3 keep every bit. */
    glRasterPos2i(0, 2);
    glCopyPixels(0, 0, GW, 1, GL_COLOR);
    glRasterPos2i(0, 3);
    glDrawPixels(GW, 1, GL_RGBA, GL_UNSIGNED_SHORT, out);
    glFinish();
    CHECK(memcmp(buf + 2 * GW * 4, buf, GW * 8) == 0);
    CHECK(memcmp(buf + 3 * GW * 4, buf, GW * 8) == 0);
    CHECK(glGetError() == GL_NO_ERROR);
    OSMesaDestroyContext(c);
}

static void float_buffer(void)
{
    static float buf[GW * GH * 4], out[GW * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, buf, GL_FLOAT, GW, GH));
    red_gradient(GW, GH);
    int levels = 1;
    double worst = 0;
    for (int x = 0; x < GW; x++) {
        double d = fabs(buf[4 * x] - (x + 0.5) / GW);
        worst = d > worst ? d : worst;
        levels += x > 0 && buf[4 * x] != buf[4 * (x - 1)];
    }
    CHECKF(levels > 1000, "%d distinct red levels\n", levels);
    CHECKF(worst < 1e-5, "red off by %g\n", worst);
    glReadPixels(0, 0, GW, 1, GL_RGBA, GL_FLOAT, out);
    CHECK(memcmp(out, buf, sizeof out) == 0);
    glRasterPos2i(0, 2);
    glCopyPixels(0, 0, GW, 1, GL_COLOR);
    glFinish();
    CHECK(memcmp(buf + 2 * GW * 4, buf, GW * 16) == 0);
    CHECK(glGetError() == GL_NO_ERROR);
    OSMesaDestroyContext(c);
}

/* OSMESA_ROW_LENGTH and OSMESA_Y_UP with 6-byte (RGB 16-bit) and 12-byte (BGR float) pixels:
 * a one-pixel scissored clear lands where the row length and the row order say, and the row
 * padding is never written. */
static void wide_row_layout(void)
{
    enum { W = 5, H = 3, ROW = 8 };
    static unsigned short b16[ROW * H * 3];
    static float bf[ROW * H * 3];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, b16, GL_UNSIGNED_SHORT, W, H));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, ROW);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    memset(b16, 0xA5, sizeof b16);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(1, 0, 1, 1); /* window (1, 0): memory row H - 1 with Y_UP 0 */
    glClearColor(1, 0.5f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    const unsigned short *p = b16 + ((H - 1) * ROW + 1) * 3;
    CHECK(p[0] == 65535 && p[1] == 32768 && p[2] == 16384);
    CHECK(b16[0] == 0 && b16[(W - 1) * 3 + 2] == 0 && b16[W * 3] == 0xA5A5 &&
          b16[ROW * 3 - 1] == 0xA5A5);
    OSMesaDestroyContext(c);

    c = OSMesaCreateContextExt(OSMESA_BGR, 0, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, bf, GL_FLOAT, W, H));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, ROW);
    memset(bf, 0, sizeof bf);
    glEnable(GL_SCISSOR_TEST);
    glScissor(W - 1, 1, 1, 1);
    glClearColor(0.75f, 0.5f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.125f, 0.375f, 0.625f);
    glRectf(-1, -1, 1, 1); /* scissored too */
    glFinish();
    const float *q = bf + (1 * ROW + W - 1) * 3; /* Y_UP 1: memory row 1; B, G, R */
    CHECK(q[0] == 0.625f && q[1] == 0.375f && q[2] == 0.125f);
    CHECK(q[3] == 0.0f && q[-1] == 0.0f);
    GLint w = 0, h = 0, f = 0;
    void *mem = NULL;
    CHECK(OSMesaGetColorBuffer(c, &w, &h, &f, &mem) && mem == (void *)bf && f == OSMESA_BGR);
    OSMesaDestroyContext(c);
}

int main(void)
{
    sixteen_bit();
    float_buffer();
    wide_row_layout();

    static unsigned char small[16 * 16 * 4], big[64 * 48 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(c != NULL);
    CHECK(OSMesaMakeCurrent(c, small, GL_UNSIGNED_BYTE, 16, 16));
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    CHECK(all_pixels(small, 16, 16, 255, 0, 0));

    /* A larger buffer: depth test on, a near quad then a far one that must lose everywhere,
     * including outside the old 16x16 area. */
    memset(big, 0x11, sizeof big);
    CHECK(OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, 64, 48));
    GLint w = 0, h = 0;
    OSMesaGetIntegerv(OSMESA_WIDTH, &w);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &h);
    CHECK(w == 64 && h == 48);
    glViewport(0, 0, 64, 48);
    glScissor(0, 0, 64, 48);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    fill_quad(0, 1, 0, -0.5f);
    fill_quad(1, 1, 1, 0.5f); /* farther: hidden */
    glFinish();
    CHECK(all_pixels(big, 64, 48, 0, 255, 0));
    CHECK(all_pixels(small, 16, 16, 255, 0, 0)); /* the old buffer is untouched */
    GLint bpv = 0;
    void *depth = NULL;
    CHECK(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &depth) && w == 64 && h == 48 && depth);

    /* Back to the small buffer. */
    CHECK(OSMesaMakeCurrent(c, small, GL_UNSIGNED_BYTE, 16, 16));
    glViewport(0, 0, 16, 16);
    glScissor(0, 0, 16, 16);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    fill_quad(1, 1, 0, 0.0f);
    glFinish();
    CHECK(all_pixels(small, 16, 16, 255, 255, 0));
    CHECK(glGetError() == GL_NO_ERROR);

    /* Regressions found by the fuzz test: a read rectangle entirely outside the buffer touches
     * nothing, and glDeleteLists before any list exists is a no-op. */
    unsigned char out[4 * 4 * 4];
    memset(out, 0x5a, sizeof out);
    glReadPixels(20, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, out);
    glReadPixels(-8, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, out);
    bool untouched = true;
    for (size_t i = 0; i < sizeof out; i++)
        untouched = untouched && out[i] == 0x5a;
    CHECK(untouched && glGetError() == GL_NO_ERROR);
    glDeleteLists(1, 1);
    CHECK(glGetError() == GL_NO_ERROR);

    /* A buffer too large for OSMESA_MAX_WIDTH is refused and the binding kept. */
    GLint maxw = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxw);
    CHECK(!OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, maxw + 1, 1));
    CHECK(OSMesaGetCurrentContext() == c);
    OSMesaGetIntegerv(OSMESA_WIDTH, &w);
    CHECK(w == 16);
    OSMesaDestroyContext(c);
    CHECK(OSMesaGetCurrentContext() == NULL);
    return UNIT_DONE();
}
