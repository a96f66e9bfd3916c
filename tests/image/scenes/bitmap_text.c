/* bitmap_text.c - glBitmap (spec 3.7) drawing text with a hand-drawn 8x8 font: strings in
 * several raster colours (the colour is latched by glRasterPos: a glColor after it does not
 * change the text), glyph origins (xorig, yorig) that shift glyphs off the raster position,
 * advances (xmove, ymove) including a NULL bitmap used only to move, a diagonal string moving
 * in x and y, GL_UNPACK_LSB_FIRST with a mirrored font, a 16-pixel-wide glyph with the default
 * alignment 4 (rows padded to 4 bytes), and a string started at an invalid raster position
 * (outside the view volume), which draws nothing. Bitmaps go through the fragment stage: the
 * last string is drawn with the depth test against a rectangle in front of part of it. */
#include "harness.h"
#include "scene_util.h"

#include <string.h>

/* Rows bottom first, most significant bit leftmost. */
static const GLubyte font[][8] = {
    /* H */ {0xC6, 0xC6, 0xC6, 0xFE, 0xFE, 0xC6, 0xC6, 0xC6},
    /* E */ {0xFE, 0xC0, 0xC0, 0xF8, 0xF8, 0xC0, 0xC0, 0xFE},
    /* L */ {0xFE, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0},
    /* O */ {0x7C, 0xC6, 0xC6, 0xC6, 0xC6, 0xC6, 0xC6, 0x7C},
    /* G */ {0x7C, 0xC6, 0xC6, 0xCE, 0xC0, 0xC0, 0xC6, 0x7C},
    /* F */ {0xC0, 0xC0, 0xC0, 0xF8, 0xF8, 0xC0, 0xC0, 0xFE},
    /* T */ {0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0xFF},
    /* 1 */ {0x7E, 0x18, 0x18, 0x18, 0x18, 0x78, 0x38, 0x18},
    /* . */ {0x30, 0x30, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},
};
static const char font_chars[] = "HELOGFT1.";

static const GLubyte *glyph(char c)
{
    const char *p = strchr(font_chars, c);
    return p && c ? font[p - font_chars] : NULL; /* space and unknown: NULL, only moves */
}

static void text(const char *s, float xorig, float yorig, float xmove, float ymove)
{
    for (; *s; s++)
        glBitmap(8, 8, xorig, yorig, xmove, ymove, glyph(*s));
}

static void draw(int w, int h)
{
    glClearColor(0.1f, 0.12f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    su_pixel_space(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glColor3f(1, 1, 0.2f);
    glRasterPos2f(10.5f, 220.25f);
    glColor3f(0, 0, 1); /* too late: the raster colour is already yellow */
    text("HELLO GL", 0, 0, 10, 0);

    glColor3f(0.3f, 1, 0.4f);
    glRasterPos2f(10.2f, 195.7f);
    text("FLOG 1.1", 3, -2, 9.5f, 0); /* origin offset, fractional advance */

    glColor3f(1, 0.4f, 0.3f);
    glRasterPos2i(10, 40);
    text("HELLO", 0, 0, 12, 15); /* diagonal */

    /* Mirrored font read with GL_UNPACK_LSB_FIRST: draws the same letters. */
    GLubyte mirrored[8][8];
    for (int g = 0; g < 5; g++)
        for (int r = 0; r < 8; r++) {
            GLubyte b = font[g][r], m = 0;
            for (int k = 0; k < 8; k++)
                if (b & (1u << k))
                    m = (GLubyte)(m | (0x80u >> k));
            mirrored[g][r] = m;
        }
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glColor3f(0.6f, 0.7f, 1);
    glRasterPos2i(120, 160);
    for (int g = 0; g < 5; g++)
        glBitmap(8, 8, 0, 0, 10, 0, mirrored[g]);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);

    /* A 16x8 glyph (two letters side by side) with alignment 4: rows of 2 bytes padded to 4. */
    GLubyte wide[8 * 4];
    memset(wide, 0xAA, sizeof wide); /* padding bytes must be skipped */
    for (int r = 0; r < 8; r++) {
        wide[r * 4] = font[5][r];
        wide[r * 4 + 1] = font[6][r];
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor3f(1, 0.6f, 1);
    glRasterPos2i(120, 130);
    glBitmap(16, 8, 0, 0, 20, 0, wide);
    glBitmap(16, 8, 0, 4, 20, 0, wide);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Invalid raster position: nothing drawn, and the following glBitmap calls do nothing. */
    glColor3f(1, 1, 1);
    glRasterPos3f(100, 100, 5); /* z outside [-1, 1] */
    text("HELLO", 0, 0, 10, 0);

    /* Depth test: a near rectangle hides the middle of the string. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.35f);
    glRectf(140, 70, 170, 110);
    glColor3f(0.9f, 0.9f, 0.9f);
    glRasterPos3f(110, 85, -0.5f); /* window z 0.75: behind the rectangle (0.5) */
    text("TOOL HELL", 0, 0, 9, 0);
    glDisable(GL_DEPTH_TEST);
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 240};
