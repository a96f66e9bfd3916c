/* errors_texture.c — texture objects, images, parameters, environment and
 * texgen: errors of every entry point, initial values, round trips, proxies,
 * GL_GENERATE_MIPMAP levels, glPushAttrib(GL_TEXTURE_BIT) and display lists. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#include <GL/glext.h>
#include <stdio.h>
#include <string.h>

#define CHECK_TEXPARAM(target, pname, ...)                                     \
    do {                                                                       \
        const float want_[] = {__VA_ARGS__};                                   \
        float got_[4] = {-7, -7, -7, -7};                                      \
        glGetTexParameterfv((target), (pname), got_);                          \
        int ok_ = 1;                                                           \
        for (size_t k_ = 0; k_ < T_COUNT(want_); k_++)                         \
            ok_ &= t_close(got_[k_], want_[k_]);                               \
        t_result(__FILE__, __LINE__, ok_, #target " " #pname, "got %g %g %g %g", \
                 got_[0], got_[1], got_[2], got_[3]);                          \
        t_drain(__FILE__, __LINE__);                                           \
    } while (0)

#define CHECK_TEXENV(target, pname, ...)                                       \
    do {                                                                       \
        const float want_[] = {__VA_ARGS__};                                   \
        float got_[4] = {-7, -7, -7, -7};                                      \
        glGetTexEnvfv((target), (pname), got_);                                \
        int ok_ = 1;                                                           \
        for (size_t k_ = 0; k_ < T_COUNT(want_); k_++)                         \
            ok_ &= t_close(got_[k_], want_[k_]);                               \
        t_result(__FILE__, __LINE__, ok_, #target " " #pname, "got %g %g %g %g", \
                 got_[0], got_[1], got_[2], got_[3]);                          \
        t_drain(__FILE__, __LINE__);                                           \
    } while (0)

#define CHECK_TEXGEN(coord, pname, ...)                                        \
    do {                                                                       \
        const float want_[] = {__VA_ARGS__};                                   \
        float got_[4] = {-7, -7, -7, -7};                                      \
        glGetTexGenfv((coord), (pname), got_);                                 \
        int ok_ = 1;                                                           \
        for (size_t k_ = 0; k_ < T_COUNT(want_); k_++)                         \
            ok_ &= t_close(got_[k_], want_[k_]);                               \
        t_result(__FILE__, __LINE__, ok_, #coord " " #pname, "got %g %g %g %g", \
                 got_[0], got_[1], got_[2], got_[3]);                          \
        t_drain(__FILE__, __LINE__);                                           \
    } while (0)

/* mipmaps(): the hash of Mesa 22.3.6 llvmpipe's generated levels. */
#define MIPMAP_HASH 0xe83f6dbfu

static GLint level_param(GLenum target, GLint level, GLenum pname)
{
    GLint v = -7;
    glGetTexLevelParameteriv(target, level, pname, &v);
    return v;
}

static void objects(void)
{
    GLuint t[3] = {0, 0, 0};
    CHECK_ERR(GL_INVALID_VALUE, glGenTextures(-1, t));
    CHECK_ERR(GL_NO_ERROR, glGenTextures(3, t));
    CHECK(t[0] != 0 && t[1] != 0 && t[2] != 0 && t[0] != t[1] && t[1] != t[2]);
    /* Generated but never bound: not a texture yet (spec 3.8.12). */
    CHECK(!glIsTexture(t[0]));
    CHECK(!glIsTexture(0));
    CHECK_GETI(GL_TEXTURE_BINDING_2D, 0);
    CHECK_ERR(GL_NO_ERROR, glBindTexture(GL_TEXTURE_2D, t[0]));
    CHECK(glIsTexture(t[0]));
    CHECK_GETI(GL_TEXTURE_BINDING_2D, (int)t[0]);
    CHECK_GETI(GL_TEXTURE_BINDING_1D, 0);
    /* An object keeps the target of its first binding. */
    CHECK_ERR(GL_INVALID_OPERATION, glBindTexture(GL_TEXTURE_1D, t[0]));
    CHECK_GETI(GL_TEXTURE_BINDING_1D, 0);
    CHECK_ERR(GL_INVALID_ENUM, glBindTexture(GL_TEXTURE_MATRIX, t[1]));
    CHECK_ERR(GL_NO_ERROR, glBindTexture(GL_TEXTURE_1D, t[1]));
    CHECK_GETI(GL_TEXTURE_BINDING_1D, (int)t[1]);
    /* Names never generated may be bound (GL 1.x). */
    CHECK_ERR(GL_NO_ERROR, glBindTexture(GL_TEXTURE_2D, 900));
    CHECK(glIsTexture(900));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glBindTexture(GL_TEXTURE_2D, 0); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glIsTexture(900); glEnd());
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glGenTextures(1, t + 2); glEnd());

    /* Each unit has its own bindings. */
    glActiveTexture(GL_TEXTURE1);
    CHECK_GETI(GL_TEXTURE_BINDING_2D, 0);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glActiveTexture(GL_TEXTURE0);
    CHECK_GETI(GL_TEXTURE_BINDING_2D, 900);

    /* Residency and priority. */
    GLboolean res[2] = {7, 7};
    GLuint pair[2] = {t[0], 900};
    CHECK(glAreTexturesResident(2, pair, res) == GL_TRUE);
    CHECK(res[0] == 7); /* untouched when all are resident */
    CHECK_ERR(GL_NO_ERROR, (void)0);
    GLuint bad[2] = {t[0], 0};
    CHECK_ERR(GL_INVALID_VALUE, glAreTexturesResident(2, bad, res));
    CHECK_ERR(GL_INVALID_VALUE, glAreTexturesResident(-1, pair, res));
    GLclampf pr[2] = {0.25f, 3.0f};
    CHECK_ERR(GL_INVALID_VALUE, glPrioritizeTextures(-1, pair, pr));
    CHECK_ERR(GL_NO_ERROR, glPrioritizeTextures(2, pair, pr));
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1); /* 900: clamped to 1 */
    glBindTexture(GL_TEXTURE_2D, t[0]);
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.25f);

    /* Deleting a bound texture binds 0 on every unit. */
    CHECK_ERR(GL_INVALID_VALUE, glDeleteTextures(-1, t));
    CHECK_ERR(GL_NO_ERROR, glDeleteTextures(1, t));
    CHECK(!glIsTexture(t[0]));
    CHECK_GETI(GL_TEXTURE_BINDING_2D, 0);
    glActiveTexture(GL_TEXTURE1);
    CHECK_GETI(GL_TEXTURE_BINDING_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    GLuint more[3] = {t[1], t[2], 900};
    CHECK_ERR(GL_NO_ERROR, glDeleteTextures(3, more));
    CHECK_GETI(GL_TEXTURE_BINDING_1D, 0);
    CHECK(!glIsTexture(900));
    /* A deleted name may be bound again, with any target. */
    CHECK_ERR(GL_NO_ERROR, glBindTexture(GL_TEXTURE_1D, 900));
    glBindTexture(GL_TEXTURE_1D, 0);
    glDeleteTextures(1, more + 2);
}

static void parameters(void)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &max);
    CHECK(max >= 4); /* softgl 4, Mesa 8 */
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    CHECK(max >= 4096);
    CHECK_GETF(GL_MAX_TEXTURE_LOD_BIAS, 16);
    GLenum targets[2] = {GL_TEXTURE_1D, GL_TEXTURE_2D};
    for (int i = 0; i < 2; i++) {
        GLenum tg = targets[i];
        t_item = i;
        CHECK_TEXPARAM(tg, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
        CHECK_TEXPARAM(tg, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        CHECK_TEXPARAM(tg, GL_TEXTURE_WRAP_S, GL_REPEAT);
        CHECK_TEXPARAM(tg, GL_TEXTURE_WRAP_T, GL_REPEAT);
        CHECK_TEXPARAM(tg, GL_TEXTURE_WRAP_R, GL_REPEAT);
        CHECK_TEXPARAM(tg, GL_TEXTURE_BORDER_COLOR, 0, 0, 0, 0);
        CHECK_TEXPARAM(tg, GL_TEXTURE_MIN_LOD, -1000);
        CHECK_TEXPARAM(tg, GL_TEXTURE_MAX_LOD, 1000);
        CHECK_TEXPARAM(tg, GL_TEXTURE_BASE_LEVEL, 0);
        CHECK_TEXPARAM(tg, GL_TEXTURE_MAX_LEVEL, 1000);
        CHECK_TEXPARAM(tg, GL_TEXTURE_PRIORITY, 1);
        CHECK_TEXPARAM(tg, GL_GENERATE_MIPMAP, 0);
        CHECK_TEXPARAM(tg, GL_TEXTURE_COMPARE_MODE, GL_NONE);
        CHECK_TEXPARAM(tg, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        CHECK_TEXPARAM(tg, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
        CHECK_TEXPARAM(tg, GL_TEXTURE_RESIDENT, 1);
    }
    t_item = T_NO_ITEM;
    GLenum tg = GL_TEXTURE_2D;
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(GL_TEXTURE_3D + 100, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_TEXTURE_WIDTH, 1));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_TEXTURE_MIN_FILTER, GL_REPEAT));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_TEXTURE_WRAP_S, GL_LINEAR));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_TEXTURE_COMPARE_MODE, GL_LINEAR));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_TEXTURE_COMPARE_FUNC, GL_LINEAR));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_DEPTH_TEXTURE_MODE, GL_RGB));
    CHECK_ERR(GL_INVALID_ENUM, glTexParameteri(tg, GL_TEXTURE_RESIDENT, 1));
    CHECK_ERR(GL_INVALID_VALUE, glTexParameteri(tg, GL_TEXTURE_BASE_LEVEL, -1));
    CHECK_ERR(GL_INVALID_VALUE, glTexParameteri(tg, GL_TEXTURE_MAX_LEVEL, -1));
    CHECK_ERR(GL_INVALID_OPERATION,
              glBegin(GL_POINTS); glTexParameteri(tg, GL_TEXTURE_MIN_FILTER, GL_LINEAR); glEnd());
    CHECK_TEXPARAM(tg, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
    CHECK_TEXPARAM(tg, GL_TEXTURE_BASE_LEVEL, 0);

    /* Round trips of every parameter. */
    static const GLenum mins[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                  GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                  GL_LINEAR_MIPMAP_LINEAR};
    for (size_t i = 0; i < T_COUNT(mins); i++) {
        t_item = (long)i;
        CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_TEXTURE_MIN_FILTER, (GLint)mins[i]));
        CHECK_TEXPARAM(tg, GL_TEXTURE_MIN_FILTER, (float)mins[i]);
    }
    static const GLenum wraps[] = {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                   GL_MIRRORED_REPEAT, GL_REPEAT};
    for (size_t i = 0; i < T_COUNT(wraps); i++) {
        t_item = (long)i;
        CHECK_ERR(GL_NO_ERROR, glTexParameterf(tg, GL_TEXTURE_WRAP_S, (GLfloat)wraps[i]));
        CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_TEXTURE_WRAP_T, (GLint)wraps[i]));
        CHECK_TEXPARAM(tg, GL_TEXTURE_WRAP_S, (float)wraps[i]);
        CHECK_TEXPARAM(tg, GL_TEXTURE_WRAP_T, (float)wraps[i]);
    }
    static const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER,
                                   GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    for (size_t i = 0; i < T_COUNT(funcs); i++) {
        t_item = (long)i;
        CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_TEXTURE_COMPARE_FUNC, (GLint)funcs[i]));
        CHECK_TEXPARAM(tg, GL_TEXTURE_COMPARE_FUNC, (float)funcs[i]);
    }
    t_item = T_NO_ITEM;
    const GLfloat border[4] = {0.25f, 1.5f, -1.0f, 0.5f};
    CHECK_ERR(GL_INVALID_ENUM, glTexParameterf(tg, GL_TEXTURE_BORDER_COLOR, 0.5f));
    CHECK_ERR(GL_NO_ERROR, glTexParameterfv(tg, GL_TEXTURE_BORDER_COLOR, border));
    CHECK_TEXPARAM(tg, GL_TEXTURE_BORDER_COLOR, 0.25f, 1, 0, 0.5f);
    const GLint iborder[4] = {0x7fffffff, 0, 0x3fffffff, 0x7fffffff};
    CHECK_ERR(GL_NO_ERROR, glTexParameteriv(tg, GL_TEXTURE_BORDER_COLOR, iborder));
    CHECK_TEXPARAM(tg, GL_TEXTURE_BORDER_COLOR, 1, 0, 0.5f, 1);
    GLint ib[4];
    glGetTexParameteriv(tg, GL_TEXTURE_BORDER_COLOR, ib);
    CHECK(ib[0] == 0x7fffffff && ib[1] == 0);
    CHECK_ERR(GL_NO_ERROR, glTexParameterf(tg, GL_TEXTURE_MIN_LOD, -2.5f));
    CHECK_ERR(GL_NO_ERROR, glTexParameterf(tg, GL_TEXTURE_MAX_LOD, 7.25f));
    CHECK_TEXPARAM(tg, GL_TEXTURE_MIN_LOD, -2.5f);
    CHECK_TEXPARAM(tg, GL_TEXTURE_MAX_LOD, 7.25f);
    CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_TEXTURE_BASE_LEVEL, 2));
    CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_TEXTURE_MAX_LEVEL, 5));
    CHECK_TEXPARAM(tg, GL_TEXTURE_BASE_LEVEL, 2);
    CHECK_TEXPARAM(tg, GL_TEXTURE_MAX_LEVEL, 5);
    glTexParameteri(tg, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(tg, GL_TEXTURE_MAX_LEVEL, 1000);
    CHECK_ERR(GL_NO_ERROR, glTexParameterf(tg, GL_TEXTURE_PRIORITY, -3));
    CHECK_TEXPARAM(tg, GL_TEXTURE_PRIORITY, 0);
    CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_GENERATE_MIPMAP, GL_TRUE));
    CHECK_TEXPARAM(tg, GL_GENERATE_MIPMAP, 1);
    glTexParameteri(tg, GL_GENERATE_MIPMAP, GL_FALSE);
    CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE));
    CHECK_TEXPARAM(tg, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    CHECK_ERR(GL_NO_ERROR, glTexParameteri(tg, GL_DEPTH_TEXTURE_MODE, GL_ALPHA));
    CHECK_TEXPARAM(tg, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    /* The parameters belong to the object, not to the unit. */
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(tg, t);
    CHECK_TEXPARAM(tg, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    CHECK_TEXPARAM(tg, GL_TEXTURE_MIN_LOD, -1000);
    glBindTexture(tg, 0);
    CHECK_TEXPARAM(tg, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    glDeleteTextures(1, &t);
    GLfloat f = -7;
    CHECK_ERR(GL_INVALID_ENUM, glGetTexParameterfv(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &f));
    CHECK_ERR(GL_INVALID_ENUM, glGetTexParameterfv(tg, GL_TEXTURE_WIDTH, &f));
    CHECK(f == -7);
}

/* Image uploads, formats, sizes and level queries. */
static void images(void)
{
    GLubyte px[16 * 16 * 4];
    for (int i = 0; i < (int)sizeof px; i++)
        px[i] = (GLubyte)(i * 7);
    GLenum tg = GL_TEXTURE_2D;
    /* Target, level, border, size, format, type and internal format errors. */
    CHECK_ERR(GL_INVALID_ENUM, glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_ENUM, glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 20, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, GL_RGBA, 4, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, GL_RGBA, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, GL_RGBA, 1 << 15, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(tg, 0, GL_RGBA_MODE, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_ENUM, glTexImage2D(tg, 0, GL_RGBA, 4, 4, 0, GL_RGBA_MODE, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_ENUM, glTexImage2D(tg, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_RGBA, px));
    CHECK_ERR(GL_INVALID_OPERATION, glTexImage2D(tg, 0, GL_RGBA, 4, 4, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_OPERATION, glTexImage2D(tg, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px));
    CHECK_ERR(GL_INVALID_OPERATION, glTexImage2D(tg, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    CHECK_ERR(GL_INVALID_OPERATION, glTexImage2D(tg, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glTexImage2D(tg, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); glEnd());
    CHECK(level_param(tg, 0, GL_TEXTURE_WIDTH) == 0);

    /* Undefined level defaults (table 6.18). Mesa reads internal format GL_RGBA where the
     * spec's initial value is 1. */
    CHECK(level_param(tg, 0, GL_TEXTURE_HEIGHT) == 0);
    CHECK(level_param(tg, 0, GL_TEXTURE_BORDER) == 0);
    CHECK(level_param(tg, 0, GL_TEXTURE_RED_SIZE) == 0);
    SPEC_ONLY(CHECK(level_param(tg, 0, GL_TEXTURE_INTERNAL_FORMAT) == 1));
    CHECK_ERR(GL_INVALID_VALUE, level_param(tg, -1, GL_TEXTURE_WIDTH));
    CHECK_ERR(GL_INVALID_VALUE, level_param(tg, 20, GL_TEXTURE_WIDTH));
    CHECK_ERR(GL_INVALID_ENUM, level_param(GL_TEXTURE_ENV, 0, GL_TEXTURE_WIDTH));
    CHECK_ERR(GL_INVALID_ENUM, level_param(tg, 0, GL_TEXTURE_MIN_FILTER));

    /* A non-power-of-two image and its level parameters. */
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 0, GL_RGB5_A1, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    CHECK(level_param(tg, 0, GL_TEXTURE_WIDTH) == 5);
    CHECK(level_param(tg, 0, GL_TEXTURE_HEIGHT) == 3);
    CHECK(level_param(tg, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGB5_A1);
    CHECK(level_param(tg, 0, GL_TEXTURE_RED_SIZE) == 5);
    CHECK(level_param(tg, 0, GL_TEXTURE_ALPHA_SIZE) == 1);
    CHECK(level_param(tg, 0, GL_TEXTURE_LUMINANCE_SIZE) == 0);
    CHECK(level_param(tg, 0, GL_TEXTURE_DEPTH_SIZE) == 0);
    /* A border counts in the width and height (spec table 6.18). Mesa strips the border at
     * upload and reports the image without it (width 4, height 2, border 0). */
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 1, GL_LUMINANCE, 6, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px));
    SPEC_ONLY(CHECK(level_param(tg, 1, GL_TEXTURE_WIDTH) == 6);
              CHECK(level_param(tg, 1, GL_TEXTURE_HEIGHT) == 4);
              CHECK(level_param(tg, 1, GL_TEXTURE_BORDER) == 1));
    CHECK(level_param(tg, 1, GL_TEXTURE_LUMINANCE_SIZE) == 8);
    CHECK(level_param(tg, 1, GL_TEXTURE_RED_SIZE) == 0);
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 2, 3, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL));
    CHECK(level_param(tg, 2, GL_TEXTURE_INTERNAL_FORMAT) == 3);
    CHECK(level_param(tg, 2, GL_TEXTURE_BLUE_SIZE) == 8);
    CHECK(level_param(tg, 2, GL_TEXTURE_ALPHA_SIZE) == 0);

    /* Sized formats and what Mesa keeps of them (quantization read back). */
    static const struct {
        GLenum ifmt;
        int r, g, b, a, l, i;
    } sized[] = {
        {GL_RGBA4, 4, 4, 4, 4, 0, 0},      {GL_RGB5, 5, 5, 5, 0, 0, 0},
        {GL_R3_G3_B2, 3, 3, 2, 0, 0, 0},   {GL_RGB8, 8, 8, 8, 0, 0, 0},
        {GL_RGBA8, 8, 8, 8, 8, 0, 0},      {GL_ALPHA8, 0, 0, 0, 8, 0, 0},
        {GL_LUMINANCE8, 0, 0, 0, 0, 8, 0}, {GL_LUMINANCE4_ALPHA4, 0, 0, 0, 4, 4, 0},
        {GL_INTENSITY8, 0, 0, 0, 0, 0, 8}, {GL_RGB4, 4, 4, 4, 0, 0, 0},
        {GL_RGBA2, 4, 4, 4, 4, 0, 0},      {GL_LUMINANCE8_ALPHA8, 0, 0, 0, 8, 8, 0},
    };
    GLubyte row[8 * 4];
    for (int i = 0; i < 8; i++) {
        row[4 * i] = (GLubyte)(i * 36);
        row[4 * i + 1] = (GLubyte)(255 - i * 30);
        row[4 * i + 2] = (GLubyte)(i * 17 + 40);
        row[4 * i + 3] = (GLubyte)(i * 33 + 3);
    }
    for (size_t k = 0; k < T_COUNT(sized); k++) {
        t_item = (long)k;
        CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 3, (GLint)sized[k].ifmt, 8, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, row));
        CHECK(level_param(tg, 3, GL_TEXTURE_RED_SIZE) == sized[k].r);
        CHECK(level_param(tg, 3, GL_TEXTURE_GREEN_SIZE) == sized[k].g);
        CHECK(level_param(tg, 3, GL_TEXTURE_BLUE_SIZE) == sized[k].b);
        CHECK(level_param(tg, 3, GL_TEXTURE_ALPHA_SIZE) == sized[k].a);
        CHECK(level_param(tg, 3, GL_TEXTURE_LUMINANCE_SIZE) == sized[k].l);
        CHECK(level_param(tg, 3, GL_TEXTURE_INTENSITY_SIZE) == sized[k].i);
        GLubyte out[8 * 4];
        memset(out, 0x55, sizeof out);
        glGetTexImage(tg, 3, GL_RGBA, GL_UNSIGNED_BYTE, out);
        /* Quantization: every component rounds to nearest in its bits, expanded by bit
         * replication; checked against the expected bits for each format. */
        int bits[4] = {sized[k].r, sized[k].g, sized[k].b, sized[k].a};
        if (sized[k].l) bits[0] = sized[k].l;
        if (sized[k].i) bits[0] = sized[k].i;
        int ok = 1;
        for (int i = 0; i < 8; i++) {
            for (int c = 0; c < 4; c++) {
                int n = bits[c];
                int src = row[4 * i + (sized[k].l || sized[k].i ? (c == 3 ? 3 : 0) : c)];
                int w;
                if (n == 0) {
                    w = c == 3 ? 255 : 0;
                } else {
                    int q = (src * ((1 << n) - 1) + 127) / 255;
                    w = 0;
                    for (int s = 8 - n; s > -n; s -= n)
                        w |= s >= 0 ? q << s : q >> -s;
                }
                if ((sized[k].l || sized[k].i) && (c == 1 || c == 2))
                    w = 0;
                if (sized[k].i && c == 3)
                    w = 255;
                if (out[4 * i + c] != w) {
                    if (ok)
                        printf("  texel %d comp %d: got %d want %d\n", i, c, out[4 * i + c], w);
                    ok = 0;
                }
            }
        }
        CHECK(ok);
    }
    t_item = T_NO_ITEM;

    /* Depth textures. */
    GLfloat depth[4] = {0, 0.25f, 0.5f, 1};
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 0, GL_DEPTH_COMPONENT24, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth));
    CHECK(level_param(tg, 0, GL_TEXTURE_DEPTH_SIZE) == 24);
    CHECK(level_param(tg, 0, GL_TEXTURE_RED_SIZE) == 0);
    GLfloat dout[4] = {9, 9, 9, 9};
    CHECK_ERR(GL_NO_ERROR, glGetTexImage(tg, 0, GL_DEPTH_COMPONENT, GL_FLOAT, dout));
    CHECK(t_close(dout[1], 0.25f) && t_close(dout[3], 1));
    CHECK_ERR(GL_INVALID_OPERATION, glGetTexImage(tg, 0, GL_RGBA, GL_FLOAT, dout));
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 0, GL_DEPTH_COMPONENT16, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth));
    CHECK(level_param(tg, 0, GL_TEXTURE_DEPTH_SIZE) == 16);

    /* glGetTexImage errors and formats. */
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 0, GL_LUMINANCE_ALPHA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, row));
    GLubyte la[8] = {0};
    CHECK_ERR(GL_NO_ERROR, glGetTexImage(tg, 0, GL_RGBA, GL_UNSIGNED_BYTE, la));
    CHECK(la[0] == row[0] && la[1] == 0 && la[2] == 0 && la[3] == row[3]);
    CHECK(la[4] == row[4] && la[7] == row[7]);
    CHECK_ERR(GL_NO_ERROR, glGetTexImage(tg, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la));
    CHECK(la[0] == row[0] && la[1] == row[3] && la[2] == row[4] && la[3] == row[7]);
    CHECK_ERR(GL_INVALID_ENUM, glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, la));
    CHECK_ERR(GL_INVALID_VALUE, glGetTexImage(tg, -1, GL_RGBA, GL_UNSIGNED_BYTE, la));
    CHECK_ERR(GL_INVALID_ENUM, glGetTexImage(tg, 0, GL_RGBA, GL_RGBA, la));
    CHECK_ERR(GL_INVALID_OPERATION, glGetTexImage(tg, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, la));
    CHECK_ERR(GL_INVALID_OPERATION, glGetTexImage(tg, 0, GL_DEPTH_COMPONENT, GL_FLOAT, la));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glGetTexImage(tg, 0, GL_RGBA, GL_UNSIGNED_BYTE, la); glEnd());

    /* 1D images with a border. */
    GLubyte line[6 * 4];
    for (int i = 0; i < 24; i++)
        line[i] = (GLubyte)(i * 10);
    CHECK_ERR(GL_NO_ERROR, glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, line));
    SPEC_ONLY(CHECK(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH) == 6);
              CHECK(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_BORDER) == 1));
    CHECK(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT) == 1);
    CHECK_ERR(GL_INVALID_VALUE, glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, line));
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
    GLubyte lout[6 * 4];
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, lout);
    CHECK(memcmp(lout, line, sizeof line) == 0);
    CHECK_ERR(GL_NO_ERROR, glTexSubImage1D(GL_TEXTURE_1D, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, lout);
    CHECK(memcmp(lout, line, 8) == 0 && memcmp(lout + 8, row, 8) == 0 &&
          memcmp(lout + 16, line + 16, 8) == 0);
    CHECK_ERR(GL_INVALID_VALUE, glTexSubImage1D(GL_TEXTURE_1D, 0, 5, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    CHECK_ERR(GL_INVALID_VALUE, glTexSubImage1D(GL_TEXTURE_1D, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    CHECK_ERR(GL_INVALID_ENUM, glTexSubImage1D(GL_TEXTURE_2D, 0, 0, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    CHECK_ERR(GL_INVALID_OPERATION, glTexSubImage1D(GL_TEXTURE_1D, 4, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, row));

    /* glTexSubImage2D. */
    glTexImage2D(tg, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERR(GL_NO_ERROR, glTexSubImage2D(tg, 0, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    GLubyte out[16 * 4];
    glGetTexImage(tg, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(memcmp(out + 4 * 9, row, 8) == 0 && memcmp(out + 4 * 13, row + 8, 8) == 0);
    CHECK(memcmp(out, px, 4 * 9) == 0 && memcmp(out + 4 * 11, px + 4 * 11, 8) == 0);
    CHECK_ERR(GL_INVALID_VALUE, glTexSubImage2D(tg, 0, 3, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    CHECK_ERR(GL_INVALID_VALUE, glTexSubImage2D(tg, 0, 0, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    CHECK_ERR(GL_INVALID_VALUE, glTexSubImage2D(tg, 0, 0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, row));
    CHECK_ERR(GL_INVALID_ENUM, glTexSubImage2D(tg, 0, 0, 0, 1, 1, GL_RGBA, GL_BITMAP, row));
    CHECK_ERR(GL_INVALID_OPERATION, glTexSubImage2D(tg, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth));
    CHECK_ERR(GL_INVALID_OPERATION, glTexSubImage2D(tg, 9, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, row));
    CHECK_ERR(GL_INVALID_ENUM, glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, row));
    /* Formats: BGRA swaps, ALPHA leaves colour 0. */
    GLubyte bgra[4] = {10, 20, 30, 40};
    glTexSubImage2D(tg, 0, 0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
    glTexSubImage2D(tg, 0, 1, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, bgra);
    glTexSubImage2D(tg, 0, 2, 0, 1, 1, GL_GREEN, GL_UNSIGNED_BYTE, bgra);
    glGetTexImage(tg, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(out[0] == 30 && out[1] == 20 && out[2] == 10 && out[3] == 40);
    CHECK(out[4] == 0 && out[5] == 0 && out[6] == 0 && out[7] == 10);
    CHECK(out[8] == 0 && out[9] == 10 && out[10] == 0 && out[11] == 255);

    /* Unpack store: row length, skips, alignment. */
    GLubyte src[4 * 12];
    for (int i = 0; i < 48; i++)
        src[i] = (GLubyte)(100 + i);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 0, GL_LUMINANCE, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, src));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    GLubyte lum[4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    CHECK_ERR(GL_NO_ERROR, glGetTexImage(tg, 0, GL_RED, GL_UNSIGNED_BYTE, lum));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    /* Row 1 starts at pixel 4 (12 bytes), skip 1 pixel: byte 15 = 115. */
    CHECK(lum[0] == 115 && lum[1] == 118 && lum[2] == 127 && lum[3] == 130);
}

/* glGetTexImage of every base format read back in every format (OpenGL 1.5 section 6.1.4): the
 * texel becomes R, G, B, A by table 6.1 (L and I go to R; missing colour 0, missing alpha 1),
 * then the requested format picks from those, L (and LA's L) taken from R. The sum
 * L = R + G + B is glReadPixels' rule (4.3.2) only: an RGB or RGBA texel (51, 102, 153, 204)
 * reads back as L = 51, not 255. Depth textures read back only as GL_DEPTH_COMPONENT; colour
 * formats of a depth texture, and GL_DEPTH_COMPONENT of a colour one, are
 * GL_INVALID_OPERATION. Mesa agrees with every entry. */
static void get_tex_image_formats(void)
{
    const GLenum tg = GL_TEXTURE_2D;
    static const GLubyte texel[4] = {51, 102, 153, 204};
    static const struct {
        GLenum base;
        GLubyte rgba[4]; /* the texel as R, G, B, A after table 6.1 */
    } bases[] = {
        {GL_ALPHA, {0, 0, 0, 204}},
        {GL_LUMINANCE, {51, 0, 0, 255}},
        {GL_LUMINANCE_ALPHA, {51, 0, 0, 204}},
        {GL_INTENSITY, {51, 0, 0, 255}},
        {GL_RGB, {51, 102, 153, 255}},
        {GL_RGBA, {51, 102, 153, 204}},
    };
    /* Each read format as indices into R, G, B, A (4 = none). */
    static const struct {
        GLenum format;
        int n, comp[4];
    } reads[] = {
        {GL_RED, 1, {0}},          {GL_GREEN, 1, {1}},
        {GL_BLUE, 1, {2}},         {GL_ALPHA, 1, {3}},
        {GL_RGB, 3, {0, 1, 2}},    {GL_RGBA, 4, {0, 1, 2, 3}},
        {GL_BGR, 3, {2, 1, 0}},    {GL_BGRA, 4, {2, 1, 0, 3}},
        {GL_LUMINANCE, 1, {0}},    {GL_LUMINANCE_ALPHA, 2, {0, 3}},
    };
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(tg, t);
    GLfloat zbuf[4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (size_t b = 0; b < T_COUNT(bases); b++) {
        CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 0, (GLint)bases[b].base, 1, 1, 0, GL_RGBA,
                                            GL_UNSIGNED_BYTE, texel));
        for (size_t r = 0; r < T_COUNT(reads); r++) {
            t_item = (long)(b * 100 + r);
            GLubyte ub[4] = {7, 7, 7, 7};
            GLushort us[4] = {7, 7, 7, 7};
            GLfloat fl[4] = {-7, -7, -7, -7};
            CHECK_ERR(GL_NO_ERROR,
                      glGetTexImage(tg, 0, reads[r].format, GL_UNSIGNED_BYTE, ub);
                      glGetTexImage(tg, 0, reads[r].format, GL_UNSIGNED_SHORT, us);
                      glGetTexImage(tg, 0, reads[r].format, GL_FLOAT, fl));
            int ok = 1;
            for (int k = 0; k < 4; k++) {
                int want = k < reads[r].n ? bases[b].rgba[reads[r].comp[k]] : 7;
                ok &= ub[k] == want;
                ok &= us[k] == (k < reads[r].n ? want * 257 : 7);
                ok &= k < reads[r].n ? t_close(fl[k], (float)want / 255.0f) : fl[k] == -7.0f;
            }
            t_result(__FILE__, __LINE__, ok, "glGetTexImage",
                     "got %d %d %d %d, %d %d %d %d, %g %g %g %g", ub[0], ub[1], ub[2], ub[3],
                     us[0], us[1], us[2], us[3], (double)fl[0], (double)fl[1], (double)fl[2],
                     (double)fl[3]);
        }
        t_item = (long)b;
        CHECK_ERR(GL_INVALID_OPERATION, glGetTexImage(tg, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zbuf));
    }
    /* A depth texture: 0.25 as GL_DEPTH_COMPONENT only (to float within t_close: neither
     * implementation keeps the float exactly). */
    const GLfloat z = 0.25f;
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(tg, 0, GL_DEPTH_COMPONENT, 1, 1, 0, GL_DEPTH_COMPONENT,
                                        GL_FLOAT, &z));
    GLfloat zf = -1.0f;
    GLushort zs = 0;
    CHECK_ERR(GL_NO_ERROR, glGetTexImage(tg, 0, GL_DEPTH_COMPONENT, GL_FLOAT, &zf);
              glGetTexImage(tg, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &zs));
    t_item = T_NO_ITEM;
    CHECK(t_close(zf, 0.25f) && zs == 16384);
    for (size_t r = 0; r < T_COUNT(reads); r++) {
        t_item = (long)r;
        GLubyte ub[4] = {7, 7, 7, 7};
        CHECK_ERR(GL_INVALID_OPERATION,
                  glGetTexImage(tg, 0, reads[r].format, GL_UNSIGNED_BYTE, ub));
        CHECK(ub[0] == 7);
    }
    t_item = T_NO_ITEM;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(tg, 0);
    glDeleteTextures(1, &t);
}

static void proxies(void)
{
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    CHECK(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 64);
    CHECK(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT) == 32);
    CHECK(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGBA8);
    CHECK(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE) == 8);
    /* Too large: no error, every field zero. */
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 1 << 15, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    CHECK(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0);
    CHECK(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT) == 0);
    CHECK_ERR(GL_NO_ERROR, glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_ALPHA, 16, 0, GL_ALPHA, GL_UNSIGNED_BYTE, NULL));
    CHECK(level_param(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH) == 16);
    CHECK(level_param(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_ALPHA_SIZE) == 8);
    /* Errors other than size still are errors. */
    CHECK_ERR(GL_INVALID_VALUE, glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    CHECK_ERR(GL_INVALID_ENUM, glTexImage2D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    /* The proxy does not touch the real texture. */
    CHECK(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH) == 6);
}

static void copies(void)
{
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLenum tg = GL_TEXTURE_2D;
    CHECK_ERR(GL_NO_ERROR, glCopyTexImage2D(tg, 0, GL_RGBA, 2, 3, 4, 2, 0));
    CHECK(level_param(tg, 0, GL_TEXTURE_WIDTH) == 4);
    CHECK(level_param(tg, 0, GL_TEXTURE_HEIGHT) == 2);
    CHECK(level_param(tg, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGBA);
    GLubyte out[8 * 4];
    glGetTexImage(tg, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(out[0] == 51 && out[1] == 102 && out[2] == 153 && out[3] == 204);
    CHECK(out[28] == 51 && out[31] == 204);
    CHECK_ERR(GL_INVALID_ENUM, glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK_ERR(GL_INVALID_ENUM, glCopyTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK_ERR(GL_INVALID_VALUE, glCopyTexImage2D(tg, -1, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK_ERR(GL_INVALID_VALUE, glCopyTexImage2D(tg, 0, GL_RGBA, 0, 0, -4, 4, 0));
    CHECK_ERR(GL_INVALID_VALUE, glCopyTexImage2D(tg, 0, GL_RGBA, 0, 0, 4, 4, 2));
    /* Unlike glTexImage (GL_INVALID_VALUE), Mesa refuses a bad internal format of
     * glCopyTexImage, and the formats 1-4 it does not accept (spec 3.8.2), with
     * GL_INVALID_ENUM. */
    CHECK_ERR(GL_INVALID_ENUM, glCopyTexImage2D(tg, 0, 0x1234, 0, 0, 4, 4, 0));
    CHECK_ERR(GL_INVALID_ENUM, glCopyTexImage2D(tg, 0, 3, 0, 0, 4, 4, 0));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glCopyTexImage2D(tg, 0, GL_RGBA, 0, 0, 4, 4, 0); glEnd());
    /* Copy into part of it: a different clear colour. */
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK_ERR(GL_NO_ERROR, glCopyTexSubImage2D(tg, 0, 1, 1, 10, 10, 2, 1));
    glGetTexImage(tg, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(out[4 * 5] == 255 && out[4 * 5 + 1] == 0 && out[4 * 6 + 3] == 255);
    CHECK(out[4 * 4] == 51 && out[4 * 7] == 51);
    CHECK_ERR(GL_INVALID_VALUE, glCopyTexSubImage2D(tg, 0, 3, 1, 0, 0, 2, 1));
    CHECK_ERR(GL_INVALID_OPERATION, glCopyTexSubImage2D(tg, 7, 0, 0, 0, 0, 1, 1));
    CHECK_ERR(GL_INVALID_ENUM, glCopyTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 0, 0, 1, 1));
    /* 1D, and depth from the depth buffer. */
    CHECK_ERR(GL_NO_ERROR, glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 0, 0, 8, 0));
    CHECK(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH) == 8);
    GLubyte l[8];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, l);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    CHECK(l[0] == 255 && l[7] == 255);
    CHECK_ERR(GL_NO_ERROR, glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 0, 0, 3));
    CHECK_ERR(GL_INVALID_VALUE, glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 6, 0, 0, 3));
    CHECK_ERR(GL_INVALID_ENUM, glCopyTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 0));
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1);
    CHECK_ERR(GL_NO_ERROR, glCopyTexImage2D(tg, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0));
    GLfloat d[4] = {9, 9, 9, 9};
    glGetTexImage(tg, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    CHECK(d[0] > 0.2499f && d[0] < 0.2501f && d[3] > 0.2499f && d[3] < 0.2501f);
    glClearColor(0, 0, 0, 0);
}

static void mipmaps(void)
{
    /* GL_GENERATE_MIPMAP with non-power-of-two sizes: levels halve (floor) per dimension
     * down to 1x1; the values are Mesa's, exactly (a bilinear blit of the level above). */
    GLubyte img[5 * 3 * 4];
    for (int i = 0; i < 15; i++) {
        img[4 * i] = (GLubyte)(i * 17);
        img[4 * i + 1] = (GLubyte)((i * i * 5) & 255);
        img[4 * i + 2] = (GLubyte)(i & 1 ? 255 : 0);
        img[4 * i + 3] = (GLubyte)(255 - i * 10);
    }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    CHECK_ERR(GL_NO_ERROR, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
    CHECK(level_param(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH) == 2);
    CHECK(level_param(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT) == 1);
    CHECK(level_param(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH) == 1);
    CHECK(level_param(GL_TEXTURE_2D, 2, GL_TEXTURE_HEIGHT) == 1);
    CHECK(level_param(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH) == 0);
    static const GLubyte l1[8] = {98, 166, 64, 198, 140, 85, 64, 173};
    static const GLubyte l2[4] = {119, 126, 64, 186};
    GLubyte out[8];
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    int ok = 1;
    for (int i = 0; i < 8; i++)
        ok &= out[i] == l1[i];
    CHECK(ok);
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, out);
    ok = 1;
    for (int i = 0; i < 4; i++)
        ok &= out[i] == l2[i];
    CHECK(ok);
    /* A sub-image of the base level regenerates the chain. */
    GLubyte white[4] = {255, 255, 255, 255};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(out[0] == l2[0]); /* texel (0,0) has weight 0 in level 1 */
    /* 1D, 7 texels: weights 1/3 and 2/3. */
    glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE);
    CHECK_ERR(GL_NO_ERROR, glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
    static const GLubyte m1[12] = {11, 3, 170, 248, 51, 45, 255, 225, 91, 143, 170, 202};
    GLubyte o1[12];
    glGetTexImage(GL_TEXTURE_1D, 1, GL_RGBA, GL_UNSIGNED_BYTE, o1);
    ok = level_param(GL_TEXTURE_1D, 1, GL_TEXTURE_WIDTH) == 3;
    for (int i = 0; i < 12; i++)
        ok &= o1[i] == m1[i];
    CHECK(ok);
    CHECK(level_param(GL_TEXTURE_1D, 2, GL_TEXTURE_WIDTH) == 1);
    glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_FALSE);

    /* Whole chains of pseudo-random images, every texel of every generated level: an FNV-1a
     * hash of them, the value Mesa's levels give (the Mesa build checks it too). */
    static GLubyte rnd[64 * 64 * 4], lv[64 * 64 * 4];
    unsigned x = 7;
    for (int i = 0; i < 64 * 64 * 4; i++) {
        x = x * 1103515245u + 12345u;
        rnd[i] = (GLubyte)(x >> 16);
    }
    static const int sizes[][2] = {{37, 23}, {64, 64}, {63, 17}, {12, 10}, {1, 9}};
    unsigned hash = 2166136261u;
    for (size_t k = 0; k < T_COUNT(sizes); k++) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, sizes[k][0], sizes[k][1], 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, rnd);
        GLint w = sizes[k][0], h = sizes[k][1];
        for (int l = 1; w > 1 || h > 1; l++) {
            w = w > 1 ? w / 2 : 1;
            h = h > 1 ? h / 2 : 1;
            glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, lv);
            for (int i = 0; i < w * h * 4; i++)
                hash = (hash ^ lv[i]) * 16777619u;
        }
    }
    /* The hash is llvmpipe's (the reference renderer); softpipe's levels round differently. */
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    if (T_MESA && !(renderer && strstr(renderer, "llvmpipe"))) {
        t_skip(__FILE__, __LINE__);
    } else {
        if (hash != MIPMAP_HASH)
            printf("  generated mipmap hash 0x%08x\n", hash);
        CHECK(hash == MIPMAP_HASH);
    }
    glDeleteTextures(1, &t);
}

static void environment(void)
{
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0, 0, 0, 0);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PREVIOUS);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_CONSTANT);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_SRC_ALPHA);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1);
    CHECK_TEXENV(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);

    CHECK_ERR(GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_DECAL));
    CHECK_ERR(GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR));
    CHECK_ERR(GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1));
    CHECK_ERR(GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_DECAL));
    CHECK_ERR(GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB));
    CHECK_ERR(GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_SRC_COLOR));
    CHECK_ERR(GL_INVALID_ENUM, glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR));
    CHECK_ERR(GL_INVALID_VALUE, glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3));
    CHECK_ERR(GL_INVALID_VALUE, glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.5f));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL); glEnd());
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);

    static const GLenum modes[] = {GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE, GL_MODULATE};
    for (size_t i = 0; i < T_COUNT(modes); i++) {
        t_item = (long)i;
        CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[i]));
        CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (float)modes[i]);
    }
    t_item = T_NO_ITEM;
    const GLfloat col[4] = {0.5f, -1, 2, 0.25f};
    CHECK_ERR(GL_NO_ERROR, glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col));
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5f, 0, 1, 0.25f);
    GLint iv[4];
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv);
    CHECK(iv[0] == 0x3fffffff && iv[1] == 0 && iv[2] == 0x7fffffff && iv[3] == 0x1fffffff);
    /* The single-value form names a single-valued parameter (as glLightf, spec 2.14.2); Mesa
     * sets the colour to (param, 0, 0, 0). */
    SPEC_ONLY(CHECK_ERR(GL_INVALID_ENUM, glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1));
              CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5f, 0, 1, 0.25f));
    CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA));
    CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_INTERPOLATE));
    CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE1));
    CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR));
    CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA));
    CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    CHECK_ERR(GL_NO_ERROR, glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4));
    CHECK_ERR(GL_NO_ERROR, glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2));
    CHECK_ERR(GL_NO_ERROR, glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.5f));
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_INTERPOLATE);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE1);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_RGB_SCALE, 4);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2);
    CHECK_TEXENV(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.5f);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_RGB_SCALE, iv);
    CHECK(iv[0] == 4);
    /* Per unit. */
    glActiveTexture(GL_TEXTURE2);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    CHECK_TEXENV(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);
    glActiveTexture(GL_TEXTURE0);
    GLfloat f = -7;
    CHECK_ERR(GL_INVALID_ENUM, glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, &f));
    CHECK_ERR(GL_INVALID_ENUM, glGetTexEnvfv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &f));
    CHECK(f == -7);
    /* Back to the defaults for the tests after. */
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);
}

static void texgen(void)
{
    CHECK_TEXGEN(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    CHECK_TEXGEN(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    CHECK_TEXGEN(GL_S, GL_OBJECT_PLANE, 1, 0, 0, 0);
    CHECK_TEXGEN(GL_T, GL_OBJECT_PLANE, 0, 1, 0, 0);
    CHECK_TEXGEN(GL_R, GL_OBJECT_PLANE, 0, 0, 0, 0);
    CHECK_TEXGEN(GL_S, GL_EYE_PLANE, 1, 0, 0, 0);
    CHECK_TEXGEN(GL_T, GL_EYE_PLANE, 0, 1, 0, 0);
    CHECK_TEXGEN(GL_Q, GL_EYE_PLANE, 0, 0, 0, 0);
    CHECK_ENABLED(GL_TEXTURE_GEN_S, GL_FALSE);

    CHECK_ERR(GL_INVALID_ENUM, glTexGeni(GL_S + 10, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    /* A plane has four values: not for the single-value form (spec 2.11.4); Mesa sets
     * (param, 0, 0, 0). */
    SPEC_ONLY(CHECK_ERR(GL_INVALID_ENUM, glTexGeni(GL_S, GL_OBJECT_PLANE, 2)));
    CHECK_ERR(GL_INVALID_ENUM, glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR));
    CHECK_ERR(GL_INVALID_ENUM, glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    CHECK_ERR(GL_INVALID_ENUM, glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
    CHECK_ERR(GL_INVALID_ENUM, glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP));
    CHECK_ERR(GL_INVALID_OPERATION, glBegin(GL_POINTS); glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glEnd());
    CHECK_ERR(GL_NO_ERROR, glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    CHECK_ERR(GL_NO_ERROR, glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    CHECK_ERR(GL_NO_ERROR, glTexGend(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
    const GLint nm = GL_NORMAL_MAP;
    CHECK_ERR(GL_NO_ERROR, glTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &nm));
    CHECK_TEXGEN(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    CHECK_TEXGEN(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    CHECK_TEXGEN(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    const GLdouble plane[4] = {1, 2, 3, 4};
    CHECK_ERR(GL_NO_ERROR, glTexGendv(GL_T, GL_OBJECT_PLANE, plane));
    CHECK_TEXGEN(GL_T, GL_OBJECT_PLANE, 1, 2, 3, 4);
    /* The eye plane is multiplied by the inverse modelview (spec 2.11.4): with a translation
     * by (0, 0, -2), p' = p M^-1 = (1, 2, 3, 4 + 2 * 3). */
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(0, 0, -2);
    const GLfloat fp[4] = {1, 2, 3, 4};
    CHECK_ERR(GL_NO_ERROR, glTexGenfv(GL_Q, GL_EYE_PLANE, fp));
    glPopMatrix();
    CHECK_TEXGEN(GL_Q, GL_EYE_PLANE, 1, 2, 3, 10);
    GLint ip[4];
    glGetTexGeniv(GL_Q, GL_EYE_PLANE, ip);
    CHECK(ip[0] == 1 && ip[3] == 10);
    GLdouble dp[4];
    glGetTexGendv(GL_T, GL_OBJECT_PLANE, dp);
    CHECK(dp[1] == 2 && dp[3] == 4);
    GLfloat f = -7;
    CHECK_ERR(GL_INVALID_ENUM, glGetTexGenfv(GL_S, GL_TEXTURE_ENV_MODE, &f));
    CHECK_ERR(GL_INVALID_ENUM, glGetTexGenfv(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, &f));
    CHECK(f == -7);
    /* Per unit. */
    glActiveTexture(GL_TEXTURE3);
    CHECK_TEXGEN(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glActiveTexture(GL_TEXTURE0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
}

static void attrib(void)
{
    GLuint t[2];
    glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
    glPushAttrib(GL_TEXTURE_BIT);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETI(GL_ACTIVE_TEXTURE, GL_TEXTURE0);
    CHECK_GETI(GL_TEXTURE_BINDING_2D, (int)t[0]);
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    CHECK_TEXGEN(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    CHECK_ENABLED(GL_TEXTURE_2D, GL_TRUE);
    glActiveTexture(GL_TEXTURE1);
    CHECK_GETI(GL_TEXTURE_BINDING_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    /* t[1] was not bound at the push: its parameter keeps the change. */
    glBindTexture(GL_TEXTURE_2D, t[1]);
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    /* A texture deleted while pushed is bound again by the pop, as glBindTexture would: the
     * name becomes a texture again, with the pushed parameters. */
    glPushAttrib(GL_TEXTURE_BIT);
    glDeleteTextures(1, &t[1]);
    CHECK(!glIsTexture(t[1]));
    CHECK_ERR(GL_NO_ERROR, glPopAttrib());
    CHECK_GETI(GL_TEXTURE_BINDING_2D, (int)t[1]);
    CHECK(glIsTexture(t[1]));
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(2, t);
}

static void lists(void)
{
    GLuint t;
    glGenTextures(1, &t);
    GLubyte img[4 * 4] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160};
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const GLfloat bc[4] = {0.5f, 0.25f, 0.125f, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    /* A format error is raised when the list runs. */
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_RGBA, img);
    /* A proxy image is executed at once. */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glEndList();
    CHECK_ERR(GL_NO_ERROR, (void)0);
    CHECK(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 8);
    CHECK(!glIsTexture(t));
    /* Changing the client image after compiling does not change the list. */
    memset(img, 0, sizeof img);
    CHECK_ERR(GL_INVALID_ENUM, glCallList(list));
    CHECK_GETI(GL_TEXTURE_BINDING_2D, (int)t);
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0.5f, 0.25f, 0.125f, 1);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    CHECK_TEXGEN(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    GLubyte out[4 * 2 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    static const GLubyte want[16] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 10, 20, 30, 40};
    CHECK(memcmp(out, want, 16) == 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);

    /* Copies and priorities in a list read the framebuffer and the names when run. */
    glNewList(list, GL_COMPILE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 2, 0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 0, 0, 1, 1);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 3, 0);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 0, 0, 1);
    glPrioritizeTextures(1, &t, (const GLclampf[]){0.75f});
    const GLdouble eye[4] = {0, 0, 2, 1};
    glTexGendv(GL_R, GL_EYE_PLANE, eye);
    const GLint ic[4] = {0, 0x7fffffff, 0, 0x7fffffff};
    glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ic);
    glEndList();
    CHECK(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 2); /* nothing ran yet */
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0, 0, 0, 0);
    CHECK_ERR(GL_NO_ERROR, glCallList(list));
    CHECK(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 4);
    CHECK(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGB);
    CHECK(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH) == 3);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    CHECK(out[0] == 0 && out[1] == 255 && out[3] == 255);
    CHECK_TEXPARAM(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.75f);
    CHECK_TEXGEN(GL_R, GL_EYE_PLANE, 0, 0, 2, 1);
    CHECK_TEXENV(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0, 1, 0, 1);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(1, &t);
    glDeleteLists(list, 1);
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    objects();
    parameters();
    images();
    get_tex_image_formats();
    proxies();
    copies();
    mipmaps();
    environment();
    texgen();
    attrib();
    lists();
    t_teardown(ctx);
    return t_finish();
}
