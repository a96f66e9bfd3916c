/* tex_mag_filters.c - texture magnification: an 8x8 texture of distinct colours with an "F"
 * in it, magnified about 13x with GL_NEAREST (left column) and GL_LINEAR (right column), once
 * flat in screen space and slightly rotated (top row), once on a plane receding in perspective
 * (bottom row; still magnified everywhere, so only the mag filter is used).
 *
 * The scale (8 texels over 107 pixels) and rotation keep texel boundaries off pixel centres:
 * where a boundary passes exactly through a centre, NEAREST may pick either texel. */
#include "harness.h"
#include "scene_util.h"

static void make_texture(void)
{
    GLubyte img[8][8][4];
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            img[j][i][0] = (GLubyte)(40 + 27 * i);
            img[j][i][1] = (GLubyte)(30 + 29 * j);
            img[j][i][2] = (GLubyte)(((i + j) & 1) ? 200 : 60);
            img[j][i][3] = 255;
        }
    /* An "F": column 2, rows 1..6; bars at rows 6 and 4. */
    for (int j = 1; j <= 6; j++)
        img[j][2][0] = img[j][2][1] = img[j][2][2] = 255;
    for (int i = 3; i <= 5; i++)
        img[6][i][0] = img[6][i][1] = img[6][i][2] = 255;
    for (int i = 3; i <= 4; i++)
        img[4][i][0] = img[4][i][1] = img[4][i][2] = 255;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
}

static void quad(double x0, double y0, double x1, double y1)
{
    /* Two triangles with the same diagonal on every implementation. */
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex2d(x0, y0);
    glTexCoord2f(1, 0); glVertex2d(x1, y0);
    glTexCoord2f(1, 1); glVertex2d(x1, y1);
    glTexCoord2f(0, 0); glVertex2d(x0, y0);
    glTexCoord2f(1, 1); glVertex2d(x1, y1);
    glTexCoord2f(0, 1); glVertex2d(x0, y1);
    glEnd();
}

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.1f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    make_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int k = 0; k < 4; k++) {
        int tw, th;
        su_tile(k, 2, 2, w, h, &tw, &th);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, k % 2 ? GL_LINEAR : GL_NEAREST);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (k < 2) {
            glOrtho(0, tw, 0, th, -1, 1);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glTranslated(tw / 2.0, th / 2.0, 0);
            glRotated(7, 0, 0, 1);
            quad(-53.5, -53.5, 53.5, 53.5);
        } else {
            glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glTranslated(0, -0.1, -1.6);
            glRotated(-55, 1, 0, 0);
            quad(-0.45, -0.7, 0.45, 0.5);
        }
    }
}

const struct scene_desc scene = {.draw = draw};
