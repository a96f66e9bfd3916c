/* planar_shadow.c - projected planar shadows: a lit sphere and torus above a
 * floor; their shadows are the same geometry flattened onto the floor plane
 * by the shadow matrix of a point light, drawn as translucent black (blend
 * GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA) through the stencil buffer: the
 * floor writes stencil 1, a shadow fragment passes only where the stencil is
 * 1 and sets it to 2, so overlapping shadow triangles darken each floor pixel
 * once and nothing falls off the floor's edge. */
#include "harness.h"
#include "scene_util.h"

/* The matrix projecting from point light l (w = 1) onto plane p (p . x = 0), column-major:
 * M = (p . l) I - l p^T. */
static void shadow_matrix(const GLfloat p[4], const GLfloat l[4], GLfloat m[16])
{
    GLfloat d = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            m[c * 4 + r] = (r == c ? d : 0.0f) - l[r] * p[c];
}

static void objects(int lit)
{
    static const GLfloat red[4] = {0.9f, 0.2f, 0.15f, 1}, gold[4] = {0.9f, 0.7f, 0.2f, 1};
    static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1}, none[4] = {0, 0, 0, 1};
    glPushMatrix();
    glTranslatef(-0.7f, 1.0f, 0.2f);
    if (lit)
        su_material(GL_FRONT, red, red, spec, 40);
    su_sphere(0.6, 32, 20);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.9f, 0.9f, -0.3f);
    glRotatef(60, 1, 0, 0);
    glRotatef(25, 0, 1, 0);
    if (lit)
        su_material(GL_FRONT, gold, gold, none, 1);
    su_torus(0.45, 0.17, 16, 32);
    glPopMatrix();
}

static void draw(int w, int h)
{
    static const GLfloat light[4] = {-1.5f, 4.0f, 2.0f, 1};
    static const GLfloat floor_plane[4] = {0, 1, 0, 0};
    static const GLfloat white[4] = {1, 1, 1, 1}, amb[4] = {0.15f, 0.15f, 0.15f, 1};
    static const GLfloat zero[4] = {0, 0, 0, 1};
    glClearColor(0.15f, 0.2f, 0.3f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    su_perspective(45, (double)w / h, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    su_look_at(0, 3.2, 5.5, 0, 0.4, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
    glEnable(GL_LIGHT0);

    /* Floor: a checkerboard of unlit triangles, stencil 1 where it is drawn. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_TRIANGLES);
    for (int i = -4; i < 4; i++)
        for (int j = -4; j < 4; j++) {
            float x0 = i * 0.5f, z0 = j * 0.5f, x1 = x0 + 0.5f, z1 = z0 + 0.5f;
            if ((i + j) & 1)
                glColor3f(0.85f, 0.85f, 0.8f);
            else
                glColor3f(0.35f, 0.55f, 0.4f);
            glVertex3f(x0, 0, z0); glVertex3f(x0, 0, z1); glVertex3f(x1, 0, z1);
            glVertex3f(x0, 0, z0); glVertex3f(x1, 0, z1); glVertex3f(x1, 0, z0);
        }
    glEnd();

    /* Shadows: flattened objects, blended once per floor pixel, no depth test (they lie in
     * the floor plane). */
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

    /* The objects themselves, lit. */
    glEnable(GL_LIGHTING);
    objects(1);
}

const struct scene_desc scene = {.draw = draw};
