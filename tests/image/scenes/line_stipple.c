/* line_stipple.c - glLineStipple: horizontal, vertical and diagonal lines
 * (endpoints on pixel centres) with several patterns and repeat factors, a
 * line strip and a line loop (the pattern continues from segment to
 * segment), separate GL_LINES (restarting at each line), lines drawn in both
 * directions, and wide lines (the pattern replicated across the width). */
#include "harness.h"
#include "scene_util.h"

#include <stdbool.h>

/* Endpoints a quarter pixel off the pixel centres along the major axis: llvmpipe stipples by
 * splitting the line into unit pieces from its first vertex, and pieces ending exactly on
 * pixel centres would leave the pixel they share to float rounding. */
static void seg(float x0, float y0, float x1, float y1)
{
    float dx = x1 - x0, dy = y1 - y0;
    bool xmajor = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
    float ox = xmajor ? 0.25f : 0.5f, oy = xmajor ? 0.5f : 0.25f;
    glVertex2f(x0 + ox, y0 + oy);
    glVertex2f(x1 + ox, y1 + oy);
}

static void draw(int w, int h)
{
    static const GLushort pats[6] = {0x00ff, 0x0f0f, 0xaaaa, 0x3f07, 0x8001, 0xf3cf};
    glClearColor(0.05f, 0.05f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glEnable(GL_LINE_STIPPLE);
    for (int i = 0; i < 6; i++) {
        glLineStipple(1 + i % 3, pats[i]);
        glBegin(GL_LINES);
        glColor3f(1, 0.3f + 0.1f * i, 0.2f);
        seg(10, 10 + 8 * i, 240, 10 + 8 * i);          /* left to right */
        glColor3f(0.3f, 1, 0.3f + 0.1f * i);
        seg(240, 62 + 8 * i, 10, 62 + 8 * i);          /* right to left */
        glColor3f(0.3f, 0.6f, 1);
        seg(10 + 6 * i, 120, 10 + 6 * i, 240);         /* vertical */
        glColor3f(1, 1, 0.3f);
        seg(50 + 10 * i, 120, 110 + 10 * i, 240);      /* steep diagonal */
        glEnd();
    }
    /* A strip and a loop: the pattern runs on across the vertices. */
    glLineStipple(2, 0x1c47);
    glColor3f(1, 0.5f, 1);
    glBegin(GL_LINE_STRIP);
    glVertex2f(120.25f, 130.5f); glVertex2f(170.25f, 150.5f); glVertex2f(190.5f, 200.25f);
    glVertex2f(240.25f, 210.5f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(130.25f, 215.5f); glVertex2f(180.25f, 215.5f); glVertex2f(160.5f, 245.25f);
    glEnd();
    /* Wide lines: the whole width follows the pattern. */
    glLineWidth(4);
    glLineStipple(3, 0x33ff);
    glColor3f(0.2f, 1, 1);
    glBegin(GL_LINES);
    seg(130, 170, 240, 178);
    seg(200, 120, 206, 190);
    glEnd();
}

const struct scene_desc scene = {.draw = draw};
