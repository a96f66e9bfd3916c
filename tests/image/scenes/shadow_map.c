/* shadow_map.c - the classic shadow-buffer technique (Williams 1978, in OpenGL 1.4 terms):
 *   1. render the scene's depth from the light (colour writes off, polygon offset against
 *      self-shadowing) and copy the depth buffer into a GL_DEPTH_COMPONENT texture with
 *      glCopyTexImage2D;
 *   2. render from the camera with GL_EYE_LINEAR texgen giving world coordinates (eye planes
 *      set under the camera's view matrix) and a texture matrix bias * light projection *
 *      light view, so (s/q, t/q) is the point's place in the shadow map and r/q its depth from
 *      the light; GL_COMPARE_R_TO_TEXTURE with GL_LEQUAL gives 1 where lit, 0 in shadow, and
 *      GL_LINEAR filters four comparisons (soft edges);
 *   3. GL_COMBINE INTERPOLATE between the lit primary colour and a dark constant by that
 *      result.
 * A floor, a box and a sphere lit by one positional light, seen from above and in front. */
#include "harness.h"
#include "scene_util.h"

static const GLfloat light_pos[4] = {2.5f, 5.0f, 3.0f, 1};

static void objects(void)
{
    static const GLfloat floor_col[4] = {0.8f, 0.8f, 0.75f, 1};
    static const GLfloat box_col[4] = {0.9f, 0.3f, 0.2f, 1};
    static const GLfloat ball_col[4] = {0.2f, 0.5f, 0.9f, 1};
    static const GLfloat zero[4] = {0, 0, 0, 1};
    glPushMatrix();
    glRotated(-90, 1, 0, 0);
    su_material(GL_FRONT, floor_col, floor_col, zero, 1);
    su_grid(8, 8, 16, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslated(-0.8, 0.6, 0.2);
    glRotated(30, 0, 1, 0);
    su_material(GL_FRONT, box_col, box_col, zero, 1);
    su_box(1.0, 1.2, 1.0);
    glPopMatrix();
    glPushMatrix();
    glTranslated(1.0, 0.8, 0.9);
    su_material(GL_FRONT, ball_col, ball_col, zero, 1);
    su_sphere(0.7, 32, 20);
    glPopMatrix();
}

static void light_view(void)
{
    su_perspective(60, 1, 3, 12);
    glMatrixMode(GL_MODELVIEW);
}

static void draw(int w, int h)
{
    /* 1. Depth from the light. */
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    light_view();
    glLoadIdentity();
    su_look_at(light_pos[0], light_pos[1], light_pos[2], 0, 0, 0, 0, 1, 0);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    objects();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D, 1);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, w, h, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);

    /* 2. The camera. */
    glClearColor(0.15f, 0.15f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    su_perspective(45, (double)w / h, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    su_look_at(-1.5, 4.5, 7.5, 0, 0.3, 0, 0, 1, 0);
    /* Eye planes given under the view matrix: texgen yields world coordinates. */
    static const GLfloat planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                   GL_TEXTURE_GEN_Q};
    for (int i = 0; i < 4; i++) {
        glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coords[i], GL_EYE_PLANE, planes[i]);
        glEnable(gens[i]);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.5, 0.5, 0.5);
    glScaled(0.5, 0.5, 0.5);
    light_view();
    glMatrixMode(GL_TEXTURE);
    su_look_at(light_pos[0], light_pos[1], light_pos[2], 0, 0, 0, 0, 1, 0);
    glMatrixMode(GL_MODELVIEW);

    static const GLfloat white[4] = {1, 1, 1, 1}, amb[4] = {0.15f, 0.15f, 0.15f, 1};
    static const GLfloat shadow[4] = {0.12f, 0.12f, 0.2f, 1};
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    su_light(GL_LIGHT0, light_pos, amb, white, white);
    glEnable(GL_LIGHT0);

    /* 3. lit * shadow + dark * (1 - shadow). */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, shadow);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
    objects();
}

const struct scene_desc scene = {.draw = draw};
