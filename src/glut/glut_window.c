/* glut_window.c - GLUT windows: each is an OSMesa context rendering into a client-memory colour
 * buffer that the backend shows (X11) or writes out (headless); creation, the current window,
 * size, position, title, visibility and destruction. */
#include "glut_internal.h"

#include <stdlib.h>
#include <string.h>

sgl_glut_window *sgl_glut_window_get(int id)
{
    if (id < 1 || id > sgl_glut.window_count)
        return NULL;
    return sgl_glut.windows[id - 1];
}

sgl_glut_window *sgl_glut_require_window(const char *what)
{
    sgl_glut_require_init(what);
    if (!sgl_glut.current)
        sgl_glut_fatal("%s called with no current window defined", what);
    return sgl_glut.current;
}

bool sgl_glut_any_window(void)
{
    for (int i = 0; i < sgl_glut.window_count; i++)
        if (sgl_glut.windows[i])
            return true;
    return false;
}

void sgl_glut_make_current(sgl_glut_window *w)
{
    sgl_glut.current = w;
    if (w && !OSMesaMakeCurrent(w->ctx, w->pixels, GL_UNSIGNED_BYTE, w->width, w->height))
        sgl_glut_fatal("cannot make the context of window %d current (%dx%d)", w->id, w->width,
                       w->height);
}

/* A colour buffer of width x height pixels; the size is bounded by softgl's largest buffer. */
static unsigned char *alloc_pixels(int width, int height, int bpp)
{
    if (width > 16384 || height > 16384)
        sgl_glut_fatal("window size %dx%d is larger than 16384x16384", width, height);
    return sgl_glut_xmalloc((size_t)width * (size_t)height * (size_t)bpp);
}

void sgl_glut_window_set_size(sgl_glut_window *w, int width, int height)
{
    if (width < 1)
        width = 1;
    if (height < 1)
        height = 1;
    if (width == w->width && height == w->height)
        return;
    unsigned char *pixels = alloc_pixels(width, height, w->bpp);
    /* keep what overlaps, bottom-left anchored as GL's window coordinates are, so a window that
     * grows shows the old frame until it is redrawn rather than garbage */
    int cw = width < w->width ? width : w->width, ch = height < w->height ? height : w->height;
    for (int y = 0; y < ch; y++)
        memcpy(pixels + (size_t)y * width * w->bpp, w->pixels + (size_t)y * w->width * w->bpp,
               (size_t)cw * w->bpp);
    free(w->pixels);
    w->pixels = pixels;
    w->width = width;
    w->height = height;
    w->need_reshape = true;
    w->need_redisplay = true;
    sgl_glut_window *was = sgl_glut.current;
    sgl_glut_make_current(w); /* rebinds the context to the new buffer and size */
    if (was != w)
        sgl_glut_make_current(was);
    if (sgl_glut.backend->window_resized)
        sgl_glut.backend->window_resized(w);
}

int FGAPIENTRY glutCreateWindow(const char *title)
{
    sgl_glut_require_init("glutCreateWindow");
    unsigned mode = sgl_glut.init_mode;
    if (mode & (GLUT_INDEX | GLUT_LUMINANCE))
        sgl_glut_fatal("glutCreateWindow: colour-index and luminance modes are not supported "
                       "(softgl renders RGBA only)");
    sgl_glut_window **grown = realloc(sgl_glut.windows,
                                      (size_t)(sgl_glut.window_count + 1) * sizeof *grown);
    if (!grown)
        sgl_glut_fatal("out of memory creating a window");
    sgl_glut.windows = grown;

    sgl_glut_window *w = sgl_glut_xmalloc(sizeof *w);
    w->id = sgl_glut.window_count + 1;
    w->title = sgl_glut_strdup(title);
    w->mode = mode;
    if (!sgl_glut_init_size(&w->width, &w->height))
        w->width = w->height = 300; /* GLUT's default size */
    if (!sgl_glut_init_position(&w->x, &w->y))
        w->x = w->y = 0;            /* X11 places an unplaced window at the origin */
    /* No alpha channel unless asked for, as freeglut + Mesa: destination alpha then reads 1. */
    w->format = mode & GLUT_ALPHA ? OSMESA_RGBA : OSMESA_RGB;
    w->bpp = mode & GLUT_ALPHA ? 4 : 3;
    int alpha, depth, stencil, accum;
    sgl_glut_mode_bits(mode, &alpha, &depth, &stencil, &accum);
    w->ctx = OSMesaCreateContextExt(w->format, depth, stencil, accum, NULL);
    if (!w->ctx)
        sgl_glut_fatal("glutCreateWindow: cannot create a GL context (depth %d, stencil %d, "
                       "accum %d bits)", depth, stencil, accum);
    w->pixels = alloc_pixels(w->width, w->height, w->bpp);
    w->shown = !sgl_glut.iconic;
    w->need_reshape = true;
    w->need_redisplay = true;
    sgl_glut.windows[sgl_glut.window_count++] = w;
    sgl_glut_make_current(w);
    sgl_glut.backend->window_open(w);
    return w->id;
}

static void destroy_window(sgl_glut_window *w)
{
    if (w->destroying) /* glutDestroyWindow from its own close callback */
        return;
    w->destroying = true;
    if (w->close && !sgl_glut.exiting) {
        sgl_glut_window *was = sgl_glut.current;
        sgl_glut_make_current(w);
        w->close();
        sgl_glut_make_current(was != w ? was : w);
    }
    sgl_glut.backend->window_close(w);
    if (sgl_glut.current == w) {
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        sgl_glut.current = NULL;
    }
    OSMesaDestroyContext(w->ctx);
    sgl_glut.windows[w->id - 1] = NULL;
    free(w->pixels);
    free(w->title);
    free(w);
}

void sgl_glut_destroy_all_windows(void)
{
    for (int i = 0; i < sgl_glut.window_count; i++)
        if (sgl_glut.windows[i])
            destroy_window(sgl_glut.windows[i]);
}

void FGAPIENTRY glutDestroyWindow(int id)
{
    sgl_glut_require_init("glutDestroyWindow");
    sgl_glut_window *w = sgl_glut_window_get(id);
    if (!w) {
        sgl_glut_warning("glutDestroyWindow: no window %d", id);
        return;
    }
    destroy_window(w);
}

void sgl_glut_window_close_request(sgl_glut_window *w)
{
    /* freeglut's GLUT_ACTION_ON_WINDOW_CLOSE: exit at once, or destroy the window and either
     * leave the main loop or go on (the loop ends anyway once no window is left) */
    if (sgl_glut.action_on_close == GLUT_ACTION_EXIT) {
        if (w->close) {
            sgl_glut_make_current(w);
            w->close();
        }
        exit(0);
    }
    destroy_window(w);
    if (sgl_glut.action_on_close == GLUT_ACTION_GLUTMAINLOOP_RETURNS)
        sgl_glut.leave = true;
}

void FGAPIENTRY glutSetWindow(int id)
{
    sgl_glut_require_init("glutSetWindow");
    sgl_glut_window *w = sgl_glut_window_get(id);
    if (!w) {
        sgl_glut_warning("glutSetWindow: no window %d", id);
        return;
    }
    if (w != sgl_glut.current)
        sgl_glut_make_current(w);
}

int FGAPIENTRY glutGetWindow(void)
{
    sgl_glut_require_init("glutGetWindow");
    return sgl_glut.current ? sgl_glut.current->id : 0;
}

void FGAPIENTRY glutSetWindowTitle(const char *title)
{
    sgl_glut_window *w = sgl_glut_require_window("glutSetWindowTitle");
    free(w->title);
    w->title = sgl_glut_strdup(title);
    sgl_glut.backend->set_title(w);
}

void FGAPIENTRY glutSetIconTitle(const char *title)
{
    sgl_glut_require_window("glutSetIconTitle");
    (void)title; /* no icons in either backend */
}

void FGAPIENTRY glutReshapeWindow(int width, int height)
{
    sgl_glut_window *w = sgl_glut_require_window("glutReshapeWindow");
    if (width < 1 || height < 1) {
        sgl_glut_warning("glutReshapeWindow: size %dx%d is not positive", width, height);
        return;
    }
    w->fullscreen = false;
    sgl_glut.backend->request_size(w, width, height);
}

void FGAPIENTRY glutPositionWindow(int x, int y)
{
    sgl_glut_window *w = sgl_glut_require_window("glutPositionWindow");
    w->fullscreen = false;
    sgl_glut.backend->request_position(w, x, y);
}

void FGAPIENTRY glutShowWindow(void)
{
    sgl_glut_window *w = sgl_glut_require_window("glutShowWindow");
    sgl_glut.backend->request_show(w, true);
}

void FGAPIENTRY glutHideWindow(void)
{
    sgl_glut_window *w = sgl_glut_require_window("glutHideWindow");
    sgl_glut.backend->request_show(w, false);
}

void FGAPIENTRY glutIconifyWindow(void)
{
    sgl_glut_window *w = sgl_glut_require_window("glutIconifyWindow");
    sgl_glut.backend->request_show(w, false);
}

void FGAPIENTRY glutPushWindow(void)
{
    sgl_glut_require_window("glutPushWindow"); /* stacking order: nothing to track */
}

void FGAPIENTRY glutPopWindow(void)
{
    sgl_glut_require_window("glutPopWindow");
}

void FGAPIENTRY glutFullScreen(void)
{
    sgl_glut_window *w = sgl_glut_require_window("glutFullScreen");
    if (!w->fullscreen) {
        w->fullscreen = true;
        sgl_glut.backend->request_fullscreen(w, true);
    }
}

void FGAPIENTRY glutLeaveFullScreen(void)
{
    sgl_glut_window *w = sgl_glut_require_window("glutLeaveFullScreen");
    if (w->fullscreen) {
        w->fullscreen = false;
        sgl_glut.backend->request_fullscreen(w, false);
    }
}

void FGAPIENTRY glutFullScreenToggle(void)
{
    sgl_glut_window *w = sgl_glut_require_window("glutFullScreenToggle");
    w->fullscreen = !w->fullscreen;
    sgl_glut.backend->request_fullscreen(w, w->fullscreen);
}

void FGAPIENTRY glutPostRedisplay(void)
{
    sgl_glut_require_window("glutPostRedisplay")->need_redisplay = true;
}

void FGAPIENTRY glutPostWindowRedisplay(int id)
{
    sgl_glut_require_init("glutPostWindowRedisplay");
    sgl_glut_window *w = sgl_glut_window_get(id);
    if (w)
        w->need_redisplay = true;
    else
        sgl_glut_warning("glutPostWindowRedisplay: no window %d", id);
}

void FGAPIENTRY glutSwapBuffers(void)
{
    sgl_glut_window *w = sgl_glut_require_window("glutSwapBuffers");
    /* GLUT swaps implicitly flush; single-buffered windows have nothing to swap */
    glFinish();
    if (!(w->mode & GLUT_DOUBLE))
        return;
    sgl_glut.backend->present(w);
    w->swapped = true;
}

void FGAPIENTRY glutWarpPointer(int x, int y)
{
    sgl_glut_window *w = sgl_glut_require_window("glutWarpPointer");
    sgl_glut.backend->warp_pointer(w, x, y);
}

void FGAPIENTRY glutSetCursor(int cursor)
{
    sgl_glut_require_window("glutSetCursor")->cursor = cursor; /* the pointer shape is not changed */
}

void *FGAPIENTRY glutGetWindowData(void)
{
    return sgl_glut_require_window("glutGetWindowData")->data;
}

void FGAPIENTRY glutSetWindowData(void *data)
{
    sgl_glut_require_window("glutSetWindowData")->data = data;
}

int *FGAPIENTRY glutGetModeValues(GLenum mode, int *size)
{
    /* multisampling is not offered: no sample counts to list */
    (void)mode;
    if (size)
        *size = 0;
    return NULL;
}
