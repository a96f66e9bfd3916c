/* drawpixels_fragment_ops.c - pixel rectangles go through the per-fragment operations like any
 * primitive (spec 3.6.5, 3.7): one 40x30 image (a colour ramp with an alpha ramp and an F) and
 * one 16x16 bitmap drawn under, per tile (reading order): 0 GL_MODULATE texturing with the
 * raster position's texture coordinates (one texel for the whole rectangle), 1 GL_DECAL with a
 * half-transparent texel, 2 alpha blending over a
 * striped background, 3 the alpha test (GL_GREATER 0.5 cuts the image in half), 4 GL_XOR logic
 * op, 5 the stencil test against a disc written with glClear through a scissor box and a
 * stencil image, 6 the depth test of a zoomed image against a slanted quad, 7 colour mask
 * (green off) with GL_ADD blending, 8 a bitmap blended with its raster colour's alpha. Fog is
 * left out: Mesa 22.3.6 does not fog pixel rectangles (the spec fogs every fragment, and so do
 * we); so are textured bitmaps: Mesa 22.3.6 (llvmpipe) crashes in the next draw after a
 * glBitmap with GL_TEXTURE_2D enabled and GL_REPLACE. */
#include "harness.h"
#include "scene_util.h"

#include <stdint.h>

#define IW 40
#define IH 30

static uint8_t img[IH][IW][4];
static GLubyte bits[16 * 2];

static void tile_origin(int i, int w, int h, int *x, int *y)
{
    int tw = w / 3, th = h / 3;
    *x = (i % 3) * tw;
    *y = h - th - (i / 3) * th;
}

static void stripes(int x, int y)
{
    for (int k = 0; k < 8; k++) {
        glColor3f(k % 2 ? 0.8f : 0.2f, 0.3f, k % 2 ? 0.2f : 0.7f);
        glRectf((float)x + 5 + 7 * k, (float)y + 5, (float)x + 12 + 7 * k, (float)y + 75);
    }
}

static void draw(int w, int h)
{
    for (int y = 0; y < IH; y++)
        for (int x = 0; x < IW; x++) {
            uint8_t *p = img[y][x];
            p[0] = (uint8_t)(x * 255 / (IW - 1));
            p[1] = (uint8_t)(255 - y * 255 / (IH - 1));
            p[2] = (uint8_t)((x / 5 + y / 5) % 2 ? 220 : 60);
            p[3] = (uint8_t)(x * 255 / (IW - 1));
            if ((x >= 3 && x < 6 && y >= 3 && y < 26) || (y >= 23 && y < 26 && x >= 3 && x < 20) ||
                (y >= 13 && y < 16 && x >= 3 && x < 14))
                p[0] = p[1] = p[2] = p[3] = 255;
        }
    for (int r = 0; r < 16; r++) {
        bits[r * 2] = (GLubyte)(0xFF << (r % 8));
        bits[r * 2 + 1] = (GLubyte)(r < 8 ? 0x0F : 0xF0);
    }
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    su_pixel_space(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    static const GLubyte tex[2][2][4] = {{{255, 60, 60, 255}, {60, 255, 60, 255}},
                                         {{60, 60, 255, 255}, {255, 255, 60, 128}}};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    int x, y;

    /* 0: modulate by the texel at (0.75, 0.25) (green) */
    tile_origin(0, w, h, &x, &y);
    glEnable(GL_TEXTURE_2D);
    glTexCoord2f(0.75f, 0.25f);
    glRasterPos2i(x + 20, y + 25);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    /* 1: GL_DECAL with the half-transparent texel at (0.75, 0.75): image and yellow mixed */
    tile_origin(1, w, h, &x, &y);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexCoord2f(0.75f, 0.75f);
    glRasterPos2i(x + 20, y + 25);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDisable(GL_TEXTURE_2D);
    glTexCoord2f(0, 0);

    /* 2: blending over stripes */
    tile_origin(2, w, h, &x, &y);
    stripes(x, y);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(x + 20, y + 25);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_BLEND);

    /* 3: alpha test */
    tile_origin(3, w, h, &x, &y);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glRasterPos2i(x + 20, y + 25);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_ALPHA_TEST);

    /* 4: XOR over stripes */
    tile_origin(4, w, h, &x, &y);
    stripes(x, y);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glRasterPos2i(x + 20, y + 25);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_COLOR_LOGIC_OP);

    /* 5: stencil: a 1 written by a scissored clear (left part) and by a stencil image (a
     * triangle of 2s on the right); the image is drawn where the stencil is non-zero. */
    tile_origin(5, w, h, &x, &y);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x + 15, y + 20, 25, 40);
    glClearStencil(1);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    static uint8_t tri[30][30];
    for (int j = 0; j < 30; j++)
        for (int i = 0; i < 30; i++)
            tri[j][i] = (uint8_t)(i < j ? 2 : 0);
    glRasterPos2i(x + 40, y + 22);
    glDrawPixels(30, 30, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, tri);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glRasterPos2i(x + 20, y + 25);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_STENCIL_TEST);

    /* 6: depth test: a slanted quad (z from -0.9 to 0.9 left to right) then the image zoomed
     * 1.5 x 2 at window z 0.5: visible only where the quad is farther. */
    tile_origin(6, w, h, &x, &y);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex3f((float)x + 5, (float)y + 5, 0.9f);
    glVertex3f((float)x + 80, (float)y + 5, -0.9f);
    glVertex3f((float)x + 5, (float)y + 80, 0.9f);
    glVertex3f((float)x + 80, (float)y + 80, -0.9f);
    glEnd();
    glRasterPos2i(x + 10, y + 10);
    glPixelZoom(5.0f / 3.0f, 2);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glDisable(GL_DEPTH_TEST);

    /* 7: green masked, additive blending over stripes */
    tile_origin(7, w, h, &x, &y);
    stripes(x, y);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glRasterPos2i(x + 20, y + 25);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* 8: bitmaps blended with the raster colour's alpha */
    tile_origin(8, w, h, &x, &y);
    stripes(x, y);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int k = 0; k < 3; k++) {
        glColor4f(1, 1, 0.2f, 0.25f + 0.35f * k);
        glRasterPos2i(x + 10 + 22 * k, y + 30);
        glBitmap(16, 16, 0, 0, 0, 0, bits);
    }
    glDisable(GL_BLEND);
}

const struct scene_desc scene = {.draw = draw, .width = 255, .height = 255};
