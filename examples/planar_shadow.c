/* planar_shadow.c - softgl example: projected planar shadows through the stencil buffer. A lit
 * sphere and torus stand on a checkered floor; their shadows are the same geometry flattened
 * onto the floor by the shadow matrix of the point light and blended in translucent black. The
 * floor writes stencil 1 and each shadow fragment needs stencil 1 and increments it, so
 * overlapping shadow triangles darken a floor pixel only once and no shadow falls off the floor.
 * Only OpenGL 1.x and OSMesa, so the same source builds against Mesa's OSMesa too:
 *     cc planar_shadow.c $(pkg-config --cflags --libs softgl) -lpng -lm -o planar_shadow
 * Usage: planar_shadow [OUTPUT.png] [WIDTHxHEIGHT]   (default planar_shadow.png, 800x600) */
#include "example.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Projection from the point light l (w = 1) onto the plane p (p . x = 0), column-major:
 * M = (p . l) I - l p^T (every point goes to where the ray from the light through it meets the
 * plane). */
static void shadow_matrix(const GLfloat p[4], const GLfloat l[4], GLfloat m[16])
{
    GLfloat d = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            m[c * 4 + r] = (r == c ? d : 0.0f) - l[r] * p[c];
}

static void objects(int lit)
{
    glPushMatrix();
    glTranslatef(-0.9f, 1.0f, 0.2f);
    if (lit)
        ex_material(0.8f, 0.15f, 0.1f, 0.9f, 60);
    ex_sphere(0.8f, 48, 32, GL_QUAD_STRIP);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.2f, 0.9f, -0.2f);
    glRotatef(65, 1, 0, 0);
    glRotatef(20, 0, 1, 0);
    if (lit)
        ex_material(0.15f, 0.45f, 0.85f, 0.7f, 25);
    ex_torus(0.22f, 0.6f, 32, 64, GL_QUAD_STRIP);
    glPopMatrix();
}

static void draw_scene(int w, int h)
{
    static const GLfloat light[4] = {-2.0f, 5.0f, 3.0f, 1}, floor_plane[4] = {0, 1, 0, 0};
    static const GLfloat white[4] = {1, 1, 1, 1}, global[4] = {0.15f, 0.15f, 0.15f, 1};
    glViewport(0, 0, w, h);
    glClearColor(0.12f, 0.14f, 0.2f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    ex_perspective(50, (double)w / h, 1, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -0.8f, -7);
    glRotatef(28, 1, 0, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global);
    glEnable(GL_LIGHT0);

    /* The floor, unlit, writing stencil 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_QUADS);
    for (int i = -6; i < 6; i++)
        for (int j = -6; j < 6; j++) {
            if ((i + j) & 1)
                glColor3f(0.85f, 0.85f, 0.8f);
            else
                glColor3f(0.3f, 0.5f, 0.38f);
            float x0 = (float)i * 0.5f, z0 = (float)j * 0.5f;
            glVertex3f(x0, 0, z0);
            glVertex3f(x0, 0, z0 + 0.5f);
            glVertex3f(x0 + 0.5f, 0, z0 + 0.5f);
            glVertex3f(x0 + 0.5f, 0, z0);
        }
    glEnd();

    /* The shadows: flattened, blended once per floor pixel. They lie in the floor's plane, so
     * the depth test is off while they are drawn. */
    GLfloat m[16];
    shadow_matrix(floor_plane, light, m);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0, 0, 0, 0.5f);
    glPushMatrix();
    glMultMatrixf(m);
    objects(0);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);

    /* The objects, lit. */
    glEnable(GL_LIGHTING);
    objects(1);
    glFinish();
}

static int draw_frame(int w, int h)
{
    draw_scene(w, h);
    return 0;
}

int main(int argc, char **argv)
{
    static const example ex = {"planar_shadow.png", 800, 600, 1, 8, draw_frame,
                               "projected planar shadows through the stencil buffer"};
    return example_run(&ex, argc, argv);
}
