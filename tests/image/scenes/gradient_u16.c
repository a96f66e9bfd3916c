/* gradient_u16.c - precision of a GL_UNSIGNED_SHORT colour buffer: smooth-shaded ramps across
 * 1024 pixels (red along x, green along y, blue along the diagonal, alpha falling), so the
 * buffer must hold about a thousand red levels, far more than 8 bits give (the harness fails
 * the run below 900: min_red_levels), and a lit sphere drawn over them with blending. The
 * values are compared with Mesa's in 16-bit units (hpcmp), the PNG in 8 bits. */
#include "harness.h"
#include "scene_util.h"

#include "gradient_common.h"

const struct scene_desc scene = {
    .draw = gradient_draw, .width = 1024, .height = 96, .type = GL_UNSIGNED_SHORT,
    .min_red_levels = 900,
};
