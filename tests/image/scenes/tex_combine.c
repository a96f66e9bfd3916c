/* tex_combine.c - GL_COMBINE (spec 3.8.13, tables 3.19 and 3.20) on unit 1, after unit 0
 * MODULATEs a first texture with the primary colour (so GL_PREVIOUS differs from
 * GL_PRIMARY_COLOR). Columns: COMBINE_RGB = REPLACE, MODULATE, ADD, ADD_SIGNED, INTERPOLATE,
 * SUBTRACT, DOT3_RGB, DOT3_RGBA; COMBINE_ALPHA cycles through the six non-DOT3 functions.
 * Rows rotate the sources of the three arguments over TEXTURE, PREVIOUS, PRIMARY_COLOR,
 * CONSTANT and TEXTURE0 (the crossbar), the RGB operands over SRC_COLOR, ONE_MINUS_SRC_COLOR,
 * SRC_ALPHA, ONE_MINUS_SRC_ALPHA, the alpha operands over SRC_ALPHA / ONE_MINUS_SRC_ALPHA,
 * and the scales over 1, 2, 4 (mostly 1). The framebuffer alpha is compared too. */
#include "harness.h"
#include "scene_util.h"

static void texture(GLuint name, int seed)
{
    GLubyte img[4][4][4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            img[j][i][0] = (GLubyte)((60 * i + 35 * j + 50 * seed) % 256);
            img[j][i][1] = (GLubyte)((200 - 45 * j + 70 * seed) % 256);
            img[j][i][2] = (GLubyte)(((i + j + seed) & 1) ? 220 : 40);
            img[j][i][3] = (GLubyte)(40 + 13 * i + 45 * j);
        }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void draw(int w, int h)
{
    static const GLenum funcs[8] = {GL_REPLACE,     GL_MODULATE, GL_ADD,      GL_ADD_SIGNED,
                                    GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    static const GLenum srcs[5] = {GL_TEXTURE, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT,
                                   GL_TEXTURE0};
    static const GLenum ops[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                                  GL_ONE_MINUS_SRC_ALPHA};
    static const GLfloat constant[4] = {0.3f, 0.8f, 0.55f, 0.35f};
    /* Mostly 1, sometimes 2 or 4: larger scales saturate most tiles to white. */
    static const GLfloat scales[4] = {1, 2, 1, 4};
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glActiveTexture(GL_TEXTURE0);
    texture(1, 0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    texture(2, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int r = 0; r < 4; r++)
        for (int f = 0; f < 8; f++) {
            su_tile(r * 8 + f, 8, 4, w, h, NULL, NULL);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)funcs[f]);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)funcs[(f + r) % 6]);
            for (int k = 0; k < 3; k++) {
                glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + k, (GLint)srcs[(r + k + f) % 5]);
                glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + k, (GLint)srcs[(r + 2 * k + 1) % 5]);
                glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + k, (GLint)ops[(r + k) % 4]);
                glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + k, (GLint)ops[2 + (r + k + f) % 2]);
            }
            glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scales[(r + f) % 4]);
            glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, scales[(r + 2 * f + 1) % 4]);
            glBegin(GL_TRIANGLE_STRIP);
            glColor4f(0.9f, 0.3f, 0.2f, 0.9f);
            glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
            glVertex2f(0.05f, 0.05f);
            glColor4f(0.2f, 0.9f, 0.3f, 0.3f);
            glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
            glVertex2f(0.95f, 0.05f);
            glColor4f(0.3f, 0.4f, 0.9f, 0.6f);
            glMultiTexCoord2f(GL_TEXTURE0, 0, 1); glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
            glVertex2f(0.05f, 0.95f);
            glColor4f(0.9f, 0.9f, 0.8f, 1.0f);
            glMultiTexCoord2f(GL_TEXTURE0, 1, 1); glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
            glVertex2f(0.95f, 0.95f);
            glEnd();
        }
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 128};
