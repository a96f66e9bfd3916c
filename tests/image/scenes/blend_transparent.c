/* blend_transparent.c - the classic transparency blend, GL_SRC_ALPHA /
 * GL_ONE_MINUS_SRC_ALPHA: three overlapping translucent quads (alphas 0.3,
 * 0.5, 0.75, one with an alpha ramp) over a red "F" on blue, drawn back to
 * front with the depth test on and depth writes off. */
#include "harness.h"
#include "scene_util.h"

static void quad(float x0, float y0, float x1, float y1)
{
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
}

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.15f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    su_pixel_space(w, h);
    glColor3f(0.9f, 0.1f, 0.1f);
    su_letter_F(30, 30, 190);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glBegin(GL_QUADS);
    glColor4f(1, 1, 0.2f, 0.3f); quad(20, 100, 180, 230);
    glColor4f(0.2f, 1, 0.3f, 0.5f); quad(70, 40, 230, 170);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor4f(1, 1, 1, 0.0f); glVertex2f(10, 10);
    glColor4f(0.3f, 0.3f, 1, 1.0f); glVertex2f(250, 60);
    glColor4f(1, 0.3f, 1, 0.75f); glVertex2f(120, 250);
    glEnd();
}

const struct scene_desc scene = {.draw = draw};
