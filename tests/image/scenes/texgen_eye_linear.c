/* texgen_eye_linear.c - GL_EYE_LINEAR texture coordinate generation (spec 2.11.4): the planes are
 * transformed by the inverse of the modelview current at glTexGen time, so the texture stays
 * fixed in that frame while the objects move through it.
 *
 * Left: planes given with the identity modelview (fixed in eye space) on a rotated sphere.
 * Right: planes given after the camera transform and a rotation (fixed in that world frame) on a
 * torus drawn with another rotation. Bottom: a projective texture, S, T and Q all eye linear
 * (q grows with the distance, so s/q and t/q shrink: the pattern converges), on a floor grid. */
#include "harness.h"
#include "scene_util.h"
#include "texgen_util.h"

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    tg_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1, 1, 1);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);

    /* Planes in eye space: the modelview is the identity here. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    tg_gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.6f, 0.1f, 0, 0.5f);
    tg_gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, -0.1f, 0.6f, 0.05f, 0.3f);
    su_camera(35, w, h, 7);
    glPushMatrix();
    glTranslated(-1.2, 0.9, 0);
    glRotated(50, 0.2, 1, 0.3);
    su_sphere(1.0, 40, 24);
    glPopMatrix();

    /* Planes in a rotated world frame. */
    glPushMatrix();
    glTranslated(1.3, 0.9, 0);
    glRotated(30, 0, 0, 1);
    tg_gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.5f, 0, 0.2f, 0.5f);
    tg_gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0.5f, 0.1f, 0.5f);
    glRotated(65, 1, 0, 0);
    glColor3f(0.8f, 1.0f, 0.9f);
    su_torus(0.75, 0.3, 24, 40);
    glPopMatrix();

    /* Projective: (s, t, q) from eye planes; q = 0.25 - 0.15 z_eye > 0 in front of the eye. */
    glPushMatrix();
    glTranslated(0, -1.3, 0);
    glRotated(-60, 1, 0, 0);
    glPushMatrix();
    glLoadIdentity();
    tg_gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.5f, 0, 0, 0.4f);
    tg_gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0.5f, 0.05f, 0.9f);
    tg_gen(GL_Q, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0, -0.15f, 0.25f);
    glPopMatrix();
    glEnable(GL_TEXTURE_GEN_Q);
    glColor3f(1, 1, 1);
    su_grid(4.0, 2.0, 16, 8);
    glPopMatrix();
}

const struct scene_desc scene = {.draw = draw};
