/* glut_modes.c - prints the display mode glutInitDisplayString makes of a list of strings and the
 * init-time glutGet answers, for an exact comparison of softgl-glut with freeglut. */
#include <GL/freeglut.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    static const char *const strings[] = {
        "rgba double depth>=16", "rgb single", "rgba stencil~8 depth acca samples=4", "acc",
        "alpha", "stencil", "samples", "double single", "index", "luminance", "stereo",
        "conformant", "num", "buffer", "rgb alpha", "red", "depth=24", "index rgb",
        "xtruecolor", "slow", "aux", "bogus depth", "",
    };
    glutInit(&argc, argv);
    printf("default mode %d, window %d %d %d %d, state %d\n", glutGet(GLUT_INIT_DISPLAY_MODE),
           glutGet(GLUT_INIT_WINDOW_X), glutGet(GLUT_INIT_WINDOW_Y),
           glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT),
           glutGet(GLUT_INIT_STATE));
    for (unsigned i = 0; i < sizeof strings / sizeof strings[0]; i++) {
        glutInitDisplayString(strings[i]);
        printf("'%s' -> %d\n", strings[i], glutGet(GLUT_INIT_DISPLAY_MODE));
    }
    glutInitWindowSize(-5, 10); /* ignored: not positive */
    glutInitWindowPosition(-3, 7);
    printf("after bad size: %d %d %d %d, version %d\n", glutGet(GLUT_INIT_WINDOW_WIDTH),
           glutGet(GLUT_INIT_WINDOW_HEIGHT), glutGet(GLUT_INIT_WINDOW_X),
           glutGet(GLUT_INIT_WINDOW_Y), glutGet(GLUT_VERSION));
    return 0;
}
