/* teapot.c - the classic lit teapot: one white light, a shiny gold material, a perspective
 * camera looking slightly down at a solid teapot. One frame. */
#include <GL/glut.h>

static void display(void)
{
    static const GLfloat pos[] = {2.0f, 3.0f, 4.0f, 0.0f};
    static const GLfloat amb[] = {0.25f, 0.2f, 0.07f, 1}, dif[] = {0.75f, 0.6f, 0.23f, 1};
    static const GLfloat spe[] = {0.63f, 0.56f, 0.37f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0, 1.5, 4, 0, 0, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
    glMaterialf(GL_FRONT, GL_SHININESS, 51.2f);
    glRotatef(-30, 0, 1, 0);
    glutSolidTeapot(1.0);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("teapot");
    glClearColor(0.1f, 0.1f, 0.3f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
