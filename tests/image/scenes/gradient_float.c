/* gradient_float.c - gradient_u16's scene in a GL_FLOAT colour buffer: a thousand red levels
 * (at least 900, min_red_levels), compared with Mesa in 16-bit units and in 8 bits. */
#include "harness.h"
#include "scene_util.h"

#include "gradient_common.h"

const struct scene_desc scene = {
    .draw = gradient_draw, .width = 1024, .height = 96, .type = GL_FLOAT, .min_red_levels = 900,
};
