/* errors_buffers.c — glDrawBuffer and glReadBuffer (the names a single-buffered OSMesa context
 * accepts, their errors, GL_NONE: colour writes discarded while depth and stencil are still
 * written, colour reads refused), and the colour-index calls an RGBA context accepts without
 * effect: glClearIndex, glIndexMask, glIndex*, glIndexPointer and their state. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#include <string.h>

/* Names and their result in both calls, measured on Mesa 22.3's OSMesa (RGBA, single
 * buffered): every name of the front-left buffer or of a back buffer is accepted and means the
 * one colour buffer; right and auxiliary buffers do not exist (GL_AUX_BUFFERS is 0). */
static const struct {
    GLenum name;
    GLenum err;
} names[] = {
    { GL_FRONT, GL_NO_ERROR },
    { GL_BACK, GL_NO_ERROR },
    { GL_LEFT, GL_NO_ERROR },
    { GL_FRONT_LEFT, GL_NO_ERROR },
    { GL_BACK_LEFT, GL_NO_ERROR },
    { GL_FRONT_AND_BACK, GL_NO_ERROR },
    { GL_NONE, GL_NO_ERROR },
    { GL_RIGHT, GL_INVALID_OPERATION },
    { GL_FRONT_RIGHT, GL_INVALID_OPERATION },
    { GL_BACK_RIGHT, GL_INVALID_OPERATION },
    { GL_AUX0, GL_INVALID_OPERATION },
    { GL_AUX3, GL_INVALID_OPERATION },
    { GL_AUX3 + 1, GL_INVALID_ENUM },
    { GL_TEXTURE_2D, GL_INVALID_ENUM },
    { GL_RGBA, GL_INVALID_ENUM },
    { 0x1234, GL_INVALID_ENUM },
};

static void buffer_names(void)
{
    CHECK_GETI(GL_DRAW_BUFFER, GL_FRONT);
    CHECK_GETI(GL_READ_BUFFER, GL_FRONT);
    CHECK_GETI(GL_DOUBLEBUFFER, GL_FALSE);
    CHECK_GETI(GL_AUX_BUFFERS, 0);
    for (size_t i = 0; i < T_COUNT(names); i++) {
        t_item = (long)names[i].name;
        glDrawBuffer(GL_FRONT);
        glReadBuffer(GL_FRONT);
        CHECK_ERR(names[i].err, glDrawBuffer(names[i].name));
        CHECK_GETI(GL_DRAW_BUFFER, names[i].err == GL_NO_ERROR ? (int)names[i].name : GL_FRONT);
        CHECK_ERR(names[i].err, glReadBuffer(names[i].name));
        CHECK_GETI(GL_READ_BUFFER, names[i].err == GL_NO_ERROR ? (int)names[i].name : GL_FRONT);
        CHECK_GETI(GL_DRAW_BUFFER, names[i].err == GL_NO_ERROR ? (int)names[i].name : GL_FRONT);
    }
    t_item = T_NO_ITEM;
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glDrawBuffer(GL_BACK); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glReadBuffer(GL_BACK); glEnd());
    CHECK_GETI(GL_DRAW_BUFFER, GL_FRONT);
    CHECK_GETI(GL_READ_BUFFER, GL_FRONT);
}

static void read_rgba(int x, int y, GLubyte *p)
{
    memset(p, 0x5A, 4);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
}

/* glDrawBuffer(GL_NONE): no colour is written by clears, primitives, pixel rectangles or
 * bitmaps; depth and stencil are (spec 4.2.1). GL_BACK draws into the one buffer, as Mesa. */
static void draw_none(void)
{
    GLubyte p[4];
    glClearColor(0, 0, 1, 1);
    glClearDepth(1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    CHECK_ERR(GL_NO_ERROR, glDrawBuffer(GL_NONE));
    glClearColor(0, 1, 0, 1);
    glClearStencil(3);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 9, 0xff);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glColor3f(1, 0, 0);
    glRectf(-1, -1, 1, 1); /* z = 0: depth 0.5 */
    glDisable(GL_STENCIL_TEST);
    static const GLubyte white[4] = { 255, 255, 255, 255 };
    glWindowPos2i(2, 2);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    static const GLubyte bits[1] = { 0x80 };
    glWindowPos2i(3, 3);
    glBitmap(1, 1, 0, 0, 0, 0, bits);
    glDisable(GL_DEPTH_TEST);
    t_drain(__FILE__, __LINE__);
    read_rgba(0, 0, p);
    CHECK(p[0] == 0 && p[1] == 0 && p[2] == 255 && p[3] == 255); /* the first clear's blue */
    read_rgba(2, 2, p);
    CHECK(p[0] == 0 && p[1] == 0 && p[2] == 255);
    read_rgba(3, 3, p);
    CHECK(p[0] == 0 && p[1] == 0 && p[2] == 255);
    GLfloat z = -1;
    glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    CHECK(t_close(z, 0.5f));
    GLubyte s = 0;
    glReadPixels(5, 5, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    CHECK(s == 9);
    glReadPixels(T_W - 1, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    CHECK(s == 9);
    /* Colour reads still work: the read buffer is GL_FRONT. */
    CHECK_ERR(GL_NO_ERROR, read_rgba(1, 1, p));
    /* GL_BACK, GL_FRONT_AND_BACK and GL_LEFT all draw into the one buffer. */
    static const GLenum ones[] = { GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_BACK_LEFT, GL_FRONT };
    for (size_t i = 0; i < T_COUNT(ones); i++) {
        t_item = (long)ones[i];
        glDrawBuffer(ones[i]);
        glClearColor((float)i / 8.0f, 1, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        read_rgba(4, 4, p);
        CHECK(p[0] == (GLubyte)(i * 255 / 8 + (i * 255 % 8 >= 4)) && p[1] == 255 && p[2] == 0);
    }
    t_item = T_NO_ITEM;
    glClearColor(0, 0, 0, 0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glColor3f(1, 1, 1);
}

/* glReadBuffer(GL_NONE): colour reads and copies have no source, GL_INVALID_OPERATION (GL 3.0,
 * Mesa); depth and stencil reads and copies are unaffected. */
static void read_none(void)
{
    GLubyte p[4] = { 0, 0, 0, 0 };
    GLfloat z;
    CHECK_ERR(GL_NO_ERROR, glReadBuffer(GL_NONE));
    CHECK_ERR(GL_INVALID_OPERATION, glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
    CHECK_ERR(GL_INVALID_OPERATION, glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_FLOAT, p));
    CHECK_ERR(GL_INVALID_OPERATION, glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, p));
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z));
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, p));
    glWindowPos2i(1, 1);
    CHECK_ERR(GL_INVALID_OPERATION, glCopyPixels(0, 0, 1, 1, GL_COLOR));
    CHECK_ERR(GL_NO_ERROR, glCopyPixels(0, 0, 1, 1, GL_DEPTH));
    CHECK_ERR(GL_NO_ERROR, glCopyPixels(0, 0, 1, 1, GL_STENCIL));
    /* Mesa 22.3 crashes in glCopyTexImage2D with no read buffer: the spec's error only. */
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    SPEC_ONLY(CHECK_ERR(GL_INVALID_OPERATION,
                        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0)));
    glReadBuffer(GL_FRONT);
    CHECK_ERR(GL_NO_ERROR, glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    glReadBuffer(GL_NONE);
    SPEC_ONLY(CHECK_ERR(GL_INVALID_OPERATION,
                        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2)));
    glReadBuffer(GL_FRONT);
    CHECK_ERR(GL_NO_ERROR, glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2));
    glDeleteTextures(1, &t);
    CHECK_ERR(GL_NO_ERROR, glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p));
}

/* The draw buffer is GL_COLOR_BUFFER_BIT state, the read buffer GL_PIXEL_MODE_BIT state
 * (the spec's state tables; Mesa agrees), and both are recorded in display lists. */
static void buffer_state(void)
{
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_BACK);
    glPopAttrib();
    CHECK_GETI(GL_DRAW_BUFFER, GL_FRONT);
    CHECK_GETI(GL_READ_BUFFER, GL_BACK);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glReadBuffer(GL_NONE);
    glDrawBuffer(GL_BACK);
    glPopAttrib();
    CHECK_GETI(GL_READ_BUFFER, GL_BACK);
    CHECK_GETI(GL_DRAW_BUFFER, GL_BACK);
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);

    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_FRONT_LEFT);
    glDrawBuffer(GL_AUX2); /* recorded; the error is raised when the list runs */
    glEndList();
    CHECK_ERR(GL_NO_ERROR, (void)0);
    CHECK_GETI(GL_DRAW_BUFFER, GL_FRONT);
    CHECK_ERR(GL_INVALID_OPERATION, glCallList(l));
    CHECK_GETI(GL_DRAW_BUFFER, GL_NONE);
    CHECK_GETI(GL_READ_BUFFER, GL_FRONT_LEFT);
    glDeleteLists(l, 1);
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
}

/* Colour-index state in an RGBA context (spec 2.7, 4.2.2, 4.2.3 and the state tables):
 * accepted, kept, no effect on rendering. */
static void color_index(void)
{
    CHECK_GETI(GL_INDEX_MODE, GL_FALSE);
    CHECK_GETI(GL_RGBA_MODE, GL_TRUE);
    CHECK_GETI(GL_INDEX_BITS, 0);
    CHECK_GETF(GL_INDEX_CLEAR_VALUE, 0);
    CHECK_GETI(GL_INDEX_WRITEMASK, -1);
    CHECK_GETF(GL_CURRENT_INDEX, 1);
    CHECK_GETI(GL_INDEX_SHIFT, 0);
    CHECK_GETI(GL_INDEX_OFFSET, 0);

    CHECK_ERR(GL_NO_ERROR, glClearIndex(3.7f)); /* kept as an integer, as Mesa */
    CHECK_GETF(GL_INDEX_CLEAR_VALUE, 3);
    CHECK_ERR(GL_NO_ERROR, glClearIndex(-2.5f));
    CHECK_GETI(GL_INDEX_CLEAR_VALUE, -2);
    CHECK_ERR(GL_NO_ERROR, glIndexMask(0x1234));
    CHECK_GETI(GL_INDEX_WRITEMASK, 0x1234);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glClearIndex(1); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glIndexMask(1); glEnd());
    CHECK_GETI(GL_INDEX_CLEAR_VALUE, -2);
    CHECK_GETI(GL_INDEX_WRITEMASK, 0x1234);
    /* glIndex is legal between glBegin and glEnd. */
    CHECK_ERR(GL_NO_ERROR, glBegin(GL_POINTS); glIndexf(5); glEnd());
    CHECK_GETF(GL_CURRENT_INDEX, 5);
    glIndexub(200);
    CHECK_GETF(GL_CURRENT_INDEX, 200);
    glIndexs(-3);
    CHECK_GETF(GL_CURRENT_INDEX, -3);
    glIndexd(2.75);
    CHECK_GETF(GL_CURRENT_INDEX, 2.75f);
    CHECK_GETI(GL_CURRENT_INDEX, 3);
    static const GLint iv[1] = { 17 };
    glIndexiv(iv);
    CHECK_GETF(GL_CURRENT_INDEX, 17);

    /* The clear index is GL_COLOR_BUFFER_BIT state, like the index write mask; the current
     * index GL_CURRENT_BIT state. */
    glClearIndex(7);
    glIndexMask(0xf0);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearIndex(9);
    glIndexMask(0x3);
    glPopAttrib();
    CHECK_GETF(GL_INDEX_CLEAR_VALUE, 7);
    CHECK_GETI(GL_INDEX_WRITEMASK, 0xf0);
    glIndexf(4);
    glPushAttrib(GL_CURRENT_BIT);
    glIndexf(8);
    glPopAttrib();
    CHECK_GETF(GL_CURRENT_INDEX, 4);

    /* No effect on RGBA rendering: glClear uses the clear colour whatever the clear index and
     * index mask are. */
    GLubyte p[4];
    glClearColor(0, 1, 0, 1);
    glClearIndex(3);
    glIndexMask(0);
    glClear(GL_COLOR_BUFFER_BIT);
    read_rgba(0, 0, p);
    CHECK(p[0] == 0 && p[1] == 255 && p[2] == 0 && p[3] == 255);

    /* Recorded in lists. Mesa 22.3 replays glClearIndex with the float's bits read as an
     * integer (11.0 reads back as 1093664768). */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glClearIndex(11);
    glIndexMask(0x55);
    glIndexi(12);
    glEndList();
    CHECK_GETF(GL_INDEX_CLEAR_VALUE, 3);
    CHECK_GETF(GL_CURRENT_INDEX, 4);
    CHECK_ERR(GL_NO_ERROR, glCallList(l));
    SPEC_ONLY(CHECK_GETF(GL_INDEX_CLEAR_VALUE, 11));
    CHECK_GETI(GL_INDEX_WRITEMASK, 0x55);
    CHECK_GETF(GL_CURRENT_INDEX, 12);
    glDeleteLists(l, 1);

    /* The index array: client state, queries, client attribute group. */
    static const GLubyte idx[4] = { 1, 2, 3, 4 };
    CHECK_GETI(GL_INDEX_ARRAY_TYPE, GL_FLOAT);
    CHECK_ERR(GL_NO_ERROR, glIndexPointer(GL_UNSIGNED_BYTE, 2, idx));
    CHECK_ERR(GL_INVALID_ENUM, glIndexPointer(GL_BYTE, 0, idx));
    CHECK_GETI(GL_INDEX_ARRAY_TYPE, GL_UNSIGNED_BYTE);
    CHECK_GETI(GL_INDEX_ARRAY_STRIDE, 2);
    GLvoid *ptr = NULL;
    glGetPointerv(GL_INDEX_ARRAY_POINTER, &ptr);
    CHECK(ptr == idx);
    CHECK_ENABLED(GL_INDEX_ARRAY, GL_FALSE);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_INDEX_ARRAY);
    CHECK_ENABLED(GL_INDEX_ARRAY, GL_TRUE);
    glIndexPointer(GL_SHORT, 0, NULL);
    glPopClientAttrib();
    CHECK_ENABLED(GL_INDEX_ARRAY, GL_FALSE);
    CHECK_GETI(GL_INDEX_ARRAY_TYPE, GL_UNSIGNED_BYTE);
    glIndexPointer(GL_FLOAT, 0, NULL);

    glClearIndex(0);
    glIndexMask(0xffffffffu);
    glIndexf(1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    buffer_names();
    draw_none();
    read_none();
    buffer_state();
    color_index();
    t_teardown(ctx);
    return t_finish();
}
