/* fog_exp2.c - GL_EXP2 fog (density 0.12) on the fog_linear scene: f = exp(-(d c)^2) per fragment. */
#define FOG_MODE GL_EXP2
#include "fog_linear.c"
