/* ortho2d.c - gluOrtho2D with a non-square, off-centre world window: an "F" of rectangles,
 * filled partial disks as pie slices (negative sweeps, sweeps beyond a full turn) and a disk in
 * line style, all unlit; the asymmetric layout shows any flip or stretch of the 2D mapping. */
#include <GL/glu.h>

#include "harness.h"

static void draw(int w, int h)
{
    (void)w;
    (void)h;
    glClearColor(0.1f, 0.15f, 0.35f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(-2.0, 6.0, -1.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0.95f, 0.2f, 0.15f); /* the F */
    glRectf(-1.5f, -0.5f, -0.9f, 4.0f);
    glRectf(-0.9f, 3.4f, 1.0f, 4.0f);
    glRectf(-0.9f, 1.8f, 0.5f, 2.4f);
    GLUquadric *q = gluNewQuadric();
    static const double pies[4][2] = {{0.0, 90.0}, {100.0, -150.0}, {200.0, 500.0}, {-30.0, 60.0}};
    for (int i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(2.2f + 1.7f * (float)(i % 2), 0.6f + 1.8f * (float)(i / 2), 0.0f);
        glColor3f(0.3f + 0.2f * i, 0.9f - 0.15f * i, 0.2f + 0.2f * i);
        gluPartialDisk(q, 0.15 * i, 0.8, 12, 2, pies[i][0], pies[i][1]);
        glPopMatrix();
    }
    gluQuadricDrawStyle(q, GLU_LINE);
    glColor3f(1.0f, 1.0f, 0.6f);
    glPushMatrix();
    glTranslatef(4.6f, 4.2f, 0.0f);
    gluDisk(q, 0.2, 0.6, 8, 2);
    glPopMatrix();
    gluDeleteQuadric(q);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 192};
