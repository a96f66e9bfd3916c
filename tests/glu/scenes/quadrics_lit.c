/* quadrics_lit.c - GLU quadrics filled and smooth-shaded under two lights, through a
 * gluPerspective / gluLookAt camera: a sphere, a cylinder, a cone, a disk with a hole and a
 * partial disk, each in its own colour and pose (asymmetric, so flips and swapped axes show).
 * Exercises GLU's vertices, smooth normals and primitive order for the GLU_FILL style. */
#include <GL/glu.h>

#include "harness.h"

static void material(float r, float g, float b)
{
    const GLfloat diff[4] = {r, g, b, 1.0f};
    const GLfloat amb[4] = {r * 0.25f, g * 0.25f, b * 0.25f, 1.0f};
    static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

static void draw(int w, int h)
{
    static const GLfloat pos0[4] = {-2.0f, 3.0f, 4.0f, 1.0f};
    static const GLfloat pos1[4] = {3.0f, -1.0f, 1.0f, 0.0f};
    static const GLfloat blue[4] = {0.3f, 0.4f, 0.9f, 1.0f};
    glClearColor(0.12f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(40.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(1.0, 3.0, 8.0, 0.3, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);

    GLUquadric *q = gluNewQuadric();
    glPushMatrix(); /* sphere, its pole tipped towards the viewer */
    glTranslatef(-1.8f, 0.9f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.2f, 0.0f);
    material(0.9f, 0.25f, 0.2f);
    gluSphere(q, 1.0, 20, 14);
    glPopMatrix();
    glPushMatrix(); /* open cylinder, tilted */
    glTranslatef(0.6f, 0.4f, -0.8f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    material(0.2f, 0.8f, 0.3f);
    gluCylinder(q, 0.6, 0.6, 1.8, 18, 4);
    glPopMatrix();
    glPushMatrix(); /* cone */
    glTranslatef(2.3f, -0.6f, 0.5f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    material(0.9f, 0.8f, 0.2f);
    gluCylinder(q, 0.8, 0.0, 1.7, 16, 3);
    glPopMatrix();
    glPushMatrix(); /* annulus, facing up-left */
    glTranslatef(-1.2f, -1.4f, 1.0f);
    glRotatef(-50.0f, 1.0f, 0.6f, 0.0f);
    material(0.3f, 0.5f, 1.0f);
    gluDisk(q, 0.35, 1.0, 24, 3);
    glPopMatrix();
    glPushMatrix(); /* partial disk: 250 degrees from 20 */
    glTranslatef(0.9f, -1.5f, 1.6f);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    material(0.85f, 0.4f, 0.9f);
    gluPartialDisk(q, 0.0, 0.8, 20, 2, 20.0, 250.0);
    glPopMatrix();
    gluDeleteQuadric(q);
}

const struct scene_desc scene = {.draw = draw, .width = 320, .height = 240};
