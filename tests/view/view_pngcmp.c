/* view_pngcmp.c - compares two PNG screenshots of softgl-view row band by row band, for
 * view_test.sh. The status line lives in the bottom rows of the window, so a comparison is
 * restricted either to the rows above it (the model's image) or to the band itself.
 *
 *   view_pngcmp same   A B ROWS [DIFF]  exit 0 if A and B are identical (RGBA) outside their
 *                                       bottom ROWS rows, else 1 and, when DIFF is given, a PNG
 *                                       there: differing pixels red, others grey.
 *   view_pngcmp differ A B ROWS         exit 0 if they differ somewhere outside the bottom ROWS
 *   view_pngcmp strip  A B ROWS         exit 0 if their bottom ROWS rows differ somewhere
 *   view_pngcmp info   A                prints "WIDTHxHEIGHT"
 * Either way one line says what was found; exit 2 on a usage or file error. */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct image {
    int w, h;
    unsigned char *rgba; /* w * h * 4, rows top-down as in the file */
};

/* Reads any 8- or 16-bit PNG as RGBA8. Returns 0, or 1 after a message naming the file. */
static int read_png(const char *path, struct image *img)
{
    memset(img, 0, sizeof *img);
    FILE *f = fopen(path, "rb");
    if (!f) {
        perror(path);
        return 1;
    }
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    png_bytep *volatile rows = NULL; /* volatile: freed after a longjmp from libpng */
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "%s: not a readable PNG file\n", path);
        png_destroy_read_struct(&png, &info, NULL);
        free(rows);
        free(img->rgba);
        img->rgba = NULL;
        fclose(f);
        return 1;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    /* every colour type and depth to 8-bit RGBA */
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    img->w = (int)png_get_image_width(png, info);
    img->h = (int)png_get_image_height(png, info);
    img->rgba = malloc((size_t)img->w * (size_t)img->h * 4);
    rows = malloc((size_t)img->h * sizeof *rows);
    if (!img->rgba || !rows)
        png_error(png, "out of memory");
    for (int y = 0; y < img->h; y++)
        rows[y] = img->rgba + (size_t)y * (size_t)img->w * 4;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    free(rows);
    fclose(f);
    return 0;
}

static int write_png(const char *path, const struct image *img)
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
    png_set_IHDR(png, info, (png_uint_32)img->w, (png_uint_32)img->h, 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < img->h; y++)
        png_write_row(png, img->rgba + (size_t)y * (size_t)img->w * 4);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return fclose(f) != 0;
}

/* Counts the pixels differing in rows y0..y1-1 (file order, top-down); the first one found
 * goes to *fx, *fy and the largest channel difference to *maxd. Marks diff when not NULL. */
static long count_diff(const struct image *a, const struct image *b, int y0, int y1, int *fx,
                       int *fy, int *maxd, struct image *diff)
{
    long n = 0;
    *maxd = 0;
    for (int y = y0; y < y1; y++)
        for (int x = 0; x < a->w; x++) {
            size_t i = ((size_t)y * (size_t)a->w + (size_t)x) * 4;
            int d = 0;
            for (size_t c = 0; c < 4; c++) {
                int e = abs(a->rgba[i + c] - b->rgba[i + c]);
                d = e > d ? e : d;
            }
            if (d) {
                if (n++ == 0)
                    *fx = x, *fy = y;
                *maxd = d > *maxd ? d : *maxd;
            }
            if (diff) {
                unsigned char g = (unsigned char)(a->rgba[i] / 4 + 96);
                unsigned char *p = diff->rgba + i;
                p[0] = d ? 255 : g, p[1] = d ? 0 : g, p[2] = d ? 0 : g, p[3] = 255;
            }
        }
    return n;
}

int main(int argc, char **argv)
{
    if (argc == 3 && !strcmp(argv[1], "info")) {
        struct image a;
        if (read_png(argv[2], &a))
            return 2;
        printf("%dx%d\n", a.w, a.h);
        free(a.rgba);
        return 0;
    }
    const char *mode = argc > 1 ? argv[1] : "";
    int same = !strcmp(mode, "same"), differ = !strcmp(mode, "differ"),
        strip = !strcmp(mode, "strip");
    if (!(same || differ || strip) || argc < 5 || argc > (same ? 6 : 5)) {
        fprintf(stderr, "usage: %s same|differ|strip A B ROWS [DIFF] | info A\n", argv[0]);
        return 2;
    }
    char *end;
    long rows = strtol(argv[4], &end, 10);
    if (*end || rows < 0) {
        fprintf(stderr, "%s: ROWS: expected a row count, not '%s'\n", argv[0], argv[4]);
        return 2;
    }
    struct image a, b, diff = {0, 0, NULL};
    if (read_png(argv[2], &a))
        return 2;
    if (read_png(argv[3], &b)) {
        free(a.rgba);
        return 2;
    }
    int rc = 2;
    if (a.w != b.w || a.h != b.h) {
        printf("sizes differ: %s is %dx%d, %s is %dx%d\n", argv[2], a.w, a.h, argv[3], b.w, b.h);
        rc = 1;
        goto done;
    }
    if (rows > a.h)
        rows = a.h;
    int y0 = strip ? a.h - (int)rows : 0, y1 = strip ? a.h : a.h - (int)rows;
    if (same && argc == 6) {
        diff = a;
        diff.rgba = malloc((size_t)a.w * (size_t)a.h * 4);
        if (!diff.rgba) {
            fprintf(stderr, "%s: out of memory\n", argv[0]);
            goto done;
        }
        memset(diff.rgba, 0, (size_t)a.w * (size_t)a.h * 4);
    }
    int fx = 0, fy = 0, maxd = 0;
    long n = count_diff(&a, &b, y0, y1, &fx, &fy, &maxd, diff.rgba ? &diff : NULL);
    const char *where = strip ? "in the bottom" : "outside the bottom";
    if (n == 0)
        printf("identical %s %ld rows\n", where, rows);
    else
        printf("%ld pixels differ %s %ld rows, the first at x %d y %d (from the top), channels by "
               "up to %d\n", n, where, rows, fx, fy, maxd);
    rc = same ? n != 0 : n == 0;
    if (diff.rgba && n && write_png(argv[5], &diff))
        rc = 2;
done:
    free(a.rgba);
    free(b.rgba);
    free(diff.rgba);
    return rc;
}
