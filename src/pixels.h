/* pixels.h - rasterization of pixel rectangles (pixels.c) and the accumulation buffer
 * (accum.c): what api_pixels.c calls after validating glDrawPixels, glCopyPixels, glBitmap,
 * glAccum and glClear(GL_ACCUM_BUFFER_BIT). */
#ifndef SGL_PIXELS_H
#define SGL_PIXELS_H

#include "context.h"

enum sgl_pixels_kind {
    SGL_PIXELS_COLOR,   /* rgba: colour per pixel (after pixel transfer, clamped) */
    SGL_PIXELS_DEPTH,   /* depth: window z per pixel, colour from the raster position */
    SGL_PIXELS_STENCIL, /* index: written to the stencil buffer (scissor, write mask) */
    SGL_PIXELS_BITMAP   /* bits: 1 = fragment with the raster position's colour */
};

/* An image of width x height values, row 0 at the bottom, placed with its lower-left corner at
 * window (x, y) and each pixel covering zoom_x x zoom_y window pixels (negative: mirrored). */
typedef struct sgl_pixel_rect {
    enum sgl_pixels_kind kind;
    int width, height;
    double x, y;
    double zoom_x, zoom_y;
    const float *rgba;
    const float *depth;
    const uint32_t *index;
    const uint8_t *bits;
} sgl_pixel_rect;

/* Generate the fragments of img (through sgl_fragment_block with the raster position's z,
 * colour, texture coordinates and fog as the constant attributes), or write its stencil values.
 * The caller checked that the raster position is valid. */
void sgl_pixels_draw(sgl_context *ctx, const sgl_pixel_rect *img);

/* accum.c */
/* (Re)allocate the accumulation buffer for the bound size when the context has accum bits;
 * false on allocation failure (the old buffer is kept). Called by sgl_fb_bind. */
bool sgl_accum_bind(sgl_context *ctx, int width, int height);
void sgl_accum_free(sgl_context *ctx);
/* glClear(GL_ACCUM_BUFFER_BIT) inside the scissor rectangle r (x0, y0, x1, y1 exclusive). */
void sgl_accum_clear(sgl_context *ctx, const int r[4]);
/* glAccum after validation (op valid, buffer present, outside glBegin/glEnd). */
void sgl_accum(sgl_context *ctx, GLenum op, float value);

#endif
