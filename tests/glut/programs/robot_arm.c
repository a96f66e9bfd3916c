/* robot_arm.c - the Red Book's robot arm: a shoulder and an elbow joint, each a scaled cube
 * drawn inside glPushMatrix/glPopMatrix; 's'/'S' turn the shoulder, 'e'/'E' the elbow, the
 * left/right arrows turn the whole arm. Lit solid cubes with a wire outline, and a sphere for
 * the hand. */
#include <GL/glut.h>

static int shoulder = 20, elbow = 30, base;

static void segment(const GLfloat *color)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
    glPushMatrix();
    glScalef(2.0f, 0.4f, 1.0f);
    glutSolidCube(1.0);
    glPopMatrix();
}

static void display(void)
{
    static const GLfloat red[] = {0.9f, 0.2f, 0.2f, 1}, green[] = {0.2f, 0.8f, 0.3f, 1};
    static const GLfloat yellow[] = {0.9f, 0.9f, 0.2f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef((GLfloat)base, 0, 1, 0);
    glTranslatef(-1.5f, 0, 0);
    glRotatef((GLfloat)shoulder, 0, 0, 1);
    glTranslatef(1.0f, 0, 0);
    segment(red);
    glTranslatef(1.0f, 0, 0);
    glRotatef((GLfloat)elbow, 0, 0, 1);
    glTranslatef(1.0f, 0, 0);
    segment(green);
    glTranslatef(1.1f, 0, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, yellow);
    glutSolidSphere(0.3, 16, 12);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(65, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    switch (key) {
    case 's': shoulder = (shoulder + 5) % 360; break;
    case 'S': shoulder = (shoulder - 5) % 360; break;
    case 'e': elbow = (elbow + 5) % 360; break;
    case 'E': elbow = (elbow - 5) % 360; break;
    default: return;
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x, (void)y;
    if (key == GLUT_KEY_LEFT)
        base = (base + 15) % 360;
    else if (key == GLUT_KEY_RIGHT)
        base = (base - 15) % 360;
    else
        return;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    static const GLfloat pos[] = {1, 2, 3, 0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("robot arm");
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE); /* the segments are scaled */
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMainLoop();
    return 0;
}
