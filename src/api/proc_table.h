/* proc_table.h - the generated name table (proc_table.c, tools/gen_gl.py) and its lookup. */
#ifndef SGL_PROC_TABLE_H
#define SGL_PROC_TABLE_H

#include <GL/gl.h>
#include <stddef.h>

/* The generic function pointer every GetProcAddress returns; callers cast it back. */
typedef void (*sgl_proc)(void);

typedef struct {
    const char *name; /* "glActiveTextureARB" */
    sgl_proc proc;
} sgl_proc_entry;

/* Sorted by strcmp of name; every entry points at a function of this library. */
extern const sgl_proc_entry sgl_proc_table[];
extern const size_t sgl_proc_table_size;

/* glGetString(GL_VERSION): "1.1 softgl 0.1", the highest version all of whose commands are
 * exported (gl_extensions.txt), then the library's name and version (CMakeLists.txt). */
extern const char sgl_gl_version_string[];
/* The same version as numbers: OSMesaCreateContextAttribs accepts requests up to it. */
extern const int sgl_gl_version_major, sgl_gl_version_minor;
/* The advertised extensions, space-separated, as glGetString(GL_EXTENSIONS) returns them. */
extern const char sgl_gl_extensions_string[];

/* The function named name, or NULL for a name the table does not hold (or NULL). */
sgl_proc sgl_proc_lookup(const char *name);

/*
 * GLX's loader entry points, exported by libsoftgl so that loaders which dlopen it under
 * libGL.so.1's name (glad, GLEW, PyOpenGL) resolve GL names through the same table as
 * OSMesaGetProcAddress. softgl has no GLX: only these two functions of GLX exist, and no
 * public header declares them (a program includes its own GL/glx.h).
 */
GLAPI sgl_proc GLAPIENTRY glXGetProcAddress(const GLubyte *procName);
GLAPI sgl_proc GLAPIENTRY glXGetProcAddressARB(const GLubyte *procName);

#endif
