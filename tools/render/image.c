/* image.c - PNG (libpng) and PPM output of a rendered buffer, through glut_output.c's safe
 * output file. */
/* stat, fstat: POSIX beside C11 */
#define _POSIX_C_SOURCE 200809L
#include "image.h"
#include "glut_output.h"

#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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

/* libpng's error callback: keeps the message for write_png's one line instead of libpng's own
 * "libpng error: ..." line on stderr, and leaves through the setjmp as libpng requires. */
static void png_error_to_caller(png_structp png, png_const_charp msg)
{
    const char *volatile *slot = png_get_error_ptr(png);
    *slot = msg;
    png_longjmp(png, 1);
}

static void png_warning_ignored(png_structp png, png_const_charp msg)
{
    (void)png, (void)msg; /* nothing in a write of plain RGBA rows warns */
}

static int write_png(FILE *f, const char *path, const unsigned char *rgba, int w, int h)
{
    /* volatile: set by the error callback after setjmp and read after the longjmp back */
    const char *volatile png_message = "libpng error";
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, (png_voidp)&png_message,
                                              png_error_to_caller, png_warning_ignored);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        fprintf(stderr, "%s: cannot write PNG: out of memory\n", path);
        png_destroy_write_struct(&png, &info);
        return 1;
    }
    if (setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "%s: cannot write PNG: %s\n", path, errno ? strerror(errno) : png_message);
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
    /* glut_output.c picks how: a random temporary renamed over a regular or missing file, in
     * place for a device or FIFO, a refusal for a directory */
    sgl_glut_output out;
    if (sgl_glut_output_open(&out, path) != 0) {
        fprintf(stderr, "%s: %s\n", path, out.error);
        return 1;
    }
    errno = 0;
    int ppm = ends_with(path, ".ppm");
    int rc = ppm ? write_ppm(out.file, rgba, w, h) : write_png(out.file, path, rgba, w, h);
    if (rc != 0) {
        if (ppm) /* write_png names the problem itself */
            fprintf(stderr, "%s: cannot write PPM: %s\n", path, errno ? strerror(errno) : "error");
        sgl_glut_output_discard(&out);
        return 1;
    }
    if (sgl_glut_output_commit(&out) != 0) {
        fprintf(stderr, "%s: %s\n", path, out.error);
        return 1;
    }
    return 0;
}

FILE *render_note_stream(const char *path)
{
    struct stat file, out;
    if (stat(path, &file) == 0 && fstat(STDOUT_FILENO, &out) == 0 && file.st_dev == out.st_dev &&
        file.st_ino == out.st_ino)
        return stderr;
    return stdout;
}
