/* glut_font.c - GLUT bitmap text: glutBitmapCharacter/String draw glyph cells with glBitmap at
 * the current raster position and advance it, as freeglut does, so text lands on the same pixels
 * as with freeglut + Mesa; widths, lengths and heights for layout. */
#include "glut_internal.h"
#include "glut_font.h"

#include <stddef.h>

/* The font handles are the addresses of these symbols (freeglut's ABI on Unix); their values are
 * never read. */
void *glutStrokeRoman;
void *glutStrokeMonoRoman;
void *glutBitmap9By15;
void *glutBitmap8By13;
void *glutBitmapTimesRoman10;
void *glutBitmapTimesRoman24;
void *glutBitmapHelvetica10;
void *glutBitmapHelvetica12;
void *glutBitmapHelvetica18;

/* The proportional fonts are not shipped: each draws with the fixed font of nearest height
 * (Times 10 and Helvetica 10/12 with 8x13, Times 24 and Helvetica 18 with 9x15). Stroke fonts
 * are not provided at all: NULL. */
static const sgl_glut_font *font_of(void *handle)
{
    if (handle == GLUT_BITMAP_8_BY_13 || handle == GLUT_BITMAP_TIMES_ROMAN_10 ||
        handle == GLUT_BITMAP_HELVETICA_10 || handle == GLUT_BITMAP_HELVETICA_12)
        return &sgl_glut_font_8_13;
    if (handle == GLUT_BITMAP_9_BY_15 || handle == GLUT_BITMAP_TIMES_ROMAN_24 ||
        handle == GLUT_BITMAP_HELVETICA_18)
        return &sgl_glut_font_9_15;
    return NULL;
}

static const sgl_glut_font *require_font(void *handle, const char *what)
{
    const sgl_glut_font *f = font_of(handle);
    if (!f)
        sgl_glut_warning("%s: font %p is not a bitmap font softgl-glut provides", what, handle);
    return f;
}

/* The unpack state glBitmap reads is the program's: set GLUT's (tightly packed bytes, most
 * significant bit first) around the draw and give the program's back, as freeglut does. */
static void begin_bitmaps(void)
{
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

static void draw_glyph(const sgl_glut_font *f, int c)
{
    glBitmap(f->advance, f->height, (GLfloat)f->xorig, (GLfloat)f->yorig, (GLfloat)f->advance,
             0.0f, f->bits + (size_t)c * (size_t)f->glyph_bytes);
}

void FGAPIENTRY glutBitmapCharacter(void *font, int c)
{
    const sgl_glut_font *f = require_font(font, "glutBitmapCharacter");
    /* as freeglut, character 0 and codes outside Latin-1 draw nothing and do not move */
    if (!f || c < 1 || c > 255)
        return;
    begin_bitmaps();
    draw_glyph(f, c);
    glPopClientAttrib();
}

void FGAPIENTRY glutBitmapString(void *font, const unsigned char *s)
{
    const sgl_glut_font *f = require_font(font, "glutBitmapString");
    if (!f || !s)
        return;
    begin_bitmaps();
    /* a newline goes back to where the line started and one cell height down */
    float line = 0.0f;
    for (; *s; s++) {
        if (*s == '\n') {
            glBitmap(0, 0, 0.0f, 0.0f, -line, (GLfloat)-f->height, NULL);
            line = 0.0f;
        } else {
            draw_glyph(f, *s);
            line += (float)f->advance;
        }
    }
    glPopClientAttrib();
}

int FGAPIENTRY glutBitmapWidth(void *font, int c)
{
    const sgl_glut_font *f = require_font(font, "glutBitmapWidth");
    if (!f || c < 1 || c > 255)
        return 0;
    return f->advance;
}

int FGAPIENTRY glutBitmapLength(void *font, const unsigned char *s)
{
    /* the width of the longest line, as freeglut */
    const sgl_glut_font *f = require_font(font, "glutBitmapLength");
    if (!f || !s)
        return 0;
    int longest = 0, line = 0;
    for (; *s; s++) {
        if (*s == '\n') {
            line = 0;
        } else {
            line += f->advance;
            if (line > longest)
                longest = line;
        }
    }
    return longest;
}

int FGAPIENTRY glutBitmapHeight(void *font)
{
    const sgl_glut_font *f = require_font(font, "glutBitmapHeight");
    return f ? f->height : 0;
}
