/* fog_exp.c - GL_EXP fog (density 0.15) on the fog_linear scene: f = exp(-d c) per fragment. */
#define FOG_MODE GL_EXP
#include "fog_linear.c"
