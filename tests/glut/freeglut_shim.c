/* freeglut_shim.c - test-only LD_PRELOAD library that makes an unchanged GLUT program, linked
 * against freeglut + Mesa and run under Xvfb, produce the same frames as softgl-glut's headless
 * backend: it replaces glutMainLoop with a loop driven by a virtual clock, delivers the scripted
 * keys, fires timers and idle at the same virtual times, and writes every swapped frame as a PNG.
 *
 * Environment (the same variables as softgl-glut's headless backend):
 *   SOFTGL_GLUT_OUTPUT  printf pattern of the frame files (frame number), e.g. out%03d.png
 *   SOFTGL_GLUT_FRAMES  exit(0) after this many swapped frames (default 1)
 *   SOFTGL_GLUT_KEYS    comma-separated key presses, one delivered before each frame's display
 *                       (a single character, or up/down/left/right/f1..f12/esc/space/...)
 *
 * The real window is still created by freeglut (it holds the GL context and the back buffer);
 * only the event loop is taken over, so no X event (expose, configure) can make the two runs
 * differ. Frames are read from the back buffer just before the real swap. */
#define _GNU_SOURCE
#include <GL/freeglut.h>
#include <dlfcn.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The virtual clock runs at 60 frame steps per virtual second, as softgl-glut's. */
#define GLUT_SHIM_FPS 60

static void (*display_cb)(void), (*reshape_cb)(int, int), (*idle_cb)(void);
static void (*keyboard_cb)(unsigned char, int, int), (*special_cb)(int, int, int);
static void (*keyboard_up_cb)(unsigned char, int, int), (*special_up_cb)(int, int, int);
static int frames_written, frames_wanted = 1;
static double now_ms;

struct timer { double due; void (*fn)(int); int value; unsigned long seq; };
static struct timer timers[256];
static int ntimers;
static unsigned long timer_seq;

typedef void (*voidfn_cb)(void (*)(void));
typedef int (*getfn)(GLenum);
typedef void (*voidfn)(void);
/* The next definition of a symbol (freeglut's), looked up once. */
#define REAL(name, type) static type real_##name; if (!real_##name) real_##name = (type)dlsym(RTLD_NEXT, #name)

void glutDisplayFunc(void (*f)(void))
{
    REAL(glutDisplayFunc, voidfn_cb);
    display_cb = f;
    real_glutDisplayFunc(f); /* freeglut insists on one; it never runs (no freeglut loop) */
}
void glutReshapeFunc(void (*f)(int, int)) { reshape_cb = f; }
void glutIdleFunc(void (*f)(void)) { idle_cb = f; }
void glutKeyboardFunc(void (*f)(unsigned char, int, int)) { keyboard_cb = f; }
void glutKeyboardUpFunc(void (*f)(unsigned char, int, int)) { keyboard_up_cb = f; }
void glutSpecialFunc(void (*f)(int, int, int)) { special_cb = f; }
void glutSpecialUpFunc(void (*f)(int, int, int)) { special_up_cb = f; }
void glutPostRedisplay(void) {} /* every frame step displays anyway */

void glutTimerFunc(unsigned int ms, void (*fn)(int), int value)
{
    if (ntimers < 256)
        timers[ntimers++] = (struct timer){now_ms + ms, fn, value, ++timer_seq};
}

int glutGet(GLenum what)
{
    REAL(glutGet, getfn);
    if (what == GLUT_ELAPSED_TIME)
        return (int)now_ms;
    return real_glutGet(what);
}

static void write_png(const char *path, int w, int h, unsigned char *rgba)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "freeglut_shim: cannot write %s\n", path);
        exit(2);
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = h - 1; y >= 0; y--) /* GL rows are bottom first, PNG rows top first */
        png_write_row(png, rgba + (size_t)y * w * 4);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
}

void glutSwapBuffers(void)
{
    REAL(glutSwapBuffers, voidfn);
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *px = malloc((size_t)w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    /* The X visual may have no alpha channel: the frames are compared opaque. */
    for (size_t i = 0; i < (size_t)w * h; i++)
        px[4 * i + 3] = 255;
    const char *pat = getenv("SOFTGL_GLUT_OUTPUT");
    char path[4096];
    snprintf(path, sizeof path, pat ? pat : "frame%03d.png", frames_written);
    write_png(path, w, h, px);
    free(px);
    real_glutSwapBuffers();
    if (++frames_written >= frames_wanted)
        exit(0);
}

static const struct { const char *name; int key; } specials[] = {
    {"up", GLUT_KEY_UP}, {"down", GLUT_KEY_DOWN}, {"left", GLUT_KEY_LEFT},
    {"right", GLUT_KEY_RIGHT}, {"pageup", GLUT_KEY_PAGE_UP}, {"pagedown", GLUT_KEY_PAGE_DOWN},
    {"home", GLUT_KEY_HOME}, {"end", GLUT_KEY_END}, {"insert", GLUT_KEY_INSERT},
    {"f1", GLUT_KEY_F1}, {"f2", GLUT_KEY_F2}, {"f3", GLUT_KEY_F3}, {"f4", GLUT_KEY_F4},
    {"f5", GLUT_KEY_F5}, {"f6", GLUT_KEY_F6}, {"f7", GLUT_KEY_F7}, {"f8", GLUT_KEY_F8},
    {"f9", GLUT_KEY_F9}, {"f10", GLUT_KEY_F10}, {"f11", GLUT_KEY_F11}, {"f12", GLUT_KEY_F12},
};

static void press(const char *k, size_t len)
{
    char name[32];
    if (len == 0 || len >= sizeof name)
        return;
    memcpy(name, k, len);
    name[len] = 0;
    int ch = -1;
    if (len == 1)
        ch = (unsigned char)name[0];
    else if (!strcmp(name, "esc"))
        ch = 27;
    else if (!strcmp(name, "space"))
        ch = ' ';
    else if (!strcmp(name, "enter"))
        ch = '\r';
    else if (!strcmp(name, "tab"))
        ch = '\t';
    else if (!strcmp(name, "comma"))
        ch = ',';
    if (ch >= 0) {
        if (keyboard_cb)
            keyboard_cb((unsigned char)ch, 0, 0);
        if (keyboard_up_cb)
            keyboard_up_cb((unsigned char)ch, 0, 0);
        return;
    }
    for (size_t i = 0; i < sizeof specials / sizeof specials[0]; i++)
        if (!strcmp(name, specials[i].name)) {
            if (special_cb)
                special_cb(specials[i].key, 0, 0);
            if (special_up_cb)
                special_up_cb(specials[i].key, 0, 0);
            return;
        }
    fprintf(stderr, "freeglut_shim: unknown key name '%s'\n", name);
    exit(2);
}

/* Fires the timers due by now in due order (ties in creation order); timers a callback sets
 * wait for the next frame. */
static void fire_timers(void)
{
    unsigned long limit = timer_seq;
    for (;;) {
        int best = -1;
        for (int i = 0; i < ntimers; i++)
            if (timers[i].due <= now_ms && timers[i].seq <= limit &&
                (best < 0 || timers[i].due < timers[best].due ||
                 (timers[i].due == timers[best].due && timers[i].seq < timers[best].seq)))
                best = i;
        if (best < 0)
            return;
        struct timer t = timers[best];
        timers[best] = timers[--ntimers];
        t.fn(t.value);
    }
}

void glutMainLoop(void)
{
    const char *s = getenv("SOFTGL_GLUT_FRAMES");
    if (s)
        frames_wanted = atoi(s);
    const char *keys = getenv("SOFTGL_GLUT_KEYS");
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    if (reshape_cb)
        reshape_cb(w, h);
    else
        glViewport(0, 0, w, h);
    /* One frame step k, as softgl-glut's headless backend (src/glut/glut_headless.c): the clock
     * reads floor(k * 1000 / 60) ms, key k is pressed and released, due timers fire, the
     * window is displayed (posted or not, as if exposed), then idle runs. */
    for (long k = 0; k < 100000; k++) {
        now_ms = (double)(k * 1000 / GLUT_SHIM_FPS);
        if (keys && *keys) {
            const char *end = strchr(keys, ',');
            size_t len = end ? (size_t)(end - keys) : strlen(keys);
            press(keys, len);
            keys = end ? end + 1 : NULL;
        }
        fire_timers();
        if (display_cb)
            display_cb();
        if (idle_cb)
            idle_cb();
    }
    fprintf(stderr, "freeglut_shim: the program stopped drawing after %d frames\n", frames_written);
    exit(1);
}
