/* texgen_object_linear.c - GL_OBJECT_LINEAR texture coordinate generation (spec 2.11.4): s and t
 * from object-space planes, so the texture sticks to each object whatever its modelview.
 *
 * A sphere and a torus, rotated differently, with planes that are not axis-aligned; a third
 * object (a grid) generates S only and takes T from glTexCoord, and a texture matrix scales the
 * generated coordinates on the sphere (texgen comes before the texture matrix). Unlit, GL_REPLACE
 * for the sphere and GL_MODULATE with a colour elsewhere. */
#include "harness.h"
#include "scene_util.h"
#include "texgen_util.h"

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    su_camera(35, w, h, 7);
    tg_texture();
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);

    /* Sphere, upper left: planes through the object's axes, tilted. */
    glPushMatrix();
    glTranslated(-1.2, 0.9, 0);
    glRotated(35, 0.3, 1, 0.2);
    tg_gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.5f, 0.1f, 0.2f, 0.5f);
    tg_gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, -0.1f, 0.45f, 0.15f, 0.5f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.25, 0, 0);
    glScaled(1.5, 1.5, 1);
    glMatrixMode(GL_MODELVIEW);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    su_sphere(1.0, 40, 24);
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Torus, upper right, modulated with a pale colour. */
    glPushMatrix();
    glTranslated(1.3, 0.9, 0);
    glRotated(60, 1, 0, 0);
    glRotated(20, 0, 0, 1);
    tg_gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.4f, 0, 0.3f, 0.2f);
    tg_gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0, 0.4f, -0.2f, 0.1f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(0.9f, 1.0f, 0.8f);
    su_torus(0.75, 0.3, 24, 40);
    glPopMatrix();

    /* Grid, bottom: S generated (with a w term), T from the vertices' own coordinates. */
    glDisable(GL_TEXTURE_GEN_T);
    glPushMatrix();
    glTranslated(0, -1.3, 0);
    glRotated(-50, 1, 0, 0);
    tg_gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.3f, 0.05f, 0, 0.25f);
    glColor3f(1, 1, 1);
    su_grid(4.0, 1.6, 8, 4);
    glPopMatrix();
}

const struct scene_desc scene = {.draw = draw};
