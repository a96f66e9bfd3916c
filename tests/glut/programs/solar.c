/* solar.c - the Red Book's planet: a sun, a planet on its orbit and a moon around the planet,
 * placed with glPushMatrix/glRotate/glTranslate; 'd' advances a day, 'y' a year step, 'q'
 * quits. Lit, with the sun emissive and the light at its centre. */
#include <GL/glut.h>
#include <stdlib.h>

static int year, day;

static void display(void)
{
    static const GLfloat origin[] = {0, 0, 0, 1}, black[] = {0, 0, 0, 1};
    static const GLfloat sun[] = {1.0f, 0.8f, 0.2f, 1}, planet[] = {0.2f, 0.4f, 1.0f, 1};
    static const GLfloat moon[] = {0.7f, 0.7f, 0.7f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glLightfv(GL_LIGHT0, GL_POSITION, origin);
    glMaterialfv(GL_FRONT, GL_EMISSION, sun);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
    glutSolidSphere(1.0, 24, 16);
    glMaterialfv(GL_FRONT, GL_EMISSION, black);
    glRotatef((GLfloat)year, 0, 1, 0);
    glTranslatef(2.6f, 0, 0);
    glPushMatrix();
    glRotatef((GLfloat)day, 0, 1, 0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, planet);
    glutSolidSphere(0.35, 16, 12);
    glPopMatrix();
    glRotatef((GLfloat)day * 2, 0, 1, 0);
    glTranslatef(0.7f, 0, 0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, moon);
    glutSolidSphere(0.12, 12, 8);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55, (double)w / h, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 3, 6, 0, 0, 0, 0, 1, 0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    switch (key) {
    case 'd': day = (day + 10) % 360; break;
    case 'y': year = (year + 25) % 360; break;
    case 'q': exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("solar");
    glClearColor(0, 0, 0.05f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
