/* blend_format_bgra.c - blending and logic ops into an OSMESA_BGRA buffer (blend_format_common.h). */
#define FORMAT OSMESA_BGRA
#define MESA_FORMAT 0
#include "blend_format_common.h"
