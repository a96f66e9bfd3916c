/* tex_wrap_modes.c - the five wrap modes with both filters: texture coordinates from -1 to 2
 * across each tile, so the texture shows three times per axis. Columns, left to right:
 * wrap_s = REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT, and wrap_t the next
 * mode in that list (so each tile tests two modes); top row GL_NEAREST, bottom row GL_LINEAR.
 * The border colour is magenta: CLAMP_TO_BORDER shows it outside, GL_CLAMP with GL_LINEAR
 * blends it into the edge texels (as Mesa does), CLAMP_TO_EDGE never shows it.
 *
 * The 4x4 texture has distinct colours per texel and an asymmetric corner so flips show. */
#include "harness.h"
#include "scene_util.h"

static void draw(int w, int h)
{
    static const GLenum modes[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                    GL_MIRRORED_REPEAT};
    static const GLfloat border[4] = {0.9f, 0.15f, 0.85f, 1};
    GLubyte img[4][4][4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            img[j][i][0] = (GLubyte)(30 + 70 * i);
            img[j][i][1] = (GLubyte)(30 + 70 * j);
            img[j][i][2] = (GLubyte)(i == 3 && j == 3 ? 255 : 90);
            img[j][i][3] = 255;
        }
    img[0][0][0] = img[0][0][1] = img[0][0][2] = 250; /* white lower-left texel */
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int k = 0; k < 10; k++) {
        int tw, th, m = k % 5;
        su_tile(k, 5, 2, w, h, &tw, &th);
        GLenum f = k < 5 ? GL_NEAREST : GL_LINEAR;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, modes[m]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, modes[(m + 1) % 5]);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, 1, 0, 1, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glBegin(GL_TRIANGLE_STRIP);
        glTexCoord2f(-1, -1); glVertex2f(0, 0);
        glTexCoord2f(2, -1); glVertex2f(1, 0);
        glTexCoord2f(-1, 2); glVertex2f(0, 1);
        glTexCoord2f(2, 2); glVertex2f(1, 1);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw, .width = 320, .height = 160};
