/* glut_layers.c - the colour-map, overlay, layer and game-mode calls on an RGBA window: prints
 * each answer on standard output, unbuffered so that GLUT's warnings on standard error fall
 * between the lines of the call that printed them (layers_test.sh merges the two streams).
 * Built against softgl-glut (headless) and against freeglut + Mesa (under Xvfb), which must print
 * the same lines and warn at the same places.
 *
 * GLUT_LAYERS_CALL=name makes the program call that one function before glutInit (or, with
 * GLUT_LAYERS_NOWINDOW set, after glutInit without a window) and print "returned": which calls
 * stop an uninitialised program. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void display(void) {}

static void call_one(const char *name)
{
    if (!strcmp(name, "glutSetColor")) glutSetColor(1, 1.0f, 0.5f, 0.25f);
    else if (!strcmp(name, "glutGetColor")) (void)glutGetColor(1, GLUT_RED);
    else if (!strcmp(name, "glutCopyColormap")) glutCopyColormap(1);
    else if (!strcmp(name, "glutEstablishOverlay")) glutEstablishOverlay();
    else if (!strcmp(name, "glutRemoveOverlay")) glutRemoveOverlay();
    else if (!strcmp(name, "glutUseLayer")) glutUseLayer(GLUT_NORMAL);
    else if (!strcmp(name, "glutPostOverlayRedisplay")) glutPostOverlayRedisplay();
    else if (!strcmp(name, "glutPostWindowOverlayRedisplay")) glutPostWindowOverlayRedisplay(1);
    else if (!strcmp(name, "glutShowOverlay")) glutShowOverlay();
    else if (!strcmp(name, "glutHideOverlay")) glutHideOverlay();
    else if (!strcmp(name, "glutOverlayDisplayFunc")) glutOverlayDisplayFunc(display);
    else if (!strcmp(name, "glutLayerGet")) (void)glutLayerGet(GLUT_OVERLAY_POSSIBLE);
    else if (!strcmp(name, "glutGameModeString")) glutGameModeString("640x480");
    else if (!strcmp(name, "glutEnterGameMode")) (void)glutEnterGameMode();
    else if (!strcmp(name, "glutLeaveGameMode")) glutLeaveGameMode();
    else if (!strcmp(name, "glutGameModeGet")) (void)glutGameModeGet(GLUT_GAME_MODE_POSSIBLE);
    else { fprintf(stderr, "glut_layers: unknown call %s\n", name); exit(2); }
    printf("returned\n");
}

static void game_mode(const char *request)
{
    glutGameModeString(request);
    printf("game mode \"%s\": %d x %d, depth %d, rate %d, possible %d\n", request,
           glutGameModeGet(GLUT_GAME_MODE_WIDTH), glutGameModeGet(GLUT_GAME_MODE_HEIGHT),
           glutGameModeGet(GLUT_GAME_MODE_PIXEL_DEPTH), glutGameModeGet(GLUT_GAME_MODE_REFRESH_RATE),
           glutGameModeGet(GLUT_GAME_MODE_POSSIBLE));
}

int main(int argc, char **argv)
{
    setvbuf(stdout, NULL, _IONBF, 0);
    const char *one = getenv("GLUT_LAYERS_CALL");
    if (one && !getenv("GLUT_LAYERS_NOWINDOW")) {
        call_one(one);
        return 0;
    }
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    if (one) {
        call_one(one);
        return 0;
    }
    printf("before a window: game mode possible %d, width %d\n",
           glutGameModeGet(GLUT_GAME_MODE_POSSIBLE), glutGameModeGet(GLUT_GAME_MODE_WIDTH));
    glutInitWindowSize(100, 80);
    int win = glutCreateWindow("layers");
    glutDisplayFunc(display);

    printf("layer get: overlay possible %d, layer in use %d, has overlay %d\n",
           glutLayerGet(GLUT_OVERLAY_POSSIBLE), glutLayerGet(GLUT_LAYER_IN_USE),
           glutLayerGet(GLUT_HAS_OVERLAY));
    printf("layer get: transparent index %d, overlay damaged %d\n",
           glutLayerGet(GLUT_TRANSPARENT_INDEX), glutLayerGet(GLUT_OVERLAY_DAMAGED));
    printf("layer get 12345:\n");
    printf("= %d\n", glutLayerGet(12345));

    printf("get color 1 red %g, 0 green %g, 255 blue %g\n", (double)glutGetColor(1, GLUT_RED),
           (double)glutGetColor(0, GLUT_GREEN), (double)glutGetColor(255, GLUT_BLUE));
    glutSetColor(1, 1.0f, 0.5f, 0.25f);
    printf("after set color: 1 red %g\n", (double)glutGetColor(1, GLUT_RED));
    printf("copy colormap:\n");
    glutCopyColormap(win);

    glutEstablishOverlay();
    glutUseLayer(GLUT_OVERLAY);
    glutOverlayDisplayFunc(display);
    glutPostOverlayRedisplay();
    glutPostWindowOverlayRedisplay(win);
    glutShowOverlay();
    glutHideOverlay();
    glutUseLayer(GLUT_NORMAL);
    printf("after overlay calls: has overlay %d, layer in use %d, window %d\n",
           glutLayerGet(GLUT_HAS_OVERLAY), glutLayerGet(GLUT_LAYER_IN_USE), glutGetWindow());
    glutRemoveOverlay();

    printf("game mode: active %d, display changed %d, width %d, height %d, depth %d, rate %d\n",
           glutGameModeGet(GLUT_GAME_MODE_ACTIVE), glutGameModeGet(GLUT_GAME_MODE_DISPLAY_CHANGED),
           glutGameModeGet(GLUT_GAME_MODE_WIDTH), glutGameModeGet(GLUT_GAME_MODE_HEIGHT),
           glutGameModeGet(GLUT_GAME_MODE_PIXEL_DEPTH),
           glutGameModeGet(GLUT_GAME_MODE_REFRESH_RATE));
    printf("game mode get 999:\n");
    printf("= %d\n", glutGameModeGet(999));
    game_mode("640x480");
    game_mode("800x600:32@85");
    game_mode(":16");
    game_mode("@75");
    game_mode("-5x-5");
    game_mode(" 640x 480: 16");
    game_mode("640x480junk");
    game_mode("640x480@60:24");
    printf("unreadable strings:\n");
    game_mode("garbage");
    game_mode("640");
    game_mode("x480");
    game_mode("");
    game_mode("1024x768:24@60");
    printf("enter game mode:\n");
    int entered = glutEnterGameMode();
    printf("= %d, active %d, display changed %d, window %d, %d x %d\n", entered,
           glutGameModeGet(GLUT_GAME_MODE_ACTIVE), glutGameModeGet(GLUT_GAME_MODE_DISPLAY_CHANGED),
           glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    glutLeaveGameMode();
    printf("after leave: active %d, window %d\n", glutGameModeGet(GLUT_GAME_MODE_ACTIVE),
           glutGetWindow());
    return 0;
}
