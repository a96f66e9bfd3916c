/* draw_buffer_none.c - glDrawBuffer (spec 4.2.1): with GL_NONE a depth and stencil pre-pass
 * (a lit torus, a glClear of colour and stencil, a glDrawPixels and a glBitmap) leaves the colour
 * buffer as it was while depth and stencil are written; then with GL_FRONT the scene is drawn
 * again with GL_EQUAL depth, so only the pre-pass's nearest surfaces get colour, and quads
 * tested against the stencil written in the pre-pass show where it landed (the torus's left
 * quarter in grey, the rectangle and the bitmap in orange). GL_BACK and
 * GL_FRONT_AND_BACK draw into the one buffer of a single-buffered OSMesa context, as in Mesa.
 * glReadBuffer(GL_NONE) makes a glCopyPixels of colour an error that draws nothing. */
#include "harness.h"
#include "scene_util.h"

static void torus(void)
{
    glPushMatrix();
    glRotatef(35, 1, 0, 0);
    glRotatef(20, 0, 1, 0);
    su_torus(0.55, 0.22, 24, 36);
    glPopMatrix();
}

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.12f, 0.2f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* Pre-pass into no colour buffer: depth of the torus, stencil 1 where it is drawn. */
    glDrawBuffer(GL_NONE);
    glClearColor(1, 0, 1, 1); /* would turn the buffer magenta */
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(1, 1, 0);
    torus();
    /* A rectangle and a bitmap in pixel space, stencil 2, no colour. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 2, 0xff);
    static unsigned char white[24][40][4];
    for (int y = 0; y < 24; y++)
        for (int x = 0; x < 40; x++)
            for (int c = 0; c < 4; c++)
                white[y][x][c] = 255;
    glRasterPos2i(8, 8);
    glDrawPixels(40, 24, GL_RGBA, GL_UNSIGNED_BYTE, white);
    static const GLubyte bitmap[16 * 2] = {
        0xFF, 0xFF, 0xC0, 0x03, 0xC0, 0x03, 0xCF, 0xF3, 0xCF, 0xF3, 0xCC, 0x03, 0xCC, 0x03, 0xCF,
        0xC3, 0xCF, 0xC3, 0xCC, 0x03, 0xCC, 0x03, 0xCC, 0x03, 0xC0, 0x03, 0xC0, 0x03, 0xFF, 0xFF,
        0x00, 0x00,
    };
    glRasterPos2i(200, 12);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* rows of 2 bytes */
    glBitmap(16, 16, 0, 0, 0, 0, bitmap);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* Colour again, through GL_BACK (the same buffer): the stencil shown by three quads. */
    glDrawBuffer(GL_BACK);
    glStencilFunc(GL_EQUAL, 2, 0xff);
    glColor3f(0.95f, 0.6f, 0.1f);
    glRecti(0, 0, w, 48);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(0.3f, 0.3f, 0.35f);
    glRecti(0, 48, w / 4, h);
    glDisable(GL_STENCIL_TEST);
    /* No read buffer: this copy of the bottom-left corner is an error and draws nothing. */
    glReadBuffer(GL_NONE);
    glRasterPos2i(w - 60, h - 40);
    glCopyPixels(0, 0, 50, 30, GL_COLOR);
    (void)glGetError(); /* the expected GL_INVALID_OPERATION (tests/errors/errors_buffers.c) */
    glReadBuffer(GL_FRONT);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    /* The torus again with GL_FRONT_AND_BACK and depth GL_EQUAL: lit, front surfaces only,
     * right of the grey stencil silhouette. */
    glDrawBuffer(GL_FRONT_AND_BACK);
    glEnable(GL_SCISSOR_TEST);
    glScissor(w / 4, 0, w - w / 4, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_EQUAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat pos[4] = { 0.4f, 0.8f, 1, 0 };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.2f, 0.7f, 0.9f);
    torus();
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glDrawBuffer(GL_FRONT);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 256};
