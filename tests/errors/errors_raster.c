/* errors_raster.c — the current raster position (spec 2.13): glRasterPos and glWindowPos
 * values (position, w, validity, colour, secondary colour, texture coordinates, distance,
 * index), clipping by the view volume and user planes, lighting, the depth range, the
 * attribute stack (GL_CURRENT_BIT) and display lists. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#ifndef GL_CURRENT_RASTER_SECONDARY_COLOR
#define GL_CURRENT_RASTER_SECONDARY_COLOR 0x845F
#endif

/* Initial values (tables 6.5, 6.17). */
static void defaults(void)
{
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 0, 0, 0, 1);
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 1, 1, 1, 1);
    CHECK_GETF(GL_CURRENT_RASTER_SECONDARY_COLOR, 0, 0, 0, 1);
    CHECK_GETF(GL_CURRENT_RASTER_TEXTURE_COORDS, 0, 0, 0, 1);
    CHECK_GETF(GL_CURRENT_RASTER_DISTANCE, 0);
    CHECK_GETF(GL_CURRENT_RASTER_INDEX, 1);
    CHECK_GETF(GL_ZOOM_X, 1);
    CHECK_GETF(GL_ZOOM_Y, 1);
    CHECK_GETF(GL_RED_SCALE, 1);
    CHECK_GETF(GL_ALPHA_BIAS, 0);
    CHECK_GETF(GL_DEPTH_SCALE, 1);
    CHECK_GETF(GL_DEPTH_BIAS, 0);
    CHECK_GETI(GL_INDEX_SHIFT, 0);
    CHECK_GETI(GL_INDEX_OFFSET, 0);
    CHECK_GETI(GL_MAP_COLOR, GL_FALSE);
    CHECK_GETI(GL_MAP_STENCIL, GL_FALSE);
    CHECK_GETF(GL_ACCUM_CLEAR_VALUE, 0, 0, 0, 0);
}

static void raster_values(void)
{
    /* Object (0.5, -0.5, 0.5) with identity matrices: window ((0.5+1)/2 T_W, (-0.5+1)/2 T_H,
     * (0.5+1)/2), w 1. */
    CHECK_ERR(GL_NO_ERROR, glRasterPos3f(0.5f, -0.5f, 0.5f));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 0.75f * T_W, 0.25f * T_H, 0.75f, 1);
    /* w is the clip w; x, y, z are divided by it. */
    CHECK_ERR(GL_NO_ERROR, glRasterPos4f(0.5f, 0.5f, 0, 2));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 0.625f * T_W, 0.625f * T_H, 0.5f, 2);
    /* Integer and double forms, 2/3/4 components. */
    CHECK_ERR(GL_NO_ERROR, glRasterPos2i(1, 1));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, T_W, T_H, 0.5f, 1);
    CHECK_ERR(GL_NO_ERROR, glRasterPos3d(-1, 0, 1));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 0, T_H / 2.0f, 1, 1);
    const GLshort sv[4] = { 0, 0, 0, 1 };
    CHECK_ERR(GL_NO_ERROR, glRasterPos4sv(sv));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, T_W / 2.0f, T_H / 2.0f, 0.5f, 1);

    /* Colour, secondary colour and texture coordinates come from the current values;
     * texture coordinates go through the texture matrix. */
    glColor4f(0.25f, 0.5f, 0.75f, 0.5f);
    glSecondaryColor3f(0.1f, 0.2f, 0.3f);
    glIndexf(7);
    glTexCoord4f(1, 2, 3, 1);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0, 0);
    glMatrixMode(GL_MODELVIEW);
    CHECK_ERR(GL_NO_ERROR, glRasterPos2f(0, 0));
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.25f, 0.5f, 0.75f, 0.5f);
    CHECK_GETF(GL_CURRENT_RASTER_SECONDARY_COLOR, 0.1f, 0.2f, 0.3f, 1);
    CHECK_GETF(GL_CURRENT_RASTER_TEXTURE_COORDS, 1.5f, 2, 3, 1);
    CHECK_GETF(GL_CURRENT_RASTER_INDEX, 1); /* colour-index state: an RGBA context keeps 1 */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    /* The raster colour is latched: a later glColor does not change it. */
    glColor4f(1, 1, 1, 1);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.25f, 0.5f, 0.75f, 0.5f);

    /* Distance: the eye-space distance (Mesa: the true length, not |z|). */
    glTranslatef(0, 0, -0.5f);
    glRasterPos3f(0.3f, 0.4f, 0);
    CHECK_GETF(GL_CURRENT_RASTER_DISTANCE, 0.70710677f);
    glLoadIdentity();
    /* With GL_FOG_COORDINATE as the source: the current fog coordinate. */
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogCoordf(3.5f);
    glRasterPos2f(0, 0);
    CHECK_GETF(GL_CURRENT_RASTER_DISTANCE, 3.5f);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glFogCoordf(0);
    glSecondaryColor3f(0, 0, 0);
    glTexCoord4f(0, 0, 0, 1);
    glIndexf(1);
}

static void clipping(void)
{
    /* Outside the view volume in x, y, z, or behind a user clip plane: invalid; the position
     * and colour keep their last values. */
    static const float out[][4] = {
        { 1.5f, 0, 0, 1 }, { 0, -1.01f, 0, 1 }, { 0, 0, 2, 1 }, { 0, 0, 0, -1 }, { 1, 1, 1, 0.5f },
    };
    for (size_t i = 0; i < T_COUNT(out); i++) {
        t_item = (long)i;
        glColor3f(0, 1, 0);
        glRasterPos2f(0, 0);
        glColor3f(1, 0, 0);
        CHECK_ERR(GL_NO_ERROR, glRasterPos4fv(out[i]));
        CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_FALSE);
        CHECK_GETF(GL_CURRENT_RASTER_POSITION, T_W / 2.0f, T_H / 2.0f, 0.5f, 1);
        CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0, 1, 0, 1);
    }
    t_item = T_NO_ITEM;
    /* The boundary itself is inside. */
    CHECK_ERR(GL_NO_ERROR, glRasterPos3f(1, -1, 1));
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE);
    const GLdouble plane[4] = { 1, 0, 0, 0 }; /* keeps x >= 0 */
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glRasterPos2f(-0.25f, 0);
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_FALSE);
    glRasterPos2f(0.25f, 0);
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE);
    glDisable(GL_CLIP_PLANE0);
    glColor3f(1, 1, 1);
    glRasterPos2f(0, 0);
}

static void lighting(void)
{
    /* Lit with the current normal and the front material: one white directional light along
     * +z, normal +z: ambient 0.2 * 0.2 (scene) + diffuse 0.8 = 0.84. Facing away: ambient only. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glRasterPos2f(0, 0);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.84f, 0.84f, 0.84f, 1);
    glNormal3f(0, 0, -1);
    glRasterPos2f(0, 0);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.04f, 0.04f, 0.04f, 1);
    /* Separate specular: the specular term goes to the raster secondary colour. */
    const GLfloat spec[4] = { 1, 1, 1, 1 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glNormal3f(0, 0, 1);
    glRasterPos2f(0, 0);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.84f, 0.84f, 0.84f, 1);
    CHECK_GETF(GL_CURRENT_RASTER_SECONDARY_COLOR, 1, 1, 1, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glRasterPos2f(0, 0);
    CHECK_GETF(GL_CURRENT_RASTER_SECONDARY_COLOR, 0, 0, 0, 1);
    const GLfloat nospec[4] = { 0, 0, 0, 1 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, nospec);
    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT0);
    glRasterPos2f(0, 0);
}

static void window_pos(void)
{
    /* Window coordinates as given (not clipped, always valid), z through the depth range
     * after clamping to [0, 1]; current colour even with lighting; distance 0. */
    glEnable(GL_LIGHTING);
    glColor4f(0.5f, 0.25f, 1, 1);
    glRasterPos3f(0, 0, 5);
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_FALSE);
    CHECK_ERR(GL_NO_ERROR, glWindowPos3f(3.5f, 4.25f, 0.5f));
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE);
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 3.5f, 4.25f, 0.5f, 1);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.5f, 0.25f, 1, 1);
    CHECK_GETF(GL_CURRENT_RASTER_DISTANCE, 0);
    glDisable(GL_LIGHTING);
    glDepthRange(0.2, 0.6);
    CHECK_ERR(GL_NO_ERROR, glWindowPos3i(-3, 400, 2));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, -3, 400, 0.6f, 1);
    CHECK_ERR(GL_NO_ERROR, glWindowPos3d(1, 2, -1));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 1, 2, 0.2f, 1);
    glDepthRange(0, 1);
    const GLfloat fv[2] = { 7, 8 };
    CHECK_ERR(GL_NO_ERROR, glWindowPos2fv(fv));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 7, 8, 0, 1);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glWindowPos2f(1, 1); glEnd());
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 7, 8, 0, 1);
    glColor4f(1, 1, 1, 1);
    glRasterPos2f(0, 0);
}

static void stack_and_lists(void)
{
    glColor3f(0.5f, 0.5f, 0.5f);
    glWindowPos2f(5, 6);
    CHECK_ERR(GL_NO_ERROR, glPushAttrib(GL_CURRENT_BIT));
    glColor3f(1, 0, 0);
    glRasterPos3f(0, 0, 9); /* invalid */
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETI(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE);
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 5, 6, 0, 1);
    CHECK_GETF(GL_CURRENT_RASTER_COLOR, 0.5f, 0.5f, 0.5f, 1);

    /* Listed raster positions, zoom and transfer run when the list is called, not before. */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glRasterPos2f(0, 0);
    glWindowPos2f(9, 10);
    glPixelZoom(2, 3);
    glPixelTransferi(GL_INDEX_OFFSET, 4);
    glEndList();
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 5, 6, 0, 1);
    CHECK_GETF(GL_ZOOM_X, 1);
    CHECK_GETI(GL_INDEX_OFFSET, 0);
    CHECK_ERR(GL_NO_ERROR, glCallList(l));
    CHECK_GETF(GL_CURRENT_RASTER_POSITION, 9, 10, 0, 1);
    CHECK_GETF(GL_ZOOM_X, 2);
    CHECK_GETF(GL_ZOOM_Y, 3);
    CHECK_GETI(GL_INDEX_OFFSET, 4);
    glDeleteLists(l, 1);
    glPixelZoom(1, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glColor3f(1, 1, 1);
    glRasterPos2f(0, 0);
}

/* glDrawPixels and glBitmap in lists: the image is unpacked when the list is compiled (a later
 * change of the client memory or of the unpack store does not matter), drawn when it runs with
 * the pixel transfer and raster position of then; argument errors are raised when it runs. */
static void pixel_lists(void)
{
    GLubyte img[8] = { 255, 0, 0, 255, 0, 255, 0, 255 };
    static const GLubyte bm[1] = { 0x80 };
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glWindowPos2i(3, 3);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); /* the green pixel (skipped 1) */
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); /* client state: not listed, runs now */
    glColor3f(0, 0, 1);
    glWindowPos2i(5, 5);
    glBitmap(1, 1, 0, 0, 2, 0, bm);
    glBitmap(8, 8, 0, 0, 1, 1, NULL); /* moves only */
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEndList();
    /* Errors of listed commands are raised when the list runs (spec 5.4); Mesa 22.3.6 also
     * reports GL_OUT_OF_MEMORY while compiling the negative-width glDrawPixels. */
    GLenum compile_err = glGetError();
    SPEC_ONLY(CHECK(compile_err == GL_NO_ERROR));
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    img[5] = 0; /* too late to change the listed image */
    GLubyte p[4] = { 9, 9, 9, 9 };
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    CHECK(p[0] == 0 && p[1] == 0); /* GL_COMPILE: nothing drawn yet */
    glPixelTransferf(GL_RED_BIAS, 0.5f);
    CHECK_ERR(GL_INVALID_VALUE, glCallList(l));
    glPixelTransferf(GL_RED_BIAS, 0);
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    CHECK(p[0] == 128 && p[1] == 255 && p[2] == 0);
    glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    CHECK(p[0] == 0 && p[1] == 0 && p[2] == 255);
    /* Spec 3.7: a NULL bitmap still moves the raster position; Mesa 22.3.6 skips the move
     * when the NULL bitmap comes from a display list. */
    SPEC_ONLY(CHECK_GETF(GL_CURRENT_RASTER_POSITION, 8, 6, 0, 1));
    glDeleteLists(l, 1);
    glColor3f(1, 1, 1);
    glRasterPos2f(0, 0);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    defaults();
    raster_values();
    clipping();
    lighting();
    window_pos();
    stack_and_lists();
    pixel_lists();
    t_teardown(ctx);
    return t_finish();
}
