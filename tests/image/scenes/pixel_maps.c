/* pixel_maps.c - glPixelMap at work (spec 3.6.3, 3.6.5): an asymmetric RGBA image read back with
 * GL_MAP_COLOR through R_TO_R (4-level posterize), G_TO_G (256-entry inversion), B_TO_B (2-level
 * threshold) and A_TO_A, and drawn again; the same image loaded as a texture with GL_MAP_COLOR;
 * a GL_COLOR_INDEX image through 16-entry I_TO_R/G/B/A maps, drawn with glDrawPixels, as a
 * GL_BITMAP image, and loaded as a texture with GL_INDEX_OFFSET; and a stencil image read back
 * through S_TO_S with GL_MAP_STENCIL, written again, then shown by stencil-tested quads.
 * Map entries are multiples of 1/255 and no lookup address falls on a rounding tie, so both
 * implementations give exact bytes. Left out, as Mesa 22.3.6's llvmpipe deviates from the spec
 * there (tests/errors/errors_pixel_maps.c checks softgl alone): glDrawPixels / glCopyPixels with
 * GL_MAP_COLOR (channels mixed up) or GL_MAP_STENCIL (ignored), and GL_INDEX_SHIFT /
 * GL_INDEX_OFFSET in glDrawPixels of colour indices (ignored). */
#include "harness.h"
#include "scene_util.h"

#include <stdint.h>

#define IW 64
#define IH 48

/* A textured quad of the bound texture, 1:1 with its texels, lower-left corner at (x, y). */
static void texture_quad(int x, int y)
{
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2i(x, y);
    glTexCoord2f(1, 0);
    glVertex2i(x + IW, y);
    glTexCoord2f(1, 1);
    glVertex2i(x + IW, y + IH);
    glTexCoord2f(0, 1);
    glVertex2i(x, y + IH);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

static void draw(int w, int h)
{
    static uint8_t rgba[IH][IW][4], mapped[IH][IW][4];
    static uint8_t index[IH][IW], bits[IH][IW / 8], stencil[IH][IW], remapped[IH][IW];
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            /* Red rises to the right, green upwards, blue along the diagonal; an "F"-like
             * notch of full alpha-less black marks the orientation. */
            rgba[y][x][0] = (uint8_t)(x * 255 / (IW - 1));
            rgba[y][x][1] = (uint8_t)(y * 255 / (IH - 1));
            rgba[y][x][2] = (uint8_t)((x + y) * 255 / (IW + IH - 2));
            rgba[y][x][3] = 255;
            if (x > 8 && x < 14 && y > 6 && y < 40)
                rgba[y][x][0] = rgba[y][x][1] = rgba[y][x][2] = 0;
            if (x >= 14 && x < 30 && y > 34 && y < 40)
                rgba[y][x][0] = rgba[y][x][1] = rgba[y][x][2] = 0;
            index[y][x] = (uint8_t)((x / 8 + 3 * (y / 8)) % 19); /* 16..18 wrap to 0..2 */
            stencil[y][x] = (uint8_t)((x / 16 + y / 12) % 4);
        }
    for (int y = 0; y < IH; y++)
        for (int b = 0; b < IW / 8; b++)
            bits[y][b] = (uint8_t)((y / 4) % 2 ? 0xF0 >> (b % 4) : 0x0F << (b % 3));

    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    su_pixel_space(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* Component maps. */
    static GLfloat rr[4], gg[256], bb[2], aa[1];
    for (int i = 0; i < 4; i++)
        rr[i] = (float)(i * 85) / 255.0f; /* 0, 1/3, 2/3, 1 */
    for (int i = 0; i < 256; i++)
        gg[i] = (float)(255 - i) / 255.0f;
    bb[0] = 51.0f / 255.0f;
    bb[1] = 204.0f / 255.0f;
    aa[0] = 1.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, rr);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, gg);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, bb);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 1, aa);

    /* Top row: the image as given; read back through the maps and drawn again; loaded as a
     * texture through the maps. */
    glRasterPos2i(10, 190);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glReadPixels(10, 190, IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, mapped);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, IW, IH, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glRasterPos2i(90, 190);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, mapped);
    texture_quad(170, 190);

    /* Middle row: colour indices through I_TO_R/G/B/A (16 entries: index & 15). */
    static GLfloat ir[16], ig[16], ib[16], ia[16];
    for (int i = 0; i < 16; i++) {
        ir[i] = (float)((i * 7) % 16 * 17) / 255.0f;
        ig[i] = (float)((15 - i) * 17) / 255.0f;
        ib[i] = (float)((i % 4) * 85) / 255.0f;
        ia[i] = 1.0f;
    }
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 16, ib);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 16, ia);
    glRasterPos2i(10, 110);
    glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index);
    /* Bitmap indices: 0 and 1 only, at zoom (1, 1.5). */
    glRasterPos2i(170, 100);
    glPixelZoom(1, 1.5f);
    glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_BITMAP, bits);
    glPixelZoom(1, 1);
    /* As a texture, with index offset 5 (index i shows entry (i + 5) & 15). */
    glPixelTransferi(GL_INDEX_OFFSET, 5);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, IW, IH, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    texture_quad(90, 110);

    /* Bottom row: a stencil image of 0..3, read back through S_TO_S (a rotation 0->2, 1->3,
     * 2->1, 3->0) and written again to the right; stencil-tested quads then show both. */
    static const GLuint ss[4] = { 2, 3, 1, 0 };
    glRasterPos2i(10, 20);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, ss);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(10, 20, IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, remapped);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glRasterPos2i(90, 20);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, remapped);
    glEnable(GL_STENCIL_TEST);
    static const float c[4][3] = {
        { 0.9f, 0.2f, 0.2f }, { 0.2f, 0.8f, 0.3f }, { 0.2f, 0.4f, 0.9f }, { 0.95f, 0.85f, 0.2f },
    };
    for (int v = 0; v < 4; v++) {
        glStencilFunc(GL_EQUAL, v, 0xff);
        glColor3fv(c[v]);
        glRecti(0, 10, 170, 80);
    }
    glDisable(GL_STENCIL_TEST);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 256};
