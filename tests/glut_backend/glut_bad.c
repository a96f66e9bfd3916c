/* glut_bad.c - GLUT misuse the library must answer with a clear message and exit status 1 rather
 * than a crash or a hang. argv[1] (after GLUT's options) picks the case:
 *   noloop    glutMainLoop with no window
 *   noswap    a double-buffered display callback that never calls glutSwapBuffers
 *   nowindow  glutPostRedisplay with no current window
 *   noinit    glutCreateWindow before glutInit
 *   window    only opens a window and runs (for the no-display case: the backend is chosen at
 *             glutInit, which fails first) */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[argc - 1] : "";
    if (strcmp(what, "noinit") == 0) {
        glutCreateWindow("bad");
        return 0;
    }
    glutInit(&argc, argv);
    if (strcmp(what, "nowindow") == 0) {
        glutPostRedisplay();
        return 0;
    }
    if (strcmp(what, "noloop") != 0) {
        glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
        glutCreateWindow("bad");
        glutDisplayFunc(display);
    }
    glutMainLoop();
    return 0;
}
