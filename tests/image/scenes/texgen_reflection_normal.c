/* texgen_reflection_normal.c - GL_REFLECTION_MAP and GL_NORMAL_MAP texture coordinate generation
 * (spec 2.11.4, the cube-map modes) looked up in a 2D texture: s and t are the reflection vector
 * r = u - 2 n' (n' . u), or the eye-space normal n', mapped from [-1, 1] to [0, 1] by the
 * texture matrix (texgen comes first). R is generated too (it is ignored by a 2D lookup but
 * exercises the third coordinate's path).
 *
 * Left: a sphere with the reflection map; right: a torus with the normal map; bottom: a grid
 * with bent normals and the reflection map, under a texture matrix that also rotates. */
#include "harness.h"
#include "scene_util.h"
#include "texgen_util.h"

static void gen_all(GLenum mode)
{
    tg_gen(GL_S, mode, 0, 0, 0, 0, 0);
    tg_gen(GL_T, mode, 0, 0, 0, 0, 0);
    tg_gen(GL_R, mode, 0, 0, 0, 0, 0);
}

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    tg_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1, 1, 1);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.5, 0.5, 0);
    glScaled(0.5, 0.5, 1);
    su_camera(35, w, h, 7);

    gen_all(GL_REFLECTION_MAP);
    glPushMatrix();
    glTranslated(-1.2, 0.7, 0);
    glRotated(30, 0, 1, 0);
    su_sphere(1.0, 48, 32);
    glPopMatrix();

    gen_all(GL_NORMAL_MAP);
    glPushMatrix();
    glTranslated(1.4, 0.7, 0);
    glRotated(50, 1, 0.3, 0);
    su_torus(0.7, 0.3, 32, 48);
    glPopMatrix();

    gen_all(GL_REFLECTION_MAP);
    glMatrixMode(GL_TEXTURE);
    glRotated(25, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslated(0, -1.5, 0);
    glRotated(-55, 1, 0, 0);
    for (int j = 0; j < 4; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= 12; i++) {
            for (int k = 1; k >= 0; k--) {
                double x = -2.0 + 4.0 * i / 12, y = -0.8 + 1.6 * (j + k) / 4;
                glNormal3d(0.3 * x, -0.4 * y, 1.0);
                glVertex3d(x, y, 0);
            }
        }
        glEnd();
    }
    glPopMatrix();
}

const struct scene_desc scene = {.draw = draw};
