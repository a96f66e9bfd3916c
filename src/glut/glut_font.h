/* glut_font.h - a GLUT bitmap font: fixed-width glyph cells drawn with glBitmap. */
#ifndef SGL_GLUT_FONT_H
#define SGL_GLUT_FONT_H

#include <GL/gl.h>

typedef struct sgl_glut_font {
    int advance;          /* cell width = raster position move per character, pixels */
    int height;           /* cell height (glutBitmapHeight) */
    int xorig, yorig;     /* glBitmap origin: the baseline is yorig rows above the cell bottom */
    int glyph_bytes;      /* bytes of one glyph: height rows of (advance + 7) / 8 bytes */
    const GLubyte *bits;  /* 256 glyphs, bottom row first, most significant bit leftmost */
} sgl_glut_font;

extern const sgl_glut_font sgl_glut_font_8_13;
extern const sgl_glut_font sgl_glut_font_9_15;

#endif
