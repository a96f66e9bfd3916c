/* tex_depth_compare.c - depth textures (spec 3.8.14): a 4x4 GL_DEPTH_COMPONENT texture with
 * sixteen depths (0.03 .. 0.97, in an order that is not monotonic along either axis), on tiles
 * read left to right, top to bottom:
 *   row 1: no comparison, GL_DEPTH_TEXTURE_MODE LUMINANCE, INTENSITY and ALPHA (MODULATE with
 *          a smooth primary colour, so ALPHA shows in the alpha channel only), and LUMINANCE
 *          with GL_LINEAR;
 *   rows 2-3: GL_COMPARE_R_TO_TEXTURE with each of the eight compare functions, NEAREST,
 *          r running from -0.25 (left) to 1.25 (right) so the clamp of r to [0,1] shows;
 *   row 4: LEQUAL, GEQUAL, LESS, GREATER with GL_LINEAR: four comparisons filtered. */
#include <stdbool.h>

#include "harness.h"
#include "scene_util.h"

static void draw(int w, int h)
{
    static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const GLenum linear_funcs[4] = {GL_LEQUAL, GL_GEQUAL, GL_LESS, GL_GREATER};
    static const GLenum modes[4] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_LUMINANCE};
    static const int order[16] = {5, 12, 0, 9, 14, 3, 10, 7, 1, 8, 15, 4, 11, 6, 13, 2};
    GLfloat depth[16];
    for (int k = 0; k < 16; k++)
        depth[k] = (order[k] + 0.5f) / 16.0f;
    glClearColor(0.2f, 0.1f, 0.3f, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 depth);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int k = 0; k < 16; k++) {
        su_tile(k, 4, 4, w, h, NULL, NULL);
        bool linear = k == 3 || k >= 12;
        GLenum f = linear ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
        if (k < 4) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
            glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, (GLint)modes[k]);
        } else {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC,
                            (GLint)(k < 12 ? funcs[k - 4] : linear_funcs[k - 12]));
            glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
        }
        glBegin(GL_TRIANGLE_STRIP);
        glColor4f(1, 0.9f, 0.8f, 1);
        glTexCoord3f(0, 0, -0.25f); glVertex2f(0.04f, 0.04f);
        glColor4f(0.8f, 1, 0.9f, 0.8f);
        glTexCoord3f(1, 0, 1.25f); glVertex2f(0.96f, 0.04f);
        glColor4f(0.9f, 0.8f, 1, 0.9f);
        glTexCoord3f(0, 1, -0.25f); glVertex2f(0.04f, 0.96f);
        glColor4f(1, 1, 1, 0.7f);
        glTexCoord3f(1, 1, 1.25f); glVertex2f(0.96f, 0.96f);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw};
