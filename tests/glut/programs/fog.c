/* fog.c - the Red Book's fog: five lit teapots at increasing distance in a grey fog; 'f'
 * cycles the fog mode through GL_EXP, GL_EXP2 and GL_LINEAR. */
#include <GL/glut.h>

static GLint mode = GL_EXP;

static void display(void)
{
    static const GLfloat red[] = {0.7f, 0.1f, 0.1f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFogi(GL_FOG_MODE, mode);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    for (int i = 0; i < 5; i++) {
        glPushMatrix();
        glTranslatef(-2.0f + 1.1f * i, -0.5f + 0.2f * i, -1.5f - 2.0f * i);
        glRotatef(20.0f * i, 0, 1, 0);
        glutSolidTeapot(0.6);
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    if (key != 'f')
        return;
    mode = mode == GL_EXP ? GL_EXP2 : mode == GL_EXP2 ? GL_LINEAR : GL_EXP;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 0.5, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -1);
}

int main(int argc, char **argv)
{
    static const GLfloat grey[] = {0.5f, 0.5f, 0.5f, 1}, pos[] = {0.5f, 1, 1, 0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("fog");
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, grey);
    glFogf(GL_FOG_DENSITY, 0.15f);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 12.0f);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
