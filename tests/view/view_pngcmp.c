/* view_pngcmp.c - compares two PNG screenshots of softgl-view row band by row band, for
 * view_test.sh. The status line lives in the bottom rows of the window, so a comparison is
 * restricted either to the rows above it (the model's image) or to the band itself.
 *
 *   view_pngcmp same   A B ROWS [DIFF]  exit 0 if A and B are identical (RGBA) outside their
 *                                       bottom ROWS rows, else 1 and, when DIFF is given, a PNG
 *                                       there: differing pixels red, others grey.
 *   view_pngcmp differ A B ROWS         exit 0 if they differ somewhere outside the bottom ROWS
 *   view_pngcmp strip  A B ROWS         exit 0 if their bottom ROWS rows differ somewhere
 *   view_pngcmp corner A B ROWS COLS    exit 0 if the bottom ROWS rows are identical in the
 *                                       rightmost COLS columns (the status band ends before)
 *   view_pngcmp info   A                prints "WIDTHxHEIGHT"
 * Either way one line says what was found; exit 2 on a usage or file error. */
#include "png_io.h" /* tests/image: 8-bit RGBA PNG reading and writing */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long count_diff(const struct img *a, const struct img *b, int x0, int y0, int y1,
                       int *fx, int *fy, int *maxd, struct img *diff)
{
    long n = 0;
    *maxd = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < a->width; x++) {
            size_t i = ((size_t)y * (size_t)a->width + (size_t)x) * 4;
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
        struct img a;
        if (img_read_png(argv[2], &a))
            return 2;
        printf("%dx%d\n", a.width, a.height);
        free(a.rgba);
        return 0;
    }
    const char *mode = argc > 1 ? argv[1] : "";
    int same = !strcmp(mode, "same"), differ = !strcmp(mode, "differ"),
        corner = !strcmp(mode, "corner"), strip = corner || !strcmp(mode, "strip");
    if (!(same || differ || strip) || argc < 5 || argc > (same || corner ? 6 : 5) ||
        (corner && argc != 6)) {
        fprintf(stderr, "usage: %s same|differ|strip A B ROWS [DIFF] | corner A B ROWS COLS | "
                "info A\n", argv[0]);
        return 2;
    }
    char *end;
    long rows = strtol(argv[4], &end, 10);
    if (*end || rows < 0) {
        fprintf(stderr, "%s: ROWS: expected a row count, not '%s'\n", argv[0], argv[4]);
        return 2;
    }
    struct img a, b, diff = {0, 0, NULL};
    if (img_read_png(argv[2], &a))
        return 2;
    if (img_read_png(argv[3], &b)) {
        free(a.rgba);
        return 2;
    }
    int rc = 2;
    if (a.width != b.width || a.height != b.height) {
        printf("sizes differ: %s is %dx%d, %s is %dx%d\n", argv[2], a.width, a.height, argv[3],
               b.width, b.height);
        rc = 1;
        goto done;
    }
    if (rows > a.height)
        rows = a.height;
    int y0 = strip ? a.height - (int)rows : 0, y1 = strip ? a.height : a.height - (int)rows;
    if (same && argc == 6) {
        diff = a;
        diff.rgba = malloc((size_t)a.width * (size_t)a.height * 4);
        if (!diff.rgba) {
            fprintf(stderr, "%s: out of memory\n", argv[0]);
            goto done;
        }
        memset(diff.rgba, 0, (size_t)a.width * (size_t)a.height * 4);
    }
    int x0 = 0;
    if (corner) {
        long cols = strtol(argv[5], &end, 10);
        if (*end || cols < 0 || cols > a.width) {
            fprintf(stderr, "%s: COLS: expected 0..%d, not '%s'\n", argv[0], a.width, argv[5]);
            goto done;
        }
        x0 = a.width - (int)cols;
    }
    int fx = 0, fy = 0, maxd = 0;
    long n = count_diff(&a, &b, x0, y0, y1, &fx, &fy, &maxd, diff.rgba ? &diff : NULL);
    const char *where = strip ? "in the bottom" : "outside the bottom";
    if (n == 0)
        printf("identical %s %ld rows\n", where, rows);
    else
        printf("%ld pixels differ %s %ld rows, the first at x %d y %d (from the top), channels by "
               "up to %d\n", n, where, rows, fx, fy, maxd);
    rc = same || corner ? n != 0 : n == 0;
    if (diff.rgba && n && img_write_png(argv[5], &diff))
        rc = 2;
done:
    free(a.rgba);
    free(b.rgba);
    free(diff.rgba);
    return rc;
}
