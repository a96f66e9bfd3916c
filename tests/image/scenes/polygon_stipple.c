/* polygon_stipple.c - glPolygonStipple: an asymmetric 32x32 pattern (a
 * diagonal band, a block and a dotted corner) on smooth-shaded triangles and
 * a quad, over a red "F" on blue, the pattern anchored at window (0, 0) and
 * repeating every 32 pixels; a second pattern given with
 * GL_UNPACK_LSB_FIRST; lines and points are not stippled. */
#include "harness.h"
#include "scene_util.h"

static void draw(int w, int h)
{
    GLubyte pat[128];
    for (int y = 0; y < 32; y++)
        for (int xb = 0; xb < 4; xb++) {
            GLubyte v = 0;
            for (int b = 0; b < 8; b++) {
                int x = xb * 8 + b;
                int on = ((x + y) % 16 < 5) || (x < 10 && y > 20) || (x > 24 && y < 8 && (x + y) % 2);
                if (on)
                    v |= (GLubyte)(0x80 >> b); /* msb first: bit 7 is the leftmost pixel */
            }
            pat[y * 4 + xb] = v;
        }
    glClearColor(0.1f, 0.15f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glColor3f(0.9f, 0.1f, 0.1f);
    su_letter_F(20, 20, 200);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(pat);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex2f(10, 10);
    glColor3f(0, 1, 0.5f); glVertex2f(200, 40);
    glColor3f(0, 0.5f, 1); glVertex2f(60, 190);
    glEnd();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(pat);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glBegin(GL_QUADS);
    glColor3f(1, 0.5f, 1);
    glVertex2f(130, 100); glVertex2f(250, 110); glVertex2f(245, 250); glVertex2f(120, 230);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    glVertex2f(5.5f, 250.5f); glVertex2f(250.5f, 250.5f);
    glEnd();
}

const struct scene_desc scene = {.draw = draw};
