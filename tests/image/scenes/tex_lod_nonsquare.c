/* tex_lod_nonsquare.c - level of detail for textures that are not square or not a power of
 * two: rho scales s by the width and t by the height (spec 3.8.8), so a 128x32 texture reaches
 * its levels at different distances along s and t. Each level is one flat colour (the colour is
 * the level). Tiles: 128x32 GL_LINEAR_MIPMAP_LINEAR on a plane receding and turned 35 degrees
 * (top left), the same with NEAREST_MIPMAP_LINEAR and mag NEAREST (top right); a 48x20 texture (levels 48x20,
 * 24x10, 12x5, 6x2, 3x1, 1x1) with GL_REPEAT (bottom left) and GL_CLAMP_TO_EDGE (bottom right),
 * LINEAR_MIPMAP_LINEAR, coloured per texel so wrapping shows. */
#include "harness.h"
#include "scene_util.h"

static const GLubyte colors[8][3] = {{230, 40, 40}, {40, 210, 60},   {50, 70, 230}, {230, 220, 40},
                                     {40, 220, 220}, {220, 50, 220}, {250, 250, 250}, {120, 60, 20}};

static void levels(int w, int h, int checker)
{
    static GLubyte img[128 * 32 * 4];
    for (int l = 0;; l++) {
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++) {
                GLubyte *t = img + 4 * (j * w + i);
                int dim = checker && ((i + j) & 1) ? 60 : 0;
                for (int c = 0; c < 3; c++)
                    t[c] = (GLubyte)(colors[l][c] > dim ? colors[l][c] - dim : 0);
                t[3] = 255;
            }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        if (w == 1 && h == 1)
            break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (int k = 0; k < 4; k++) {
        int tw, th;
        su_tile(k, 2, 2, w, h, &tw, &th);
        if (k == 0)
            levels(128, 32, 0);
        if (k == 2)
            levels(48, 20, 1);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        k == 1 ? GL_NEAREST_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
        /* NEAREST_MIPMAP_LINEAR with mag NEAREST: with LINEAR the spec's c = 0.5 applies,
         * which softgl follows and llvmpipe does not (texture_sample.c). */
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, k == 1 ? GL_NEAREST : GL_LINEAR);
        GLenum wrap = k == 3 ? GL_CLAMP_TO_EDGE : GL_REPEAT;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.6 * tw / th, 0.6 * tw / th, -0.6, 0.6, 1, 100);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslated(0, -0.4, -1.2);
        glRotated(-70, 1, 0, 0);
        glRotated(35, 0, 0, 1);
        float rep = k == 3 ? 1.0f : 3.0f;
        glBegin(GL_TRIANGLE_STRIP);
        glTexCoord2f(0, 0); glVertex2d(-3, -3);
        glTexCoord2f(rep, 0); glVertex2d(3, -3);
        glTexCoord2f(0, rep); glVertex2d(-3, 3);
        glTexCoord2f(rep, rep); glVertex2d(3, 3);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw};
