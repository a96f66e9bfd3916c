/* state_defaults.c — glGet of the initial state (OpenGL 1.5 specification,
 * the state tables of section 6.2), read right after the first MakeCurrent. */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum cmp { EQ, GE };

struct def {
    GLenum pname;
    const char *name;
    enum cmp cmp;
    int n;
    float v[16];
};

#define D(p, ...) { p, #p, EQ, (int)(sizeof((float[]){__VA_ARGS__}) / sizeof(float)), {__VA_ARGS__} }
#define AT_LEAST(p, x) { p, #p, GE, 1, {x} }
#define IDENTITY 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1

static const struct def defaults[] = {
    /* Transformation state (state tables, 6.2). */
    D(GL_MODELVIEW_MATRIX, IDENTITY),
    D(GL_PROJECTION_MATRIX, IDENTITY),
    D(GL_TEXTURE_MATRIX, IDENTITY),
    D(GL_MODELVIEW_STACK_DEPTH, 1),
    D(GL_PROJECTION_STACK_DEPTH, 1),
    D(GL_TEXTURE_STACK_DEPTH, 1),
    D(GL_MATRIX_MODE, GL_MODELVIEW),
    D(GL_VIEWPORT, 0, 0, T_W, T_H), /* the window size at first MakeCurrent */
    D(GL_DEPTH_RANGE, 0, 1),
    /* Current values (state tables, 6.2). */
    D(GL_CURRENT_COLOR, 1, 1, 1, 1),
    D(GL_CURRENT_NORMAL, 0, 0, 1),
    D(GL_CURRENT_TEXTURE_COORDS, 0, 0, 0, 1),
    D(GL_CURRENT_RASTER_POSITION, 0, 0, 0, 1),
    D(GL_CURRENT_RASTER_COLOR, 1, 1, 1, 1),
    D(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE),
    D(GL_EDGE_FLAG, GL_TRUE),
    /* Coloring and lighting (state tables, 6.2). */
    D(GL_SHADE_MODEL, GL_SMOOTH),
    D(GL_LIGHT_MODEL_AMBIENT, 0.2f, 0.2f, 0.2f, 1),
    D(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE),
    D(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE),
    D(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR),
    D(GL_COLOR_MATERIAL_FACE, GL_FRONT_AND_BACK),
    D(GL_COLOR_MATERIAL_PARAMETER, GL_AMBIENT_AND_DIFFUSE),
    /* Rasterization (state tables, 6.2). */
    D(GL_POINT_SIZE, 1),
    D(GL_LINE_WIDTH, 1),
    D(GL_LINE_STIPPLE_PATTERN, 0xFFFF),
    D(GL_LINE_STIPPLE_REPEAT, 1),
    D(GL_CULL_FACE_MODE, GL_BACK),
    D(GL_FRONT_FACE, GL_CCW),
    D(GL_POLYGON_MODE, GL_FILL, GL_FILL),
    D(GL_POLYGON_OFFSET_FACTOR, 0),
    D(GL_POLYGON_OFFSET_UNITS, 0),
    /* Pixel operations (state tables, 6.2). */
    D(GL_SCISSOR_BOX, 0, 0, T_W, T_H),
    D(GL_DEPTH_FUNC, GL_LESS),
    D(GL_ALPHA_TEST_FUNC, GL_ALWAYS),
    D(GL_ALPHA_TEST_REF, 0),
    D(GL_LOGIC_OP_MODE, GL_COPY),
    /* Framebuffer control (state tables, 6.2).
     * OSMesa buffers are single-buffered, so both buffers are GL_FRONT. */
    D(GL_COLOR_WRITEMASK, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE),
    D(GL_DEPTH_WRITEMASK, GL_TRUE),
    D(GL_COLOR_CLEAR_VALUE, 0, 0, 0, 0),
    D(GL_DEPTH_CLEAR_VALUE, 1),
    D(GL_STENCIL_CLEAR_VALUE, 0),
    D(GL_DRAW_BUFFER, GL_FRONT),
    D(GL_READ_BUFFER, GL_FRONT),
    D(GL_DOUBLEBUFFER, GL_FALSE),
    D(GL_RGBA_MODE, GL_TRUE),
    /* Colour-index state of an RGBA context (tables 6.5, 6.19, 6.31). */
    D(GL_INDEX_MODE, GL_FALSE),
    D(GL_INDEX_BITS, 0),
    D(GL_INDEX_CLEAR_VALUE, 0),
    D(GL_INDEX_WRITEMASK, -1),
    D(GL_CURRENT_INDEX, 1),
    /* Pixel maps: one entry each (table 3.3); Mesa's largest table. */
    D(GL_PIXEL_MAP_I_TO_I_SIZE, 1),
    D(GL_PIXEL_MAP_S_TO_S_SIZE, 1),
    D(GL_PIXEL_MAP_I_TO_R_SIZE, 1),
    D(GL_PIXEL_MAP_I_TO_G_SIZE, 1),
    D(GL_PIXEL_MAP_I_TO_B_SIZE, 1),
    D(GL_PIXEL_MAP_I_TO_A_SIZE, 1),
    D(GL_PIXEL_MAP_R_TO_R_SIZE, 1),
    D(GL_PIXEL_MAP_G_TO_G_SIZE, 1),
    D(GL_PIXEL_MAP_B_TO_B_SIZE, 1),
    D(GL_PIXEL_MAP_A_TO_A_SIZE, 1),
    D(GL_MAX_PIXEL_MAP_TABLE, 256),
    D(GL_MAP_COLOR, GL_FALSE),
    D(GL_MAP_STENCIL, GL_FALSE),
    /* Pixel store (state tables, 6.2). */
    D(GL_UNPACK_SWAP_BYTES, GL_FALSE),
    D(GL_UNPACK_LSB_FIRST, GL_FALSE),
    D(GL_UNPACK_ROW_LENGTH, 0),
    D(GL_UNPACK_SKIP_ROWS, 0),
    D(GL_UNPACK_SKIP_PIXELS, 0),
    D(GL_UNPACK_ALIGNMENT, 4),
    D(GL_UNPACK_IMAGE_HEIGHT, 0),
    D(GL_UNPACK_SKIP_IMAGES, 0),
    D(GL_PACK_SWAP_BYTES, GL_FALSE),
    D(GL_PACK_LSB_FIRST, GL_FALSE),
    D(GL_PACK_ROW_LENGTH, 0),
    D(GL_PACK_SKIP_ROWS, 0),
    D(GL_PACK_SKIP_PIXELS, 0),
    D(GL_PACK_ALIGNMENT, 4),
    D(GL_PACK_IMAGE_HEIGHT, 0),
    D(GL_PACK_SKIP_IMAGES, 0),
    /* Hints (state tables, 6.2). */
    D(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE),
    D(GL_POINT_SMOOTH_HINT, GL_DONT_CARE),
    D(GL_LINE_SMOOTH_HINT, GL_DONT_CARE),
    D(GL_POLYGON_SMOOTH_HINT, GL_DONT_CARE),
    /* Display lists and stacks (state tables, 6.2). */
    D(GL_LIST_BASE, 0),
    D(GL_LIST_INDEX, 0),
    D(GL_ATTRIB_STACK_DEPTH, 0),
    D(GL_CLIENT_ATTRIB_STACK_DEPTH, 0),
    /* Implementation limits (implementation-dependent values, 6.2): the spec's minimums. */
    D(GL_MAX_LIGHTS, 8),
    AT_LEAST(GL_MAX_CLIP_PLANES, 6),
    AT_LEAST(GL_MAX_MODELVIEW_STACK_DEPTH, 32),
    AT_LEAST(GL_MAX_PROJECTION_STACK_DEPTH, 2),
    AT_LEAST(GL_MAX_TEXTURE_STACK_DEPTH, 2),
    AT_LEAST(GL_MAX_ATTRIB_STACK_DEPTH, 16),
    AT_LEAST(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 16),
    AT_LEAST(GL_MAX_LIST_NESTING, 64),
    AT_LEAST(GL_MAX_NAME_STACK_DEPTH, 64),
    AT_LEAST(GL_SUBPIXEL_BITS, 4),
    /* The viewport must be able to cover the buffer. */
    AT_LEAST(GL_MAX_VIEWPORT_DIMS, T_W),
    /* An 8-bit RGBA buffer with the depth and stencil asked for in t_setup. */
    D(GL_RED_BITS, 8),
    D(GL_GREEN_BITS, 8),
    D(GL_BLUE_BITS, 8),
    D(GL_ALPHA_BITS, 8),
    AT_LEAST(GL_DEPTH_BITS, 16),
    D(GL_STENCIL_BITS, 8),
};

/* Capabilities that start disabled (initial value False in the 6.2 tables).
 * GL_DITHER is the one GL 1.x capability that starts enabled. */
static const GLenum off_caps[] = {
    GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT7, GL_COLOR_MATERIAL, GL_NORMALIZE,
    GL_RESCALE_NORMAL, GL_CLIP_PLANE0, GL_CLIP_PLANE5, GL_CULL_FACE, GL_DEPTH_TEST,
    GL_SCISSOR_TEST, GL_ALPHA_TEST, GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_LINE_STIPPLE,
    GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT, GL_COLOR_LOGIC_OP, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY,
    GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY,
};

static void check_table(void)
{
    for (size_t i = 0; i < T_COUNT(defaults); i++) {
        const struct def *d = &defaults[i];
        float got[32];
        for (int k = 0; k < 32; k++)
            got[k] = -12345.0f;
        glGetFloatv(d->pname, got);
        GLenum e = glGetError();
        int ok = e == GL_NO_ERROR;
        for (int k = 0; ok && k < d->n; k++)
            ok = d->cmp == EQ ? t_close(got[k], d->v[k]) : got[k] >= d->v[k];
        char msg[512];
        int len = snprintf(msg, sizeof msg, "error 0x%04x, got", e);
        for (int k = 0; k < d->n && len < 400; k++)
            len += snprintf(msg + len, sizeof msg - (size_t)len, " %g", (double)got[k]);
        t_result(__FILE__, __LINE__, ok, d->name, "%s, want %s %g", msg,
                 d->cmp == EQ ? "==" : ">=", (double)d->v[0]);
    }
}

static void check_lights(void)
{
    GLint max_lights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    /* Light 0 is white, the others black (lighting state table, 6.2). */
    for (GLint i = 0; i < max_lights && i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        float c = i == 0 ? 1.0f : 0.0f;
        t_item = i;
        CHECK_LIGHT(l, GL_AMBIENT, 0, 0, 0, 1);
        CHECK_LIGHT(l, GL_DIFFUSE, c, c, c, 1);
        CHECK_LIGHT(l, GL_SPECULAR, c, c, c, 1);
        CHECK_LIGHT(l, GL_POSITION, 0, 0, 1, 0);
        CHECK_LIGHT(l, GL_SPOT_DIRECTION, 0, 0, -1);
        CHECK_LIGHT(l, GL_SPOT_EXPONENT, 0);
        CHECK_LIGHT(l, GL_SPOT_CUTOFF, 180);
        CHECK_LIGHT(l, GL_CONSTANT_ATTENUATION, 1);
        CHECK_LIGHT(l, GL_LINEAR_ATTENUATION, 0);
        CHECK_LIGHT(l, GL_QUADRATIC_ATTENUATION, 0);
    }
    t_item = T_NO_ITEM;

    static const GLenum faces[] = { GL_FRONT, GL_BACK };
    for (size_t i = 0; i < T_COUNT(faces); i++) {
        t_item = (long)faces[i];
        CHECK_MAT(faces[i], GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
        CHECK_MAT(faces[i], GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
        CHECK_MAT(faces[i], GL_SPECULAR, 0, 0, 0, 1);
        CHECK_MAT(faces[i], GL_EMISSION, 0, 0, 0, 1);
        CHECK_MAT(faces[i], GL_SHININESS, 0);
    }
    t_item = T_NO_ITEM;
}

static void check_enables(void)
{
    for (size_t i = 0; i < T_COUNT(off_caps); i++) {
        t_item = (long)off_caps[i];
        CHECK_ENABLED(off_caps[i], GL_FALSE);
    }
    t_item = T_NO_ITEM;
    CHECK_ENABLED(GL_DITHER, GL_TRUE);
}

static void check_clip_planes(void)
{
    GLint n = 0;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &n);
    for (GLint i = 0; i < n; i++) {
        double eq[4] = { 9, 9, 9, 9 };
        glGetClipPlane(GL_CLIP_PLANE0 + (GLenum)i, eq);
        t_item = i;
        CHECK(glGetError() == GL_NO_ERROR);
        CHECK(eq[0] == 0 && eq[1] == 0 && eq[2] == 0 && eq[3] == 0);
    }
    t_item = T_NO_ITEM;
}

/* The getters convert: booleans read as integer 0/1, integers as floats,
 * and a matrix read through glGetDoublev matches the float one. */
static void check_conversions(void)
{
    GLboolean b[4] = { 7, 7, 7, 7 };
    glGetBooleanv(GL_COLOR_WRITEMASK, b);
    CHECK(b[0] == GL_TRUE && b[1] == GL_TRUE && b[2] == GL_TRUE && b[3] == GL_TRUE);
    glGetBooleanv(GL_DEPTH_TEST, b);
    CHECK(b[0] == GL_FALSE);
    /* Nonzero integer state reads back as GL_TRUE (spec 6.1.2). */
    glGetBooleanv(GL_MAX_LIGHTS, b);
    CHECK(b[0] == GL_TRUE);
    CHECK_GETI(GL_VIEWPORT, 0, 0, T_W, T_H);
    CHECK_GETI(GL_CULL_FACE_MODE, GL_BACK);
    double m[16];
    glGetDoublev(GL_PROJECTION_MATRIX, m);
    CHECK(m[0] == 1 && m[5] == 1 && m[10] == 1 && m[15] == 1 && m[1] == 0 && m[12] == 0);
    CHECK(glGetError() == GL_NO_ERROR);
}

static void check_strings(void)
{
    static const GLenum names[] = { GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS };
    for (size_t i = 0; i < T_COUNT(names); i++) {
        t_item = (long)names[i];
        const GLubyte *s = glGetString(names[i]);
        CHECK(s != NULL);
        CHECK(glGetError() == GL_NO_ERROR);
    }
    t_item = T_NO_ITEM;
    /* GL_VERSION begins "major.minor" with major >= 1 (spec 6.1.11). */
    const char *v = (const char *)glGetString(GL_VERSION);
    CHECK(v && v[0] >= '1' && v[0] <= '9' && v[1] == '.' && v[2] >= '0' && v[2] <= '9');
}

int main(void)
{
    OSMesaContext ctx = t_setup();
    check_table();
    check_lights();
    check_enables();
    check_clip_planes();
    check_conversions();
    check_strings();
    t_teardown(ctx);
    return t_finish();
}
