/* example.h - what the example programs share: parse [OUTPUT.png] [WIDTHxHEIGHT], make an OSMesa
 * context on a client buffer, draw, write the buffer as a PNG (example.c). */
#ifndef EXAMPLE_H
#define EXAMPLE_H

#include <GL/gl.h>

typedef struct example {
    const char *default_output; /* PNG written when no OUTPUT is given */
    int width, height;          /* default size in pixels */
    int min_width;              /* smallest width accepted (side-by-side examples need 2) */
    int stencil_bits;           /* 0 or 8 */
    /* Draws the frame into the current context; returns 0, or 1 after printing why not. */
    int (*draw)(int width, int height);
    const char *what;           /* printed after "wrote FILE (WxH)" */
} example;

/* Geometry and materials the scenes share: a sphere of radius r as latitude strips, a torus
 * around the z axis (tube radius r, ring radius R), both with per-vertex normals and drawn as
 * strip = GL_QUAD_STRIP or GL_TRIANGLE_STRIP (same vertices; the two split each quad along a
 * different diagonal, which shows on coarse meshes), and a front-and-back material of diffuse
 * colour (r, g, b), ambient 0.3 of it, grey specular. */
void ex_sphere(float r, int slices, int stacks, GLenum strip);
void ex_torus(float r, float R, int sides, int rings, GLenum strip);
/* Multiply the current matrix by a perspective projection, fovy in degrees (as gluPerspective). */
void ex_perspective(double fovy, double aspect, double znear, double zfar);
void ex_material(float r, float g, float b, float spec, float shininess);

/* The whole main(): returns the exit status (0, 1 on failure, 2 for bad usage). */
int example_run(const example *ex, int argc, char **argv);

#endif
