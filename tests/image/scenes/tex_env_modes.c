/* tex_env_modes.c - the fixed texture environments (spec table 3.22) for every base format:
 * columns ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA; rows (top to bottom)
 * REPLACE, MODULATE, DECAL, BLEND, ADD. DECAL is defined for RGB and RGBA only, so its row
 * leaves the other four tiles empty. Each tile is a square with a smooth primary colour
 * (different colour and alpha at each corner) under a 4x4 texture whose colour and alpha vary
 * per texel; the alpha channel of the framebuffer is compared too. GL_TEXTURE_ENV_COLOR is a
 * non-grey colour with alpha 0.6 so BLEND shows it. */
#include "harness.h"
#include "scene_util.h"

static void draw(int w, int h)
{
    static const GLenum formats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                      GL_INTENSITY, GL_RGB, GL_RGBA};
    static const GLenum modes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    static const GLfloat env_color[4] = {0.2f, 0.7f, 0.4f, 0.6f};
    GLubyte img[4][4][4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            img[j][i][0] = (GLubyte)(40 + 60 * i);
            img[j][i][1] = (GLubyte)(220 - 50 * j);
            img[j][i][2] = (GLubyte)(((i + j) & 1) ? 230 : 20);
            img[j][i][3] = (GLubyte)(30 + 15 * i + 50 * j);
        }
    glClearColor(0.05f, 0.05f, 0.1f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int m = 0; m < 5; m++)
        for (int f = 0; f < 6; f++) {
            if (modes[m] == GL_DECAL && formats[f] != GL_RGB && formats[f] != GL_RGBA)
                continue;
            su_tile(m * 6 + f, 6, 5, w, h, NULL, NULL);
            glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[f], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         img);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            glBegin(GL_TRIANGLE_STRIP);
            glColor4f(0.9f, 0.3f, 0.2f, 0.9f); glTexCoord2f(0, 0); glVertex2f(0.05f, 0.05f);
            glColor4f(0.2f, 0.9f, 0.3f, 0.3f); glTexCoord2f(1, 0); glVertex2f(0.95f, 0.05f);
            glColor4f(0.3f, 0.4f, 0.9f, 0.6f); glTexCoord2f(0, 1); glVertex2f(0.05f, 0.95f);
            glColor4f(0.9f, 0.9f, 0.8f, 1.0f); glTexCoord2f(1, 1); glVertex2f(0.95f, 0.95f);
            glEnd();
        }
}

const struct scene_desc scene = {.draw = draw, .width = 240, .height = 200};
