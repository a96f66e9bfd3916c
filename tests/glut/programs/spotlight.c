/* spotlight.c - a spot light (cutoff 25 degrees, exponent 8, with attenuation) shining down on
 * a finely tessellated floor and a sphere; the floor is a grid of quads so the per-vertex spot
 * falloff shows as a soft disc. 'a' and 'z' tilt the spot. */
#include <GL/glut.h>

static float tilt = -0.3f;

static void floor_grid(void)
{
    const int n = 40;
    glNormal3f(0, 1, 0);
    for (int i = 0; i < n; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= n; j++) {
            float x = -4 + 8.0f * j / n, z0 = -4 + 8.0f * i / n, z1 = -4 + 8.0f * (i + 1) / n;
            glVertex3f(x, 0, z1);
            glVertex3f(x, 0, z0);
        }
        glEnd();
    }
}

static void display(void)
{
    static const GLfloat pos[] = {0, 3, 0, 1}, white[] = {1, 1, 1, 1};
    static const GLfloat floor_col[] = {0.7f, 0.7f, 0.6f, 1}, ball[] = {0.9f, 0.3f, 0.2f, 1};
    GLfloat dir[] = {tilt, -1, 0.2f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0, 4, 7, 0, 0, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_col);
    floor_grid();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ball);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glTranslatef(0.3f, 0.6f, 0.2f);
    glutSolidSphere(0.6, 32, 24);
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    if (key == 'a')
        tilt += 0.15f;
    else if (key == 'z')
        tilt -= 0.15f;
    else
        return;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 1, 30);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    static const GLfloat dim[] = {0.1f, 0.1f, 0.1f, 1};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("spot light");
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
