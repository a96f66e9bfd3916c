/* freeglut.h - the whole softgl-glut API: GLUT (<GL/freeglut_std.h>) and the freeglut
 * extensions it provides (<GL/freeglut_ext.h>), as freeglut's <GL/freeglut.h>. */
#ifndef __FREEGLUT_H__
#define __FREEGLUT_H__

#include <GL/freeglut_std.h>
#include <GL/freeglut_ext.h>

#endif
