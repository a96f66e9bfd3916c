/* replay.c - main() for a fuzz target outside libFuzzer: runs every file named on the command
 * line (a directory: every file in it, in name order) through LLVMFuzzerTestOneInput once, so
 * the seed corpus and the regression inputs of each target run in every build, with gcc and
 * under the sanitizers. A crash or a failed check aborts with the file's name printed first.
 * Fails when it found no input at all: a replay of nothing would pass whatever the code did. */
#define _POSIX_C_SOURCE 200809L

#include "fuzz_target.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static FILE *out; /* the tested code's stdout and stderr may be silenced */
static long replayed;

static void run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(out, "replay: cannot open %s\n", path);
        exit(1);
    }
    unsigned char *data = NULL;
    size_t size = 0, cap = 0, got;
    do {
        if (size == cap) {
            cap = cap ? 2 * cap : 4096;
            data = realloc(data, cap);
            if (!data) {
                fprintf(out, "replay: out of memory reading %s\n", path);
                exit(1);
            }
        }
        got = fread(data + size, 1, cap - size, f);
        size += got;
    } while (got);
    fclose(f);
    fprintf(out, "replay: %s (%zu bytes)\n", path, size);
    fflush(out);
    LLVMFuzzerTestOneInput(data, size);
    free(data);
    replayed++;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void run_path(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        fprintf(out, "replay: %s does not exist\n", path);
        exit(1);
    }
    if (!S_ISDIR(st.st_mode)) {
        run_file(path);
        return;
    }
    DIR *d = opendir(path);
    if (!d) {
        fprintf(out, "replay: cannot read directory %s\n", path);
        exit(1);
    }
    char **names = NULL;
    size_t n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue; /* ., .., and hidden files such as .gitkeep */
        char **grown = realloc(names, (n + 1) * sizeof *names);
        size_t len = strlen(path) + strlen(e->d_name) + 2;
        if (!grown || !(grown[n] = malloc(len))) {
            fprintf(out, "replay: out of memory listing %s\n", path);
            exit(1);
        }
        names = grown;
        snprintf(names[n++], len, "%s/%s", path, e->d_name);
    }
    closedir(d);
    qsort(names, n, sizeof *names, by_name);
    for (size_t i = 0; i < n; i++) {
        run_path(names[i]);
        free(names[i]);
    }
    free(names);
}

int main(int argc, char **argv)
{
    out = stdout;
    LLVMFuzzerInitialize(&argc, &argv);
    for (int i = 1; i < argc; i++)
        run_path(argv[i]);
    fprintf(out, "replay: %ld inputs ran\n", replayed);
    if (!replayed) {
        fprintf(out, "replay: no inputs found\n");
        return 1;
    }
    return 0;
}
