/* harness.c - main() shared by every image-test scene: makes an OSMesa
 * context and buffer as the scene asks, draws it, writes an RGBA PNG.
 *
 * Usage: <scene>_softgl|<scene>_mesa OUTPUT.png
 *
 * The same file is compiled against softgl's headers and library and
 * against Mesa's, so it uses only the OSMesa API and GL 1.x.
 *
 * Scenes with a GL_UNSIGNED_SHORT or GL_FLOAT buffer also get OUTPUT.png.hp:
 * the text line "SGLHP W H", a newline, then W * H * 4 native floats, RGBA
 * per pixel, top row first, each channel v / 65535 (16-bit) or the stored
 * float (unclamped), alpha 1 for formats without alpha.
 */
#include "harness.h"
#include "png_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Byte written over the whole client buffer before rendering, so bytes the
 * implementation should not touch (row padding of OSMESA_ROW_LENGTH) can be
 * checked afterwards. 0xA5 is unlikely as a whole run of rendered bytes. */
#define SENTINEL 0xA5

/* Where each channel sits inside one pixel of the client buffer, in
 * channel elements (bytes, uint16s or floats), and the pixel size in
 * elements; alpha -1 = format without alpha (PNG gets 255). */
struct layout {
    int r, g, b, a;
    int elems;
};

static int layout_of(GLenum format, struct layout *l)
{
    switch (format) {
    case OSMESA_RGBA: *l = (struct layout){0, 1, 2, 3, 4}; return 0;
    case OSMESA_BGRA: *l = (struct layout){2, 1, 0, 3, 4}; return 0;
    case OSMESA_ARGB: *l = (struct layout){1, 2, 3, 0, 4}; return 0;
    case OSMESA_RGB:  *l = (struct layout){0, 1, 2, -1, 3}; return 0;
    case OSMESA_BGR:  *l = (struct layout){2, 1, 0, -1, 3}; return 0;
    default: return -1;
    }
}

static size_t elem_size(GLenum type)
{
    return type == GL_UNSIGNED_SHORT ? 2 : type == GL_FLOAT ? 4 : 1;
}

/* Channel k (element index) of the pixel at p as a float: v / 255,
 * v / 65535 or the stored float. */
static float channel(const unsigned char *p, GLenum type, int k)
{
    if (type == GL_UNSIGNED_SHORT) {
        unsigned short v;
        memcpy(&v, p + 2 * k, 2);
        return (float)v / 65535.0f;
    }
    if (type == GL_FLOAT) {
        float v;
        memcpy(&v, p + 4 * k, 4);
        return v;
    }
    return (float)p[k] / 255.0f;
}

/* The PNG's 8 bits of channel k: exact for 8-bit buffers, rounded for
 * wider ones (16-bit v to round(v * 255 / 65535); floats clamped). */
static unsigned char channel8(const unsigned char *p, GLenum type, int k)
{
    if (type == GL_UNSIGNED_SHORT) {
        unsigned short v;
        memcpy(&v, p + 2 * k, 2);
        return (unsigned char)(((unsigned)v * 255u + 32767u) / 65535u);
    }
    if (type == GL_FLOAT) {
        float v = channel(p, type, k);
        v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
        return (unsigned char)(v * 255.0f + 0.5f);
    }
    return p[k];
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTPUT.png\n", argv[0]);
        return 2;
    }
    const struct scene_desc *s = &scene;
    int width = s->width ? s->width : 256;
    int height = s->height ? s->height : 256;
    GLenum format = s->format ? s->format : OSMESA_RGBA;
    /* The buffer type: the scene's, else the one this harness was built for
     * (IMAGE_BUFFER_TYPE: the image tests' 16-bit and float variants of
     * 8-bit scenes, CMakeLists.txt). */
#ifndef IMAGE_BUFFER_TYPE
#define IMAGE_BUFFER_TYPE GL_UNSIGNED_BYTE
#endif
    GLenum type = s->type ? s->type : IMAGE_BUFFER_TYPE;
    /* Whether the PNG carries the buffer's alpha, decided by the format the
     * scene asked for, so a substituted reference format matches it. */
    int has_alpha = format != OSMESA_RGB && format != OSMESA_BGR;
#ifdef IMAGE_MESA
    if (s->mesa_format)
        format = s->mesa_format;
    /* Mesa 22.3 with 16-bit and float buffers (measured): BGR is refused
     * with every type and RGB with GL_UNSIGNED_SHORT is not cleared, so
     * those render into RGBA; BGRA and ARGB are accepted but stored in RGBA
     * order, so the buffer is read as RGBA (softgl keeps the format's order). */
    GLenum layout_format = format;
    if (type != GL_UNSIGNED_BYTE) {
        if (format == OSMESA_BGR || (format == OSMESA_RGB && type == GL_UNSIGNED_SHORT))
            format = layout_format = OSMESA_RGBA;
        if (format == OSMESA_BGRA || format == OSMESA_ARGB)
            layout_format = OSMESA_RGBA;
    }
#else
    GLenum layout_format = format;
#endif
    int depth = s->depth_bits == SCENE_NONE ? 0 : s->depth_bits ? s->depth_bits : 24;
    int stencil = s->stencil_bits == SCENE_NONE ? 0 : s->stencil_bits ? s->stencil_bits : 8;
    int row_length = s->row_length ? s->row_length : width;
    struct layout l;
    if (layout_of(layout_format, &l) != 0 || row_length < width) {
        fprintf(stderr, "%s: bad scene descriptor (format 0x%x, row length %d)\n",
                argv[0], (unsigned)format, row_length);
        return 2;
    }

    OSMesaContext ctx = OSMesaCreateContextExt(format, depth, stencil, s->accum_bits, NULL);
    if (!ctx) {
        fprintf(stderr, "%s: OSMesaCreateContextExt failed\n", argv[0]);
        return 2;
    }
    size_t bytes = (size_t)l.elems * elem_size(type);
    size_t stride = (size_t)row_length * bytes;
    size_t size = stride * (size_t)height;
    unsigned char *buf = malloc(size);
    struct img out = {width, height, malloc((size_t)width * (size_t)height * 4)};
    if (!buf || !out.rgba) {
        fprintf(stderr, "%s: out of memory\n", argv[0]);
        return 2;
    }
    memset(buf, SENTINEL, size);
    if (!OSMesaMakeCurrent(ctx, buf, type, width, height)) {
        fprintf(stderr, "%s: OSMesaMakeCurrent failed\n", argv[0]);
        return 2;
    }
    /* Pixel-store settings apply to the current context, so after MakeCurrent. */
    if (row_length != width)
        OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
    if (s->y_down)
        OSMesaPixelStore(OSMESA_Y_UP, 0);

    glViewport(0, 0, width, height);
    s->draw(width, height);
    glFinish();
    for (GLenum err; (err = glGetError()) != GL_NO_ERROR;)
        fprintf(stderr, "%s: warning: GL error 0x%04x after drawing\n", argv[0], (unsigned)err);

    int status = 0;
    FILE *hp = NULL;
    if (type != GL_UNSIGNED_BYTE) {
        size_t n = strlen(argv[1]);
        char *name = malloc(n + 4);
        if (!name) {
            fprintf(stderr, "%s: out of memory\n", argv[0]);
            return 2;
        }
        memcpy(name, argv[1], n);
        memcpy(name + n, ".hp", 4);
        hp = fopen(name, "wb");
        if (!hp) {
            fprintf(stderr, "%s: cannot write %s\n", argv[0], name);
            return 2;
        }
        free(name);
        fprintf(hp, "SGLHP %d %d\n", width, height);
    }
    /* Distinct red values, in 16-bit units (min_red_levels). */
    static unsigned char seen[65536];
    int levels = 0;
    for (int y = 0; y < height; y++) {
        /* PNG rows go top first; the buffer's row 0 is the bottom row
         * unless the scene asked for OSMESA_Y_UP = 0. */
        const unsigned char *row = buf + stride * (size_t)(s->y_down ? y : height - 1 - y);
        const unsigned char *src = row;
        unsigned char *dst = out.rgba + (size_t)y * (size_t)width * 4;
        for (int x = 0; x < width; x++, src += bytes, dst += 4) {
            int alpha = l.a >= 0 && has_alpha;
            dst[0] = channel8(src, type, l.r);
            dst[1] = channel8(src, type, l.g);
            dst[2] = channel8(src, type, l.b);
            dst[3] = alpha ? channel8(src, type, l.a) : 255;
            float v[4] = {channel(src, type, l.r), channel(src, type, l.g),
                          channel(src, type, l.b), alpha ? channel(src, type, l.a) : 1.0f};
            if (hp && fwrite(v, sizeof v, 1, hp) != 1)
                status = 2;
            float r = v[0] > 0.0f ? (v[0] < 1.0f ? v[0] : 1.0f) : 0.0f;
            unsigned r16 = (unsigned)(r * 65535.0f + 0.5f);
            levels += !seen[r16];
            seen[r16] = 1;
        }
        /* Bytes past the width of a row belong to the application. */
        for (size_t i = (size_t)width * bytes; i < stride; i++) {
            if (row[i] != SENTINEL && status == 0) {
                fprintf(stderr, "%s: row padding overwritten (row %d, byte %zu)\n",
                        argv[0], y, i);
                status = 1;
            }
        }
    }
    if (hp && fclose(hp) != 0)
        status = 2;
    if (s->min_red_levels && levels < s->min_red_levels) {
        fprintf(stderr, "%s: the buffer holds %d distinct red values, fewer than %d\n",
                argv[0], levels, s->min_red_levels);
        status = 1;
    }
    if (img_write_png(argv[1], &out) != 0)
        status = 2;

    OSMesaDestroyContext(ctx);
    free(buf);
    free(out.rgba);
    return status;
}
