/* select.h - the GL_SELECT and GL_FEEDBACK render modes (select.c): what primitive assembly and
 * the raster-position code hand over instead of rasterizing. */
#ifndef SGL_SELECT_H
#define SGL_SELECT_H

#include "context.h"
#include "raster.h"

/* Primitive assembly (prim.c) calls these instead of sgl_raster_* when ctx->render_mode is not
 * GL_RENDER, with the same arguments: the primitive after clipping, culling and polygon mode.
 * GL_SELECT records its window z in the current hit; GL_FEEDBACK writes its tokens. */
void sgl_select_triangle(sgl_context *ctx, const sgl_vertex *v0, const sgl_vertex *v1,
                         const sgl_vertex *v2, const sgl_prim_attr *pa);
void sgl_select_line(sgl_context *ctx, const sgl_vertex *v0, const sgl_vertex *v1,
                     const sgl_prim_attr *pa);
void sgl_select_point(sgl_context *ctx, const sgl_vertex *v, const sgl_prim_attr *pa);

/* For the raster position (glRasterPos, glWindowPos) and the pixel commands (glBitmap,
 * glDrawPixels, glCopyPixels), which the specification also makes hit or write feedback when
 * the raster position is valid:
 *   GL_SELECT: a hit at window z (in [0,1]);
 *   GL_FEEDBACK: `token` (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN) and the
 *   current raster position as one vertex (for glRasterPos itself nothing is written: pass 0).
 * Nothing in GL_RENDER mode. */
void sgl_select_raster_hit(sgl_context *ctx, GLenum token);

/* GL_SELECT: extend the current hit's z range by window z in [0,1]. */
void sgl_select_hit(sgl_context *ctx, float z);

/* The name stack and mode changes (api_select.c does the argument and state checks). */
GLint sgl_select_render_mode(sgl_context *ctx, GLenum mode); /* returns glRenderMode's value */
void sgl_select_init_names(sgl_context *ctx);
void sgl_select_load_name(sgl_context *ctx, GLuint name);   /* depth > 0 */
void sgl_select_push_name(sgl_context *ctx, GLuint name);   /* depth < max */
void sgl_select_pop_name(sgl_context *ctx);                 /* depth > 0 */
/* Writes a hit record for the current hit, if any (before every name stack change). */
void sgl_select_flush_hit(sgl_context *ctx);
/* glPassThrough in GL_FEEDBACK mode. */
void sgl_feedback_pass_through(sgl_context *ctx, GLfloat token);

/* glGet: GL_RENDER_MODE, GL_NAME_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH, GL_SELECTION_BUFFER_SIZE,
 * GL_FEEDBACK_BUFFER_SIZE, GL_FEEDBACK_BUFFER_TYPE: stores the value(s) in v and returns how many
 * (1), or 0 for any other pname. */
int sgl_select_get(const sgl_context *ctx, GLenum pname, double *v);

#endif
