/* glut_args.c - prints what glutInit left of the command line and the settings it made, then
 * the buffer sizes of a window of each of a few display modes (GLUT_WINDOW_*_SIZE), so the test
 * can check option parsing and mode handling without drawing. */
#include <GL/freeglut.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    printf("argc %d\n", argc);
    for (int i = 1; i < argc; i++)
        printf("arg %s\n", argv[i]);
    printf("init %d %d %d %d mode %d\n", glutGet(GLUT_INIT_WINDOW_X), glutGet(GLUT_INIT_WINDOW_Y),
           glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT),
           glutGet(GLUT_INIT_DISPLAY_MODE));
    unsigned modes[] = {GLUT_RGB | GLUT_SINGLE, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH,
                        GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL,
                        GLUT_RGB | GLUT_ALPHA | GLUT_DEPTH | GLUT_ACCUM};
    for (int i = 0; i < 4; i++) {
        glutInitDisplayMode(modes[i]);
        int id = glutCreateWindow("args");
        GLint bits[6];
        glGetIntegerv(GL_RED_BITS, &bits[0]);
        glGetIntegerv(GL_ALPHA_BITS, &bits[1]);
        glGetIntegerv(GL_DEPTH_BITS, &bits[2]);
        glGetIntegerv(GL_STENCIL_BITS, &bits[3]);
        glGetIntegerv(GL_ACCUM_RED_BITS, &bits[4]);
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        printf("window %d mode %#x: glut r%d a%d d%d s%d acc%d db%d size %dx%d | gl r%d a%d d%d "
               "s%d acc%d viewport %d %d %d %d\n", id, modes[i], glutGet(GLUT_WINDOW_RED_SIZE),
               glutGet(GLUT_WINDOW_ALPHA_SIZE), glutGet(GLUT_WINDOW_DEPTH_SIZE),
               glutGet(GLUT_WINDOW_STENCIL_SIZE), glutGet(GLUT_WINDOW_ACCUM_RED_SIZE),
               glutGet(GLUT_WINDOW_DOUBLEBUFFER), glutGet(GLUT_WINDOW_WIDTH),
               glutGet(GLUT_WINDOW_HEIGHT), bits[0], bits[1], bits[2], bits[3], bits[4], vp[0],
               vp[1], vp[2], vp[3]);
    }
    printf("window %d, unknown query %d\n", glutGetWindow(), glutGet(0x7fff));
    return 0;
}
