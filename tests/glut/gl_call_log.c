/* gl_call_log.c - test-only LD_PRELOAD library that logs, as text, the GL calls a GLUT shape
 * makes (array pointers, client state, every vertex each glDrawArrays/glDrawElements reads with
 * its position, normal and texture coordinate) and forwards them. glut.shape_geometry runs
 * freeglut's shapes and softgl's glut_shapes.c under it and compares the two logs.
 * GL_CALL_LOG names the output file. Float and double arrays only (all the shapes use). */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

static FILE *out;
static struct array { GLint size; GLenum type; GLsizei stride; const void *p; int on; } va, na, ta;

static FILE *log_file(void)
{
    if (!out) {
        const char *f = getenv("GL_CALL_LOG");
        out = f ? fopen(f, "w") : NULL;
        if (!out)
            out = stderr;
    }
    return out;
}

#define NEXT(name, ...) \
    static void (*real)(__VA_ARGS__); \
    if (!real) \
        real = (void (*)(__VA_ARGS__))dlsym(RTLD_NEXT, #name)

static void set_array(struct array *a, GLint size, GLenum type, GLsizei stride, const void *p)
{
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->p = p;
}

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    NEXT(glVertexPointer, GLint, GLenum, GLsizei, const void *);
    set_array(&va, size, type, stride, p);
    fprintf(log_file(), "VertexPointer %d 0x%x %d\n", size, type, stride);
    real(size, type, stride, p);
}

void glNormalPointer(GLenum type, GLsizei stride, const void *p)
{
    NEXT(glNormalPointer, GLenum, GLsizei, const void *);
    set_array(&na, 3, type, stride, p);
    fprintf(log_file(), "NormalPointer 0x%x %d\n", type, stride);
    real(type, stride, p);
}

void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    NEXT(glTexCoordPointer, GLint, GLenum, GLsizei, const void *);
    set_array(&ta, size, type, stride, p);
    fprintf(log_file(), "TexCoordPointer %d 0x%x %d\n", size, type, stride);
    real(size, type, stride, p);
}

static struct array *which(GLenum a)
{
    return a == GL_VERTEX_ARRAY ? &va : a == GL_NORMAL_ARRAY ? &na
         : a == GL_TEXTURE_COORD_ARRAY ? &ta : NULL;
}

void glEnableClientState(GLenum a)
{
    NEXT(glEnableClientState, GLenum);
    fprintf(log_file(), "EnableClientState 0x%x\n", a);
    if (which(a))
        which(a)->on = 1;
    real(a);
}

void glDisableClientState(GLenum a)
{
    NEXT(glDisableClientState, GLenum);
    fprintf(log_file(), "DisableClientState 0x%x\n", a);
    if (which(a))
        which(a)->on = 0;
    real(a);
}

static void put(const char *tag, const struct array *a, int i)
{
    if (!a->on)
        return;
    int es = a->type == GL_DOUBLE ? 8 : 4;
    const char *b = (const char *)a->p + (size_t)i * (a->stride ? a->stride : a->size * es);
    fprintf(log_file(), " %s", tag);
    for (int c = 0; c < a->size; c++)
        fprintf(log_file(), " %.9g",
                a->type == GL_DOUBLE ? ((const double *)b)[c] : (double)((const float *)b)[c]);
}

static void vertex(int i)
{
    fprintf(log_file(), "  [%d]", i);
    put("v", &va, i);
    put("n", &na, i);
    put("t", &ta, i);
    fprintf(log_file(), "\n");
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    NEXT(glDrawArrays, GLenum, GLint, GLsizei);
    fprintf(log_file(), "DrawArrays %d %d %d\n", mode, first, count);
    for (int i = first; i < first + count; i++)
        vertex(i);
    real(mode, first, count);
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *idx)
{
    NEXT(glDrawElements, GLenum, GLsizei, GLenum, const void *);
    fprintf(log_file(), "DrawElements %d %d 0x%x\n", mode, count, type);
    for (int i = 0; i < count; i++)
        vertex(type == GL_UNSIGNED_BYTE ? ((const GLubyte *)idx)[i]
               : type == GL_UNSIGNED_SHORT ? ((const GLushort *)idx)[i]
                                           : (int)((const GLuint *)idx)[i]);
    real(mode, count, type, idx);
}

void glBegin(GLenum m)
{
    NEXT(glBegin, GLenum);
    fprintf(log_file(), "Begin %d\n", m);
    real(m);
}

void glEnd(void)
{
    NEXT(glEnd, void);
    fprintf(log_file(), "End\n");
    real();
}
