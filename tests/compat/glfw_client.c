/* glfw_client.c - a GLFW 3.3 program on GLFW's OSMesa context API: glfwWindowHint(
 * GLFW_CONTEXT_CREATION_API, GLFW_OSMESA_CONTEXT_API) makes GLFW dlopen libOSMesa.so.8 and give
 * the window an off-screen context; every gl* function comes from glfwGetProcAddress (the
 * program links no GL library), and the frame is read back with glfwGetOSMesaColorBuffer.
 * Debian's GLFW is built for X11, so glfwInit needs a display (tests/compat runs it under
 * Xvfb). Draws a smooth-shaded, lit fan and a flat red "F" on blue; prints GL_RENDERER. */
#define GLFW_INCLUDE_NONE
#define GLFW_EXPOSE_NATIVE_OSMESA
#include <GL/gl.h> /* types and constants only: no gl* function is called by name */
#include <GLFW/glfw3.h>
#include <GLFW/glfw3native.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "png_write.h"

enum { W = 128, H = 96 };

#define GL_FUNCTIONS(X)                                                                        \
    X(void, glClearColor, (GLfloat, GLfloat, GLfloat, GLfloat))                                \
    X(void, glClear, (GLbitfield))                                                             \
    X(void, glEnable, (GLenum))                                                                \
    X(void, glDisable, (GLenum))                                                               \
    X(void, glMatrixMode, (GLenum))                                                            \
    X(void, glLoadIdentity, (void))                                                            \
    X(void, glOrtho, (GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble))             \
    X(void, glLightfv, (GLenum, GLenum, const GLfloat *))                                      \
    X(void, glBegin, (GLenum))                                                                 \
    X(void, glEnd, (void))                                                                     \
    X(void, glColor3f, (GLfloat, GLfloat, GLfloat))                                            \
    X(void, glNormal3f, (GLfloat, GLfloat, GLfloat))                                           \
    X(void, glVertex2f, (GLfloat, GLfloat))                                                    \
    X(void, glRectf, (GLfloat, GLfloat, GLfloat, GLfloat))                                     \
    X(void, glFinish, (void))                                                                  \
    X(const GLubyte *, glGetString, (GLenum))

#define DECLARE(ret, name, params) static ret(*p_##name) params;
GL_FUNCTIONS(DECLARE)
#undef DECLARE

static void on_error(int code, const char *text)
{
    fprintf(stderr, "GLFW error 0x%x: %s\n", code, text);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
        return 2;
    }
    glfwSetErrorCallback(on_error);
    if (!glfwInit())
        return 1;
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_OSMESA_CONTEXT_API);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow *win = glfwCreateWindow(W, H, "glfw_client", NULL, NULL);
    if (!win) {
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(win);
    int missing = 0;
#define LOAD(ret, name, params)                                                                \
    {                                                                                          \
        GLFWglproc f = glfwGetProcAddress(#name);                                              \
        if (!f) {                                                                              \
            fprintf(stderr, "glfwGetProcAddress(%s) is NULL\n", #name);                        \
            missing++;                                                                         \
        }                                                                                      \
        memcpy(&p_##name, &f, sizeof f);                                                       \
    }
    GL_FUNCTIONS(LOAD)
#undef LOAD
    if (missing)
        return 1;
    printf("GL_RENDERER=%s\n", (const char *)p_glGetString(GL_RENDERER));

    p_glClearColor(0.1f, 0.1f, 0.55f, 1);
    p_glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    p_glMatrixMode(GL_PROJECTION);
    p_glLoadIdentity();
    p_glOrtho(0, W, 0, H, -1, 1);
    p_glMatrixMode(GL_MODELVIEW);
    p_glLoadIdentity();
    p_glColor3f(0.9f, 0.1f, 0.1f);
    p_glRectf(6, 14, 12, 84);
    p_glRectf(12, 78, 34, 84);
    p_glRectf(12, 50, 28, 56);
    /* a lit fan: normals tilt around the centre, the light comes from the upper left */
    static const GLfloat dir[] = {-0.5f, 0.6f, 0.6f, 0}, diffuse[] = {1, 0.9f, 0.7f, 1};
    p_glLightfv(GL_LIGHT0, GL_POSITION, dir);
    p_glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    p_glEnable(GL_LIGHTING);
    p_glEnable(GL_LIGHT0);
    p_glBegin(GL_TRIANGLE_FAN);
    p_glNormal3f(0, 0, 1);
    p_glVertex2f(82, 48);
    for (int i = 0; i <= 24; i++) {
        float a = 2 * 3.14159265f * (float)i / 24.0f;
        p_glNormal3f(0.8f * cosf(a), 0.8f * sinf(a), 0.6f);
        p_glVertex2f(82 + 38 * cosf(a), 48 + 38 * sinf(a));
    }
    p_glEnd();
    p_glDisable(GL_LIGHTING);
    p_glFinish();

    int w = 0, h = 0, format = 0;
    void *buf = NULL;
    if (!glfwGetOSMesaColorBuffer(win, &w, &h, &format, &buf) || w != W || h != H ||
        format != GL_RGBA) {
        fprintf(stderr, "glfwGetOSMesaColorBuffer: %dx%d format 0x%x\n", w, h, format);
        return 1;
    }
    int rc = compat_write_png(argv[1], buf, w, h);
    glfwDestroyWindow(win);
    glfwTerminate();
    return rc == 0 ? 0 : 1;
}
