/* materials.c - the Red Book's material grid: 3 rows x 4 columns of spheres; rows vary the
 * ambient term, columns add diffuse, specular with low and high shininess, and emission. */
#include <GL/glut.h>

static void sphere_at(float x, float y, const GLfloat *amb, const GLfloat *spec, float shin,
                      const GLfloat *emis)
{
    static const GLfloat dif[] = {0.1f, 0.5f, 0.8f, 1};
    glPushMatrix();
    glTranslatef(x, y, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, shin);
    glMaterialfv(GL_FRONT, GL_EMISSION, emis);
    glutSolidSphere(0.9, 20, 16);
    glPopMatrix();
}

static void display(void)
{
    static const GLfloat none[] = {0, 0, 0, 1}, amb[] = {0.7f, 0.7f, 0.7f, 1};
    static const GLfloat amb_col[] = {0.8f, 0.8f, 0.2f, 1}, spec[] = {1, 1, 1, 1};
    static const GLfloat emis[] = {0.3f, 0.2f, 0.2f, 0};
    const GLfloat *rows[3] = {none, amb, amb_col};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int r = 0; r < 3; r++) {
        float y = 2.5f - 2.5f * r;
        sphere_at(-3.75f, y, rows[r], none, 0, none);
        sphere_at(-1.25f, y, rows[r], spec, 5, none);
        sphere_at(1.25f, y, rows[r], spec, 100, none);
        sphere_at(3.75f, y, rows[r], none, 0, emis);
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* keep the grid's aspect whatever the window's: 7.5 units high, as wide as the window */
    double aspect = (double)w / (h ? h : 1);
    glOrtho(-3.75 * aspect, 3.75 * aspect, -3.75, 3.75, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    static const GLfloat amb[] = {0, 0, 0, 1}, dif[] = {1, 1, 1, 1}, pos[] = {0, 3, 2, 0};
    static const GLfloat model_amb[] = {0.4f, 0.4f, 0.4f, 1};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("materials");
    glClearColor(0, 0.1f, 0.1f, 1);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_amb);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
