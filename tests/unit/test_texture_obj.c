/* test_texture_obj.c - texture objects (texture.c): name allocation and reuse, deletion while
 * bound, completeness (spec 3.8.10) for every filter class, base/max level and non-power-of-two
 * chains, the per-unit choice of sgl_tex_validate, mipmap generation sizes and values computed
 * the slow way, quantization of sized formats, and allocation failure at every step. */
#define GL_GLEXT_PROTOTYPES
#include "alloc.h"
#include "attrib.h"
#include "context.h"
#include "unit.h"

#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

enum { W = 16, H = 16 };
static GLubyte pixels[W * H * 4];

static void names(void)
{
    GLuint a[3], b[2];
    glGenTextures(3, a);
    CHECK(a[0] == 1 && a[1] == 2 && a[2] == 3);
    /* Names above every one used so far come first, even after a deletion. */
    glDeleteTextures(1, &a[1]);
    glGenTextures(2, b);
    CHECK(b[0] == 4 && b[1] == 5);
    /* A bound, never generated name takes part in the numbering. */
    glBindTexture(GL_TEXTURE_2D, 100);
    glGenTextures(1, b);
    CHECK(b[0] == 101);
    CHECK(glIsTexture(100) && !glIsTexture(101) && !glIsTexture(2));
    glBindTexture(GL_TEXTURE_2D, 0);
    GLuint all[6] = {1, 3, 4, 5, 100, 101};
    glDeleteTextures(6, all);
    CHECK(!glIsTexture(100));
    CHECK(glGetError() == GL_NO_ERROR);

    /* Deleting a texture bound on two units rebinds both to the defaults. */
    sgl_context *ctx = sgl_current();
    glBindTexture(GL_TEXTURE_2D, 7);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, 7);
    glActiveTexture(GL_TEXTURE0);
    sgl_texture_object *o = sgl_tex_lookup(ctx, 7);
    CHECK(o && ctx->tex.unit[0].bound[SGL_TEX_2D] == o && ctx->tex.unit[3].bound[SGL_TEX_2D] == o);
    GLuint seven = 7;
    glDeleteTextures(1, &seven);
    CHECK(ctx->tex.unit[0].bound[SGL_TEX_2D] == ctx->tex.default_object[SGL_TEX_2D]);
    CHECK(ctx->tex.unit[3].bound[SGL_TEX_2D] == ctx->tex.default_object[SGL_TEX_2D]);
    CHECK(sgl_tex_lookup(ctx, 7) == NULL);
}

/* Level l of the bound 2D texture defined as w x h RGBA. */
static void level(int l, int w, int h)
{
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

static const sgl_texture_object *bound2d(void)
{
    sgl_context *ctx = sgl_current();
    sgl_texture_object *o = ctx->tex.unit[ctx->active_texture].bound[SGL_TEX_2D];
    sgl_tex_object_validate(o);
    return o;
}

static void completeness(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    CHECK(!bound2d()->complete); /* no image */
    /* The default min filter mipmaps: level 0 alone is incomplete. NPOT 13x5 needs
     * 6x2, 3x1, 1x1 (floor halving, each dimension on its own). */
    level(0, 13, 5);
    CHECK(!bound2d()->complete);
    level(1, 6, 2);
    level(2, 3, 1);
    CHECK(!bound2d()->complete);
    level(3, 1, 1);
    CHECK(bound2d()->complete && bound2d()->last_level == 3);
    /* A level of the wrong size breaks the chain. */
    level(2, 2, 1);
    CHECK(!bound2d()->complete);
    /* ... unless the filter does not mipmap. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    CHECK(bound2d()->complete && bound2d()->last_level == 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    CHECK(!bound2d()->complete);
    /* The chain may stop at GL_TEXTURE_MAX_LEVEL. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
    CHECK(bound2d()->complete && bound2d()->last_level == 1);
    /* A different internal format in the chain: incomplete. */
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 6, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    CHECK(!bound2d()->complete);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 6, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    CHECK(bound2d()->complete);
    /* Base level beyond max level, or an undefined base level: incomplete. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    CHECK(!bound2d()->complete);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
    level(2, 3, 1);
    CHECK(bound2d()->complete && bound2d()->last_level == 3); /* 3x1 -> 1x1 */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 6);
    CHECK(!bound2d()->complete);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);

    /* sgl_tex_validate: the active object per unit; 2D wins over 1D; incomplete = off. */
    sgl_context *ctx = sgl_current();
    sgl_validate(ctx);
    CHECK(ctx->tex.active_mask == 0);
    glEnable(GL_TEXTURE_2D);
    sgl_validate(ctx);
    CHECK(ctx->tex.active_mask == 1 && ctx->tex.active[0] == sgl_tex_lookup(ctx, t));
    level(3, 2, 2); /* breaks the chain: the unit is off */
    sgl_validate(ctx);
    CHECK(ctx->tex.active_mask == 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    sgl_validate(ctx);
    CHECK(ctx->tex.active_mask == 1 && ctx->tex.active[0] == sgl_tex_lookup(ctx, t));
    glActiveTexture(GL_TEXTURE2);
    GLubyte one[4] = {1, 2, 3, 4};
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one);
    glEnable(GL_TEXTURE_1D);
    sgl_validate(ctx);
    CHECK(ctx->tex.active_mask == 5 && ctx->tex.active[2] == ctx->tex.default_object[SGL_TEX_1D]);
    /* Enabling 2D on unit 2, whose 2D texture is the empty default, turns the unit off. */
    glEnable(GL_TEXTURE_2D);
    sgl_validate(ctx);
    CHECK(ctx->tex.active_mask == 1 && ctx->tex.active[2] == NULL);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_1D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    /* Deleting the active texture: the unit falls back to the (empty) default at validate. */
    glEnable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);
    sgl_validate(ctx);
    CHECK(ctx->tex.active_mask == 0);
    glDisable(GL_TEXTURE_2D);
    CHECK(glGetError() == GL_NO_ERROR);
}

/* The generated level of Mesa's bilinear blit, computed the slow way in double. */
static double blit(const GLubyte *src, int sw, int sh, int dw, int dh, int i, int j, int c)
{
    double s = (i + 0.5) * sw / dw - 0.5, t = (j + 0.5) * sh / dh - 0.5;
    int i0 = (int)floor(s), j0 = (int)floor(t);
    double fs = s - i0, ft = t - j0;
    double v = 0;
    for (int dj = 0; dj < 2; dj++) {
        for (int di = 0; di < 2; di++) {
            int x = i0 + di, y = j0 + dj;
            x = x < 0 ? 0 : x >= sw ? sw - 1 : x;
            y = y < 0 ? 0 : y >= sh ? sh - 1 : y;
            v += (di ? fs : 1 - fs) * (dj ? ft : 1 - ft) * src[4 * (y * sw + x) + c];
        }
    }
    return v;
}

static void mipmap_generation(void)
{
    static const struct {
        int w, h, levels;
        int sizes[6][2];
    } cases[] = {
        {13, 5, 4, {{13, 5}, {6, 2}, {3, 1}, {1, 1}}},
        {1, 7, 3, {{1, 7}, {1, 3}, {1, 1}}},
        {16, 16, 5, {{16, 16}, {8, 8}, {4, 4}, {2, 2}, {1, 1}}},
        {9, 2, 4, {{9, 2}, {4, 1}, {2, 1}, {1, 1}}},
    };
    for (int i = 0; i < W * H * 4; i++)
        pixels[i] = (GLubyte)((i * 37 + (i >> 4) * 11) & 255);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        /* Clear the old chain: a 1x1 level 0 has no levels below it to generate. */
        for (int l = 1; l < 8; l++)
            glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        level(0, cases[k].w, cases[k].h);
        const sgl_texture_object *o = bound2d();
        CHECKF(o->complete && o->last_level == cases[k].levels - 1, "case %zu", k);
        GLubyte prev[W * H * 4], cur[W * H * 4];
        memcpy(prev, pixels, sizeof prev);
        for (int l = 0; l < cases[k].levels; l++) {
            GLint w = 0, h = 0;
            glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &w);
            glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &h);
            CHECKF(w == cases[k].sizes[l][0] && h == cases[k].sizes[l][1],
                   "case %zu level %d: %dx%d", k, l, w, h);
            glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, cur);
            if (l > 0) {
                int pw = cases[k].sizes[l - 1][0], ph = cases[k].sizes[l - 1][1];
                double worst = 0;
                for (int j = 0; j < h; j++)
                    for (int i = 0; i < w; i++)
                        for (int c = 0; c < 4; c++) {
                            double want = blit(prev, pw, ph, w, h, i, j, c);
                            double d = fabs(cur[4 * (j * w + i) + c] - want);
                            worst = d > worst ? d : worst;
                        }
                /* llvmpipe's 8-bit lerps (texture.c) round the weight and each of the three
                 * lerps: within one step of the exact bilinear value. */
                CHECKF(worst <= 1.0001, "case %zu level %d: off by %g", k, l, worst);
            }
            memcpy(prev, cur, sizeof prev);
        }
        GLint w = -1;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, cases[k].levels, GL_TEXTURE_WIDTH, &w);
        CHECK(w == 0);
    }
    glDeleteTextures(1, &t);
}

static void quantization(void)
{
    /* Every 8-bit value through each sized format of fewer bits: nearest of the 2^n levels,
     * read back by bit replication (so 0 and 255 are exact and the levels are evenly spaced). */
    static const struct {
        GLenum ifmt;
        int bits[4];
    } fmts[] = {
        {GL_RGBA4, {4, 4, 4, 4}}, {GL_RGB5_A1, {5, 5, 5, 1}}, {GL_R3_G3_B2, {3, 3, 2, 8}},
        {GL_RGB5, {5, 5, 5, 8}},  {GL_RGBA8, {8, 8, 8, 8}},
    };
    GLubyte img[256 * 4], out[256 * 4];
    for (int i = 0; i < 256; i++)
        for (int c = 0; c < 4; c++)
            img[4 * i + c] = (GLubyte)((i + 64 * c) & 255);
    for (size_t k = 0; k < sizeof fmts / sizeof fmts[0]; k++) {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)fmts[k].ifmt, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     img);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        int bad = 0;
        for (int i = 0; i < 256; i++) {
            for (int c = 0; c < 4; c++) {
                int n = fmts[k].bits[c], v = img[4 * i + c], max = (1 << n) - 1;
                int want;
                if (fmts[k].ifmt == GL_R3_G3_B2 || fmts[k].ifmt == GL_RGB5) {
                    if (c == 3) {
                        bad += out[4 * i + c] != 255;
                        continue;
                    }
                }
                /* Nearest level: |v/255 - q/max| smallest; the expansion is q * 255 / max
                 * rounded, which bit replication gives exactly for n = 1, 2, 4, 8 and within
                 * 1 for 3 and 5. */
                int q = (int)floor(v * max / 255.0 + 0.5);
                want = (int)floor(q * 255.0 / max + 0.5);
                int d = abs(out[4 * i + c] - want);
                bad += d > ((n == 3 || n == 5) ? 1 : 0);
            }
        }
        CHECKF(bad == 0, "format 0x%x: %d components off", fmts[k].ifmt, bad);
    }
    CHECK(glGetError() == GL_NO_ERROR);
}

/* Every allocation of a texture upload failing in turn: GL_OUT_OF_MEMORY, nothing changed. */
static void out_of_memory(void)
{
    sgl_context *ctx = sgl_current();
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    level(0, 4, 4);
    const sgl_texture_object *o = sgl_tex_lookup(ctx, t);
    GLubyte before = o->level[0].texels[0];
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    int failures = 0;
    for (long n = 1; n < 50; n++) {
        sgl_alloc_fail_nth(n);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        bool reached = !sgl_alloc_fail_pending();
        sgl_alloc_fail_nth(0);
        GLenum e = glGetError();
        if (!reached) {
            CHECK(e == GL_NO_ERROR);
            break;
        }
        failures++;
        CHECKF(e == GL_OUT_OF_MEMORY, "allocation %ld: error 0x%x", n, e);
        /* Either the old level 0 (failure before the level was replaced) or the new one with a
         * consistent, possibly shorter, chain. */
        CHECK(o->level[0].width == 4 || o->level[0].width == 8);
        if (o->level[0].width == 4)
            CHECK(o->level[0].texels[0] == before && o->level[0].internal_format == GL_RGBA);
        level(0, 4, 4);
    }
    CHECK(failures >= 3); /* unpack buffer, level 0, at least one generated level */
    /* Names: a failing glGenTextures reserves none. */
    GLuint names[4] = {0, 0, 0, 0};
    sgl_alloc_fail_nth(1);
    glGenTextures(4, names);
    bool reached = !sgl_alloc_fail_pending();
    sgl_alloc_fail_nth(0);
    if (reached) {
        CHECK(glGetError() == GL_OUT_OF_MEMORY);
        CHECK(names[0] == 0);
    }
    /* A failing first bind creates nothing and keeps the binding. */
    sgl_alloc_fail_nth(1);
    glBindTexture(GL_TEXTURE_2D, 500);
    sgl_alloc_fail_nth(0);
    CHECK(glGetError() == GL_OUT_OF_MEMORY);
    CHECK(!glIsTexture(500));
    GLint b = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    CHECK(b == (GLint)t);
    glDeleteTextures(1, &t);
    CHECK(glGetError() == GL_NO_ERROR);
}

/* GL_MAX_TEXTURE_SIZE (4096) and its halving per level; a proxy reports the refusal as zero
 * fields instead of an error. */
static void limits(void)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    CHECK(max == SGL_MAX_TEXTURE_SIZE);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4096, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    GLint w = -1;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 4096);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4098, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 4098); /* 4096 plus the border */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4097, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 3, GL_RGBA, 513, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 0);
    CHECK(glGetError() == GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4097, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 12, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 12, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK(glGetError() == GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_2D, 13, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 12, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
}

int main(void)
{
    static GLubyte buffer[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "cannot create a context\n");
        return 1;
    }
    names();
    completeness();
    mipmap_generation();
    quantization();
    out_of_memory();
    limits();
    OSMesaDestroyContext(c);
    return UNIT_DONE();
}
