/* fog_linear.c - GL_LINEAR fog evaluated per fragment: a lit floor and a row
 * of spheres receding from the camera into a blue-grey fog between eye
 * distances 4 and 16; the background is cleared to the fog colour, so the
 * far geometry fades into it. The floor is two huge triangles, so only a
 * per-fragment fog factor (not one interpolated from its vertices) matches. */
#include "harness.h"
#include "scene_util.h"

#ifndef FOG_MODE
#define FOG_MODE GL_LINEAR
#endif

static void draw(int w, int h)
{
    static const GLfloat fog_color[4] = {0.55f, 0.6f, 0.7f, 1};
    static const GLfloat zero[4] = {0, 0, 0, 1};
    static const GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat pos[4] = {-1, 2, 1.5f, 0};
    static const GLfloat mats[3][4] = {{0.9f, 0.2f, 0.1f, 1}, {0.2f, 0.8f, 0.2f, 1},
                                       {0.9f, 0.8f, 0.2f, 1}};
    glClearColor(fog_color[0], fog_color[1], fog_color[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    su_perspective(50, (double)w / h, 0.5, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    su_look_at(0, 1.5, 3, 0, 0.5, -6, 0, 1, 0);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, FOG_MODE);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 4.0f);
    glFogf(GL_FOG_END, 16.0f);
    glFogf(GL_FOG_DENSITY, FOG_MODE == GL_EXP2 ? 0.12f : 0.15f);
    /* Unlit floor: two big triangles with a red-to-green colour ramp. */
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.3f, 0.3f); glVertex3f(-8, 0, 3);
    glColor3f(0.3f, 0.9f, 0.3f); glVertex3f(8, 0, 3);
    glColor3f(0.3f, 0.3f, 0.9f); glVertex3f(8, 0, -30);
    glColor3f(0.9f, 0.3f, 0.3f); glVertex3f(-8, 0, 3);
    glColor3f(0.3f, 0.3f, 0.9f); glVertex3f(8, 0, -30);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(-8, 0, -30);
    glEnd();
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    su_light(GL_LIGHT0, pos, amb, white, zero);
    glEnable(GL_LIGHT0);
    for (int i = 0; i < 6; i++) {
        glPushMatrix();
        glTranslated(i % 2 ? 1.2 : -1.2, 0.7, -1.0 - 3.0 * i);
        su_material(GL_FRONT, mats[i % 3], mats[i % 3], zero, 1);
        su_sphere(0.7, 24, 16);
        glPopMatrix();
    }
}

const struct scene_desc scene = {.draw = draw};
