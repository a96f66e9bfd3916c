/* phong_sphere.c - per-pixel (Phong) shading, GL_WIN_phong_shading: a coarse 12 x 8 sphere
 * lit per fragment, with highlights that fall inside its facets.
 *
 * Mesa has no GL_PHONG_WIN, so the reference is Phong shading's definition built by refinement
 * (phong_refine.h): the Mesa build draws every coarse triangle split into 16^2 small ones lit
 * per vertex, carrying the interpolated position, normal and colour. A finely tessellated true
 * sphere is no usable reference: the flat facets of a coarse sphere cover other pixels and face
 * other directions than the sphere at the same pixel (measured against a 256 x 128 Gouraud
 * sphere: 79.5% within 2/255 and 29.0 dB for 12 x 8 facets, still 96.8% for 32 x 16).
 *
 * Two lights: a white positional one at the upper left front (local viewer, shininess 40) and a
 * dim blue directional one from the lower right; colour material (ambient and diffuse). Measured:
 * Phong 99.81% within 2/255, 55.2 dB; the coarse mesh with GL_SMOOTH (-DPR_GOURAUD) fails at
 * 65.0%, 25.3 dB, its highlights lost or smeared into the facets' shape. */
#include "harness.h"
#include "scene_util.h"

#include "phong_refine.h"

#include <math.h>

/* Point (slice s, stack t) of a unit lat-long sphere, z towards the viewer at t = stacks / 2. */
static void sphere_point(int s, int t, int slices, int stacks, double out[3])
{
    double phi = SU_PI * t / stacks - SU_PI / 2; /* latitude, -pi/2 .. pi/2 */
    double theta = 2 * SU_PI * s / slices + 0.3; /* rotated so no seam faces the viewer */
    out[0] = cos(phi) * sin(theta);
    out[1] = sin(phi);
    out[2] = cos(phi) * cos(theta);
}

static void coarse_sphere(int slices, int stacks)
{
    const double col[3][4] = {{0.9, 0.3, 0.2, 1}, {0.9, 0.3, 0.2, 1}, {0.9, 0.3, 0.2, 1}};
    for (int t = 0; t < stacks; t++) {
        for (int s = 0; s < slices; s++) {
            double a[3], b[3], c[3], d[3];
            sphere_point(s, t, slices, stacks, a);
            sphere_point(s + 1, t, slices, stacks, b);
            sphere_point(s + 1, t + 1, slices, stacks, c);
            sphere_point(s, t + 1, slices, stacks, d);
            /* Counter-clockwise seen from outside; the pole rows are single triangles. */
            if (t > 0) {
                const double p[3][3] = {{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}};
                pr_triangle(p, p, col);
            }
            if (t < stacks - 1) {
                const double p[3][3] = {{a[0], a[1], a[2]}, {c[0], c[1], c[2]}, {d[0], d[1], d[2]}};
                pr_triangle(p, p, col);
            }
        }
    }
}

static void draw(int w, int h)
{
    static const GLfloat zero[4] = {0, 0, 0, 1};
    static const GLfloat amb[4] = {0.08f, 0.08f, 0.1f, 1};
    static const GLfloat pos0[4] = {-2.5f, 2.0f, 3.0f, 1};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat pos1[4] = {1, -0.8f, 0.6f, 0};
    static const GLfloat blue[4] = {0.15f, 0.25f, 0.6f, 1};
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.8f, 1};
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    su_camera(30, w, h, 5);
    su_light(GL_LIGHT0, pos0, zero, white, white);
    su_light(GL_LIGHT1, pos1, zero, blue, blue);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glShadeModel(PR_SHADE_MODEL);
    glRotated(20, 1, 0, 0);
    coarse_sphere(12, 8);
}

const struct scene_desc scene = {.draw = draw};
