/*
 * signatures.c - every softgl prototype must be compatible with Mesa's.
 *
 * softgl's headers and Mesa's use the same include guards (__gl_h_,
 * __gl_glext_h_) and version and extension macros; check_signatures.sh
 * writes softgl_withdraw.h, which #undefs every one of them softgl's headers
 * defined, so that Mesa's headers are read in full after softgl's in one
 * translation unit.  C makes a second declaration of a function
 * with an incompatible type a hard error ("conflicting types"), so this
 * file compiles only if each entry point Mesa also declares has a matching
 * return type and parameter list in our headers; likewise a typedef may be
 * repeated only with the same type, which checks our PFNGL...PROC types.  Built by
 * check_signatures.sh with -iquote pointing at softgl's include directory:
 * "quoted" includes find softgl's headers, <angled> ones find Mesa's.
 */

/* Both glext.h files declare their prototypes: softgl's generated ones are
 * compared with Mesa's too. */
#define GL_GLEXT_PROTOTYPES 1
#include "GL/gl.h" /* softgl, which includes softgl's glext.h */

#ifndef SOFTGL_GL_H
#error "softgl's gl.h was not found through -iquote"
#endif

/* Withdraw softgl's guards and claims, or Mesa's headers would skip exactly
 * the declarations to compare. */
#include "softgl_withdraw.h"
#include <GL/gl.h> /* Mesa, which includes Mesa's glext.h */

/*
 * Mesa's gl.h claims 1.2 and 1.3 itself, so glext.h skipped its 1.2 and
 * 1.3 blocks, which hold most of the PFNGL...PROC types of those versions.
 * Read glext.h once more with those claims withdrawn; everything else in it
 * is a repeat of identical declarations, which C11 allows.
 */
#undef GL_VERSION_1_2
#undef GL_VERSION_1_3
#undef __gl_glext_h_
#include <GL/glext.h> /* Mesa */

/* softgl's osmesa.h; its own <GL/gl.h> is Mesa's, already read. */
#include "GL/osmesa.h"

/*
 * Mesa declares OSMESAproc as void (*)() and softgl as void (*)(void):
 * compatible types, but C forbids redefining a typedef as a different
 * type, so Mesa's copy is renamed.  OSMesaGetProcAddress is still
 * compared: its two return types must be compatible.
 */
#define OSMESAproc mesa_OSMESAproc
#include <GL/osmesa.h> /* Mesa */
#undef OSMESAproc

#ifndef SOFTGL_OSMESA_H
#error "softgl's osmesa.h was not found through -iquote"
#endif

/* A translation unit must declare something besides what it includes. */
int softgl_signatures_checked = 1;
