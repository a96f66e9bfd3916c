/* loader_client.c - a glad-style client: no GL headers and no GL library at link time. It
 * dlopens the GL libraries, resolves every gl* function it calls through one resolver, as glad
 * and GLEW do, and draws a multitextured scene (GL_ARB_multitexture: two textures modulated on
 * two units).
 *
 *   loader_client --resolver glx OUT.png     glXGetProcAddressARB from libGL.so.1, the context
 *                                            from libOSMesa.so.8 (the softgl run, softgl-run)
 *   loader_client --resolver osmesa OUT.png  OSMesaGetProcAddress from libOSMesa.so.8
 *
 * The resolver is a choice because Mesa's libGL.so.1 is glvnd's: its glXGetProcAddressARB hands
 * out dispatch stubs that only reach a driver through a GLX context, so with an OSMesa context
 * they do nothing; the Mesa reference run resolves through OSMesaGetProcAddress. With softgl
 * both names are the same library, which the glx run checks (one dlopen handle). */
#define __gl_h_ /* as glad does: keep any system GL/gl.h from declaring prototypes */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "png_write.h"

typedef unsigned int GLenum;
typedef unsigned int GLuint;
typedef int GLint;
typedef int GLsizei;
typedef float GLfloat;
typedef unsigned int GLbitfield;
typedef unsigned char GLubyte;
typedef double GLdouble;

#define GL_COLOR_BUFFER_BIT 0x00004000
#define GL_TRIANGLES 0x0004
#define GL_UNSIGNED_BYTE 0x1401
#define GL_RGB 0x1907
#define GL_RGBA 0x1908
#define GL_LUMINANCE 0x1909
#define GL_RENDERER 0x1F01
#define GL_EXTENSIONS 0x1F03
#define GL_TEXTURE_2D 0x0DE1
#define GL_TEXTURE_MAG_FILTER 0x2800
#define GL_TEXTURE_MIN_FILTER 0x2801
#define GL_NEAREST 0x2600
#define GL_LINEAR 0x2601
#define GL_TEXTURE_ENV 0x2300
#define GL_TEXTURE_ENV_MODE 0x2200
#define GL_MODULATE 0x2100
#define GL_PROJECTION 0x1701
#define GL_MODELVIEW 0x1700
#define GL_UNPACK_ALIGNMENT 0x0CF5
#define GL_PACK_ALIGNMENT 0x0D05
#define GL_TEXTURE0_ARB 0x84C0
#define GL_TEXTURE1_ARB 0x84C1
#define OSMESA_RGBA GL_RGBA

typedef void (*anyproc)(void);
typedef void *OSMesaContext;

/* every GL function the program uses: X(return type, name, parameters) */
#define GL_FUNCTIONS(X)                                                                        \
    X(void, glClearColor, (GLfloat, GLfloat, GLfloat, GLfloat))                                \
    X(void, glClear, (GLbitfield))                                                             \
    X(void, glEnable, (GLenum))                                                                \
    X(void, glDisable, (GLenum))                                                               \
    X(void, glMatrixMode, (GLenum))                                                            \
    X(void, glLoadIdentity, (void))                                                            \
    X(void, glFrustum, (GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble))           \
    X(void, glTranslatef, (GLfloat, GLfloat, GLfloat))                                         \
    X(void, glRotatef, (GLfloat, GLfloat, GLfloat, GLfloat))                                   \
    X(void, glGenTextures, (GLsizei, GLuint *))                                                \
    X(void, glBindTexture, (GLenum, GLuint))                                                   \
    X(void, glTexParameteri, (GLenum, GLenum, GLint))                                          \
    X(void, glTexImage2D, (GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,      \
                           const void *))                                                      \
    X(void, glTexEnvi, (GLenum, GLenum, GLint))                                                \
    X(void, glPixelStorei, (GLenum, GLint))                                                    \
    X(void, glActiveTextureARB, (GLenum))                                                      \
    X(void, glMultiTexCoord2fARB, (GLenum, GLfloat, GLfloat))                                  \
    X(void, glBegin, (GLenum))                                                                 \
    X(void, glEnd, (void))                                                                     \
    X(void, glColor3f, (GLfloat, GLfloat, GLfloat))                                            \
    X(void, glVertex3f, (GLfloat, GLfloat, GLfloat))                                           \
    X(void, glFinish, (void))                                                                  \
    X(const GLubyte *, glGetString, (GLenum))                                                  \
    X(void, glReadPixels, (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *))

#define DECLARE(ret, name, params) static ret(*p_##name) params;
GL_FUNCTIONS(DECLARE)
#undef DECLARE

static anyproc (*resolve)(const char *);
static anyproc (*glx_get_proc)(const GLubyte *);
static anyproc (*osmesa_get_proc)(const char *);
static anyproc resolve_glx(const char *name) { return glx_get_proc((const GLubyte *)name); }
static anyproc resolve_osmesa(const char *name) { return osmesa_get_proc(name); }

/* object pointer -> function pointer, as POSIX allows for dlsym */
static anyproc as_proc(void *p)
{
    anyproc f;
    memcpy(&f, &p, sizeof f);
    return f;
}

static int load_gl(void)
{
    int missing = 0;
#define LOAD(ret, name, params)                                                                \
    {                                                                                          \
        anyproc f = resolve(#name);                                                            \
        if (!f) {                                                                              \
            fprintf(stderr, "loader: %s not found\n", #name);                                  \
            missing++;                                                                         \
        }                                                                                      \
        memcpy(&p_##name, &f, sizeof f);                                                       \
    }
    GL_FUNCTIONS(LOAD)
#undef LOAD
    return missing;
}

enum { W = 128, H = 128 };

int main(int argc, char **argv)
{
    if (argc != 4 || strcmp(argv[1], "--resolver") != 0 ||
        (strcmp(argv[2], "glx") != 0 && strcmp(argv[2], "osmesa") != 0)) {
        fprintf(stderr, "usage: %s --resolver glx|osmesa OUT.png\n", argv[0]);
        return 2;
    }
    int use_glx = strcmp(argv[2], "glx") == 0;
    void *gl = NULL;
    if (use_glx) {
        gl = dlopen("libGL.so.1", RTLD_NOW | RTLD_GLOBAL);
        if (!gl) {
            fprintf(stderr, "loader: %s\n", dlerror());
            return 1;
        }
        glx_get_proc = (anyproc(*)(const GLubyte *))as_proc(dlsym(gl, "glXGetProcAddressARB"));
        if (!glx_get_proc) {
            fprintf(stderr, "loader: libGL.so.1 has no glXGetProcAddressARB\n");
            return 1;
        }
        resolve = resolve_glx;
    }
    void *osmesa = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
    if (!osmesa) {
        fprintf(stderr, "loader: %s\n", dlerror());
        return 1;
    }
    if (use_glx)
        printf("libGL.so.1 and libOSMesa.so.8 are %s\n",
               gl == osmesa ? "one library" : "two libraries");
    OSMesaContext (*create)(GLenum, GLint, GLint, GLint, OSMesaContext) =
        (OSMesaContext(*)(GLenum, GLint, GLint, GLint, OSMesaContext))as_proc(
            dlsym(osmesa, "OSMesaCreateContextExt"));
    unsigned char (*make_current)(OSMesaContext, void *, GLenum, GLsizei, GLsizei) =
        (unsigned char (*)(OSMesaContext, void *, GLenum, GLsizei, GLsizei))as_proc(
            dlsym(osmesa, "OSMesaMakeCurrent"));
    void (*destroy)(OSMesaContext) = (void (*)(OSMesaContext))as_proc(dlsym(osmesa, "OSMesaDestroyContext"));
    osmesa_get_proc = (anyproc(*)(const char *))as_proc(dlsym(osmesa, "OSMesaGetProcAddress"));
    if (!create || !make_current || !destroy || !osmesa_get_proc) {
        fprintf(stderr, "loader: libOSMesa.so.8 lacks the OSMesa API\n");
        return 1;
    }
    if (!use_glx)
        resolve = resolve_osmesa;

    static unsigned char buf[W * H * 4], out[W * H * 4];
    OSMesaContext ctx = create(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !make_current(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "loader: no OSMesa context\n");
        return 1;
    }
    /* as glad: load after the context is current, then trust what came back */
    if (load_gl() != 0)
        return 1;
    const GLubyte *renderer = p_glGetString(GL_RENDERER);
    if (!renderer) {
        fprintf(stderr, "loader: glGetString(GL_RENDERER) is NULL: no context in the library "
                        "the gl* functions came from\n");
        return 1;
    }
    printf("GL_RENDERER=%s\n", (const char *)renderer);
    const GLubyte *ext = p_glGetString(GL_EXTENSIONS);
    if (!ext || !strstr((const char *)ext, "GL_ARB_multitexture")) {
        fprintf(stderr, "loader: GL_ARB_multitexture not advertised\n");
        return 1;
    }

    /* unit 0: an RGB checker, nearest; unit 1: a luminance ramp with bright stripes, linear */
    static unsigned char checker[8 * 8 * 3], ramp[16 * 16];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            unsigned char *p = checker + (y * 8 + x) * 3;
            int on = (x ^ y) & 1;
            p[0] = on ? 250 : 30;
            p[1] = on ? 120 : 200;
            p[2] = on ? 40 : 230;
        }
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            ramp[y * 16 + x] = (unsigned char)(x % 5 == 0 ? 255 : 60 + 10 * y);
    GLuint tex[2];
    p_glGenTextures(2, tex);
    p_glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    p_glActiveTextureARB(GL_TEXTURE0_ARB);
    p_glBindTexture(GL_TEXTURE_2D, tex[0]);
    p_glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    p_glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    p_glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    p_glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    p_glEnable(GL_TEXTURE_2D);
    p_glActiveTextureARB(GL_TEXTURE1_ARB);
    p_glBindTexture(GL_TEXTURE_2D, tex[1]);
    p_glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    p_glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    p_glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, ramp);
    p_glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    p_glEnable(GL_TEXTURE_2D);

    p_glClearColor(0.05f, 0.1f, 0.45f, 1);
    p_glClear(GL_COLOR_BUFFER_BIT);
    p_glMatrixMode(GL_PROJECTION);
    p_glLoadIdentity();
    p_glFrustum(-1, 1, -1, 1, 2, 10);
    p_glMatrixMode(GL_MODELVIEW);
    p_glLoadIdentity();
    p_glTranslatef(0, 0, -4);
    p_glRotatef(-50, 1, 0, 0);
    p_glRotatef(20, 0, 0, 1);
    /* a perspective plane (two triangles), the two units with different coordinate scales,
     * a vertex colour per corner */
    static const float corner[4][5] = {
        /* x, y, r, g, b */
        {-1.5f, -1.5f, 1, 1, 1}, {1.5f, -1.5f, 1, 0.6f, 0.6f},
        {1.5f, 1.5f, 0.6f, 1, 0.6f}, {-1.5f, 1.5f, 1, 1, 0.5f}};
    static const int tri[6] = {0, 1, 2, 0, 2, 3};
    p_glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; i++) {
        const float *c = corner[tri[i]];
        float s = c[0] > 0 ? 1.0f : 0.0f, t = c[1] > 0 ? 1.0f : 0.0f;
        p_glColor3f(c[2], c[3], c[4]);
        p_glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 2 * s, 2 * t);
        p_glMultiTexCoord2fARB(GL_TEXTURE1_ARB, 0.25f + 0.5f * s, 0.25f + 0.5f * t);
        p_glVertex3f(c[0], c[1], 0);
    }
    p_glEnd();
    /* a small triangle on unit 0 only, in front (unit 1 switched off) */
    p_glActiveTextureARB(GL_TEXTURE1_ARB);
    p_glDisable(GL_TEXTURE_2D);
    p_glBegin(GL_TRIANGLES);
    p_glColor3f(1, 1, 1);
    p_glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 0, 0);
    p_glVertex3f(-1.2f, -1.2f, 0.5f);
    p_glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 1, 0);
    p_glVertex3f(-0.2f, -1.2f, 0.5f);
    p_glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 0, 1);
    p_glVertex3f(-1.2f, -0.2f, 0.5f);
    p_glEnd();
    p_glFinish();
    p_glPixelStorei(GL_PACK_ALIGNMENT, 1);
    p_glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);

    int rc = compat_write_png(argv[3], out, W, H);
    destroy(ctx);
    return rc == 0 ? 0 : 1;
}
