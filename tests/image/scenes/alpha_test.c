/* alpha_test.c - glAlphaFunc with all eight functions: eight columns, each a
 * quad whose alpha ramps from 0 at the bottom to 1 at the top (colour ramping
 * across), drawn with the alpha test on against reference 0.5 (0.3 for
 * GL_EQUAL / GL_NOTEQUAL, whose band is then a few rows where alpha quantizes
 * to the reference's 8-bit value), over a red "F" on blue. */
#include "harness.h"
#include "scene_util.h"

#include <stdbool.h>

static void draw(int w, int h)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0.1f, 0.15f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    su_pixel_space(w, h);
    glColor3f(0.9f, 0.1f, 0.1f);
    su_letter_F(40, 40, 170);
    glEnable(GL_ALPHA_TEST);
    float cw = (float)w / 8;
    for (int i = 0; i < 8; i++) {
        bool eq = funcs[i] == GL_EQUAL || funcs[i] == GL_NOTEQUAL;
        glAlphaFunc(funcs[i], eq ? 0.3f : 0.5f);
        float x0 = i * cw + 3, x1 = (i + 1) * cw - 3;
        glBegin(GL_TRIANGLES);
        glColor4f(1, 1, 0.2f, 0); glVertex2f(x0, 10);
        glColor4f(0.2f, 1, 0.8f, 0); glVertex2f(x1, 10);
        glColor4f(0.2f, 1, 0.8f, 1); glVertex2f(x1, 246);
        glColor4f(1, 1, 0.2f, 0); glVertex2f(x0, 10);
        glColor4f(0.2f, 1, 0.8f, 1); glVertex2f(x1, 246);
        glColor4f(1, 1, 0.2f, 1); glVertex2f(x0, 246);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw};
