/* harness.c - main() shared by every image-test scene: makes an OSMesa
 * context and buffer as the scene asks, draws it, writes an RGBA PNG.
 *
 * Usage: <scene>_softgl|<scene>_mesa OUTPUT.png
 *
 * The same file is compiled against softgl's headers and library and
 * against Mesa's, so it uses only the OSMesa API and GL 1.x.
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

/* Where each channel sits inside one pixel of the client buffer, and the
 * pixel size in bytes; alpha -1 = format without alpha (PNG gets 255). */
struct layout {
    int r, g, b, a;
    int bytes;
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
    /* Whether the PNG carries the buffer's alpha, decided by the format the
     * scene asked for, so a substituted reference format matches it. */
    int has_alpha = format != OSMESA_RGB && format != OSMESA_BGR;
#ifdef IMAGE_MESA
    if (s->mesa_format)
        format = s->mesa_format;
#endif
    int depth = s->depth_bits == SCENE_NONE ? 0 : s->depth_bits ? s->depth_bits : 24;
    int stencil = s->stencil_bits == SCENE_NONE ? 0 : s->stencil_bits ? s->stencil_bits : 8;
    int row_length = s->row_length ? s->row_length : width;
    struct layout l;
    if (layout_of(format, &l) != 0 || row_length < width) {
        fprintf(stderr, "%s: bad scene descriptor (format 0x%x, row length %d)\n",
                argv[0], (unsigned)format, row_length);
        return 2;
    }

    OSMesaContext ctx = OSMesaCreateContextExt(format, depth, stencil, s->accum_bits, NULL);
    if (!ctx) {
        fprintf(stderr, "%s: OSMesaCreateContextExt failed\n", argv[0]);
        return 2;
    }
    size_t stride = (size_t)row_length * (size_t)l.bytes;
    size_t size = stride * (size_t)height;
    unsigned char *buf = malloc(size);
    struct img out = {width, height, malloc((size_t)width * (size_t)height * 4)};
    if (!buf || !out.rgba) {
        fprintf(stderr, "%s: out of memory\n", argv[0]);
        return 2;
    }
    memset(buf, SENTINEL, size);
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, width, height)) {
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
    for (int y = 0; y < height; y++) {
        /* PNG rows go top first; the buffer's row 0 is the bottom row
         * unless the scene asked for OSMESA_Y_UP = 0. */
        const unsigned char *row = buf + stride * (size_t)(s->y_down ? y : height - 1 - y);
        const unsigned char *src = row;
        unsigned char *dst = out.rgba + (size_t)y * (size_t)width * 4;
        for (int x = 0; x < width; x++, src += l.bytes, dst += 4) {
            dst[0] = src[l.r];
            dst[1] = src[l.g];
            dst[2] = src[l.b];
            dst[3] = l.a < 0 || !has_alpha ? 255 : src[l.a];
        }
        /* Bytes past the width of a row belong to the application. */
        for (size_t i = (size_t)width * (size_t)l.bytes; i < stride; i++) {
            if (row[i] != SENTINEL && status == 0) {
                fprintf(stderr, "%s: row padding overwritten (row %d, byte %zu)\n",
                        argv[0], y, i);
                status = 1;
            }
        }
    }
    if (img_write_png(argv[1], &out) != 0)
        status = 2;

    OSMesaDestroyContext(ctx);
    free(buf);
    free(out.rgba);
    return status;
}
