/* shapes_ext.c - freeglut's extra shapes, lit: cylinder, rhombic dodecahedron, teacup,
 * teaspoon and a level-3 Sierpinski sponge, solid in the first frame and wire in the second
 * ('w'). Uses <GL/freeglut.h>, as a program calling freeglut's extensions does. */
#include <GL/freeglut.h>

static int wire;

static void display(void)
{
    static double sponge_at[3] = {0, 0, 0};
    static const GLfloat cols[6][4] = {
        {0.9f, 0.4f, 0.3f, 1}, {0.3f, 0.8f, 0.4f, 1}, {0.9f, 0.9f, 0.9f, 1},
        {0.8f, 0.7f, 0.3f, 1}, {0.4f, 0.5f, 1.0f, 1}, {0.9f, 0.3f, 0.8f, 1},
    };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 6; i++) {
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, cols[i]);
        glPushMatrix();
        glTranslatef(-2.4f + 2.4f * (i % 3), 1.3f - 2.6f * (i / 3), 0);
        glRotatef(30, 1, 0, 0);
        glRotatef(-40 + 15.0f * i, 0, 1, 0);
        switch (i) {
        case 0: wire ? glutWireCylinder(0.6, 1.2, 16, 3) : glutSolidCylinder(0.6, 1.2, 16, 3); break;
        case 1: wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron(); break;
        case 2: wire ? glutWireTeacup(1.6) : glutSolidTeacup(1.6); break;
        case 3: wire ? glutWireTeaspoon(1.6) : glutSolidTeaspoon(1.6); break;
        case 4:
            wire ? glutWireSierpinskiSponge(3, sponge_at, 1.0)
                 : glutSolidSierpinskiSponge(3, sponge_at, 1.0);
            break;
        default: wire ? glutWireTeapot(0.6) : glutSolidTeapot(0.6); break;
        }
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    if (key == 'w') {
        wire = !wire;
        glutPostRedisplay();
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.6, 3.6, -2.7, 2.7, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    static const GLfloat pos[] = {-1, 1, 2, 0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("freeglut shapes");
    glClearColor(0.1f, 0.12f, 0.15f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); /* the cup and spoon show their insides */
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
