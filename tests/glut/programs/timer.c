/* timer.c - a timer-driven animation: glutTimerFunc re-arms itself every 50 ms and sets the
 * angle from glutGet(GLUT_ELAPSED_TIME) (degrees = ms / 10), so the pictures depend only on the
 * clock; a lit dodecahedron and icosahedron turn, a wire cube around them. */
#include <GL/glut.h>

static double angle;

static void display(void)
{
    static const GLfloat blue[] = {0.3f, 0.5f, 1, 1}, orange[] = {1, 0.6f, 0.2f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glPushMatrix();
    glTranslatef(-1.1f, 0, 0);
    glRotated(angle, 0.3, 1, 0.2);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glScalef(0.55f, 0.55f, 0.55f);
    glutSolidDodecahedron();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.1f, 0, 0);
    glRotated(-angle, 1, 0.2, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, orange);
    glutSolidIcosahedron();
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glColor3f(0.8f, 0.8f, 0.8f);
    glRotated(angle / 2, 0, 1, 0);
    glutWireCube(3.2);
    glEnable(GL_LIGHTING);
    glutSwapBuffers();
}

static void tick(int value)
{
    angle = glutGet(GLUT_ELAPSED_TIME) / 10.0;
    glutPostRedisplay();
    glutTimerFunc(50, tick, value + 1);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    static const GLfloat pos[] = {-1, 2, 3, 0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("timer");
    glClearColor(0.05f, 0.05f, 0.05f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutTimerFunc(50, tick, 0);
    glutMainLoop();
    return 0;
}
