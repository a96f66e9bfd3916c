/* example.c - the main() of the example programs: arguments, OSMesa context, PNG output. */
#include "example.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

static int write_png(const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return 1;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "%s: cannot write PNG\n", path);
        png_destroy_write_struct(&png, &info);
        fclose(f);
        return 1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = h - 1; y >= 0; y--) /* OSMesa rows are bottom-up, PNG rows top-down */
        png_write_row(png, rgba + (size_t)y * (size_t)w * 4);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return fclose(f) == 0 ? 0 : 1;
}

int example_run(const example *ex, int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : ex->default_output;
    int w = ex->width, h = ex->height;
    if (argc > 3 || (argc > 2 && (sscanf(argv[2], "%dx%d", &w, &h) != 2 || w < ex->min_width ||
                                  h < 1 || w > 8192 || h > 8192))) {
        fprintf(stderr, "usage: %s [OUTPUT.png] [WIDTHxHEIGHT]\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, ex->stencil_bits, 0, NULL);
    unsigned char *buf = malloc((size_t)w * (size_t)h * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cannot create an OSMesa context of %dx%d\n", w, h);
        if (ctx)
            OSMesaDestroyContext(ctx);
        free(buf);
        return 1;
    }
    int rc = ex->draw(w, h);
    if (rc == 0) {
        glFinish();
        rc = write_png(out, buf, w, h);
    }
    if (rc == 0)
        printf("wrote %s (%dx%d): %s, rendered by %s\n", out, w, h, ex->what,
               (const char *)glGetString(GL_RENDERER));
    OSMesaDestroyContext(ctx);
    free(buf);
    return rc;
}
