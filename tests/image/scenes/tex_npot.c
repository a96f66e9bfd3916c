/* tex_npot.c - non-power-of-two textures (GL 2.0 rules, which Mesa applies to GL 1.x too):
 * a 37x13 RGB picture with an "F", a 5x3 RGBA one and a 1x7 luminance strip, each drawn with
 * GL_NEAREST and GL_LINEAR magnification, the 37x13 one also repeated 1.5 times with
 * GL_REPEAT (wrapping at a size that is not a power of two) and minified with GL_LINEAR.
 * Cells in a 3x3 grid, reading order. */
#include "harness.h"
#include "scene_util.h"

static void quad(float s0, float t0, float s1, float t1)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glTexCoord2f(s0, t0); glVertex2f(0.04f, 0.07f);
    glTexCoord2f(s1, t0); glVertex2f(0.93f, 0.07f);
    glTexCoord2f(s1, t1); glVertex2f(0.93f, 0.91f);
    glTexCoord2f(s0, t0); glVertex2f(0.04f, 0.07f);
    glTexCoord2f(s1, t1); glVertex2f(0.93f, 0.91f);
    glTexCoord2f(s0, t1); glVertex2f(0.04f, 0.91f);
    glEnd();
}

static void draw(int w, int h)
{
    static GLubyte big[13][37][3];
    for (int j = 0; j < 13; j++)
        for (int i = 0; i < 37; i++) {
            big[j][i][0] = (GLubyte)(i * 6 + 20);
            big[j][i][1] = (GLubyte)(j * 18 + 10);
            big[j][i][2] = (GLubyte)((i / 3 + j / 2) % 2 ? 220 : 60);
        }
    for (int j = 2; j <= 10; j++)
        big[j][5][0] = big[j][5][1] = big[j][5][2] = 255;
    for (int i = 6; i <= 11; i++)
        big[10][i][0] = big[10][i][1] = big[10][i][2] = 255;
    for (int i = 6; i <= 9; i++)
        big[6][i][0] = big[6][i][1] = big[6][i][2] = 255;
    static const GLubyte small[3][5][4] = {
        {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}, {0, 255, 255, 255}},
        {{90, 30, 160, 255}, {250, 250, 250, 255}, {20, 20, 20, 255}, {160, 90, 30, 255}, {30, 160, 90, 255}},
        {{255, 0, 255, 255}, {128, 128, 0, 255}, {0, 128, 128, 255}, {200, 120, 60, 255}, {60, 120, 200, 255}},
    };
    static const GLubyte strip[7] = {10, 240, 60, 200, 100, 160, 130};

    glClearColor(0.1f, 0.12f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLuint t[3];
    glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 37, 13, 0, GL_RGB, GL_UNSIGNED_BYTE, big);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, small);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 7, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, strip);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    for (int k = 0; k < 9; k++) {
        su_tile(k, 3, 3, w, h, NULL, NULL);
        glBindTexture(GL_TEXTURE_2D, t[k / 3 == 0 ? 0 : k / 3 == 1 ? 1 : 2]);
        int col = k % 3;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, col == 1 ? GL_LINEAR : GL_NEAREST);
        if (k == 2) {
            /* Minified and repeated 1.5 times in s and 2.25 times in t. */
            quad(-0.25f, 0.1f, 1.25f, 2.35f);
        } else if (col == 2) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            quad(0.1f, -0.2f, 0.9f, 1.2f);
        } else {
            quad(0, 0, 1, 1);
        }
    }
    glDisable(GL_SCISSOR_TEST);
    glDeleteTextures(3, t);
}

const struct scene_desc scene = {.draw = draw};
