/* check.h — a tiny table-driven check harness for the GL error and state tests.
 *
 * Every program in this folder is compiled twice from the same source: once
 * against softgl and once against Mesa's OSMesa (T_MESA defined to 1).  The
 * Mesa build proves that each expectation is what a real implementation does;
 * where Mesa departs from the OpenGL 1.5 specification the check is wrapped in
 * SPEC_ONLY(...) and counted as skipped in the Mesa build only.
 *
 * Failures print file:line, the checked call and what differed.  Each program
 * ends with t_finish(), whose last output line is "N passed, N failed".
 */
#ifndef SGL_TESTS_ERRORS_CHECK_H
#define SGL_TESTS_ERRORS_CHECK_H

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stddef.h>

#ifndef T_MESA
#define T_MESA 0
#endif

/* Buffer every program renders into: deliberately not square so that a
 * swapped width/height in the viewport or scissor defaults shows up. */
enum { T_W = 64, T_H = 48 };

#define T_COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Value printed beside a failure inside a table loop (the table entry that
 * failed); T_NO_ITEM when not looping. */
#define T_NO_ITEM (-1L)
extern long t_item;

/* Create an RGBA context with depth and stencil, make it current on a static
 * T_W x T_H buffer, and return it.  Exits the program if that fails, since no
 * check after it could mean anything. */
OSMesaContext t_setup(void);
void t_teardown(OSMesaContext ctx);

/* Report one check (used by the macros below). */
void t_result(const char *file, int line, int ok, const char *what, const char *fmt, ...);

/* Read pending errors and report any as stray: a call that was not supposed
 * to fail left an error behind. */
void t_drain(const char *file, int line);

/* Compare glGetError() with want, then require GL_NO_ERROR afterwards (one
 * error flag: a second read must be clean). */
void t_err(const char *file, int line, const char *what, GLenum want);

void t_getf(const char *file, int line, const char *what, GLenum pname, const float *want, int n);
void t_geti(const char *file, int line, const char *what, GLenum pname, const int *want, int n);
void t_light(const char *file, int line, const char *what, GLenum light, GLenum pname,
             const float *want, int n);
void t_mat(const char *file, int line, const char *what, GLenum face, GLenum pname,
           const float *want, int n);
void t_enabled(const char *file, int line, const char *what, GLenum cap, GLboolean want);
void t_skip(const char *file, int line);
int t_finish(void);

/* Float comparison used everywhere: state is stored as float in both
 * implementations, but values read through glGetFloatv may pass through a
 * double or a fixed-point color, so allow a relative 1e-5 (about 2^-17, well
 * above float rounding of one or two operations, far below any real error). */
int t_close(float got, float want);

/* Run the statements, then require glGetError() == want.  The statements go
 * in as variadic arguments so they may contain commas and several calls,
 * e.g. CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glEnable(GL_LIGHTING); glEnd()). */
#define CHECK_ERR(want, ...)                                                   \
    do {                                                                       \
        t_drain(__FILE__, __LINE__);                                           \
        __VA_ARGS__;                                                           \
        t_err(__FILE__, __LINE__, #__VA_ARGS__, (want));                       \
    } while (0)

/* A plain condition. */
#define CHECK(cond) t_result(__FILE__, __LINE__, (cond) ? 1 : 0, #cond, NULL)

/* Read state back and compare every component. */
#define T_FV(...) (const float[]){__VA_ARGS__}, (int)(sizeof((const float[]){__VA_ARGS__}) / sizeof(float))
#define T_IV(...) (const int[]){__VA_ARGS__}, (int)(sizeof((const int[]){__VA_ARGS__}) / sizeof(int))
#define CHECK_GETF(pname, ...) t_getf(__FILE__, __LINE__, #pname, (pname), T_FV(__VA_ARGS__))
#define CHECK_GETI(pname, ...) t_geti(__FILE__, __LINE__, #pname, (pname), T_IV(__VA_ARGS__))
#define CHECK_LIGHT(light, pname, ...) \
    t_light(__FILE__, __LINE__, #light " " #pname, (light), (pname), T_FV(__VA_ARGS__))
#define CHECK_MAT(face, pname, ...) \
    t_mat(__FILE__, __LINE__, #face " " #pname, (face), (pname), T_FV(__VA_ARGS__))
#define CHECK_ENABLED(cap, want) t_enabled(__FILE__, __LINE__, #cap, (cap), (want))

/* A check that follows the OpenGL 1.5 specification where Mesa does not.
 * Each use carries a comment quoting the rule.  Skipped in the Mesa build. */
#define SPEC_ONLY(...)                                                         \
    do {                                                                       \
        if (T_MESA)                                                            \
            t_skip(__FILE__, __LINE__);                                        \
        else {                                                                 \
            __VA_ARGS__;                                                       \
        }                                                                      \
    } while (0)


#endif
