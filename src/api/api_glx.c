/* api_glx.c - glXGetProcAddress and glXGetProcAddressARB for loaders that open libGL.so.1.
 *
 * TEMPORARY: both forward to OSMesaGetProcAddress until the generated name table (branch
 * wt-e-glxml) replaces this file. softgl has no GLX: there are no GLX windows or contexts, only
 * the lookup that loaders (glad, GLEW, PyOpenGL) use to fetch gl* entry points; the context
 * comes from OSMesa or softgl-glut. */
#include <GL/gl.h>
#include <GL/osmesa.h>

/* The GLX headers' types, spelled out: softgl ships no GL/glx.h. */
typedef void (*sgl_glx_proc)(void);

GLAPI sgl_glx_proc GLAPIENTRY glXGetProcAddressARB(const GLubyte *procName);
GLAPI sgl_glx_proc GLAPIENTRY glXGetProcAddress(const GLubyte *procName);

GLAPI sgl_glx_proc GLAPIENTRY glXGetProcAddressARB(const GLubyte *procName)
{
    return OSMesaGetProcAddress((const char *)procName);
}

GLAPI sgl_glx_proc GLAPIENTRY glXGetProcAddress(const GLubyte *procName)
{
    return OSMesaGetProcAddress((const char *)procName);
}
