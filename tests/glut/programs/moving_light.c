/* moving_light.c - the Red Book's movelight: a positional light orbits a lit torus; its
 * position is set under a rotation in the modelview matrix, and a small unlit wire cube marks
 * it. The idle callback turns it 30 degrees per frame. */
#include <GL/glut.h>

static int spin;

static void display(void)
{
    static const GLfloat pos[] = {0, 0, 1.5f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    glPushMatrix();
    glRotated((double)spin, 1, 0, 0);
    glRotated(30, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glTranslated(0, 0, 1.5);
    glDisable(GL_LIGHTING);
    glColor3f(1, 1, 0);
    glutSolidCube(0.15);
    glEnable(GL_LIGHTING);
    glPopMatrix();
    glRotatef(20, 1, 0, 0);
    glutSolidTorus(0.3, 0.9, 16, 32);
    glPopMatrix();
    glutSwapBuffers();
}

static void idle(void)
{
    spin = (spin + 30) % 360;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("moving light");
    glClearColor(0, 0, 0, 1);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
