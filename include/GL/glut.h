/* glut.h - the classic GLUT header: as freeglut's, it declares the standard GLUT API only
 * (<GL/freeglut_std.h>); include <GL/freeglut.h> for glutLeaveMainLoop and the other
 * freeglut extensions. */
#ifndef __GLUT_H__
#define __GLUT_H__

#include <GL/freeglut_std.h>

#endif
