/* hpcmp.c - compares the full-precision colour values of a candidate with
 * the reference, for scenes rendered into GL_UNSIGNED_SHORT or GL_FLOAT
 * buffers (the harness's OUTPUT.png.hp files, harness.c).
 *
 * Usage: hpcmp [--name NAME] REFERENCE.png.hp CANDIDATE.png.hp
 *
 * Differences are measured in 16-bit units (a value in [0,1] times 65535;
 * float values outside [0,1] are compared as they are). Prints one line:
 * share of pixels whose four channels are all within IMG_HP_TOL, and the
 * largest difference with its position (x, y from the top left). Exits 0
 * when at least IMG_HP_MIN_SHARE of the pixels are within the tolerance and
 * no channel differs by more than IMG_HP_MAX (thresholds.h), 1 when not,
 * 2 on a usage or file error.
 */
#include "thresholds.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct hp {
    int width, height;
    float *v; /* width * height * 4 */
};

static int read_hp(const char *path, struct hp *h)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "hpcmp: cannot open %s\n", path);
        return -1;
    }
    int ok = fscanf(f, "SGLHP %d %d", &h->width, &h->height) == 2 && fgetc(f) == '\n' &&
             h->width > 0 && h->height > 0 && h->width <= 16384 && h->height <= 16384;
    size_t n = ok ? (size_t)h->width * (size_t)h->height * 4u : 0;
    h->v = ok ? malloc(n * sizeof *h->v) : NULL;
    ok = ok && h->v && fread(h->v, sizeof *h->v, n, f) == n && fgetc(f) == EOF;
    fclose(f);
    if (!ok) {
        fprintf(stderr, "hpcmp: %s is not a complete SGLHP file\n", path);
        free(h->v);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *name = "image";
    int i = 1;
    if (argc > 2 && strcmp(argv[1], "--name") == 0) {
        name = argv[2];
        i = 3;
    }
    if (argc - i != 2) {
        fprintf(stderr, "usage: hpcmp [--name NAME] REFERENCE.png.hp CANDIDATE.png.hp\n");
        return 2;
    }
    struct hp ref, cand;
    if (read_hp(argv[i], &ref) != 0)
        return 2;
    if (read_hp(argv[i + 1], &cand) != 0)
        return 2;
    if (ref.width != cand.width || ref.height != cand.height) {
        fprintf(stderr, "hpcmp: %s: sizes differ (%dx%d reference, %dx%d candidate)\n", name,
                ref.width, ref.height, cand.width, cand.height);
        return 1;
    }
    size_t n = (size_t)ref.width * (size_t)ref.height, within = 0, worst_at = 0;
    double worst = 0.0;
    for (size_t p = 0; p < n; p++) {
        double m = 0.0;
        for (int c = 0; c < 4; c++) {
            double d = fabs((double)ref.v[4 * p + c] - (double)cand.v[4 * p + c]) * 65535.0;
            if (!(d == d))
                d = INFINITY; /* NaN in one of them */
            if (d > m)
                m = d;
        }
        within += m <= IMG_HP_TOL;
        if (m > worst) {
            worst = m;
            worst_at = p;
        }
    }
    double share = (double)within / (double)n;
    int pass = share >= IMG_HP_MIN_SHARE && worst <= IMG_HP_MAX;
    printf("%s: full precision: %.4f%% of pixels within %d/65535, max diff %.1f/65535 at (%zu, %zu)"
           " %s\n",
           name, share * 100.0, IMG_HP_TOL, worst, worst_at % (size_t)ref.width,
           worst_at / (size_t)ref.width, pass ? "PASS" : "FAIL");
    free(ref.v);
    free(cand.v);
    return pass ? 0 : 1;
}
