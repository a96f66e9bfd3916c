/* model_render.h - softgl-render MODEL, the command (model_render.c). */
#ifndef SGL_RENDER_MODEL_RENDER_H
#define SGL_RENDER_MODEL_RENDER_H

#include "options.h"

/* Renders o->model to o->output (or MODEL's base name with .png): one image, or the --frames
 * turntable, plus the --passes images. Returns the exit status: 0, or 1 after printing one
 * line "prog: file: reason" (model, texture or output).
 * No partial output file is left behind. */
int sgl_render_model(const char *prog, const struct render_opts *o);

#endif
