/* tex_lit_sphere.c - texturing on curved, lit geometry: two spheres (s around, t pole to
 * pole) with a mipmapped 64x32 checker-and-stripes texture MODULATEd by per-vertex lighting.
 * Left: LINEAR_MIPMAP_LINEAR (the trilinear fast path); right: NEAREST_MIPMAP_NEAREST with
 * NEAREST magnification, where the per-quad LOD on a surface curving away (derivatives that
 * change across the quad) decides the level boundaries. The texture repeats 4 x 2 times via
 * the texture matrix. */
#include "harness.h"
#include "scene_util.h"

static void make_mipmaps(void)
{
    static GLubyte lev[64 * 32 * 4];
    for (int l = 0, w = 64, h = 32;; l++) {
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++) {
                GLubyte *t = lev + 4 * (j * w + i);
                int on = ((i * 8 / w) + (j * 4 / h)) & 1;
                t[0] = (GLubyte)(on ? 240 : 60 + 20 * l);
                t[1] = (GLubyte)(on ? 200 - 15 * l : 90);
                t[2] = (GLubyte)(j * 4 / h == 1 ? 250 : 40 + 25 * l);
                t[3] = 255;
            }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, lev);
        if (w == 1 && h == 1)
            break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

static void draw(int w, int h)
{
    static const GLfloat pos[4] = {-1, 1, 1, 0}, amb[4] = {0.2f, 0.2f, 0.2f, 1};
    static const GLfloat white[4] = {1, 1, 1, 1}, zero[4] = {0, 0, 0, 1};
    glClearColor(0.1f, 0.12f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    make_mipmaps();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(4, 2, 1);
    su_camera(30, w, h, 7);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    su_light(GL_LIGHT0, pos, zero, white, zero);
    glEnable(GL_LIGHT0);
    for (int k = 0; k < 2; k++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        k ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, k ? GL_NEAREST : GL_LINEAR);
        glPushMatrix();
        glTranslated(k ? 1.05 : -1.05, 0, 0);
        glRotated(-60, 1, 0, 0);
        glRotated(25, 0, 0, 1);
        su_material(GL_FRONT, white, white, zero, 1);
        su_sphere(1.0, 48, 32);
        glPopMatrix();
    }
}

const struct scene_desc scene = {.draw = draw};
