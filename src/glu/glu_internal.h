/* glu_internal.h - what the GLU sources share: the quadric object and small helpers. GLU is a
 * client of GL: it only calls public gl* entry points, so it works on any GL (softgl or Mesa). */
#ifndef SGLU_INTERNAL_H
#define SGLU_INTERNAL_H

#include <GL/glu.h>

/* Callback type for GLU_ERROR on a quadric (cast from _GLUfuncptr). */
typedef void (GLAPIENTRYP sglu_error_cb)(GLenum);

struct GLUquadric {
    GLenum draw_style;  /* GLU_FILL (default), GLU_LINE, GLU_SILHOUETTE, GLU_POINT */
    GLenum normals;     /* GLU_SMOOTH (default), GLU_FLAT, GLU_NONE */
    GLenum orientation; /* GLU_OUTSIDE (default), GLU_INSIDE */
    GLboolean texture;  /* generate texture coordinates, default GL_FALSE */
    sglu_error_cb error_cb; /* GLU_ERROR callback, NULL when none */
};

/* quadric.c: report err through the quadric's GLU_ERROR callback (nothing without one). */
void sglu_quadric_error(GLUquadric *q, GLenum err);

#endif
