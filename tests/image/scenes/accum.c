/* accum.c - the accumulation buffer (spec 4.2.4) in its two classic uses and its arithmetic:
 * left, motion blur: an F drawn at 8 positions, each accumulated with GL_ACCUM 1/8 after a
 * GL_LOAD of the first; right, antialiasing: a rotated triangle rendered 6 times with sub-pixel
 * jitter of the projection (GL_ACCUM 1/6), then GL_RETURN. Bottom strip: GL_ADD and GL_MULT on
 * a loaded gradient, glClearAccum with a negative value, GL_RETURN with a value above 1
 * (clamped), a scissored GL_RETURN (only the scissor box changes) and a GL_RETURN through a
 * colour mask that keeps green. The context has 16 accumulation bits per channel. */
#include "harness.h"
#include "scene_util.h"

static void clear(void)
{
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void ramp(float x0, float y0, float x1, float y1)
{
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0.9f, 0.1f, 0.3f);
    glVertex2f(x0, y0);
    glColor3f(0.2f, 0.8f, 0.9f);
    glVertex2f(x1, y0);
    glColor3f(0.9f, 0.1f, 0.3f);
    glVertex2f(x0, y1);
    glColor3f(0.2f, 0.8f, 0.9f);
    glVertex2f(x1, y1);
    glEnd();
}

static void draw(int w, int h)
{
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    su_pixel_space(w, h);

    /* Motion blur (left half, top). */
    for (int i = 0; i < 8; i++) {
        clear();
        glColor3f(1, 0.9f, 0.3f);
        su_letter_F(20 + 6 * i, 150 + 2 * i, 60);
        glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 1.0f / 8);
    }
    /* Antialiasing (right half, top), jittered projections accumulated on top of the above:
     * the right half of the accumulation buffer still holds 8 clears of 1/8, i.e. the
     * background, so the loop adds onto it with GL_MULT 0 first. */
    static const float jit[6][2] = {{0.1f, 0.2f}, {0.6f, 0.1f}, {0.3f, 0.5f},
                                    {0.8f, 0.6f}, {0.2f, 0.85f}, {0.7f, 0.9f}};
    glEnable(GL_SCISSOR_TEST);
    glScissor(w / 2, 110, w / 2, h - 110);
    glAccum(GL_MULT, 0);
    for (int i = 0; i < 6; i++) {
        clear();
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-jit[i][0], w - jit[i][0], -jit[i][1], h - jit[i][1], -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glBegin(GL_TRIANGLES);
        glColor3f(0.3f, 1, 0.4f);
        glVertex2f(150, 125);
        glColor3f(1, 1, 1);
        glVertex2f(245, 160);
        glColor3f(0.4f, 0.5f, 1);
        glVertex2f(170, 245);
        glEnd();
        glAccum(GL_ACCUM, 1.0f / 6);
    }
    glDisable(GL_SCISSOR_TEST);
    su_pixel_space(w, h);
    glAccum(GL_RETURN, 1);

    /* Arithmetic strip, each in a scissor box of its own (bottom, 6 boxes of 40x90). */
    glEnable(GL_SCISSOR_TEST);
    for (int k = 0; k < 6; k++) {
        int x = 5 + 42 * k;
        glScissor(x, 10, 40, 90);
        ramp((float)x, 10, (float)x + 40, 100);
        switch (k) {
        case 0: glAccum(GL_LOAD, 0.5f); glAccum(GL_ADD, 0.25f); glAccum(GL_RETURN, 1); break;
        case 1: glAccum(GL_LOAD, 1); glAccum(GL_MULT, 0.4f); glAccum(GL_RETURN, 1.5f); break;
        case 2:
            glClearAccum(-0.25f, 0.5f, 0.75f, 1);
            glClear(GL_ACCUM_BUFFER_BIT);
            glAccum(GL_ACCUM, 0.6f);
            glAccum(GL_RETURN, 1);
            break;
        case 3: glAccum(GL_LOAD, 0.3f); glAccum(GL_RETURN, 3); break; /* clamps at 1 */
        case 4:
            glAccum(GL_LOAD, 1);
            glColor3f(0, 0, 0);
            glRectf((float)x, 10, (float)x + 40, 100);
            glScissor(x + 10, 30, 20, 50); /* only this part returns */
            glAccum(GL_RETURN, 0.8f);
            break;
        default:
            glAccum(GL_LOAD, 1);
            glColor3f(1, 0, 1);
            glRectf((float)x, 10, (float)x + 40, 100);
            glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
            glAccum(GL_RETURN, 1);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            break;
        }
    }
    glDisable(GL_SCISSOR_TEST);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 256, .accum_bits = 16};
