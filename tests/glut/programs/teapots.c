/* teapots.c - a grid of 4 x 3 teapots in different materials, drawn from one display list
 * (glNewList around glutSolidTeapot: its client arrays are dereferenced into the list), lit by
 * one light with the light model's ambient; orthographic and aspect-aware. */
#include <GL/glut.h>

static GLuint teapot_list;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 12; i++) {
        float r = (i % 4) / 3.0f, g = (i / 4) / 2.0f, b = 1 - r * 0.7f;
        GLfloat amb[] = {0.1f * r, 0.1f * g, 0.1f * b, 1};
        GLfloat dif[] = {0.2f + 0.7f * r, 0.2f + 0.6f * g, 0.3f + 0.5f * b, 1};
        GLfloat spe[] = {0.3f + 0.2f * g, 0.3f + 0.2f * g, 0.3f + 0.2f * g, 1};
        glPushMatrix();
        glTranslatef(-4.05f + 2.7f * (i % 4), 2.5f - 2.6f * (i / 4), 0);
        glRotatef(15, 1, 0, 0);
        glRotatef(-20.0f + 8 * i, 0, 1, 0);
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
        glMaterialf(GL_FRONT, GL_SHININESS, 10.0f + 10.0f * i);
        glCallList(teapot_list);
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    double aspect = (double)w / (h ? h : 1);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.2 * aspect, 4.2 * aspect, -4.2, 4.2, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    static const GLfloat pos[] = {1, 3, 3, 0}, model_amb[] = {0.3f, 0.3f, 0.3f, 1};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("teapots");
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_amb);
    teapot_list = glGenLists(1);
    glNewList(teapot_list, GL_COMPILE);
    glutSolidTeapot(0.9);
    glEndList();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
