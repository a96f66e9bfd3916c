/* test_select.c - selection and feedback internals (select.c) on a bare context: the z scaling
 * of hit records (a table against z * 2^32 truncated, computed here in exact integer
 * arithmetic), the record layout, what an overflowing buffer keeps, and the feedback vertex
 * layout of every buffer type. */
#include "context.h"
#include "select.h"
#include "unit.h"

#include <stdint.h>
#include <string.h>

static sgl_context ctx;

static void reset_select(GLuint *buf, GLsizei size)
{
    memset(&ctx.select, 0, sizeof ctx.select);
    ctx.select.buffer = buf;
    ctx.select.size = size;
    ctx.render_mode = GL_SELECT;
}

/* One hit at z in [0,1], recorded with an empty name stack: returns the record's min z. */
static GLuint scaled(float z)
{
    GLuint buf[3] = {0, 0, 0};
    reset_select(buf, 3);
    sgl_select_hit(&ctx, z);
    sgl_select_flush_hit(&ctx);
    return buf[1];
}

static void z_scaling(void)
{
    /* Floats of the form m * 2^-k with m < 2^24: z * 2^32 is an exact integer for k <= 32. */
    static const struct {
        float z;
        uint64_t want;
    } table[] = {
        {0.0f, 0},
        {0.5f, 0x80000000u},
        {0.25f, 0x40000000u},
        {0.75f, 0xC0000000u},
        {1.0f / 1024.0f, 0x00400000u},
        {0x1.fffffep-1f, 0xFFFFFF00u},   /* the float just below 1 */
        {0x1.0p-32f, 1},                  /* the smallest z that reaches 1 */
        {0x1.0p-33f, 0},                  /* truncated */
        {1.0f, 0xFFFFFFFFu},              /* the top of the range (Mesa wraps this to 0) */
        {-0.0f, 0},
        {NAN, 0},                         /* a degenerate vertex: no undefined conversion */
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        CHECKF(scaled(table[i].z) == table[i].want, "z %a: got 0x%08X, want 0x%08llX",
               (double)table[i].z, scaled(table[i].z), (unsigned long long)table[i].want);
}

static void records_and_overflow(void)
{
    GLuint buf[16];
    for (int i = 0; i < 16; i++)
        buf[i] = 0xdeadbeefu;
    reset_select(buf, 16);
    sgl_select_push_name(&ctx, 5);  /* no hit yet: nothing written */
    CHECK(ctx.select.count == 0);
    sgl_select_hit(&ctx, 0.75f);
    sgl_select_hit(&ctx, 0.25f);
    sgl_select_hit(&ctx, 0.5f);
    sgl_select_push_name(&ctx, 6);  /* writes {1, 0.25, 0.75, 5} */
    sgl_select_hit(&ctx, 0.5f);
    GLint hits = sgl_select_render_mode(&ctx, GL_RENDER); /* writes {2, 0.5, 0.5, 5, 6} */
    CHECK(hits == 2);
    static const GLuint want[] = {1, 0x40000000u, 0xC0000000u, 5,
                                  2, 0x80000000u, 0x80000000u, 5, 6, 0xdeadbeefu};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        CHECKF(buf[i] == want[i], "value %zu: 0x%08X, want 0x%08X", i, buf[i], want[i]);
    CHECK(ctx.select.depth == 0 && ctx.select.count == 0 && ctx.select.hits == 0);

    /* Size 6: the first record (4 values) fits, the second (5) only in part; -1. */
    for (int i = 0; i < 16; i++)
        buf[i] = 0xdeadbeefu;
    reset_select(buf, 6);
    sgl_select_push_name(&ctx, 1);
    sgl_select_hit(&ctx, 0.5f);
    sgl_select_push_name(&ctx, 2);
    sgl_select_hit(&ctx, 0.5f);
    hits = sgl_select_render_mode(&ctx, GL_RENDER);
    CHECK(hits == -1);
    CHECK(buf[0] == 1 && buf[3] == 1 && buf[4] == 2 && buf[5] == 0x80000000u);
    CHECK(buf[6] == 0xdeadbeefu);

    /* Size 0 (or no buffer): nothing written, hits still counted as overflow. */
    reset_select(NULL, 0);
    sgl_select_hit(&ctx, 0.1f);
    CHECK(sgl_select_render_mode(&ctx, GL_RENDER) == -1);
}

static void feedback_layout(void)
{
    static const struct {
        GLenum type;
        int per_vertex;
    } types[] = {{GL_2D, 2}, {GL_3D, 3}, {GL_3D_COLOR, 7}, {GL_3D_COLOR_TEXTURE, 11},
                 {GL_4D_COLOR_TEXTURE, 12}};
    sgl_vertex v;
    memset(&v, 0, sizeof v);
    v.win[0] = 10.5f;
    v.win[1] = 20.25f;
    v.win[2] = 0.125f;
    v.win[3] = 0.5f; /* 1 / clip w: the buffer gets w = 2 */
    for (int c = 0; c < 4; c++) {
        v.color[0][c] = 0.1f * (float)(c + 1);
        v.color[1][c] = 0.9f;
        v.tex[0][c] = (float)(c + 5);
    }
    sgl_prim_attr pa = {1, NULL, 0.0f}; /* back face: colour [1] */
    for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
        GLfloat fb[32];
        for (int i = 0; i < 32; i++)
            fb[i] = -1.0f;
        memset(&ctx.feedback, 0, sizeof ctx.feedback);
        ctx.feedback.buffer = fb;
        ctx.feedback.size = 32;
        ctx.feedback.type = types[t].type;
        ctx.render_mode = GL_FEEDBACK;
        sgl_select_point(&ctx, &v, &pa);
        int n = sgl_select_render_mode(&ctx, GL_RENDER);
        CHECKF(n == 1 + types[t].per_vertex, "type 0x%X: %d values", types[t].type, n);
        CHECK(fb[0] == (GLfloat)GL_POINT_TOKEN && fb[1] == 10.5f && fb[2] == 20.25f);
        CHECK(fb[n] == -1.0f);
        int k = 3;
        if (types[t].type != GL_2D)
            CHECK(fb[k++] == 0.125f);
        if (types[t].type == GL_4D_COLOR_TEXTURE)
            CHECK(fb[k++] == 2.0f);
        if (types[t].per_vertex >= 7) {
            CHECK(fb[k] == 0.9f && fb[k + 3] == 0.9f);
            k += 4;
        }
        if (types[t].per_vertex >= 11)
            CHECK(fb[k] == 5.0f && fb[k + 3] == 8.0f);
    }
}

int main(void)
{
    z_scaling();
    records_and_overflow();
    feedback_layout();
    return UNIT_DONE();
}
