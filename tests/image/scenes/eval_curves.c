/* eval_curves.c - one-dimensional evaluators (spec 5.1): top left, a cubic Bezier curve drawn by
 * glMapGrid1 + glEvalMesh1(GL_LINE) with its control points by glEvalMesh1(GL_POINT) over a
 * grid of 3 segments (the control polygon's vertices are at the ends only); top right, a curve
 * coloured by a GL_MAP1_COLOR_4 map through glEvalCoord1f inside glBegin(GL_LINE_STRIP), over
 * a reversed domain [1, 0]; bottom left, a rational quadratic (GL_MAP1_VERTEX_4, weights
 * 1, 1/sqrt2, 1) that is an exact quarter circle, as 16 wide points by glEvalPoint1 over a
 * partial grid 2 .. 14 of 16; bottom right, an order-6 curve textured through
 * GL_MAP1_TEXTURE_COORD_1 (a 1D ramp texture) that outranks the enabled GL_MAP1_TEXTURE_COORD_2
 * map, recorded in a display list with its glMap1d. */
#include "harness.h"
#include "scene_util.h"

#include <math.h>

static void draw(int w, int h)
{
    su_pixel_space(w, h);
    glClearColor(0.08f, 0.1f, 0.16f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Top left: cubic, line mesh and point mesh. */
    static const GLfloat cubic[4][3] = {{15, 140, 0}, {40, 250, 0}, {90, 150, 0}, {120, 240, 0}};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &cubic[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1, 0.9f, 0.2f);
    glMapGrid1f(40, 0, 1);
    glEvalMesh1(GL_LINE, 0, 40);
    glPointSize(5);
    glColor3f(1, 0.3f, 0.2f);
    glMapGrid1f(3, 0, 1);
    glEvalMesh1(GL_POINT, 0, 3);

    /* Top right: colour map along a curve, reversed domain. */
    static const GLfloat arch[3][3] = {{140, 150, 0}, {195, 290, 0}, {250, 150, 0}};
    static const GLfloat cols[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.2f, 0.3f, 1, 1}};
    glMap1f(GL_MAP1_VERTEX_3, 1, 0, 3, 3, &arch[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 1, 0, 4, 3, &cols[0][0]);
    glEnable(GL_MAP1_COLOR_4);
    glLineWidth(3);
    glColor3f(0.5f, 0.5f, 0.5f); /* stays current: the map's colours never become current */
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 30; i++)
        glEvalCoord1f((float)i / 30);
    glEnd();
    glDisable(GL_MAP1_COLOR_4);
    glLineWidth(1);
    glBegin(GL_POINTS);
    glVertex2f(195.5f, 140.5f); /* the current colour, grey */
    glEnd();

    /* Bottom left: rational quarter circle, centre (20, 20), radius 100. */
    const float s = (float)(1.0 / sqrt(2.0));
    const GLfloat quarter[3][4] = {{120, 20, 0, 1}, {120 * s, 120 * s, 0, s}, {20, 120, 0, 1}};
    glDisable(GL_MAP1_VERTEX_3);
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &quarter[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glColor3f(0.3f, 1, 0.8f);
    glPointSize(4);
    glMapGrid1f(16, 0, 1);
    glBegin(GL_POINTS);
    for (int i = 2; i <= 14; i++)
        glEvalPoint1(i);
    glEnd();
    glDisable(GL_MAP1_VERTEX_4);
    glPointSize(1);

    /* Bottom right: textured order-6 curve from a display list. */
    static const GLubyte ramp[8][3] = {{255, 0, 0},   {255, 128, 0}, {255, 255, 0}, {0, 255, 0},
                                       {0, 255, 255}, {0, 0, 255},   {128, 0, 255}, {255, 255, 255}};
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    static const GLdouble wave[6][3] = {{140, 20, 0}, {160, 130, 0}, {190, 0, 0},
                                        {210, 140, 0}, {230, 10, 0},  {250, 110, 0}};
    static const GLdouble tc1[2] = {0.02, 0.98};
    static const GLfloat tc2[2][2] = {{0.5f, 0.5f}, {0.5f, 0.5f}};
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap1d(GL_MAP1_VERTEX_3, 0, 2, 3, 6, &wave[0][0]);
    glMap1d(GL_MAP1_TEXTURE_COORD_1, 0, 2, 1, 2, tc1);
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 2, 2, 2, &tc2[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    glEnable(GL_MAP1_TEXTURE_COORD_2);
    glMapGrid1d(50, 0, 2);
    glEvalMesh1(GL_LINE, 0, 50);
    glEndList();
    /* Change the maps after compiling: the list keeps its own copies. */
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &cubic[0][0]);
    glColor3f(1, 1, 1);
    glLineWidth(4);
    glCallList(list);
    glLineWidth(1);
    glDisable(GL_TEXTURE_1D);
    glDeleteLists(list, 1);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 300};
