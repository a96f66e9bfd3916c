/* texgen_sphere_map.c - GL_SPHERE_MAP texture coordinate generation (spec 2.11.4): s and t from
 * the reflection of the eye-to-vertex direction about the eye-space normal, the classic
 * environment map.
 *
 * A sphere (centre left), a torus (right) and a tilted grid with bent normals (bottom), each with
 * a different modelview so u and n' vary; GL_NORMALIZE is on and the sphere is scaled, so the
 * normals pass through the normal matrix and renormalization before texgen. GL_REPLACE, unlit. */
#include "harness.h"
#include "scene_util.h"
#include "texgen_util.h"

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    tg_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tg_gen(GL_S, GL_SPHERE_MAP, 0, 0, 0, 0, 0);
    tg_gen(GL_T, GL_SPHERE_MAP, 0, 0, 0, 0, 0);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    su_camera(35, w, h, 7);

    glPushMatrix();
    glTranslated(-1.1, 0.6, 0);
    glScaled(1.2, 1.0, 1.1);
    su_sphere(1.0, 48, 32);
    glPopMatrix();

    glPushMatrix();
    glTranslated(1.4, 0.7, 0);
    glRotated(55, 1, 0.2, 0);
    su_torus(0.7, 0.3, 32, 48);
    glPopMatrix();

    /* A grid whose normals lean progressively, drawn by hand. */
    glPushMatrix();
    glTranslated(0, -1.5, 0);
    glRotated(-55, 1, 0, 0);
    for (int j = 0; j < 4; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= 12; i++) {
            for (int k = 1; k >= 0; k--) {
                double x = -2.0 + 4.0 * i / 12, y = -0.8 + 1.6 * (j + k) / 4;
                glNormal3d(0.35 * x, 0.5 * y, 1.0);
                glVertex3d(x, y, 0);
            }
        }
        glEnd();
    }
    glPopMatrix();
}

const struct scene_desc scene = {.draw = draw};
