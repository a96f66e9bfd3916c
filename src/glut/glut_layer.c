/* glut_layer.c - colour maps, overlays and game mode: the GLUT calls an RGBA-only library answers
 * "not possible" to, with the answers and warnings freeglut 3.4 + Mesa gives on an RGBA window
 * under Xvfb (measured: tests/glut_backend/glut_layers.expected), so such programs link and run.
 *
 * softgl-glut's windows are always RGBA (glutCreateWindow refuses GLUT_INDEX), there is no
 * overlay plane, and the display mode is never changed: freeglut cannot change Xvfb's mode either,
 * so its glutEnterGameMode fails there and returns 0, as this one does in both backends. */
#include "glut_internal.h"

#include <errno.h>
#include <limits.h>
#include <stdlib.h>

/* the glutGameModeString request; -1 where the string said nothing (freeglut's answers) */
static int gm_width = -1, gm_height = -1, gm_depth = -1, gm_rate = -1;

void FGAPIENTRY glutSetColor(int color, GLfloat red, GLfloat green, GLfloat blue)
{
    (void)color, (void)red, (void)green, (void)blue;
    sgl_glut_require_init("glutSetColor");
    /* An RGBA window has no colour map: freeglut ignores the call silently (it crashes without
     * a window; here that is the usual "no current window" stop). */
    sgl_glut_require_window("glutSetColor");
}

GLfloat FGAPIENTRY glutGetColor(int color, int component)
{
    (void)color, (void)component;
    sgl_glut_require_init("glutGetColor");
    sgl_glut_require_window("glutGetColor");
    return -1.0f; /* GLUT's "no such entry", freeglut's answer on an RGBA window */
}

void FGAPIENTRY glutCopyColormap(int window)
{
    (void)window;
    sgl_glut_require_init("glutCopyColormap");
    /* freeglut warns that it cannot copy (with or without a window) and goes on */
    sgl_glut_warning("glutCopyColormap: softgl-glut windows are RGBA and have no colour map "
                     "to copy");
}

/* Overlays: freeglut accepts each call, before glutInit too, and does nothing. */
void FGAPIENTRY glutEstablishOverlay(void) {}
void FGAPIENTRY glutRemoveOverlay(void) {}
void FGAPIENTRY glutUseLayer(GLenum layer) { (void)layer; }
void FGAPIENTRY glutPostOverlayRedisplay(void) {}
void FGAPIENTRY glutPostWindowOverlayRedisplay(int window) { (void)window; }
void FGAPIENTRY glutShowOverlay(void) {}
void FGAPIENTRY glutHideOverlay(void) {}

void FGAPIENTRY glutOverlayDisplayFunc(void (*callback)(void))
{
    (void)callback; /* never called: there is no overlay to display */
    sgl_glut_require_init("glutOverlayDisplayFunc");
}

int FGAPIENTRY glutLayerGet(GLenum what)
{
    sgl_glut_require_init("glutLayerGet");
    switch (what) {
    case GLUT_OVERLAY_POSSIBLE:
    case GLUT_HAS_OVERLAY:
    case GLUT_TRANSPARENT_INDEX: return 0;       /* freeglut's answers, TRANSPARENT_INDEX too */
    case GLUT_LAYER_IN_USE: return GLUT_NORMAL;  /* the only layer */
    case GLUT_NORMAL_DAMAGED: return sgl_glut.current ? sgl_glut.current->need_redisplay : 0;
    case GLUT_OVERLAY_DAMAGED: return -1;        /* no overlay, so no answer */
    default:
        sgl_glut_warning("glutLayerGet: unknown query 0x%x", (unsigned)what);
        return -1;
    }
}

/* A decimal number at *s (leading blanks and a sign allowed, as freeglut reads " 640x 480"),
 * clamped to int; advances *s, false when there is none. */
static bool parse_int(const char **s, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(*s, &end, 10);
    if (end == *s)
        return false;
    if (v > INT_MAX || (errno == ERANGE && v > 0))
        v = INT_MAX;
    if (v < INT_MIN || (errno == ERANGE && v < 0))
        v = INT_MIN;
    *out = (int)v;
    *s = end;
    return true;
}

/* "[WxH][:depth][@rate]", each part optional but not all, anything after them ignored (freeglut
 * reads "640x480junk" as 640x480, and "640x480@60:24" as 640x480@60). Every call starts from
 * "nothing said" and keeps what it read before a malformed part, as freeglut does ("640" gives
 * width 640 and a warning). */
void FGAPIENTRY glutGameModeString(const char *string)
{
    sgl_glut_require_init("glutGameModeString");
    gm_width = gm_height = gm_depth = gm_rate = -1;
    const char *s = string ? string : "";
    bool ok = true;
    if (*s != ':' && *s != '@')
        ok = parse_int(&s, &gm_width) && *s++ == 'x' && parse_int(&s, &gm_height);
    if (ok && *s == ':') {
        s++;
        ok = parse_int(&s, &gm_depth);
    }
    if (ok && *s == '@') {
        s++;
        ok = parse_int(&s, &gm_rate);
    }
    ok = ok && (gm_width != -1 || gm_depth != -1 || gm_rate != -1);
    if (!ok)
        sgl_glut_warning("glutGameModeString: cannot read game mode \"%s\" (expected "
                         "WIDTHxHEIGHT[:DEPTH][@RATE])", string ? string : "(null)");
}

int FGAPIENTRY glutEnterGameMode(void)
{
    sgl_glut_require_init("glutEnterGameMode");
    /* freeglut under Xvfb warns that the screen settings could not be changed and returns 0
     * without making a window; softgl-glut never changes them, in either backend. */
    sgl_glut_warning("glutEnterGameMode: softgl-glut cannot change the display mode; no game "
                     "mode window");
    return 0;
}

void FGAPIENTRY glutLeaveGameMode(void)
{
    sgl_glut_require_init("glutLeaveGameMode"); /* never entered: nothing to leave */
}

int FGAPIENTRY glutGameModeGet(GLenum what)
{
    sgl_glut_require_init("glutGameModeGet");
    switch (what) {
    case GLUT_GAME_MODE_ACTIVE:
    case GLUT_GAME_MODE_POSSIBLE:
    case GLUT_GAME_MODE_DISPLAY_CHANGED: return 0;
    case GLUT_GAME_MODE_WIDTH: return gm_width;
    case GLUT_GAME_MODE_HEIGHT: return gm_height;
    case GLUT_GAME_MODE_PIXEL_DEPTH: return gm_depth;
    case GLUT_GAME_MODE_REFRESH_RATE: return gm_rate;
    default:
        sgl_glut_warning("glutGameModeGet: unknown query 0x%x", (unsigned)what);
        return -1;
    }
}
