/* secondary_color.c - the secondary colour of unlit vertices (glSecondaryColor, the secondary
 * colour array) added to the primary colour by GL_COLOR_SUM after texturing (spec 2.7, 3.9).
 *
 * Four tiles, all unlit, in reading order:
 *  1. smooth triangles with per-vertex primary and secondary colours, GL_COLOR_SUM on (sums
 *     above 1 clamp);
 *  2. the same with GL_COLOR_SUM off: the secondary colour is ignored;
 *  3. a textured grid (GL_MODULATE with a dark primary colour) plus a secondary colour ramp:
 *     the sum comes after the texture, so the added colour is not modulated;
 *  4. primary and secondary colours from vertex arrays (glDrawArrays), left half smooth, right
 *     half flat (the provoking vertex's secondary colour too). */
/* glSecondaryColor* are GL 1.4: Mesa's gl.h declares them only through glext.h with this. */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"
#include "scene_util.h"
#include "texgen_util.h"

/* Two triangles; no edge passes through pixel centres (softpipe and llvmpipe break such ties
 * differently). */
static void triangles(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(0.8f, 0.1f, 0.1f);
    glSecondaryColor3f(0.0f, 0.0f, 0.6f);
    glVertex2f(-0.93f, -0.91f);
    glColor3f(0.1f, 0.6f, 0.1f);
    glSecondaryColor3f(0.5f, 0.0f, 0.0f);
    glVertex2f(0.87f, -0.92f);
    glColor3f(0.2f, 0.2f, 0.7f);
    glSecondaryColor3ub(0, 200, 100);
    glVertex2f(-0.91f, 0.83f);

    glColor3f(0.9f, 0.9f, 0.2f);
    glSecondaryColor3f(0.3f, 0.3f, 0.3f);
    glVertex2f(0.92f, -0.73f);
    glColor3f(0.0f, 0.0f, 0.0f);
    glSecondaryColor3f(0.9f, 0.4f, 0.1f);
    glVertex2f(0.89f, 0.91f);
    glColor3f(0.5f, 0.0f, 0.5f);
    glSecondaryColor3s(0, 16000, 32767);
    glVertex2f(-0.71f, 0.88f);
    glEnd();
}

static void draw(int w, int h)
{
    static const GLfloat pos[6][2] = {{-0.93f, -0.91f}, {0.87f, -0.92f}, {-0.91f, 0.83f},
                                      {0.03f, -0.81f},  {0.89f, 0.91f},  {-0.61f, 0.88f}};
    static const GLubyte prim[6][4] = {{200, 40, 40, 255}, {40, 160, 40, 255}, {40, 40, 200, 255},
                                       {100, 100, 0, 255}, {0, 100, 100, 255}, {100, 0, 100, 255}};
    static const GLfloat sec[6][3] = {{0, 0.5f, 0}, {0.5f, 0, 0.5f}, {0.2f, 0.2f, 0},
                                      {0, 0, 0.7f}, {0.7f, 0, 0},    {0, 0.7f, 0}};
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    su_tile(0, 2, 2, w, h, NULL, NULL);
    glEnable(GL_COLOR_SUM);
    triangles();

    su_tile(1, 2, 2, w, h, NULL, NULL);
    glDisable(GL_COLOR_SUM);
    triangles();

    su_tile(2, 2, 2, w, h, NULL, NULL);
    glEnable(GL_COLOR_SUM);
    tg_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 4; i++) {
        double x = -0.9 + 1.8 * i / 4;
        glColor3f(0.6f, 0.6f, 0.6f);
        glSecondaryColor3d(0.1 * i, 0.0, 0.4 - 0.1 * i);
        glTexCoord2d(i / 4.0, 0);
        glVertex2d(x, -0.9);
        glSecondaryColor3d(0.0, 0.1 * i, 0.0);
        glTexCoord2d(i / 4.0, 1);
        glVertex2d(x, 0.9);
    }
    glEnd();
    glDisable(GL_TEXTURE_2D);

    su_tile(3, 2, 2, w, h, NULL, NULL);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, prim);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sec);
    glScissor(w / 2, 0, w / 4, h / 2);
    glEnable(GL_SCISSOR_TEST);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glScissor(3 * w / 4, 0, w / 4, h / 2);
    glShadeModel(GL_FLAT);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_SCISSOR_TEST);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

const struct scene_desc scene = {.draw = draw};
