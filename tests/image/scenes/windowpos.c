/* windowpos.c - glWindowPos (GL 1.4, spec 2.13): the raster position set directly in window
 * coordinates whatever the matrices (a rotated, scaled modelview and a perspective projection
 * are loaded on purpose), always valid, even outside the window: images and bitmaps placed
 * with negative coordinates and beyond the right edge are clipped, not dropped. The raster
 * colour is the current colour even with lighting on (bitmaps), z goes through the depth
 * range (two images at z 0.25 and 0.75 against a rectangle at 0.5 with the depth test),
 * and every integer and float, 2 and 3 component form is used. */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"
#include "scene_util.h"

#include <GL/glext.h>
#include <stdint.h>

#define IW 24
#define IH 18

static uint8_t img[IH][IW][4];
static const GLubyte block[8] = {0xFF, 0x81, 0xBD, 0xA5, 0xA5, 0xBD, 0x81, 0xFF};

static void draw(int w, int h)
{
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            uint8_t *p = img[y][x];
            p[0] = (uint8_t)(40 + x * 9);
            p[1] = (uint8_t)(40 + y * 11);
            p[2] = (x < 3 || y > IH - 4) ? 255 : 60; /* an L-shaped frame: shows flips */
            p[3] = 255;
        }
    glClearColor(0.12f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Matrices that glWindowPos must ignore. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30, 0, 0, 1);
    glScalef(3, 3, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glWindowPos2i(10, 10);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glWindowPos2f(50.4f, 10.6f);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glWindowPos2s(-8, 40); /* partly off the left edge */
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glWindowPos2d((double)w - 12, 40); /* partly off the right edge */
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    const GLint iv[2] = {90, -6}; /* partly below the bottom */
    glWindowPos2iv(iv);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);

    /* Depth: a rectangle at window z 0.5 (in pixel space), then images at z 0.25 (in front)
     * and 0.75 (behind) overlapping it. */
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.5f, 0.5f, 0.55f);
    glRectf(120, 60, 170, 110);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glWindowPos3f(105, 70, 0.25f);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    const GLfloat fv[3] = {150, 90, 0.75f};
    glWindowPos3fv(fv);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDepthRange(0.6, 1.0); /* z 0 maps to 0.6: behind the rectangle */
    glWindowPos3d(100, 100, 0);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDepthRange(0, 1);
    glDisable(GL_DEPTH_TEST);

    /* Bitmaps take the current colour, unlit, even with lighting enabled. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    for (int i = 0; i < 12; i++) {
        glColor3f(i / 11.0f, 0.3f, 1 - i / 11.0f);
        const GLshort sv[3] = {(GLshort)(20 + 18 * i), (GLshort)(h - 30), 0};
        glWindowPos3sv(sv);
        glBitmap(8, 8, 0, 0, 0, 0, block);
        glWindowPos3i(20 + 18 * i, h - 50, 0);
        glBitmap(8, 8, 4, 4, 0, 0, block); /* origin in the middle: shifted down-left */
    }
    glDisable(GL_LIGHTING);
    /* Bitmap advance from a WindowPos outside the window back inside. */
    glColor3f(1, 1, 0);
    glWindowPos2f(-20, 140);
    for (int i = 0; i < 8; i++)
        glBitmap(8, 8, 0, 0, 12, 0, block);
}

const struct scene_desc scene = {.draw = draw, .width = 240, .height = 200};
