/* errors_prim.c — glBegin/glEnd errors, the commands allowed between them,
 * current values set inside them, and raster position. */
#include "check.h"

/* Primitive modes beyond GL_POLYGON (0x0009) do not exist in GL 1.x. */
static const GLenum bad_modes[] = { 0x0010, GL_FRONT, GL_RGBA, 0xFFFF };

static void begin_end(void)
{
    for (size_t i = 0; i < T_COUNT(bad_modes); i++) {
        t_item = (long)bad_modes[i];
        CHECK_ERR(GL_INVALID_ENUM, glBegin(bad_modes[i]));
        /* The failed glBegin did not start a primitive: glEnd is unmatched
         * and state commands work. */
        CHECK_ERR(GL_INVALID_OPERATION, glEnd());
        CHECK_ERR(GL_NO_ERROR, glEnable(GL_CULL_FACE); glDisable(GL_CULL_FACE));
    }
    t_item = T_NO_ITEM;

    /* Spec 2.6.1: mode is one of the ten primitive names, so 0x000A is an
     * INVALID_ENUM in GL 1.5.  Mesa's 4.5 compatibility context takes it as
     * GL_LINES_ADJACENCY: glBegin succeeds and glEnd then fails. */
    SPEC_ONLY(CHECK_ERR(GL_INVALID_ENUM, glBegin(GL_POLYGON + 1));
              CHECK_ERR(GL_INVALID_OPERATION, glEnd()));

    /* Every GL 1.x mode is accepted. */
    for (GLenum m = GL_POINTS; m <= GL_POLYGON; m++) {
        t_item = (long)m;
        CHECK_ERR(GL_NO_ERROR, glBegin(m); glVertex2f(0, 0); glEnd());
    }
    t_item = T_NO_ITEM;

    CHECK_ERR(GL_INVALID_OPERATION, glEnd());
    /* A nested glBegin fails; the outer primitive is still open and the
     * first glEnd closes it, so a second glEnd is unmatched. */
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_TRIANGLES); glBegin(GL_LINES); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glEnd());
    CHECK_ERR(GL_NO_ERROR, glBegin(GL_LINES); glEnd());

    /* Incomplete primitives are discarded silently (2.6.1). */
    CHECK_ERR(GL_NO_ERROR, glBegin(GL_TRIANGLES); glVertex2f(0, 0); glVertex2f(1, 0); glEnd());
    CHECK_ERR(GL_NO_ERROR, glBegin(GL_QUADS); glVertex2f(0, 0); glEnd());
    CHECK_ERR(GL_NO_ERROR, glBegin(GL_POLYGON); glEnd());
}

/* The commands 2.6.3 allows between glBegin and glEnd, and that the current
 * values they set persist afterwards (2.7). */
static void allowed_inside(void)
{
    static const float red[4] = { 1, 0, 0, 1 };
    static const float verts[] = { 0, 0, 1, 0, 0, 1 };

    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glVertex2f(0.5f, 0.5f);
    glEndList();
    CHECK(glGetError() == GL_NO_ERROR);

    glVertexPointer(2, GL_FLOAT, 0, verts);
    glEnableClientState(GL_VERTEX_ARRAY);

    CHECK_ERR(GL_NO_ERROR,
              glBegin(GL_TRIANGLES);
              glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
              glNormal3f(1, 0, 0);
              glTexCoord4f(1, 2, 3, 4);
              glEdgeFlag(GL_FALSE);
              glMaterialfv(GL_FRONT, GL_EMISSION, red);
              glVertex2f(0, 0);
              glIndexi(3);
              glVertex3f(1, 0, 0);
              glVertex4f(0, 1, 0, 1);
              glArrayElement(1);
              glCallList(list);
              glCallLists(1, GL_UNSIGNED_INT, &list);
              glEvalCoord1f(0.5f); glEvalPoint1(0);
              glEnd());
    glDisableClientState(GL_VERTEX_ARRAY);
    CHECK_GETF(GL_CURRENT_COLOR, 0.25f, 0.5f, 0.75f, 1);
    CHECK_GETF(GL_CURRENT_NORMAL, 1, 0, 0);
    CHECK_GETF(GL_CURRENT_TEXTURE_COORDS, 1, 2, 3, 4);
    CHECK_GETI(GL_EDGE_FLAG, GL_FALSE);
    CHECK_MAT(GL_FRONT, GL_EMISSION, 1, 0, 0, 1);
    glDeleteLists(list, 1);

    /* Restore the defaults the other checks assume. */
    static const float black[4] = { 0, 0, 0, 1 };
    glMaterialfv(GL_FRONT, GL_EMISSION, black);
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    glTexCoord4f(0, 0, 0, 1);
    glEdgeFlag(GL_TRUE);
}

/* Commands that 2.6.3 does not list: INVALID_OPERATION, no effect. */
static void not_allowed_inside(void)
{
    float px[4] = { 42, 42, 42, 42 };
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glRasterPos2f(0.5f, 0.5f); glEnd());
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 0, 0, 0, 1);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glRectf(0, 0, 1, 1); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px); glEnd());
    CHECK(px[0] == 42);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPushAttrib(GL_ALL_ATTRIB_BITS); glEnd());
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, 0);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPopAttrib(); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glDrawArrays(GL_POINTS, 0, 1); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glClipPlane(GL_CLIP_PLANE0, (const double[]){ 1, 0, 0, 0 }); glEnd());
    double eq[4] = { 9, 9, 9, 9 };
    glGetClipPlane(GL_CLIP_PLANE0, eq);
    CHECK(eq[0] == 0 && eq[1] == 0 && eq[2] == 0 && eq[3] == 0);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPolygonOffset(1, 1); glEnd());
    CHECK_GETF(GL_POLYGON_OFFSET_FACTOR, 0);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glLineStipple(2, 0x00FF); glEnd());
    CHECK_GETI(GL_LINE_STIPPLE_PATTERN, 0xFFFF);
    const GLubyte *s = (const GLubyte *)"x";
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); s = glGetString(GL_VENDOR); glEnd());
    CHECK(s == NULL);
}

/* glRasterPos transforms like a vertex and stores window coordinates
 * (2.13): object (0,0,0) with identity matrices lands on the viewport
 * centre at depth 0.5 (halfway through the default depth range). */
static void raster_pos(void)
{
    CHECK_ERR(GL_NO_ERROR, glRasterPos2f(0, 0));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, T_W / 2.0f, T_H / 2.0f, 0.5f, 1);
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE);
    /* The current color is latched into the raster color. */
    glColor4f(0, 1, 0, 1);
    CHECK_ERR(GL_NO_ERROR, glRasterPos3f(-1, -1, -1));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 0, 0, 0, 1);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0, 1, 0, 1);
    /* Outside the clip volume the position becomes invalid and keeps its value. */
    CHECK_ERR(GL_NO_ERROR, glRasterPos3f(0, 0, 2));
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_FALSE);
    glRasterPos2f(0, 0);
    glColor4f(1, 1, 1, 1);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    begin_end();
    allowed_inside();
    not_allowed_inside();
    raster_pos();
    t_teardown(ctx);
    return t_finish();
}
