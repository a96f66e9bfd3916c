/* tex_pixel_store.c - the unpack pixel store applied to glTexImage2D and glTexSubImage2D:
 * one client image (a 13 x 11 RGB picture with a red "F" on a gradient) read with different
 * GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS / SKIP_ROWS and
 * GL_UNPACK_SWAP_BYTES settings, each result drawn with GL_NEAREST in one cell of a 4x3 grid.
 *
 * Cells (reading order): packed widths 5 and 7 at alignments 1, 2, 4 and 8 over a buffer laid
 * out for that alignment (so every cell shows the same picture when the rows are found
 * correctly); a 6x5 window into the 13-wide image by row length and skips; the same window by
 * glTexSubImage2D into a grey texture; 16-bit components with swapped bytes; a luminance
 * image with odd width at alignment 4; and skips with the default row length. */
#include "harness.h"
#include "scene_util.h"

#include <string.h>

enum { IW = 13, IH = 11 };

static GLubyte image[IH][IW][3]; /* the picture, tightly packed */

static void make_image(void)
{
    for (int j = 0; j < IH; j++)
        for (int i = 0; i < IW; i++) {
            image[j][i][0] = (GLubyte)(20 + 15 * i);
            image[j][i][1] = (GLubyte)(30 + 20 * j);
            image[j][i][2] = (GLubyte)(200 - 10 * i);
        }
    /* An "F" at column 3, rows 2..8; bars on rows 8 and 5. */
    for (int j = 2; j <= 8; j++) {
        image[j][3][0] = 255;
        image[j][3][1] = image[j][3][2] = 0;
    }
    for (int i = 4; i <= 7; i++) {
        image[8][i][0] = 255;
        image[8][i][1] = image[8][i][2] = 0;
    }
    for (int i = 4; i <= 6; i++) {
        image[5][i][0] = 255;
        image[5][i][1] = image[5][i][2] = 0;
    }
}

/* The bottom-left w x h block of the picture, written for alignment a (rows padded to a
 * multiple of a bytes, the padding 0x80) into buf. */
static void layout(GLubyte *buf, int w, int h, int a)
{
    int stride = (w * 3 + a - 1) / a * a;
    memset(buf, 0x80, (size_t)(stride * h));
    for (int j = 0; j < h; j++)
        memcpy(buf + j * stride, image[j], (size_t)(w * 3));
}

static void cell(int k, int w, int h)
{
    int tw, th;
    su_tile(k, 4, 3, w, h, &tw, &th);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Inset so the cells stay apart; corners off pixel centres. */
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex2f(0.05f, 0.05f);
    glTexCoord2f(1, 0); glVertex2f(0.95f, 0.05f);
    glTexCoord2f(1, 1); glVertex2f(0.95f, 0.95f);
    glTexCoord2f(0, 0); glVertex2f(0.05f, 0.05f);
    glTexCoord2f(1, 1); glVertex2f(0.95f, 0.95f);
    glTexCoord2f(0, 1); glVertex2f(0.05f, 0.95f);
    glEnd();
}

static void reset_store(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
}

static void draw(int w, int h)
{
    static GLubyte buf[4096];
    make_image();
    glClearColor(0.15f, 0.15f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    int k = 0;

    /* 1-8: alignments 1, 2, 4, 8 for widths 5 and 7 (rows of 15 and 21 bytes). */
    static const int aligns[4] = {1, 2, 4, 8};
    for (int wi = 0; wi < 2; wi++) {
        int tw = wi ? 7 : 5;
        for (int a = 0; a < 4; a++) {
            layout(buf, tw, 9, aligns[a]);
            glPixelStorei(GL_UNPACK_ALIGNMENT, aligns[a]);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, tw, 9, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
            cell(k++, w, h);
        }
    }
    reset_store();

    /* 9: a 6x5 window at (2, 3) of the 13-wide picture. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, IW);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 6, 5, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
    cell(k++, w, h);

    /* 10: the same window by glTexSubImage2D into the middle of a grey 10x9 texture. */
    reset_store();
    memset(buf, 90, 10 * 9 * 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 10, 9, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, IW);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 2, 6, 5, GL_RGB, GL_UNSIGNED_BYTE, image);
    cell(k++, w, h);

    /* 11: 16-bit components, bytes swapped: the high byte of each value comes first. */
    reset_store();
    {
        static GLushort shorts[9][7][3];
        for (int j = 0; j < 9; j++)
            for (int i = 0; i < 7; i++)
                for (int c = 0; c < 3; c++) {
                    GLushort v = (GLushort)(image[j][i][c] * 256u + (unsigned)(i * 7 + j));
                    shorts[j][i][c] = (GLushort)((v >> 8) | (v << 8));
                }
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 7, 9, 0, GL_RGB, GL_UNSIGNED_SHORT, shorts);
        cell(k++, w, h);
    }

    /* 12: luminance, width 5 at alignment 4 (rows padded from 5 to 8 bytes), with 1 skipped
     * row and 2 skipped pixels at the default row length. */
    reset_store();
    {
        GLubyte lum[12][8];
        memset(lum, 0, sizeof lum);
        for (int j = 0; j < 12; j++)
            for (int i = 0; i < 7; i++)
                lum[j][i] = (GLubyte)(j == 6 || i == 3 ? 250 : 30 + 20 * j + 9 * i);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 5, 10, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
        cell(k++, w, h);
    }
    reset_store();
    glDisable(GL_SCISSOR_TEST);
}

const struct scene_desc scene = {.draw = draw};
