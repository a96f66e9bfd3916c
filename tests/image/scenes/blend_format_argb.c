/* blend_format_argb.c - blending and logic ops into an OSMESA_ARGB buffer (blend_format_common.h). */
#define FORMAT OSMESA_ARGB
#define MESA_FORMAT 0
#include "blend_format_common.h"
