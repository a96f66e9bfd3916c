/* attrib_stack.c — glPushAttrib/glPopAttrib restore exactly the groups named
 * by the mask (OpenGL 1.5 specification, 6.1.14, and the "attribute" column
 * of the state tables in 6.2), glPushClientAttrib/glPopClientAttrib, and stack over/underflow. */
#include "check.h"

static const float red[4] = { 1, 0, 0, 1 }, green[4] = { 0, 1, 0, 1 };

static void lighting_bit(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT2);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, red);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 45);
    glMaterialfv(GL_FRONT, GL_SPECULAR, red);
    glMaterialf(GL_BACK, GL_SHININESS, 10);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, red);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glShadeModel(GL_FLAT);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_LIGHTING_BIT));
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, 1);

    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT2);
    glEnable(GL_LIGHT3);
    glEnable(GL_COLOR_MATERIAL);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, green);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180);
    glMaterialfv(GL_FRONT, GL_SPECULAR, green);
    glMaterialf(GL_BACK, GL_SHININESS, 20);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, green);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    glShadeModel(GL_SMOOTH);
    glPointSize(5); /* not in GL_LIGHTING_BIT */

    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, 0);
    CHECK_ENABLED(GL_LIGHTING, GL_TRUE);
    CHECK_ENABLED(GL_LIGHT2, GL_TRUE);
    CHECK_ENABLED(GL_LIGHT3, GL_FALSE);
    CHECK_ENABLED(GL_COLOR_MATERIAL, GL_FALSE);
    CHECK_LIGHT(GL_LIGHT2, GL_DIFFUSE, 1, 0, 0, 1);
    CHECK_LIGHT(GL_LIGHT2, GL_SPOT_CUTOFF, 45);
    CHECK_MAT(GL_FRONT, GL_SPECULAR, 1, 0, 0, 1);
    CHECK_MAT(GL_BACK, GL_SHININESS, 10);
    CHECK_GETF(GL_LIGHT_MODEL_AMBIENT, 1, 0, 0, 1);
    CHECK_GETI(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    CHECK_GETI(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    CHECK_GETI(GL_COLOR_MATERIAL_FACE, GL_FRONT);
    CHECK_GETI(GL_COLOR_MATERIAL_PARAMETER, GL_EMISSION);
    CHECK_GETI(GL_SHADE_MODEL, GL_FLAT);
    CHECK_GETF(GL_POINT_SIZE, 5);
    glPointSize(1);
    /* Back to the defaults, so later raster positions are not lit. */
    static const float black[4] = { 0, 0, 0, 1 }, spec0[4] = { 0, 0, 0, 1 },
                       amb[4] = { 0.2f, 0.2f, 0.2f, 1 };
    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT2);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, black);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec0);
    glMaterialf(GL_BACK, GL_SHININESS, 0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glShadeModel(GL_SMOOTH);
}

static void enable_bit(void)
{
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CLIP_PLANE2);
    glDisable(GL_DITHER);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_ENABLE_BIT));
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CLIP_PLANE2);
    glEnable(GL_DITHER);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_LINE_STIPPLE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_LIGHT5);
    glDepthFunc(GL_GREATER); /* not in GL_ENABLE_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_ENABLED(GL_DEPTH_TEST, GL_TRUE);
    CHECK_ENABLED(GL_CLIP_PLANE2, GL_TRUE);
    CHECK_ENABLED(GL_DITHER, GL_FALSE);
    CHECK_ENABLED(GL_CULL_FACE, GL_FALSE);
    CHECK_ENABLED(GL_NORMALIZE, GL_FALSE);
    CHECK_ENABLED(GL_SCISSOR_TEST, GL_FALSE);
    CHECK_ENABLED(GL_LINE_STIPPLE, GL_FALSE);
    CHECK_ENABLED(GL_POLYGON_OFFSET_FILL, GL_FALSE);
    /* Table 6.10 lists the LIGHTi enables under "lighting/enable", so
     * GL_ENABLE_BIT restores them too; Mesa 22.3.6 restores them only
     * through GL_LIGHTING_BIT. */
    SPEC_ONLY(CHECK_ENABLED(GL_LIGHT5, GL_FALSE));
    glDisable(GL_LIGHT5);
    CHECK_GETI(GL_DEPTH_FUNC, GL_GREATER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CLIP_PLANE2);
    glEnable(GL_DITHER);
    glDepthFunc(GL_LESS);
}

static void transform_bit(void)
{
    static const double plane_a[4] = { 1, 2, 3, 4 }, plane_b[4] = { 0, 0, 1, 0 };
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClipPlane(GL_CLIP_PLANE1, plane_a);
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_RESCALE_NORMAL);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_TRANSFORM_BIT));
    glMatrixMode(GL_PROJECTION);
    glClipPlane(GL_CLIP_PLANE1, plane_b);
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1, 2, 3); /* matrices are not attribute state */
    glMatrixMode(GL_TEXTURE);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETI(GL_MATRIX_MODE, GL_MODELVIEW);
    double eq[4] = { 0 };
    glGetClipPlane(GL_CLIP_PLANE1, eq);
    CHECK(eq[0] == 1 && eq[1] == 2 && eq[2] == 3 && eq[3] == 4);
    CHECK_ENABLED(GL_CLIP_PLANE1, GL_TRUE);
    CHECK_ENABLED(GL_RESCALE_NORMAL, GL_TRUE);
    CHECK_ENABLED(GL_NORMALIZE, GL_FALSE);
    CHECK_GETF(GL_MODELVIEW_MATRIX, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1);
    glLoadIdentity();
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_RESCALE_NORMAL);
}

static void viewport_bit(void)
{
    glViewport(1, 2, 30, 40);
    glDepthRange(0.25, 0.75);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_VIEWPORT_BIT));
    glViewport(0, 0, 5, 5);
    glDepthRange(0, 0.5);
    glScissor(1, 1, 2, 2); /* not in GL_VIEWPORT_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETI(GL_VIEWPORT, 1, 2, 30, 40);
    CHECK_GETF(GL_DEPTH_RANGE, 0.25f, 0.75f);
    CHECK_GETI(GL_SCISSOR_BOX, 1, 1, 2, 2);
    glViewport(0, 0, T_W, T_H);
    glDepthRange(0, 1);
    glScissor(0, 0, T_W, T_H);
}

static void depth_buffer_bit(void)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glClearDepth(0.5);
    glDepthMask(GL_FALSE);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_DEPTH_BUFFER_BIT));
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClearDepth(0.25);
    glDepthMask(GL_TRUE);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE); /* not in GL_DEPTH_BUFFER_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_ENABLED(GL_DEPTH_TEST, GL_TRUE);
    CHECK_GETI(GL_DEPTH_FUNC, GL_LEQUAL);
    CHECK_GETF(GL_DEPTH_CLEAR_VALUE, 0.5f);
    CHECK_GETI(GL_DEPTH_WRITEMASK, GL_FALSE);
    CHECK_GETI(GL_COLOR_WRITEMASK, GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepth(1);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void polygon_bit(void)
{
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPolygonOffset(2, 3);
    glEnable(GL_POLYGON_OFFSET_LINE);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_POLYGON_BIT));
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonOffset(0, 0);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glEnable(GL_POLYGON_SMOOTH);
    glEnable(GL_POLYGON_STIPPLE);
    glLineWidth(3); /* not in GL_POLYGON_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_ENABLED(GL_CULL_FACE, GL_TRUE);
    CHECK_GETI(GL_CULL_FACE_MODE, GL_FRONT);
    CHECK_GETI(GL_FRONT_FACE, GL_CW);
    CHECK_GETI(GL_POLYGON_MODE, GL_LINE, GL_POINT);
    CHECK_GETF(GL_POLYGON_OFFSET_FACTOR, 2);
    CHECK_GETF(GL_POLYGON_OFFSET_UNITS, 3);
    CHECK_ENABLED(GL_POLYGON_OFFSET_LINE, GL_TRUE);
    CHECK_ENABLED(GL_POLYGON_SMOOTH, GL_FALSE);
    CHECK_ENABLED(GL_POLYGON_STIPPLE, GL_FALSE);
    CHECK_GETF(GL_LINE_WIDTH, 3);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonOffset(0, 0);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glLineWidth(1);
}

static void current_bit(void)
{
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glNormal3f(1, 0, 0);
    glTexCoord4f(1, 2, 3, 4);
    glEdgeFlag(GL_FALSE);
    glRasterPos2f(0, 0); /* window (T_W/2, T_H/2), latches the color above */
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_CURRENT_BIT));
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    glTexCoord4f(0, 0, 0, 1);
    glEdgeFlag(GL_TRUE);
    glRasterPos2f(-1, -1);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_CURRENT_COLOR, 0.25f, 0.5f, 0.75f, 1);
    CHECK_GETF(GL_CURRENT_NORMAL, 1, 0, 0);
    CHECK_GETF(GL_CURRENT_TEXTURE_COORDS, 1, 2, 3, 4);
    CHECK_GETI(GL_EDGE_FLAG, GL_FALSE);
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, T_W / 2.0f, T_H / 2.0f, 0.5f, 1);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.25f, 0.5f, 0.75f, 1);
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    glTexCoord4f(0, 0, 0, 1);
    glEdgeFlag(GL_TRUE);
    glRasterPos4f(-1, -1, -1, 1);
}

static void color_buffer_bit(void)
{
    glClearColor(0.5f, 0.25f, 0.125f, 1);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glDisable(GL_DITHER);
    glDrawBuffer(GL_BACK);
    glClearIndex(5);
    glIndexMask(0x0f);
    glReadBuffer(GL_BACK); /* GL_PIXEL_MODE_BIT: not restored here */
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_COLOR_BUFFER_BIT));
    glDrawBuffer(GL_NONE);
    glClearIndex(0);
    glIndexMask(0xff);
    glReadBuffer(GL_FRONT);
    glClearColor(0, 0, 0, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glEnable(GL_DITHER);
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE); /* not in GL_COLOR_BUFFER_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_COLOR_CLEAR_VALUE, 0.5f, 0.25f, 0.125f, 1);
    CHECK_GETI(GL_COLOR_WRITEMASK, GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    CHECK_ENABLED(GL_ALPHA_TEST, GL_TRUE);
    CHECK_GETI(GL_ALPHA_TEST_FUNC, GL_GREATER);
    CHECK_GETF(GL_ALPHA_TEST_REF, 0.5f);
    CHECK_ENABLED(GL_COLOR_LOGIC_OP, GL_TRUE);
    CHECK_GETI(GL_LOGIC_OP_MODE, GL_XOR);
    CHECK_ENABLED(GL_DITHER, GL_FALSE);
    CHECK_ENABLED(GL_BLEND, GL_FALSE);
    CHECK_GETI(GL_DRAW_BUFFER, GL_BACK);
    CHECK_GETI(GL_INDEX_CLEAR_VALUE, 5);
    CHECK_GETI(GL_INDEX_WRITEMASK, 0x0f);
    CHECK_GETI(GL_READ_BUFFER, GL_FRONT);
    CHECK_GETI(GL_DEPTH_WRITEMASK, GL_FALSE);
    glDrawBuffer(GL_FRONT);
    glClearIndex(0);
    glIndexMask(0xffffffffu);
    glClearColor(0, 0, 0, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glEnable(GL_DITHER);
    glDepthMask(GL_TRUE);
}

static void scissor_point_line_hint_bits(void)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(3, 4, 5, 6);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_SCISSOR_BIT));
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glViewport(0, 0, 1, 1); /* not in GL_SCISSOR_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_ENABLED(GL_SCISSOR_TEST, GL_TRUE);
    CHECK_GETI(GL_SCISSOR_BOX, 3, 4, 5, 6);
    CHECK_GETI(GL_VIEWPORT, 0, 0, 1, 1);
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, T_W, T_H);
    glViewport(0, 0, T_W, T_H);

    glPointSize(4);
    glEnable(GL_POINT_SMOOTH);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_POINT_BIT));
    glPointSize(7);
    glDisable(GL_POINT_SMOOTH);
    glLineWidth(7); /* not in GL_POINT_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_POINT_SIZE, 4);
    CHECK_ENABLED(GL_POINT_SMOOTH, GL_TRUE);
    CHECK_GETF(GL_LINE_WIDTH, 7);
    glPointSize(1);
    glDisable(GL_POINT_SMOOTH);
    glLineWidth(1);

    glLineWidth(2);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(3, 0x00FF);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_LINE_BIT));
    glLineWidth(1);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xFFFF);
    glPointSize(9); /* not in GL_LINE_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_LINE_WIDTH, 2);
    CHECK_ENABLED(GL_LINE_SMOOTH, GL_TRUE);
    CHECK_ENABLED(GL_LINE_STIPPLE, GL_TRUE);
    CHECK_GETI(GL_LINE_STIPPLE_REPEAT, 3);
    CHECK_GETI(GL_LINE_STIPPLE_PATTERN, 0x00FF);
    CHECK_GETF(GL_POINT_SIZE, 9);
    glLineWidth(1);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xFFFF);
    glPointSize(1);

    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_HINT_BIT));
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETI(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    CHECK_GETI(GL_LINE_SMOOTH_HINT, GL_FASTEST);
    CHECK_GETI(GL_POLYGON_SMOOTH_HINT, GL_DONT_CARE);
    CHECK_GETI(GL_POINT_SMOOTH_HINT, GL_DONT_CARE);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE);
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
}

/* Nested pushes pop in order; GL_ALL_ATTRIB_BITS saves every group. */
static void nesting(void)
{
    glPointSize(2);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(3);
    glShadeModel(GL_FLAT);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, 2);
    glPointSize(4);
    glShadeModel(GL_SMOOTH);
    glViewport(0, 0, 1, 1);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_POINT_SIZE, 3);
    CHECK_GETI(GL_SHADE_MODEL, GL_FLAT);
    CHECK_GETI(GL_VIEWPORT, 0, 0, T_W, T_H);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETF(GL_POINT_SIZE, 2);
    CHECK_GETI(GL_SHADE_MODEL, GL_FLAT); /* not saved by the first push */
    glPointSize(1);
    glShadeModel(GL_SMOOTH);
}

static void overflow_underflow(void)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
    CHECK(max >= 16);
    CHECK_ERR(GL_STACK_UNDERFLOW, glPopAttrib());
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, 0);
    for (GLint i = 0; i < max; i++)
        glPushAttrib(GL_POINT_BIT);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, max);
    glPointSize(6);
    CHECK_ERR(GL_STACK_OVERFLOW, glPushAttrib(GL_POINT_BIT));
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, max);
    for (GLint i = 0; i < max; i++)
        glPopAttrib();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK_GETF(GL_POINT_SIZE, 1);
    CHECK_ERR(GL_STACK_UNDERFLOW, glPopAttrib());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPushAttrib(GL_POINT_BIT); glEnd());
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, 0);
}

static void client_attrib(void)
{
    static const float verts[8] = { 0 };
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    glVertexPointer(2, GL_FLOAT, 8, verts);
    glEnableClientState(GL_VERTEX_ARRAY);
    CHECK_ERR(GL_NO_ERROR, glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
    CHECK_GETI(GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glDisableClientState(GL_VERTEX_ARRAY); /* not in GL_CLIENT_PIXEL_STORE_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopClientAttrib());
    CHECK_GETI(GL_CLIENT_ATTRIB_STACK_DEPTH, 0);
    CHECK_GETI(GL_UNPACK_ALIGNMENT, 1);
    CHECK_GETI(GL_PACK_ROW_LENGTH, 7);
    CHECK_GETI(GL_PACK_SWAP_BYTES, GL_TRUE);
    CHECK_ENABLED(GL_VERTEX_ARRAY, GL_FALSE);

    glEnableClientState(GL_VERTEX_ARRAY);
    CHECK_ERR(GL_NO_ERROR, glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT));
    glDisableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(4, GL_SHORT, 0, NULL);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2); /* not in GL_CLIENT_VERTEX_ARRAY_BIT */
    CHECK_ERR(GL_NO_ERROR, glPopClientAttrib());
    CHECK_ENABLED(GL_VERTEX_ARRAY, GL_TRUE);
    CHECK_ENABLED(GL_COLOR_ARRAY, GL_FALSE);
    CHECK_GETI(GL_VERTEX_ARRAY_SIZE, 2);
    CHECK_GETI(GL_VERTEX_ARRAY_TYPE, GL_FLOAT);
    CHECK_GETI(GL_VERTEX_ARRAY_STRIDE, 8);
    void *p = NULL;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (const void *)verts);
    CHECK_GETI(GL_UNPACK_ALIGNMENT, 2);

    /* Client and server stacks are separate. */
    glPushAttrib(GL_POINT_BIT);
    CHECK_ERR(GL_STACK_UNDERFLOW, glPopClientAttrib());
    CHECK_GETI(GL_ATTRIB_STACK_DEPTH, 1);
    glPopAttrib();

    GLint max = 0;
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
    CHECK(max >= 16);
    for (GLint i = 0; i < max; i++)
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK_ERR(GL_STACK_OVERFLOW, glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
    CHECK_GETI(GL_CLIENT_ATTRIB_STACK_DEPTH, max);
    for (GLint i = 0; i < max; i++)
        glPopClientAttrib();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK_ERR(GL_STACK_UNDERFLOW, glPopClientAttrib());
    CHECK_GETI(GL_CLIENT_ATTRIB_STACK_DEPTH, 0);

    glDisableClientState(GL_VERTEX_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    lighting_bit();
    enable_bit();
    transform_bit();
    viewport_bit();
    depth_buffer_bit();
    polygon_bit();
    current_bit();
    color_buffer_bit();
    scissor_point_line_hint_bits();
    nesting();
    overflow_underflow();
    client_attrib();
    t_teardown(ctx);
    return t_finish();
}
