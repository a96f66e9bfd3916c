/* quadric_styles.c - every GLU draw style, normal mode and orientation: a 4 x 3 grid of tiles,
 * columns GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT; rows a sphere, a cone and a partial
 * disk. Lit, with flat normals in the filled sphere and cone halves of the first column (flat
 * shade model), GLU_INSIDE orientation on the cone (seen through its open base with two-sided
 * lighting), and GLU_NONE normals (the current normal) for the points. Shows the line and point
 * topology GLU emits for each style. */
#include <GL/glu.h>

#include "harness.h"

static void shape(GLUquadric *q, int row)
{
    switch (row) {
    case 0: gluSphere(q, 0.8, 10, 7); break;
    case 1: gluCylinder(q, 0.8, 0.1, 1.4, 9, 3); break;
    default: gluPartialDisk(q, 0.25, 0.85, 10, 3, 45.0, 270.0); break;
    }
}

static void draw(int w, int h)
{
    static const GLenum styles[4] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
    static const GLfloat colours[3][4] = {
        {1.0f, 0.4f, 0.3f, 1.0f}, {0.4f, 1.0f, 0.4f, 1.0f}, {0.5f, 0.6f, 1.0f, 1.0f}};
    static const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_COLOR_MATERIAL);
    glPointSize(2.0f);
    GLUquadric *q = gluNewQuadric();
    int tw = w / 4, th = h / 3;
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 4; col++) {
            glViewport(col * tw, (2 - row) * th, tw, th);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(45.0, (double)tw / th, 1.0, 10.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glLightfv(GL_LIGHT0, GL_POSITION, pos);
            gluLookAt(0.0, 0.0, 3.2, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
            glRotatef(-65.0f, 1.0f, 0.0f, 0.0f);
            glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
            if (row == 1)
                glTranslatef(0.0f, 0.0f, -0.7f);
            glColor4fv(colours[row]);
            gluQuadricDrawStyle(q, styles[col]);
            gluQuadricNormals(q, col == 3 ? GLU_NONE : col == 0 && row < 2 ? GLU_FLAT : GLU_SMOOTH);
            glShadeModel(col == 0 && row < 2 ? GL_FLAT : GL_SMOOTH);
            gluQuadricOrientation(q, row == 1 ? GLU_INSIDE : GLU_OUTSIDE);
            glNormal3f(0.0f, 0.6f, 0.8f);
            shape(q, row);
        }
    gluDeleteQuadric(q);
}

const struct scene_desc scene = {.draw = draw, .width = 320, .height = 240};
