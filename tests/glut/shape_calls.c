/* shape_calls.c - draws one GLUT shape, named on the command line, with two parameter sets
 * ("a" and "b"), so gl_call_log.so can record its GL calls. Built against freeglut (with
 * -DWITH_FREEGLUT: a window and context first, under Xvfb) and against softgl's glut_shapes.c
 * compiled with the system GL headers (no context needed: the calls are only logged). */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef WITH_FREEGLUT
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks);
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks);
void glutWireRhombicDodecahedron(void);
void glutSolidRhombicDodecahedron(void);
void glutWireTeacup(double size);
void glutSolidTeacup(double size);
void glutWireTeaspoon(double size);
void glutSolidTeaspoon(double size);
void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale);
void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale);
#endif

static const char *shape;
static int b; /* second parameter set */

static int draw(void)
{
    const char *s = shape;
    if (!strcmp(s, "sphere")) { glutSolidSphere(b ? 2.5 : 1, b ? 7 : 5, b ? 4 : 3); glutWireSphere(b ? 2.5 : 1, b ? 7 : 5, b ? 4 : 3); }
    else if (!strcmp(s, "cube")) { glutSolidCube(b ? 3 : 1); glutWireCube(b ? 3 : 1); }
    else if (!strcmp(s, "cone")) { glutSolidCone(b ? 1.5 : 1, b ? 0.7 : 2, b ? 6 : 5, b ? 2 : 3); glutWireCone(b ? 1.5 : 1, b ? 0.7 : 2, b ? 6 : 5, b ? 2 : 3); }
    else if (!strcmp(s, "cylinder")) { glutSolidCylinder(b ? 1.5 : 1, b ? 0.7 : 2, b ? 6 : 5, b ? 2 : 3); glutWireCylinder(b ? 1.5 : 1, b ? 0.7 : 2, b ? 6 : 5, b ? 2 : 3); }
    else if (!strcmp(s, "torus")) { glutSolidTorus(b ? 0.5 : 0.3, b ? 2 : 1, b ? 6 : 4, b ? 3 : 5); glutWireTorus(b ? 0.5 : 0.3, b ? 2 : 1, b ? 6 : 4, b ? 3 : 5); }
    else if (!strcmp(s, "teapot")) { glutSolidTeapot(b ? 2.5 : 1); glutWireTeapot(b ? 2.5 : 1); }
    else if (!strcmp(s, "teacup")) { glutSolidTeacup(b ? 2.5 : 1); glutWireTeacup(b ? 2.5 : 1); }
    else if (!strcmp(s, "teaspoon")) { glutSolidTeaspoon(b ? 2.5 : 1); glutWireTeaspoon(b ? 2.5 : 1); }
    else if (!strcmp(s, "sponge")) {
        double off[3] = {0.1, 0.2, 0.3};
        for (int level = -1; level <= 3; level++) {
            glutSolidSierpinskiSponge(level, off, b ? 1.5 : 1);
            glutWireSierpinskiSponge(level, off, b ? 1.5 : 1);
        }
    }
    else if (!strcmp(s, "tetrahedron")) { glutSolidTetrahedron(); glutWireTetrahedron(); }
    else if (!strcmp(s, "octahedron")) { glutSolidOctahedron(); glutWireOctahedron(); }
    else if (!strcmp(s, "dodecahedron")) { glutSolidDodecahedron(); glutWireDodecahedron(); }
    else if (!strcmp(s, "icosahedron")) { glutSolidIcosahedron(); glutWireIcosahedron(); }
    else if (!strcmp(s, "rhombicdodecahedron")) { glutSolidRhombicDodecahedron(); glutWireRhombicDodecahedron(); }
    else if (!strcmp(s, "edges")) {
        /* Degenerate and extreme parameters: which draw nothing (stacks < 2 for a sphere,
         * fewer than 2 sides or rings for a torus, zero or negative counts), which draw with one
         * slice, negative sizes, and a sphere of more than 65536 vertices, whose GLushort
         * indices wrap in freeglut (with a warning) and so here. Not compared: a sphere with
         * negative slices, on which freeglut exits with "Failed to allocate memory" (softgl
         * draws nothing), and absurd counts (2e9 slices), on which freeglut runs for minutes
         * (softgl draws nothing above 16M vertices). */
        glutSolidSphere(1, 1, 2); glutSolidSphere(1, 2, 1); glutWireSphere(1, 2, 1); glutWireSphere(1, 1, 3);
        glutSolidSphere(1, 0, 0); glutSolidSphere(-1, 4, 3);
        glutSolidCone(1, 1, 1, 2); glutSolidCone(1, 1, 3, 0); glutWireCone(1, 1, 1, 1); glutSolidCone(1, -1, 4, 2);
        glutSolidCylinder(1, 1, 1, 2); glutWireCylinder(1, 1, 3, 0); glutWireCylinder(1, 1, 1, 2);
        glutSolidTorus(0.2, 1, 1, 3); glutSolidTorus(0.2, 1, 2, 2); glutWireTorus(0.2, 1, 3, 1);
        glutSolidTorus(1, 0.5, 4, 4);
        glutSolidCube(-1); glutSolidTeapot(0);
        glutSolidSphere(1, 300, 300);
    }
    else return 0;
    return 1;
}

#ifdef WITH_FREEGLUT
static void display(void)
{
    int ok = draw();
    glFinish();
    exit(ok ? 0 : 2);
}
#endif

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s SHAPE a|b\n", argv[0]);
        return 2;
    }
    shape = argv[1];
    b = argv[2][0] == 'b';
#ifdef WITH_FREEGLUT
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(32, 32);
    glutCreateWindow("shape calls");
    glutDisplayFunc(display);
    glutMainLoop();
    return 1;
#else
    return draw() ? 0 : 2;
#endif
}
