/* reshape.c - a reshape-aware scene in a non-square window: the reshape callback keeps the
 * aspect ratio (gluPerspective with w/h) and the display callback reads the window size with
 * glutGet to put a wire-frame frame of reference in the corner viewport. Wire shapes: sphere,
 * cone, torus, octahedron, all with lighting off. */
#include <GL/glut.h>

static int win_w, win_h;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 2, 7, 0, 0, 0, 0, 1, 0);
    glColor3f(1, 1, 0.3f);
    glPushMatrix();
    glTranslatef(-2.2f, 0, 0);
    glRotatef(-90, 1, 0, 0);
    glutWireCone(0.8, 1.6, 12, 4);
    glPopMatrix();
    glColor3f(0.3f, 1, 1);
    glutWireSphere(0.9, 14, 10);
    glColor3f(1, 0.4f, 1);
    glPushMatrix();
    glTranslatef(2.2f, 0, 0);
    glRotatef(60, 1, 0, 0);
    glutWireTorus(0.25, 0.7, 8, 16);
    glPopMatrix();
    /* corner inset: same scene size in pixels whatever the window size */
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    glViewport(w - 80, h - 80, 80, 80);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5, 1.5, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30, 1, 1, 0);
    glColor3f(1, 1, 1);
    glutWireOctahedron();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h ? h : 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)w / win_h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 180);
    glutCreateWindow("reshape");
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
