/* blend_format_rgb.c - blending and logic ops into an OSMESA_RGB buffer (blend_format_common.h). */
#define FORMAT OSMESA_RGB
#define MESA_FORMAT OSMESA_RGBA
#include "blend_format_common.h"
