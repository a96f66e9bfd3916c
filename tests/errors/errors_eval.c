/* errors_eval.c — evaluators (spec 5.1): glMap1/glMap2 argument and state errors, the initial
 * maps and grids, glGetMap in every type, glMapGrid and glEvalMesh errors, the grid queries,
 * GL_EVAL_BIT, display-list recording, and that evaluated values never become current. The
 * expectations were measured on Mesa 22.3 (this program's Mesa build checks them there). */
#include "check.h"

#include <math.h>
#include <string.h>

static const GLenum map1_targets[] = {
    GL_MAP1_COLOR_4,         GL_MAP1_INDEX,           GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3,        GL_MAP1_VERTEX_4,
};
static const int components[] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
/* The initial control point of each map (spec table 6.26). */
static const float initial[9][4] = {{1, 1, 1, 1}, {1}, {0, 0, 1}, {0}, {0, 0}, {0, 0, 0},
                                    {0, 0, 0, 1}, {0, 0, 0}, {0, 0, 0, 1}};

static void initial_state(void)
{
    CHECK_GETI(GL_MAX_EVAL_ORDER, 30);
    CHECK_GETI(GL_MAP1_GRID_SEGMENTS, 1);
    CHECK_GETF(GL_MAP1_GRID_DOMAIN, 0, 1);
    CHECK_GETI(GL_MAP2_GRID_SEGMENTS, 1, 1);
    CHECK_GETF(GL_MAP2_GRID_DOMAIN, 0, 1, 0, 1);
    CHECK_ENABLED(GL_AUTO_NORMAL, GL_FALSE);
    for (int m = 0; m < 9; m++) {
        for (int d = 1; d <= 2; d++) {
            GLenum target = map1_targets[m] + (d == 2 ? GL_MAP2_COLOR_4 - GL_MAP1_COLOR_4 : 0);
            t_item = (long)target;
            CHECK_ENABLED(target, GL_FALSE);
            GLint order[2] = {-1, -1};
            GLfloat dom[4] = {-1, -1, -1, -1}, coef[4] = {-1, -1, -1, -1};
            CHECK_ERR(GL_NO_ERROR, glGetMapiv(target, GL_ORDER, order);
                      glGetMapfv(target, GL_DOMAIN, dom); glGetMapfv(target, GL_COEFF, coef));
            CHECK(order[0] == 1 && (d == 1 ? order[1] == -1 : order[1] == 1));
            CHECK(dom[0] == 0 && dom[1] == 1 && (d == 1 ? dom[2] == -1 : dom[2] == 0 && dom[3] == 1));
            int ok = 1;
            for (int c = 0; c < 4; c++)
                ok &= c < components[m] ? coef[c] == initial[m][c] : coef[c] == -1;
            CHECK(ok);
        }
    }
    t_item = T_NO_ITEM;
}

static void map_errors(void)
{
    static const GLfloat p[64] = {0};
    static const GLdouble pd[64] = {0};
    CHECK_ERR(GL_NO_ERROR, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p));
    CHECK_ERR(GL_NO_ERROR, glMap1d(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pd));
    CHECK_ERR(GL_INVALID_ENUM, glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, p));
    CHECK_ERR(GL_INVALID_ENUM, glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, p));
    CHECK_ERR(GL_INVALID_ENUM, glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p));
    CHECK_ERR(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p));
    CHECK_ERR(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, p));  /* stride < 3 */
    CHECK_ERR(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_4, 0, 1, 3, 2, p));  /* stride < 4 */
    CHECK_ERR(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p));
    CHECK_ERR(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, p));
    CHECK_ERR(GL_INVALID_VALUE, glMap1d(GL_MAP1_INDEX, 0, 1, 1, -1, pd));
    CHECK_ERR(GL_INVALID_VALUE, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, NULL));
    CHECK_ERR(GL_NO_ERROR, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p));
    CHECK_ERR(GL_NO_ERROR, glMap2d(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, pd));
    CHECK_ERR(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 1, 1, 6, 2, p));
    CHECK_ERR(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, p));
    CHECK_ERR(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 0, 0, 1, 6, 2, p));
    CHECK_ERR(GL_INVALID_VALUE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 31, p));
    /* Evaluators feed texture unit 0: glMap with another unit active fails for every target. */
    glActiveTexture(GL_TEXTURE1);
    CHECK_ERR(GL_INVALID_OPERATION, glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, p));
    CHECK_ERR(GL_INVALID_OPERATION, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p));
    CHECK_ERR(GL_INVALID_OPERATION, glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, p));
    glActiveTexture(GL_TEXTURE0);
    /* A failed glMap changes nothing. */
    GLint order[2];
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
    CHECK(order[0] == 2 && order[1] == 2);

    CHECK_ERR(GL_INVALID_VALUE, glMapGrid1f(0, 0, 1));
    CHECK_ERR(GL_INVALID_VALUE, glMapGrid1d(-1, 0, 1));
    CHECK_ERR(GL_NO_ERROR, glMapGrid1f(5, 1, 1)); /* an empty domain is allowed for grids */
    CHECK_ERR(GL_INVALID_VALUE, glMapGrid2f(5, 0, 1, 0, 0, 1));
    CHECK_ERR(GL_INVALID_VALUE, glMapGrid2d(0, 0, 1, 5, 0, 1));
    CHECK_GETI(GL_MAP1_GRID_SEGMENTS, 5);
    CHECK_GETI(GL_MAP2_GRID_SEGMENTS, 1, 1);
    CHECK_ERR(GL_INVALID_ENUM, glEvalMesh1(GL_FILL, 0, 1));
    CHECK_ERR(GL_INVALID_ENUM, glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1));
    CHECK_ERR(GL_NO_ERROR, glEvalMesh1(GL_POINT, 1, 0); glEvalMesh2(GL_FILL, 0, 1, 0, 1));
    GLfloat f[4];
    CHECK_ERR(GL_INVALID_ENUM, glGetMapfv(GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_3, f));
    CHECK_ERR(GL_INVALID_ENUM, glGetMapfv(GL_TEXTURE_2D, GL_ORDER, f));

    /* Between glBegin and glEnd: glEvalCoord and glEvalPoint are allowed, glMap, glMapGrid and
     * glEvalMesh are not (each is checked on its own: one error is kept). */
    CHECK_ERR(GL_NO_ERROR, glBegin(GL_POINTS); glEvalCoord1f(0); glEvalPoint1(0);
              glEvalCoord2f(0, 0); glEvalPoint2(0, 0); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p);
              glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glMapGrid1f(2, 0, 1); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glEvalMesh1(GL_POINT, 0, 1); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, f);
              glEnd());
}

/* glGetMap of a map set with strides: the points come back u-major, each type converted. */
static void get_map(void)
{
    GLfloat q[18];
    for (int k = 0; k < 18; k++)
        q[k] = (float)k;
    /* u has 2 points, v has 3; point (i, j) at i * 3 + j * 6. */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0.25f, 0.75f, 6, 3, q);
    GLfloat f[18];
    glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF, f);
    static const float want[18] = {0, 1, 2, 6, 7, 8, 12, 13, 14, 3, 4, 5, 9, 10, 11, 15, 16, 17};
    CHECK(memcmp(f, want, sizeof want) == 0);
    GLdouble d[4];
    glGetMapdv(GL_MAP2_VERTEX_3, GL_DOMAIN, d);
    CHECK(d[0] == 0 && d[1] == 1 && d[2] == 0.25 && d[3] == 0.75);
    GLint i[4];
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, i);
    CHECK(i[0] == 2 && i[1] == 3);
    /* Integers round to the nearest, halves away from zero. */
    glMap1f(GL_MAP1_VERTEX_3, 1.6f, -2.5f, 3, 2, q);
    glGetMapiv(GL_MAP1_VERTEX_3, GL_DOMAIN, i);
    CHECK(i[0] == 2 && i[1] == -3);
    glMapGrid1f(3, 1.6f, -2.5f);
    CHECK_GETI(GL_MAP1_GRID_DOMAIN, 2, -3);
    CHECK_GETF(GL_MAP1_GRID_DOMAIN, 1.6f, -2.5f);
    GLdouble dd[6] = {0.5, 1.5, 2.5, 3.5, 4.5, 5.5};
    glMap1d(GL_MAP1_TEXTURE_COORD_3, -1, 1, 3, 2, dd);
    glGetMapfv(GL_MAP1_TEXTURE_COORD_3, GL_COEFF, f);
    CHECK(f[0] == 0.5f && f[5] == 5.5f);
}

static void eval_bit(void)
{
    glMapGrid1f(3, 0, 1);
    glMapGrid2f(4, 0, 1, 5, 0, 2);
    glPushAttrib(GL_EVAL_BIT);
    glMapGrid1f(7, 0, 2);
    glMapGrid2f(1, 1, 2, 1, 3, 4);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_VERTEX_4);
    glPopAttrib();
    CHECK_GETI(GL_MAP1_GRID_SEGMENTS, 3);
    CHECK_GETF(GL_MAP1_GRID_DOMAIN, 0, 1);
    CHECK_GETI(GL_MAP2_GRID_SEGMENTS, 4, 5);
    CHECK_GETF(GL_MAP2_GRID_DOMAIN, 0, 1, 0, 2);
    CHECK_ENABLED(GL_AUTO_NORMAL, GL_FALSE);
    CHECK_ENABLED(GL_MAP2_VERTEX_4, GL_FALSE);
    /* The maps are not attribute state. */
    static const GLfloat p[6] = {1, 2, 3, 4, 5, 6};
    glPushAttrib(GL_EVAL_BIT);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p);
    glPopAttrib();
    GLfloat f[6];
    glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, f);
    CHECK(f[0] == 1 && f[5] == 6);
}

static void current_untouched(void)
{
    static const GLfloat col[8] = {1, 0, 0, 1, 0, 0, 1, 1};
    static const GLfloat nrm[6] = {1, 0, 0, 0, 1, 0};
    static const GLfloat tex[4] = {0.25f, 0.5f, 0.75f, 1};
    static const GLfloat pos[6] = {0, 0, 0, 1, 1, 0};
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, col);
    glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, nrm);
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, tex);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pos);
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP1_NORMAL);
    glEnable(GL_MAP1_TEXTURE_COORD_2);
    glEnable(GL_MAP1_VERTEX_3);
    glColor4f(0.2f, 0.3f, 0.4f, 0.5f);
    glNormal3f(0, 0, -1);
    glTexCoord4f(9, 8, 7, 6);
    CHECK_ERR(GL_NO_ERROR, glBegin(GL_POINTS); glEvalCoord1f(0.5f); glEnd());
    CHECK_GETF(GL_CURRENT_COLOR, 0.2f, 0.3f, 0.4f, 0.5f);
    CHECK_GETF(GL_CURRENT_NORMAL, 0, 0, -1);
    CHECK_GETF(GL_CURRENT_TEXTURE_COORDS, 9, 8, 7, 6);
    /* Spec 5.1: "the evaluated values ... do not update the current values", glEvalMesh being
     * the loop of glEvalCoord calls. Mesa 22.3 leaves glEvalMesh1 with garbled current values
     * here (colour {0.5 0 0 -1}, normal {0.2 0.3 0.4}, texture coordinates {9 8 0 1}). */
    CHECK_ERR(GL_NO_ERROR, glMapGrid1f(4, 0, 1); glEvalMesh1(GL_LINE, 0, 4));
    SPEC_ONLY(CHECK_GETF(GL_CURRENT_COLOR, 0.2f, 0.3f, 0.4f, 0.5f);
              CHECK_GETF(GL_CURRENT_NORMAL, 0, 0, -1);
              CHECK_GETF(GL_CURRENT_TEXTURE_COORDS, 9, 8, 7, 6));
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_NORMAL);
    glDisable(GL_MAP1_TEXTURE_COORD_2);
    glDisable(GL_MAP1_VERTEX_3);
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    glTexCoord4f(0, 0, 0, 1);
}

/* Display lists: glMap copies its points at compile time (a later change of the array does not
 * reach the list), glMapGrid and glEvalMesh are recorded, and an argument error is raised when
 * the list runs, not when it is compiled. */
static void lists(void)
{
    GLfloat p[6] = {1, 2, 3, 4, 5, 6};
    GLuint l = glGenLists(1);
    CHECK_ERR(GL_NO_ERROR, glNewList(l, GL_COMPILE); glMap1f(GL_MAP1_VERTEX_3, 0, 2, 3, 2, p);
              glMapGrid1f(9, 0, 2); glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p); glEndList());
    p[0] = 100;
    glMapGrid1f(2, 0, 1);
    CHECK_ERR(GL_INVALID_VALUE, glCallList(l));
    GLfloat f[6], d[2];
    glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, f);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, d);
    CHECK(f[0] == 1 && f[5] == 6 && d[0] == 0 && d[1] == 2);
    CHECK_GETI(GL_MAP1_GRID_SEGMENTS, 9);
    /* glMap2d in a list, at its strides. */
    GLdouble q[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    CHECK_ERR(GL_NO_ERROR, glNewList(l, GL_COMPILE);
              glMap2d(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, q); glEndList();
              glCallList(l));
    GLfloat g[8];
    glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, g);
    static const float want[8] = {1, 2, 5, 6, 3, 4, 7, 8};
    CHECK(memcmp(g, want, sizeof want) == 0);
    glDeleteLists(l, 1);
}

/* A filled mesh is a quad strip per grid row (spec 5.1): in polygon mode GL_LINE each quad shows
 * its four edges and no diagonal. Mesa draws the rows as triangle strips and shows the diagonals
 * too (24 lines here instead of 16). */
static void mesh_polygon_mode(void)
{
    static const GLfloat flat[2][2][3] = {{{-0.9f, -0.9f, 0}, {-0.9f, 0.9f, 0}},
                                          {{0.9f, -0.9f, 0}, {0.9f, 0.9f, 0}}};
    static GLfloat fb[1000];
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &flat[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glFeedbackBuffer(1000, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glMapGrid2f(2, 0, 1, 2, 0, 1);
    glEvalMesh2(GL_FILL, 0, 2, 0, 2);
    const int n = glRenderMode(GL_RENDER);
    int lines = 0;
    for (int i = 0; i < n;) {
        if (fb[i] == GL_LINE_TOKEN || fb[i] == GL_LINE_RESET_TOKEN) {
            lines++;
            i += 5;
        } else {
            i++;
        }
    }
    SPEC_ONLY(CHECK(lines == 16));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* Filled, the 2x2 grid gives 8 triangles either way. */
    glFeedbackBuffer(1000, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_FILL, 0, 2, 0, 2);
    const int m = glRenderMode(GL_RENDER);
    int polys = 0;
    for (int i = 0; i < m;) {
        if (fb[i] == GL_POLYGON_TOKEN) {
            polys++;
            i += 2 + 2 * (int)fb[i + 1];
        } else {
            i++;
        }
    }
    CHECK(polys == 8);
    glDisable(GL_MAP2_VERTEX_3);
}

/* glEvalCoord evaluates the Bezier curve: a quadratic through (0,0), (1,2), (2,0) is (1, 1) at
 * u = 1/2 of the domain [2, 4]; read back through feedback in window coordinates of an
 * identity projection. */
static void evaluation(void)
{
    static const GLfloat p[9] = {-0.5f, -0.5f, 0, 0, 0.5f, 0, 0.5f, -0.5f, 0};
    static GLfloat fb[100];
    glMap1f(GL_MAP1_VERTEX_3, 2, 4, 3, 3, p);
    glEnable(GL_MAP1_VERTEX_3);
    glFeedbackBuffer(100, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glEvalCoord1d(3.0);
    glEnd();
    const int n = glRenderMode(GL_RENDER);
    /* (0, 0) in clip space is the viewport centre, (T_W / 2, T_H / 2). */
    CHECK(n == 3 && fb[0] == GL_POINT_TOKEN && t_close(fb[1], T_W / 2.0f) &&
          t_close(fb[2], T_H / 2.0f));
    glDisable(GL_MAP1_VERTEX_3);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    initial_state();
    map_errors();
    get_map();
    eval_bit();
    current_untouched();
    lists();
    mesh_polygon_mode();
    evaluation();
    t_teardown(ctx);
    return t_finish();
}
