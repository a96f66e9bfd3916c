/* shapes.c - every GLUT shape in one lit picture: the solid sphere, cube, cone, torus, teapot,
 * tetrahedron, octahedron, dodecahedron and icosahedron in a 3 x 3 grid (left), with the wire
 * versions on the right-hand side after 'w'. Checks glut_shapes.c against freeglut's geometry
 * through the images. */
#include <GL/glut.h>

static int wire;

static void shape(int i)
{
    switch (i) {
    case 0: wire ? glutWireSphere(0.8, 16, 12) : glutSolidSphere(0.8, 16, 12); break;
    case 1: wire ? glutWireCube(1.1) : glutSolidCube(1.1); break;
    case 2: wire ? glutWireCone(0.7, 1.4, 14, 5) : glutSolidCone(0.7, 1.4, 14, 5); break;
    case 3: wire ? glutWireTorus(0.2, 0.6, 10, 20) : glutSolidTorus(0.2, 0.6, 10, 20); break;
    case 4: wire ? glutWireTeapot(0.6) : glutSolidTeapot(0.6); break;
    case 5: wire ? glutWireTetrahedron() : glutSolidTetrahedron(); break;
    case 6: wire ? glutWireOctahedron() : glutSolidOctahedron(); break;
    case 7:
        glScalef(0.5f, 0.5f, 0.5f);
        wire ? glutWireDodecahedron() : glutSolidDodecahedron();
        break;
    default: wire ? glutWireIcosahedron() : glutSolidIcosahedron(); break;
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 9; i++) {
        GLfloat col[] = {0.3f + 0.08f * i, 0.9f - 0.07f * i, 0.4f + 0.05f * (i % 3), 1};
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, col);
        glPushMatrix();
        glTranslatef(-2.4f + 2.4f * (i % 3), 2.4f - 2.4f * (i / 3), 0);
        glRotatef(25, 1, 0, 0);
        glRotatef(-35 + 10.0f * i, 0, 1, 0);
        shape(i);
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
    glOrtho(-3.6, 3.6, -3.6 * h / w, 3.6 * h / w, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    static const GLfloat pos[] = {-1, 1, 2, 0}, spec[] = {0.6f, 0.6f, 0.6f, 1};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("shapes");
    glClearColor(0.15f, 0.15f, 0.2f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
