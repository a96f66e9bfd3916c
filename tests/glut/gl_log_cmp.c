/* gl_log_cmp.c - compares two logs of gl_call_log.so: the same calls in the same order, the
 * same primitive types, counts and indices, and every value within TOL (relative to the
 * value's magnitude where that is above 1).
 *   gl_log_cmp [--tol T] [--allow N] REFERENCE CANDIDATE
 * The default tolerance is 1e-5: the polyhedra, spheres, cones, cylinders and tori match
 * freeglut bit for bit (the same float operations), the teapot's and teacup's Bezier
 * evaluation within 6e-6; a wrong vertex or normal is off by far more. --allow N accepts up to
 * N differing lines (the teaspoon: see shape_geometry.sh). Exit 0 when they match, 1 when not
 * (the first differences printed), 2 on a usage or file error. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double tol = 1e-5;

static int same_line(const char *a, const char *b, double *worst)
{
    char ca[4096], cb[4096];
    snprintf(ca, sizeof ca, "%s", a);
    snprintf(cb, sizeof cb, "%s", b);
    char *sa, *sb;
    char *ta = strtok_r(ca, " \n", &sa), *tb = strtok_r(cb, " \n", &sb);
    while (ta && tb) {
        if (strcmp(ta, tb) != 0) {
            char *ea, *eb;
            double x = strtod(ta, &ea), y = strtod(tb, &eb);
            if (*ea || *eb || ea == ta || eb == tb)
                return 0;
            double d = fabs(x - y) / (fabs(x) > 1 ? fabs(x) : 1);
            if (d > *worst)
                *worst = d;
            if (d > tol)
                return 0;
        }
        ta = strtok_r(NULL, " \n", &sa);
        tb = strtok_r(NULL, " \n", &sb);
    }
    return !ta && !tb;
}

int main(int argc, char **argv)
{
    long allow = 0;
    while (argc > 3 && (!strcmp(argv[1], "--tol") || !strcmp(argv[1], "--allow"))) {
        char *end;
        if (!strcmp(argv[1], "--tol"))
            tol = strtod(argv[2], &end);
        else
            allow = strtol(argv[2], &end, 10);
        if (*end || end == argv[2]) {
            fprintf(stderr, "gl_log_cmp: bad number '%s' for %s\n", argv[2], argv[1]);
            return 2;
        }
        argv += 2;
        argc -= 2;
    }
    if (argc != 3) {
        fprintf(stderr, "usage: gl_log_cmp [--tol T] [--allow N] REFERENCE CANDIDATE\n");
        return 2;
    }
    FILE *fa = fopen(argv[1], "r"), *fb = fopen(argv[2], "r");
    if (!fa || !fb) {
        fprintf(stderr, "gl_log_cmp: cannot open %s\n", fa ? argv[2] : argv[1]);
        return 2;
    }
    char la[4096], lb[4096];
    long line = 0, bad = 0;
    double worst = 0;
    for (;;) {
        char *ra = fgets(la, sizeof la, fa), *rb = fgets(lb, sizeof lb, fb);
        if (!ra && !rb)
            break;
        line++;
        if (!ra || !rb) {
            printf("line %ld: %s ends first\n", line, ra ? "the candidate" : "the reference");
            bad++;
            break;
        }
        if (!same_line(la, lb, &worst) && ++bad <= 5)
            printf("line %ld:\n  reference: %s  candidate: %s", line, la, lb);
    }
    printf("%s: %ld lines, %ld differ (%ld allowed), largest value difference %.3g\n", argv[2], line,
           bad, allow, worst);
    return bad > allow ? 1 : 0;
}
