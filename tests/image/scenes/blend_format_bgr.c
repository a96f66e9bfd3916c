/* blend_format_bgr.c - blending and logic ops into an OSMESA_BGR buffer (blend_format_common.h). */
#define FORMAT OSMESA_BGR
#define MESA_FORMAT OSMESA_RGBA
#include "blend_format_common.h"
