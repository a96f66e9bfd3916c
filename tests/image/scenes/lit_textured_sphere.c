/* lit_textured_sphere.c - lighting and texturing together: lit spheres with a GL_MODULATE
 * texture. On the left, GL_SEPARATE_SPECULAR_COLOR: the specular term goes to the secondary
 * colour and is added after texturing, so the highlight stays white; on the right,
 * GL_SINGLE_COLOR: the highlight is part of the primary colour and the texture modulates it.
 * A positional white light with a local viewer, and a weak blue directional fill light. */
#include "harness.h"
#include "scene_util.h"
#include "texgen_util.h"

static void draw(int w, int h)
{
    static const GLfloat zero[4] = {0, 0, 0, 1};
    static const GLfloat amb[4] = {0.15f, 0.15f, 0.15f, 1};
    static const GLfloat pos0[4] = {-2.0f, 2.5f, 3.0f, 1};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat pos1[4] = {1, -0.5f, 0.5f, 0};
    static const GLfloat fill[4] = {0.1f, 0.15f, 0.35f, 1};
    static const GLfloat mat_amb[4] = {0.6f, 0.6f, 0.6f, 1};
    static const GLfloat mat_diff[4] = {0.9f, 0.9f, 0.9f, 1};
    static const GLfloat mat_spec[4] = {0.9f, 0.9f, 0.9f, 1};
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    su_camera(30, w, h, 7);
    su_light(GL_LIGHT0, pos0, zero, white, white);
    su_light(GL_LIGHT1, pos1, zero, fill, zero);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    su_material(GL_FRONT, mat_amb, mat_diff, mat_spec, 30);
    tg_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_TEXTURE);
    glScaled(2, 1, 1); /* the pattern twice around */
    glMatrixMode(GL_MODELVIEW);

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glPushMatrix();
    glTranslated(-0.95, 0, 0);
    glRotated(-30, 0, 1, 0);
    su_sphere(0.85, 48, 32);
    glPopMatrix();

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glPushMatrix();
    glTranslated(0.95, 0, 0);
    glRotated(-30, 0, 1, 0);
    su_sphere(0.85, 48, 32);
    glPopMatrix();
}

const struct scene_desc scene = {.draw = draw};
