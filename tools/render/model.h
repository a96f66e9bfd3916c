/* model.h - softgl-render MODEL: import a model file through assimp and render it (model.c). */
#ifndef SGL_RENDER_MODEL_H
#define SGL_RENDER_MODEL_H

#include "options.h"

/* Renders o->model to o->output (or MODEL's base name with .png), one image or the --frames
 * turntable. Returns the exit status: 0, or 1 after printing one line naming the file (model,
 * texture or output) and why; no partial output file is left behind. */
int sgl_render_model(const struct render_opts *o);

#endif
