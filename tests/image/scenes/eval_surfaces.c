/* eval_surfaces.c - two-dimensional evaluators (spec 5.1): top, a lit 4x4 bicubic patch of hills
 * with GL_AUTO_NORMAL, filled by glEvalMesh2 over a 20x20 grid (left) and the same patch as a line
 * mesh over a partial 8x6 grid (right); bottom left, a rational GL_MAP2_VERTEX_4 patch (a piece of
 * a cylinder: quadratic in u with weights 1, 1/sqrt2, 1, linear in v) lit through an explicit
 * GL_MAP2_NORMAL instead, with a GL_MAP2_COLOR_4 map and glColorMaterial; bottom right, a flat
 * patch textured through GL_MAP2_TEXTURE_COORD_2 with a checker, drawn from a display list, then
 * the hills again as a point mesh, squashed, in front. */
#include "harness.h"
#include "scene_util.h"

#include <math.h>

static const GLfloat hills[4][4][3] = {
    {{-1.5f, -1.5f, 1.0f}, {-0.5f, -1.5f, 2.0f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 0.5f}},
    {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 3.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
    {{-1.5f, 0.5f, 2.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 1.0f}, {1.5f, 0.5f, 1.5f}},
    {{-1.5f, 1.5f, -2.0f}, {-0.5f, 1.5f, -2.0f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}},
};

static void view(int x, int y, int s)
{
    glViewport(x, y, s, s);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3, 3, -3, 3, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void draw(int w, int h)
{
    (void)w;
    (void)h;
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Top left: lit hills, filled, automatic normals. Control points as in the classic
     * programs: ctrl[v][u], so u varies fastest (ustride 3, vstride 12). */
    static const GLfloat pos[4] = {1, 2, 4, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat gold[4] = {0.9f, 0.6f, 0.2f, 1}, spec[4] = {0.6f, 0.6f, 0.6f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &hills[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    view(0, 150, 150);
    glRotatef(-60, 1, 0, 0);
    glRotatef(25, 0, 0, 1);
    glMapGrid2f(20, 0, 1, 20, 0, 1);
    glEvalMesh2(GL_FILL, 0, 20, 0, 20);

    /* Top right: the same patch as lines over part of an 8x6 grid, unlit. */
    glDisable(GL_LIGHTING);
    glColor3f(0.4f, 0.9f, 1);
    view(150, 150, 150);
    glRotatef(-60, 1, 0, 0);
    glRotatef(-30, 0, 0, 1);
    glMapGrid2d(8, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_LINE, 1, 8, 0, 5);
    glDisable(GL_AUTO_NORMAL);

    /* Bottom left: rational cylinder piece with an explicit normal map and colour map. */
    const float s = (float)(1.0 / sqrt(2.0));
    const GLfloat cyl[3][2][4] = {
        {{2, 0, -2, 1}, {2, 0, 2, 1}},
        {{2 * s, 2 * s, -2 * s, s}, {2 * s, 2 * s, 2 * s, s}},
        {{0, 2, -2, 1}, {0, 2, 2, 1}},
    };
    static const GLfloat nrm[3][2][3] = {
        {{1, 0, 0}, {1, 0, 0}}, {{0.7071f, 0.7071f, 0}, {0.7071f, 0.7071f, 0}}, {{0, 1, 0}, {0, 1, 0}}};
    static const GLfloat col[2][2][4] = {{{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}},
                                         {{0.2f, 0.2f, 1, 1}, {1, 1, 0.2f, 1}}};
    glDisable(GL_MAP2_VERTEX_3);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 3, 0, 1, 4, 2, &cyl[0][0][0]);
    glMap2f(GL_MAP2_NORMAL, 0, 1, 6, 3, 0, 1, 3, 2, &nrm[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &col[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_NORMAL);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    view(0, 0, 150);
    glRotatef(30, 1, 0, 0);
    glRotatef(-20, 0, 1, 0);
    glMapGrid2f(12, 0, 1, 4, 0, 1);
    glEvalMesh2(GL_FILL, 0, 12, 0, 4);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_MAP2_VERTEX_4);
    glDisable(GL_MAP2_NORMAL);
    glDisable(GL_MAP2_COLOR_4);

    /* Bottom right: checker through a texture-coordinate map, from a display list. */
    GLubyte checker[8][8][3];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            const int on = (x ^ y) & 1;
            checker[y][x][0] = on ? 250 : 30;
            checker[y][x][1] = on ? 240 : 60;
            checker[y][x][2] = on ? 40 : 200;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    /* Corners off pixel centres, and texel edges (multiples of 1/8) off the grid lines (multiples
     * of 1/6 of [0.03, 0.97]), so that neither rests on a rounding decision. */
    static const GLfloat flat[2][2][3] = {{{-2.43f, -1.07f, 0}, {-2.41f, 2.47f, 0}},
                                          {{1.03f, -2.46f, 0}, {2.07f, 2.03f, 0}}};
    static const GLfloat tex[2][2][2] = {{{0.03f, 0.03f}, {0.03f, 0.97f}},
                                         {{0.97f, 0.03f}, {0.97f, 0.97f}}};
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &flat[0][0][0]);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 2, 0, 1, 2, 2, &tex[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glMapGrid2f(6, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_FILL, 0, 6, 0, 6);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glEndList();
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    view(150, 0, 150);
    glCallList(list);
    glDisable(GL_TEXTURE_2D);
    glDeleteLists(list, 1);

    /* Points of the hills over a 10x10 grid, flattened in front. */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &hills[0][0][0]);
    glColor3f(1, 0.3f, 0.9f);
    glPointSize(3);
    glScalef(0.5f, 0.5f, 0.1f);
    glTranslatef(2, -2, 20);
    glMapGrid2f(10, 0, 1, 10, 0, 1);
    glEvalMesh2(GL_POINT, 0, 10, 0, 10);
    glPointSize(1);
    glDisable(GL_MAP2_VERTEX_3);
}

const struct scene_desc scene = {.draw = draw, .width = 300, .height = 300};
