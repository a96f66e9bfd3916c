/* glut_env_fuzzer.c - softgl-glut's run-time configuration through glutInit: the environment
 * of the headless backend (SOFTGL_GLUT_OUTPUT's file name pattern, SOFTGL_GLUT_FRAMES,
 * SOFTGL_GLUT_KEYS's scripted events, parsed in glut_headless.c) and glutInit's own argv
 * options (-geometry WxH+X+Y, -display NAME, -iconic..., parsed in glut_init.c).
 *
 * Input: NUL-separated fields OUTPUT, FRAMES, KEYS, then argv[1..]; a missing FRAMES or KEYS is
 * unset, an empty OUTPUT becomes frame%03d.png (an empty one would pick the X11 backend).
 * A bad value makes softgl-glut stop the program with a message (sgl_glut_fatal); here its
 * hook jumps back instead and the input counts as rejected. Accepted inputs are checked: argv
 * keeps the program's arguments in order and loses GLUT's, and the accepted pattern formats a
 * frame number (what the backend does with it for every frame) without undefined behaviour.
 *
 * Leaks: exit would release what the rejected call still held; the jump cannot, so the fatal
 * path's only local allocation (parse_keys' copy of SOFTGL_GLUT_KEYS) is waived below, and
 * what the GLUT state still holds is freed as exit's clean-up would. */
#define _XOPEN_SOURCE 700 /* putenv */

#include "fuzz_target.h"

#include "glut_internal.h"

#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ARGS 64

const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:parse_keys\n";
}

static jmp_buf rejected;

static void fatal_jump(void)
{
    longjmp(rejected, 1);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    sgl_fuzz_quiet();
    sgl_glut_fatal_hook = fatal_jump;
    unsetenv("DISPLAY"); /* never a real window, whatever the input */
    return 0;
}

static int is_glut_option(const char *a)
{
    static const char *const opts[] = {"-display", "-geometry", "-iconic", "-direct",
                                       "-indirect", "-gldebug", "-sync"};
    for (size_t i = 0; i < sizeof opts / sizeof *opts; i++)
        if (strcmp(a, opts[i]) == 0)
            return 1;
    return 0;
}

/* What glutInit left in argv: argv[0], then a subsequence of the original arguments with no
 * GLUT option among them, NULL-terminated when it shrank. */
static void check_argv(char **before, int argc_before, char **argv, int argc)
{
    if (argc < 1 || argc > argc_before || argv[0] != before[0])
        abort();
    if (argc < argc_before && argv[argc] != NULL)
        abort();
    int j = 1;
    for (int i = 1; i < argc; i++) {
        while (j < argc_before && before[j] != argv[i])
            j++;
        if (j == argc_before || is_glut_option(argv[i]))
            abort();
        j++;
    }
}

/* A pattern the backend accepted takes one int (or none) and %% escapes: snprintf with it, as
 * frame_name does for every frame, must stay defined (UBSan and ASan watch the varargs). Runs of
 * digits are cut to one first: they change only field widths, and a width of 10^9, which the
 * backend accepted (README.md, finding 4), costs snprintf seconds, and one past INT_MAX makes it
 * fail with EOVERFLOW, which frame_name reports. */
static void check_pattern(const char *pattern)
{
    size_t n = strlen(pattern), k = 0;
    char *p = malloc(n + 1), small[8];
    if (!p)
        abort();
    for (size_t i = 0; i < n; i++)
        if (!(i > 0 && pattern[i] >= '0' && pattern[i] <= '9' && pattern[i - 1] >= '0' &&
              pattern[i - 1] <= '9'))
            p[k++] = pattern[i];
    p[k] = '\0';
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
#endif
    int len = snprintf(NULL, 0, p, 12345);
    int again = snprintf(small, sizeof small, p, -7);
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
    if (len < 0 || again < 0)
        abort();
    free(p);
}

static void check_init_values(void)
{
    int w = glutGet(GLUT_INIT_WINDOW_WIDTH), h = glutGet(GLUT_INIT_WINDOW_HEIGHT);
    /* the default 300x300 or a -geometry size, which is 1..100000 */
    if ((w == -1) != (h == -1) || (w != -1 && (w < 1 || w > 100000 || h < 1 || h > 100000)))
        abort();
    glutGet(GLUT_INIT_WINDOW_X);
    glutGet(GLUT_INIT_WINDOW_Y);
}

/* Sets (value non-NULL) or unsets variable k. Through putenv with buffers kept here and reused:
 * glibc's setenv keeps every distinct value it was ever given, which over millions of inputs
 * fills memory. */
static void set_env(int k, const char *value)
{
    static const char *const names[3] = {"SOFTGL_GLUT_OUTPUT", "SOFTGL_GLUT_FRAMES",
                                         "SOFTGL_GLUT_KEYS"};
    static char *buf[3];
    static size_t cap[3];
    if (!value) {
        unsetenv(names[k]);
        return;
    }
    size_t n = strlen(names[k]) + strlen(value) + 2;
    if (n > cap[k]) {
        char *grown = malloc(n);
        if (!grown)
            abort();
        snprintf(grown, n, "%s=%s", names[k], value);
        putenv(grown); /* the environment points at the new buffer before the old one goes */
        free(buf[k]);
        buf[k] = grown;
        cap[k] = n;
        return;
    }
    snprintf(buf[k], cap[k], "%s=%s", names[k], value);
    putenv(buf[k]);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = sgl_fuzz_cstring(data, size);
    if (!buf)
        return 0;
    char *field[3] = {NULL, NULL, NULL};
    char *argv[MAX_ARGS + 2], *before[MAX_ARGS + 2];
    int argc = 0, nfield = 0;
    argv[argc++] = "fuzz-program";
    for (size_t at = 0; at < size && argc <= MAX_ARGS; at += strlen(buf + at) + 1) {
        if (nfield < 3)
            field[nfield++] = buf + at;
        else
            argv[argc++] = buf + at;
    }
    argv[argc] = NULL;
    memcpy(before, argv, sizeof argv);

    const char *output = field[0] && field[0][0] ? field[0] : "frame%03d.png";
    set_env(0, output);
    set_env(1, field[1]);
    set_env(2, field[2]);

    int argc_io = argc;
    if (setjmp(rejected) == 0) {
        glutInit(&argc_io, argv);
        check_argv(before, argc, argv, argc_io);
        check_pattern(output);
        check_init_values();
    }
    /* what cleanup_at_exit and exit would do; glutInit may have stopped before it counted
     * as initialised, when sgl_glut_deinit leaves the names alone */
    int initialized = sgl_glut.initialized;
    sgl_glut_deinit();
    if (!initialized) {
        free(sgl_glut.program_name);
        free(sgl_glut.display_name);
        sgl_glut.program_name = sgl_glut.display_name = NULL;
    }
    sgl_glut.iconic = false;
    sgl_glut.init_x = sgl_glut.init_y = -1;
    sgl_glut.init_width = sgl_glut.init_height = 300;
    free(buf);
    return 0;
}
