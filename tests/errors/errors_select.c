/* errors_select.c — selection and feedback (OpenGL 1.5 specification, sections 5.2 and 5.3):
 * glRenderMode, glSelectBuffer, the name stack, glFeedbackBuffer and glPassThrough errors, their
 * state (glGet), hit records and overflow, and display-list behaviour of the name stack. */
#include "check.h"

static GLuint sel[64];
static GLfloat fb[256];

/* Before any buffer is given. */
static void no_buffer(void)
{
    CHECK_GETI(GL_RENDER_MODE, GL_RENDER);
    CHECK_GETI(GL_SELECTION_BUFFER_SIZE, 0);
    CHECK_GETI(GL_FEEDBACK_BUFFER_SIZE, 0);
    CHECK_GETI(GL_FEEDBACK_BUFFER_TYPE, GL_2D);
    CHECK_GETI(GL_NAME_STACK_DEPTH, 0);
    CHECK_GETI(GL_MAX_NAME_STACK_DEPTH, 64);
    /* glRenderMode reference page: "GL_INVALID_OPERATION is generated if glRenderMode is called
     * with argument GL_SELECT before glSelectBuffer is called at least once" (and likewise
     * GL_FEEDBACK before glFeedbackBuffer). Mesa enters the mode with an empty buffer. */
    SPEC_ONLY(CHECK_ERR(GL_INVALID_OPERATION, glRenderMode(GL_SELECT));
              CHECK_GETI(GL_RENDER_MODE, GL_RENDER);
              CHECK_ERR(GL_INVALID_OPERATION, glRenderMode(GL_FEEDBACK));
              CHECK_GETI(GL_RENDER_MODE, GL_RENDER));
    /* Name stack commands outside GL_SELECT are ignored, errors included. */
    CHECK_ERR(GL_NO_ERROR, glPopName());
    CHECK_ERR(GL_NO_ERROR, glLoadName(3));
    CHECK_ERR(GL_NO_ERROR, glPushName(3); glInitNames());
    CHECK_GETI(GL_NAME_STACK_DEPTH, 0);
    CHECK_ERR(GL_NO_ERROR, glPassThrough(1.0f));
    GLvoid *p = (GLvoid *)&p;
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    CHECK(p == NULL);
}

static void arguments(void)
{
    GLint r = 5;
    CHECK_ERR(GL_INVALID_ENUM, r = glRenderMode(GL_POINTS));
    CHECK(r == 0);
    CHECK_ERR(GL_INVALID_ENUM, glRenderMode(0));
    CHECK_GETI(GL_RENDER_MODE, GL_RENDER);
    CHECK_ERR(GL_INVALID_VALUE, glSelectBuffer(-1, sel));
    CHECK_GETI(GL_SELECTION_BUFFER_SIZE, 0);
    CHECK_ERR(GL_NO_ERROR, glSelectBuffer(64, sel));
    CHECK_GETI(GL_SELECTION_BUFFER_SIZE, 64);
    GLvoid *p = NULL;
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    CHECK(p == (GLvoid *)sel);

    CHECK_ERR(GL_INVALID_ENUM, glFeedbackBuffer(256, GL_RGB, fb));
    CHECK_ERR(GL_INVALID_VALUE, glFeedbackBuffer(-1, GL_3D, fb));
    CHECK_GETI(GL_FEEDBACK_BUFFER_TYPE, GL_2D);
    CHECK_ERR(GL_NO_ERROR, glFeedbackBuffer(256, GL_3D_COLOR, fb));
    CHECK_GETI(GL_FEEDBACK_BUFFER_SIZE, 256);
    CHECK_GETI(GL_FEEDBACK_BUFFER_TYPE, GL_3D_COLOR);

    /* Inside glBegin/glEnd every one of them is GL_INVALID_OPERATION. */
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); r = glRenderMode(GL_SELECT); glEnd());
    CHECK_GETI(GL_RENDER_MODE, GL_RENDER);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glSelectBuffer(8, sel); glEnd());
    CHECK_GETI(GL_SELECTION_BUFFER_SIZE, 64);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glFeedbackBuffer(8, GL_2D, fb); glEnd());
    CHECK_GETI(GL_FEEDBACK_BUFFER_SIZE, 256);
}

static void name_stack(void)
{
    GLint r;
    CHECK_ERR(GL_NO_ERROR, r = glRenderMode(GL_SELECT));
    CHECK(r == 0);
    CHECK_GETI(GL_RENDER_MODE, GL_SELECT);
    /* The buffer cannot change in GL_SELECT mode. */
    CHECK_ERR(GL_INVALID_OPERATION, glSelectBuffer(8, sel));
    CHECK_GETI(GL_SELECTION_BUFFER_SIZE, 64);
    CHECK_ERR(GL_INVALID_OPERATION, glLoadName(1)); /* empty stack */
    CHECK_ERR(GL_STACK_UNDERFLOW, glPopName());
    for (int i = 0; i < 64; i++)
        glPushName((GLuint)i);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK_GETI(GL_NAME_STACK_DEPTH, 64);
    CHECK_ERR(GL_STACK_OVERFLOW, glPushName(99));
    CHECK_GETI(GL_NAME_STACK_DEPTH, 64);
    CHECK_ERR(GL_NO_ERROR, glPopName(); glPopName());
    CHECK_GETI(GL_NAME_STACK_DEPTH, 62);
    CHECK_ERR(GL_NO_ERROR, glInitNames());
    CHECK_GETI(GL_NAME_STACK_DEPTH, 0);
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPushName(1); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glInitNames(); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glPopName(); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glLoadName(1); glEnd());
    CHECK_GETI(GL_NAME_STACK_DEPTH, 0);
    /* Leaving GL_SELECT clears the stack. */
    glPushName(4);
    CHECK_ERR(GL_NO_ERROR, r = glRenderMode(GL_RENDER));
    CHECK(r == 0);
    CHECK_GETI(GL_NAME_STACK_DEPTH, 0);
    CHECK_GETI(GL_RENDER_MODE, GL_RENDER);
    CHECK_ERR(GL_NO_ERROR, r = glRenderMode(GL_RENDER));
    CHECK(r == 0);
}

static void draw_point(float x, float y, float z)
{
    glBegin(GL_POINTS);
    glVertex3f(x, y, z);
    glEnd();
}

static void hits(void)
{
    for (int i = 0; i < 64; i++)
        sel[i] = 0xdeadbeefu;
    glSelectBuffer(64, sel);
    glRenderMode(GL_SELECT);
    draw_point(0, 0, -1); /* a hit with the empty stack: 0 names */
    glInitNames();
    glPushName(7);
    draw_point(0, 0, 0); /* window z 0.5 */
    draw_point(0, 0, -0.5f); /* 0.25 */
    glPushName(8);
    draw_point(5, 0, 0); /* clipped: no hit */
    glLoadName(9);
    glBegin(GL_TRIANGLES); /* window z 0.375 .. 0.625 */
    glVertex3f(-1, -1, -0.25f);
    glVertex3f(1, -1, 0.25f);
    glVertex3f(0, 1, 0);
    glEnd();
    glEnable(GL_CULL_FACE);
    glLoadName(10);
    glBegin(GL_TRIANGLES); /* clockwise: culled, no hit */
    glVertex3f(-1, -1, 0);
    glVertex3f(0, 1, 0);
    glVertex3f(1, -1, 0);
    glEnd();
    glDisable(GL_CULL_FACE);
    GLint n = glRenderMode(GL_RENDER);
    CHECK(glGetError() == GL_NO_ERROR);
    static const GLuint want[] = {0, 0, 0,
                                  1, 0x40000000u, 0x80000000u, 7,
                                  2, 0x60000000u, 0xA0000000u, 7, 9,
                                  0xdeadbeefu};
    CHECK(n == 3);
    for (size_t i = 0; i < T_COUNT(want); i++) {
        t_item = (long)i;
        CHECK(sel[i] == want[i]);
    }
    t_item = T_NO_ITEM;

    /* Overflow: what fits is written, glRenderMode returns -1. */
    for (int i = 0; i < 64; i++)
        sel[i] = 0xdeadbeefu;
    glSelectBuffer(5, sel);
    glRenderMode(GL_SELECT);
    glPushName(1);
    glPushName(2);
    draw_point(0, 0, 0);
    glLoadName(3); /* record 1: 2, z, z, 1, 2 fills the buffer */
    draw_point(0, 0, 0);
    n = glRenderMode(GL_RENDER); /* record 2 does not fit */
    CHECK(n == -1);
    CHECK(sel[0] == 2 && sel[1] == 0x80000000u && sel[3] == 1 && sel[4] == 2);
    CHECK(sel[5] == 0xdeadbeefu);
    /* The next selection starts empty again. */
    glRenderMode(GL_SELECT);
    n = glRenderMode(GL_RENDER);
    CHECK(n == 0);
}

static void lists(void)
{
    /* Name stack commands are compiled into display lists (and run in GL_SELECT only). */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPushName(42);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glEnd();
    glPopName();
    glEndList();
    CHECK(glGetError() == GL_NO_ERROR);
    for (int i = 0; i < 64; i++)
        sel[i] = 0xdeadbeefu;
    glSelectBuffer(64, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glCallList(l);
    GLint n = glRenderMode(GL_RENDER);
    CHECK(n == 1);
    CHECK(sel[0] == 1 && sel[3] == 42);
    CHECK(glGetError() == GL_NO_ERROR);
    /* glPassThrough is compiled too. */
    glNewList(l, GL_COMPILE);
    glPassThrough(3.5f);
    glEndList();
    glFeedbackBuffer(256, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glCallList(l);
    n = glRenderMode(GL_RENDER);
    CHECK(n == 2 && fb[0] == (GLfloat)GL_PASS_THROUGH_TOKEN && fb[1] == 3.5f);
    CHECK(glGetError() == GL_NO_ERROR);
    /* glRenderMode and glSelectBuffer are not compiled: they run at once. */
    glNewList(l, GL_COMPILE);
    glSelectBuffer(10, sel);
    n = glRenderMode(GL_SELECT);
    glEndList();
    CHECK_GETI(GL_SELECTION_BUFFER_SIZE, 10);
    CHECK_GETI(GL_RENDER_MODE, GL_SELECT);
    glRenderMode(GL_RENDER);
    glDeleteLists(l, 1);
}

static void feedback(void)
{
    for (int i = 0; i < 256; i++)
        fb[i] = -7.0f;
    glFeedbackBuffer(256, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    CHECK_ERR(GL_INVALID_OPERATION, glFeedbackBuffer(10, GL_2D, fb));
    glPassThrough(5.0f);
    draw_point(0, 0, 0);
    GLint n = glRenderMode(GL_RENDER);
    CHECK(glGetError() == GL_NO_ERROR);
    /* 2 for the pass-through, 1 + 3 for the point at the centre of the 64x48 viewport. */
    CHECK(n == 6);
    CHECK(fb[0] == (GLfloat)GL_PASS_THROUGH_TOKEN && fb[1] == 5.0f);
    CHECK(fb[2] == (GLfloat)GL_POINT_TOKEN && fb[3] == 32.0f && fb[4] == 24.0f && fb[5] == 0.5f);
    CHECK(fb[6] == -7.0f);
    /* Overflow. */
    glFeedbackBuffer(3, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    draw_point(0, 0, 0);
    draw_point(0, 0, 0);
    n = glRenderMode(GL_RENDER);
    CHECK(n == -1);
    CHECK(fb[0] == (GLfloat)GL_POINT_TOKEN && fb[1] == 32.0f && fb[2] == 24.0f);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    no_buffer();
    arguments();
    name_stack();
    hits();
    lists();
    feedback();
    t_teardown(ctx);
    return t_finish();
}
