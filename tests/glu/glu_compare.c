/* glu_compare.c - compares two text outputs of a GLU test program, the softgl build's and the
 * Mesa build's, word by word: numbers must agree within a tolerance, every other word exactly.
 *
 * usage: glu_compare TOLERANCE EXPECTED ACTUAL
 * Words are separated by blanks and the characters ()|: . A number matches when
 * |a - b| <= TOLERANCE * max(1, |b|) (relative for large values, absolute below 1), or, when
 * TOLERANCE is written abs=T, when |a - b| <= T (for bytes). A line starting with "==" opens a
 * section; a section whose header line contains the word "undefined" in either file is skipped
 * (the program marks output that is not comparable, with the reason in its source). Prints the first differences with their line numbers; exit 0
 * when equal, 1 when not, 2 on usage or I/O errors. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_LINE = 1 << 16 };

static int is_number(const char *w, double *v)
{
    char *end;
    *v = strtod(w, &end);
    return end != w && *end == '\0';
}

/* Compares two lines word by word; returns the 1-based index of the first differing word, 0 if
 * they match. */
static int absolute;

static int compare_line(char *a, char *b, double tol)
{
    char *sa, *sb;
    char *wa = strtok_r(a, " \t\r\n()|:", &sa), *wb = strtok_r(b, " \t\r\n()|:", &sb);
    int i = 1;
    for (; wa && wb; i++) {
        double x, y;
        if (is_number(wa, &x) && is_number(wb, &y)) {
            if (!(fabs(x - y) <= (absolute ? tol : tol * fmax(1.0, fabs(y)))))
                return i;
        } else if (strcmp(wa, wb) != 0) {
            return i;
        }
        wa = strtok_r(NULL, " \t\r\n()|:", &sa);
        wb = strtok_r(NULL, " \t\r\n()|:", &sb);
    }
    return wa || wb ? i : 0;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: glu_compare TOLERANCE EXPECTED ACTUAL\n");
        return 2;
    }
    absolute = strncmp(argv[1], "abs=", 4) == 0;
    double tol = atof(argv[1] + (absolute ? 4 : 0));
    FILE *fa = fopen(argv[2], "r"), *fb = fopen(argv[3], "r");
    if (!fa || !fb) {
        fprintf(stderr, "glu_compare: cannot open %s\n", !fa ? argv[2] : argv[3]);
        return 2;
    }
    static char la[MAX_LINE], lb[MAX_LINE], ca[MAX_LINE], cb[MAX_LINE];
    long line = 0, diffs = 0, lines = 0, skipped = 0;
    int skip = 0;
    for (;;) {
        char *ra = fgets(la, sizeof la, fa), *rb = fgets(lb, sizeof lb, fb);
        line++;
        if (!ra || !rb) {
            if (ra || rb) {
                printf("line %ld: %s ends first\n", line, ra ? argv[3] : argv[2]);
                diffs++;
            }
            break;
        }
        if (la[0] == '=' && la[1] == '=') {
            skip = strstr(la, " undefined") || strstr(lb, " undefined");
            skipped += skip;
        }
        if (skip)
            continue;
        lines++;
        strcpy(ca, la);
        strcpy(cb, lb);
        int w = compare_line(ca, cb, tol);
        if (w) {
            if (++diffs <= 10)
                printf("line %ld, word %d differs:\n  expected: %s  actual:   %s", line, w, la, lb);
        }
    }
    printf("%ld lines compared, %ld sections skipped as undefined, %ld differ\n", lines, skipped,
           diffs);
    return diffs ? 1 : 0;
}
