/* text.h - labels drawn into the framebuffer with glBitmap (text.c), in window pixels. */
#ifndef SGL_RENDER_TEXT_H
#define SGL_RENDER_TEXT_H

#define TEXT_CELL_W 8   /* the 8x13 font's advance, pixels */
#define TEXT_CELL_H 14  /* its cell height, pixels */

/* Draws s (ISO 8859-1) with its baseline's left end at window pixel (x, y) in colour rgb.
 * Sets the viewport to the whole w x h buffer and leaves lighting, depth test and texturing
 * off; the projection and modelview matrices are restored. */
void text_draw(int w, int h, int x, int y, const float rgb[3], const char *s);
/* Width in pixels of s. */
int text_width(const char *s);

#endif
