/* errors_state.c — errors from the state-setting entry points (enables, depth,
 * culling, polygon mode, hints, viewport, scissor, widths, queries), and that a
 * rejected call leaves the state as it was. */
#include "check.h"

#include <stddef.h>

/* Enums that name no capability.  GL_TRIANGLES and GL_FRONT are real enums of
 * other kinds, 0xFFFF is unassigned; none is a capability in any GL version. */
static const GLenum bad_caps[] = { GL_TRIANGLES, GL_FRONT, GL_RGBA, 0xFFFF };

static void enables(void)
{
    for (size_t i = 0; i < T_COUNT(bad_caps); i++) {
        t_item = (long)bad_caps[i];
        CHECK_ERR(GL_INVALID_ENUM, glEnable(bad_caps[i]));
        CHECK_ERR(GL_INVALID_ENUM, glDisable(bad_caps[i]));
        GLboolean r = GL_TRUE;
        CHECK_ERR(GL_INVALID_ENUM, r = glIsEnabled(bad_caps[i]));
        CHECK(r == GL_FALSE);
    }
    t_item = T_NO_ITEM;

    /* Lights and clip planes beyond the limits are bad enums, not bad values. */
    GLint max_lights = 0, max_planes = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    glGetIntegerv(GL_MAX_CLIP_PLANES, &max_planes);
    CHECK_ERR(GL_INVALID_ENUM, glEnable(GL_LIGHT0 + (GLenum)max_lights));
    CHECK_ERR(GL_INVALID_ENUM, glEnable(GL_CLIP_PLANE0 + (GLenum)max_planes));

    /* A good enable then a bad one: the good one sticks, the bad changes nothing. */
    CHECK_ERR(GL_NO_ERROR, glEnable(GL_DEPTH_TEST));
    CHECK_ERR(GL_INVALID_ENUM, glDisable(0xFFFF));
    CHECK_ENABLED(GL_DEPTH_TEST, GL_TRUE);
    CHECK_ERR(GL_NO_ERROR, glDisable(GL_DEPTH_TEST));
    CHECK_ENABLED(GL_DEPTH_TEST, GL_FALSE);
}

static void depth_cull_face(void)
{
    CHECK_ERR(GL_INVALID_ENUM, glDepthFunc(GL_FRONT));
    CHECK_ERR(GL_INVALID_ENUM, glDepthFunc(GL_NEVER - 1));
    CHECK_ERR(GL_INVALID_ENUM, glDepthFunc(GL_ALWAYS + 1));
    CHECK_GETI(GL_DEPTH_FUNC, GL_LESS);
    CHECK_ERR(GL_NO_ERROR, glDepthFunc(GL_GEQUAL));
    CHECK_ERR(GL_INVALID_ENUM, glDepthFunc(0));
    CHECK_GETI(GL_DEPTH_FUNC, GL_GEQUAL);
    glDepthFunc(GL_LESS);

    CHECK_ERR(GL_INVALID_ENUM, glCullFace(GL_LEFT));
    CHECK_ERR(GL_INVALID_ENUM, glCullFace(GL_CCW));
    CHECK_GETI(GL_CULL_FACE_MODE, GL_BACK);
    CHECK_ERR(GL_NO_ERROR, glCullFace(GL_FRONT_AND_BACK));
    CHECK_GETI(GL_CULL_FACE_MODE, GL_FRONT_AND_BACK);
    glCullFace(GL_BACK);

    CHECK_ERR(GL_INVALID_ENUM, glFrontFace(GL_FRONT));
    CHECK_ERR(GL_INVALID_ENUM, glFrontFace(0));
    CHECK_GETI(GL_FRONT_FACE, GL_CCW);

    CHECK_ERR(GL_INVALID_ENUM, glShadeModel(GL_LINE));
    CHECK_ERR(GL_INVALID_ENUM, glShadeModel(0));
    CHECK_GETI(GL_SHADE_MODEL, GL_SMOOTH);
    CHECK_ERR(GL_NO_ERROR, glShadeModel(GL_FLAT));
    CHECK_GETI(GL_SHADE_MODEL, GL_FLAT);
    glShadeModel(GL_SMOOTH);

    /* glPolygonMode: face must be FRONT, BACK or FRONT_AND_BACK, mode POINT,
     * LINE or FILL (spec 3.5.4). */
    CHECK_ERR(GL_INVALID_ENUM, glPolygonMode(GL_LEFT, GL_LINE));
    CHECK_ERR(GL_INVALID_ENUM, glPolygonMode(GL_FRONT_AND_BACK, GL_TRIANGLES));
    CHECK_ERR(GL_INVALID_ENUM, glPolygonMode(GL_FRONT, GL_SMOOTH));
    CHECK_GETI(GL_POLYGON_MODE, GL_FILL, GL_FILL);
    CHECK_ERR(GL_NO_ERROR, glPolygonMode(GL_BACK, GL_LINE));
    CHECK_GETI(GL_POLYGON_MODE, GL_FILL, GL_LINE);
    CHECK_ERR(GL_NO_ERROR, glPolygonMode(GL_FRONT, GL_POINT));
    CHECK_GETI(GL_POLYGON_MODE, GL_POINT, GL_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    CHECK_GETI(GL_POLYGON_MODE, GL_FILL, GL_FILL);
}

static void hints(void)
{
    CHECK_ERR(GL_INVALID_ENUM, glHint(GL_DEPTH_TEST, GL_NICEST));
    CHECK_ERR(GL_INVALID_ENUM, glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_LESS));
    CHECK_GETI(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE);
    CHECK_ERR(GL_NO_ERROR, glHint(GL_LINE_SMOOTH_HINT, GL_NICEST));
    CHECK_GETI(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
}

static void viewport_scissor(void)
{
    /* "Viewport width and height ... if either is negative, INVALID_VALUE" (2.11.1). */
    CHECK_ERR(GL_INVALID_VALUE, glViewport(1, 2, -1, 10));
    CHECK_ERR(GL_INVALID_VALUE, glViewport(1, 2, 10, -1));
    CHECK_GETI(GL_VIEWPORT, 0, 0, T_W, T_H);
    CHECK_ERR(GL_NO_ERROR, glViewport(-5, -6, 7, 8)); /* a negative origin is fine */
    CHECK_GETI(GL_VIEWPORT, -5, -6, 7, 8);
    CHECK_ERR(GL_NO_ERROR, glViewport(0, 0, 0, 0)); /* zero size is fine */
    CHECK_GETI(GL_VIEWPORT, 0, 0, 0, 0);
    glViewport(0, 0, T_W, T_H);

    /* Depth range values are clamped to [0,1], never an error (2.11.1). */
    CHECK_ERR(GL_NO_ERROR, glDepthRange(-1.0, 2.0));
    CHECK_GETF(GL_DEPTH_RANGE, 0, 1);
    CHECK_ERR(GL_NO_ERROR, glDepthRange(0.75, 0.25)); /* near > far is allowed */
    CHECK_GETF(GL_DEPTH_RANGE, 0.75f, 0.25f);
    glDepthRange(0.0, 1.0);

    CHECK_ERR(GL_INVALID_VALUE, glScissor(0, 0, -1, 4));
    CHECK_ERR(GL_INVALID_VALUE, glScissor(0, 0, 4, -1));
    CHECK_GETI(GL_SCISSOR_BOX, 0, 0, T_W, T_H);
    CHECK_ERR(GL_NO_ERROR, glScissor(-3, 4, 5, 6));
    CHECK_GETI(GL_SCISSOR_BOX, -3, 4, 5, 6);
    glScissor(0, 0, T_W, T_H);
}

static void widths(void)
{
    /* "If size is less than or equal to zero, INVALID_VALUE" (3.3, 3.4). */
    CHECK_ERR(GL_INVALID_VALUE, glPointSize(0.0f));
    CHECK_ERR(GL_INVALID_VALUE, glPointSize(-2.0f));
    CHECK_GETF(GL_POINT_SIZE, 1);
    CHECK_ERR(GL_NO_ERROR, glPointSize(3.5f));
    CHECK_GETF(GL_POINT_SIZE, 3.5f);
    glPointSize(1.0f);

    CHECK_ERR(GL_INVALID_VALUE, glLineWidth(0.0f));
    CHECK_ERR(GL_INVALID_VALUE, glLineWidth(-1.0f));
    CHECK_GETF(GL_LINE_WIDTH, 1);
    CHECK_ERR(GL_NO_ERROR, glLineWidth(2.0f));
    CHECK_GETF(GL_LINE_WIDTH, 2);
    glLineWidth(1.0f);

    /* The stipple factor is clamped to [1,256], never an error (3.4.2). */
    CHECK_ERR(GL_NO_ERROR, glLineStipple(0, 0x0F0F));
    CHECK_GETI(GL_LINE_STIPPLE_REPEAT, 1);
    CHECK_GETI(GL_LINE_STIPPLE_PATTERN, 0x0F0F);
    CHECK_ERR(GL_NO_ERROR, glLineStipple(1000, 0xFFFF));
    CHECK_GETI(GL_LINE_STIPPLE_REPEAT, 256);
    glLineStipple(1, 0xFFFF);
}

static void clear_and_masks(void)
{
    /* Bits outside the four buffer bits are an INVALID_VALUE (4.2.3). */
    CHECK_ERR(GL_INVALID_VALUE, glClear(0x00000001));
    CHECK_ERR(GL_INVALID_VALUE, glClear(GL_COLOR_BUFFER_BIT | 0x80000000u));
    CHECK_ERR(GL_NO_ERROR, glClear(0));

    /* Clear values are clamped to [0,1]. */
    CHECK_ERR(GL_NO_ERROR, glClearColor(-1.0f, 0.5f, 2.0f, 0.25f));
    CHECK_GETF(GL_COLOR_CLEAR_VALUE, 0, 0.5f, 1, 0.25f);
    CHECK_ERR(GL_NO_ERROR, glClearDepth(3.0));
    CHECK_GETF(GL_DEPTH_CLEAR_VALUE, 1);
    glClearColor(0, 0, 0, 0);

    CHECK_ERR(GL_NO_ERROR, glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE));
    CHECK_GETI(GL_COLOR_WRITEMASK, GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    CHECK_ERR(GL_NO_ERROR, glDepthMask(GL_FALSE));
    CHECK_GETI(GL_DEPTH_WRITEMASK, GL_FALSE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    CHECK_ERR(GL_INVALID_ENUM, glAlphaFunc(GL_FRONT, 0.5f));
    CHECK_GETI(GL_ALPHA_TEST_FUNC, GL_ALWAYS);
    CHECK_ERR(GL_INVALID_ENUM, glLogicOp(GL_ALWAYS));
    CHECK_GETI(GL_LOGIC_OP_MODE, GL_COPY);
}

static void queries(void)
{
    float f[16] = { 42 };
    GLint iv[16] = { 42 };
    GLboolean bv[16] = { 42 };
    double dv[16] = { 42 };
    CHECK_ERR(GL_INVALID_ENUM, glGetFloatv(0xFFFF, f));
    CHECK_ERR(GL_INVALID_ENUM, glGetIntegerv(GL_TRIANGLES, iv));
    CHECK_ERR(GL_INVALID_ENUM, glGetBooleanv(0xFFFF, bv));
    CHECK_ERR(GL_INVALID_ENUM, glGetDoublev(0xFFFF, dv));
    /* A failed query writes nothing. */
    CHECK(f[0] == 42 && iv[0] == 42 && bv[0] == 42 && dv[0] == 42);

    const GLubyte *s = (const GLubyte *)"x";
    CHECK_ERR(GL_INVALID_ENUM, s = glGetString(0xFFFF));
    CHECK(s == NULL);
}

/* glGetError returns the first error recorded and then GL_NO_ERROR.  The
 * spec allows several flags returned in any order (2.5); Mesa, and therefore
 * softgl, keeps one flag that holds the first error until it is read. */
static void first_error(void)
{
    t_drain(__FILE__, __LINE__);
    glEnable(0xFFFF);          /* INVALID_ENUM */
    glViewport(0, 0, -1, -1);  /* INVALID_VALUE */
    glPopMatrix();             /* STACK_UNDERFLOW */
    CHECK(glGetError() == GL_INVALID_ENUM);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glGetError() == GL_NO_ERROR);

    glViewport(0, 0, -1, -1);
    glEnable(0xFFFF);
    CHECK(glGetError() == GL_INVALID_VALUE);
    CHECK(glGetError() == GL_NO_ERROR);
    /* A successful call does not clear a recorded error. */
    glViewport(0, 0, -1, -1);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_TEST);
    CHECK(glGetError() == GL_INVALID_VALUE);
    CHECK_GETI(GL_VIEWPORT, 0, 0, T_W, T_H);
}

/* State commands between glBegin and glEnd are INVALID_OPERATION (2.6.3) and
 * change nothing; the error is reported after glEnd. */
static void inside_begin_end(void)
{
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glEnable(GL_DEPTH_TEST); glEnd());
    CHECK_ENABLED(GL_DEPTH_TEST, GL_FALSE);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glDisable(GL_DITHER); glEnd());
    CHECK_ENABLED(GL_DITHER, GL_TRUE);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_LINES); glDepthFunc(GL_NEVER); glEnd());
    CHECK_GETI(GL_DEPTH_FUNC, GL_LESS);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_LINES); glCullFace(GL_FRONT); glEnd());
    CHECK_GETI(GL_CULL_FACE_MODE, GL_BACK);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_LINES); glFrontFace(GL_CW); glEnd());
    CHECK_GETI(GL_FRONT_FACE, GL_CCW);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_TRIANGLES); glShadeModel(GL_FLAT); glEnd());
    CHECK_GETI(GL_SHADE_MODEL, GL_SMOOTH);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_TRIANGLES); glPolygonMode(GL_FRONT, GL_LINE); glEnd());
    CHECK_GETI(GL_POLYGON_MODE, GL_FILL, GL_FILL);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_TRIANGLES); glViewport(1, 2, 3, 4); glEnd());
    CHECK_GETI(GL_VIEWPORT, 0, 0, T_W, T_H);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_TRIANGLES); glScissor(1, 2, 3, 4); glEnd());
    CHECK_GETI(GL_SCISSOR_BOX, 0, 0, T_W, T_H);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_QUADS); glDepthRange(0.5, 0.5); glEnd());
    CHECK_GETF(GL_DEPTH_RANGE, 0, 1);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_QUADS); glPointSize(4.0f); glEnd());
    CHECK_GETF(GL_POINT_SIZE, 1);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_QUADS); glLineWidth(4.0f); glEnd());
    CHECK_GETF(GL_LINE_WIDTH, 1);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POLYGON); glClearColor(1, 1, 1, 1); glEnd());
    CHECK_GETF(GL_COLOR_CLEAR_VALUE, 0, 0, 0, 0);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POLYGON); glClear(GL_COLOR_BUFFER_BIT); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POLYGON); glColorMask(0, 0, 0, 0); glEnd());
    CHECK_GETI(GL_COLOR_WRITEMASK, 1, 1, 1, 1);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POLYGON); glDepthMask(GL_FALSE); glEnd());
    CHECK_GETI(GL_DEPTH_WRITEMASK, GL_TRUE);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glHint(GL_FOG_HINT, GL_FASTEST); glEnd());
    CHECK_GETI(GL_FOG_HINT, GL_DONT_CARE);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glFlush(); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glFinish(); glEnd());

    /* Queries inside glBegin/glEnd fail too, and write nothing. */
    GLint iv[4] = { 42, 42, 42, 42 };
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glGetIntegerv(GL_VIEWPORT, iv); glEnd());
    CHECK(iv[0] == 42);
    GLboolean b = GL_TRUE;
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); b = glIsEnabled(GL_DITHER); glEnd());
    CHECK(b == GL_FALSE);
    /* glGetError itself is not allowed either (it is not in the list of 2.6.3);
     * the first error wins, so the INVALID_ENUM from glEnable is what is seen. */
    CHECK_ERR(GL_INVALID_ENUM, glEnable(0xFFFF); glBegin(GL_POINTS); (void)glGetError(); glEnd());
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    enables();
    depth_cull_face();
    hints();
    viewport_scissor();
    widths();
    clear_and_masks();
    queries();
    first_error();
    inside_begin_end();
    t_teardown(ctx);
    return t_finish();
}
