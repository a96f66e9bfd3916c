/* image.c - PNG (libpng) and PPM output of a rendered buffer through a temporary file. */
#define _POSIX_C_SOURCE 200809L
#include "image.h"

#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    if (n < m)
        return 0;
    for (size_t i = 0; i < m; i++)
        if ((s[n - m + i] | 0x20) != suffix[i])
            return 0;
    return 1;
}

static int write_png(FILE *f, const char *path, const unsigned char *rgba, int w, int h)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        fprintf(stderr, "%s: cannot write PNG: out of memory\n", path);
        png_destroy_write_struct(&png, &info);
        return 1;
    }
    if (setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "%s: cannot write PNG: %s\n", path, errno ? strerror(errno) : "libpng error");
        png_destroy_write_struct(&png, &info);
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
    return 0;
}

static int write_ppm(FILE *f, const unsigned char *rgba, int w, int h)
{
    unsigned char *row = malloc((size_t)w * 3);
    if (!row)
        return 1;
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--) {
        const unsigned char *src = rgba + (size_t)y * (size_t)w * 4;
        for (int x = 0; x < w; x++)
            memcpy(row + 3 * x, src + 4 * x, 3);
        if (fwrite(row, 3, (size_t)w, f) != (size_t)w)
            break;
    }
    free(row);
    return ferror(f) ? 1 : 0;
}

int render_write_image(const char *path, const unsigned char *rgba, int w, int h)
{
    size_t n = strlen(path) + 16;
    char *tmp = malloc(n);
    if (!tmp) {
        fprintf(stderr, "%s: out of memory\n", path);
        return 1;
    }
    /* The temporary file is in the same directory as path, so rename() cannot cross devices. */
    snprintf(tmp, n, "%s.tmp%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "wb");
    if (!f) {
        fprintf(stderr, "%s: cannot create %s: %s\n", path, tmp, strerror(errno));
        free(tmp);
        return 1;
    }
    errno = 0;
    int rc = ends_with(path, ".ppm") ? write_ppm(f, rgba, w, h) : write_png(f, path, rgba, w, h);
    if (fclose(f) != 0 && rc == 0) {
        fprintf(stderr, "%s: cannot write: %s\n", path, strerror(errno));
        rc = 1;
    } else if (rc != 0 && ends_with(path, ".ppm")) {
        fprintf(stderr, "%s: cannot write PPM: %s\n", path, errno ? strerror(errno) : "error");
    }
    if (rc == 0 && rename(tmp, path) != 0) {
        fprintf(stderr, "%s: cannot rename %s over it: %s\n", path, tmp, strerror(errno));
        rc = 1;
    }
    if (rc != 0)
        remove(tmp);
    free(tmp);
    return rc;
}
