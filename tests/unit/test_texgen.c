/* test_texgen.c - texture coordinate generation (transform.c, spec 2.11.4), the secondary colour
 * and fog coordinate of the vertex stage, against the specification's formulas evaluated here in
 * double from the raw inputs.
 *
 * Each case sets the texgen state the way glTexGen stores it (ctx->tex.unit[u].gen[c]: object
 * plane as given, eye plane already multiplied by the inverse modelview), enables coordinates
 * through glEnable, runs vertices through sgl_vtx_process() (the real vertex stage, with
 * validation) and compares the output texture coordinates with ref_texgen() below, which shares
 * no code with transform.c. Some cases also carry values worked out by hand, so the reference
 * itself is checked.
 *
 * Required precision: 1e-5 absolute. transform.c computes in float; the inputs are of order 1-10
 * and a handful of operations (a 4-term dot product, one sqrt and one division for the sphere
 * map) give errors of a few 1e-7 relative, far below 1e-5; a texel of a 4096 texture is 2.4e-4.
 */
#include "context.h"
#include "unit.h"
#include "vertex.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <string.h>

#define TOL 1e-5

static unsigned char framebuffer[16 * 16 * 4];
static sgl_context *ctx;

/* ---- Reference -------------------------------------------------------------------------------- */

/* Column-major 4x4 times a 4-vector, in double. */
static void mat_vec(const float m[16], const double v[4], double out[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

/* The eye-space normal: inverse transpose of the modelview's upper 3x3 applied to n (computed
 * here from the 3x3 inverse by cofactors), normalized when asked. */
static void ref_normal(const float m[16], const double n[3], bool normalize, double out[3])
{
    double a[3][3]; /* a[r][c] = row r, column c of the upper 3x3 */
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            a[r][c] = m[c * 4 + r];
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    double cof[3][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof[r][c] = a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
        }
    /* inverse = cof^T / det, so inverse transpose = cof / det */
    for (int r = 0; r < 3; r++)
        out[r] = (cof[r][0] * n[0] + cof[r][1] * n[1] + cof[r][2] * n[2]) / det;
    if (normalize) {
        double l = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        for (int k = 0; k < 3; k++)
            out[k] /= l;
    }
}

/* Generated coordinate c of mode for object point o, eye point e, eye normal n. */
static double ref_texgen(GLenum mode, int c, const double plane[4], const double o[4],
                         const double e[4], const double n[3])
{
    switch (mode) {
    case GL_OBJECT_LINEAR:
        return plane[0] * o[0] + plane[1] * o[1] + plane[2] * o[2] + plane[3] * o[3];
    case GL_EYE_LINEAR:
        return plane[0] * e[0] + plane[1] * e[1] + plane[2] * e[2] + plane[3] * e[3];
    case GL_NORMAL_MAP:
        return n[c];
    default: {
        double p[3] = {e[0] / e[3], e[1] / e[3], e[2] / e[3]};
        double l = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        double u[3] = {p[0] / l, p[1] / l, p[2] / l};
        double nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
        double r[3] = {u[0] - 2 * n[0] * nu, u[1] - 2 * n[1] * nu, u[2] - 2 * n[2] * nu};
        if (mode == GL_REFLECTION_MAP)
            return r[c];
        double m = 2.0 * sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1) * (r[2] + 1));
        return r[c] / m + 0.5;
    }
    }
}

/* ---- Helpers ---------------------------------------------------------------------------------- */

static void set_gen(int unit, int c, GLenum mode, const float plane[4])
{
    sgl_texgen *g = &ctx->tex.unit[unit].gen[c];
    g->mode = mode;
    if (plane) {
        memcpy(g->object_plane, plane, sizeof g->object_plane);
        memcpy(g->eye_plane, plane, sizeof g->eye_plane);
    }
    ctx->dirty |= SGL_DIRTY_TEXTURE;
}

static void enable_gen(int unit, unsigned bits)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    for (int c = 0; c < 4; c++) {
        if (bits & (1u << c))
            glEnable(GL_TEXTURE_GEN_S + c);
        else
            glDisable(GL_TEXTURE_GEN_S + c);
    }
    glActiveTexture(GL_TEXTURE0);
}

/* A non-trivial modelview: rotation about (1, 2, 3) by 40 degrees, scale (1.5, 0.5, 2),
 * translation (0.3, -0.2, -6) (so eye z < 0 and the normal matrix is not orthonormal). */
static void load_modelview(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.3f, -0.2f, -6.0f);
    glRotatef(40.0f, 1.0f, 2.0f, 3.0f);
    glScalef(1.5f, 0.5f, 2.0f);
}

static const float objs[][4] = {
    {0.0f, 0.0f, 0.0f, 1.0f},   {1.0f, 0.5f, -0.25f, 1.0f}, {-2.0f, 1.0f, 0.5f, 1.0f},
    {0.3f, -0.7f, 1.2f, 1.0f},  {0.5f, 0.5f, 0.5f, 2.0f},   {-1.0f, -1.0f, 2.0f, 0.5f},
};
static const float normals[][3] = {
    {0.0f, 0.0f, 1.0f}, {0.6f, 0.0f, 0.8f}, {-0.48f, 0.6f, 0.64f},
    {0.0f, -1.0f, 0.0f}, {2.0f, 1.0f, -0.5f}, {0.1f, 0.2f, 0.3f},
};
#define NV ((int)(sizeof objs / sizeof objs[0]))

/* Run the NV vertices through the vertex stage with per-vertex normals, current texture
 * coordinates (0.25, 0.5, 0.75, 1) on every unit. */
static void run(sgl_vertex out[NV])
{
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) {
        ctx->current.texcoord[u][0] = 0.25f;
        ctx->current.texcoord[u][1] = 0.5f;
        ctx->current.texcoord[u][2] = 0.75f;
        ctx->current.texcoord[u][3] = 1.0f;
    }
    sgl_vertex_input in = {0};
    in.obj = objs;
    in.normal = normals;
    sgl_vtx_process(ctx, &in, NV, out);
}

/* Check every vertex's coordinates of unit against the reference: generated where bits says,
 * the current value (times the texture matrix tm when given) elsewhere. */
static void check_unit(const sgl_vertex out[NV], int unit, unsigned bits, bool normalize,
                       const char *what)
{
    const float *mv = ctx->modelview.m[ctx->modelview.depth];
    const float *tm = ctx->texture[unit].m[ctx->texture[unit].depth];
    for (int i = 0; i < NV; i++) {
        double o[4] = {objs[i][0], objs[i][1], objs[i][2], objs[i][3]};
        double e[4], n[3], nin[3] = {normals[i][0], normals[i][1], normals[i][2]};
        mat_vec(mv, o, e);
        ref_normal(mv, nin, normalize, n);
        double t[4] = {0.25, 0.5, 0.75, 1.0};
        for (int c = 0; c < 4; c++) {
            if (!(bits & (1u << c)))
                continue;
            const sgl_texgen *g = &ctx->tex.unit[unit].gen[c];
            const float *pl = g->mode == GL_OBJECT_LINEAR ? g->object_plane : g->eye_plane;
            double plane[4] = {pl[0], pl[1], pl[2], pl[3]};
            t[c] = ref_texgen(g->mode, c, plane, o, e, n);
        }
        double tt[4];
        mat_vec(tm, t, tt);
        for (int c = 0; c < 4; c++)
            CHECKF(fabs(out[i].tex[unit][c] - tt[c]) <= TOL * (1.0 + fabs(tt[c])),
                   "%s: vertex %d unit %d coord %d: %.8g, expected %.8g", what, i, unit, c,
                   out[i].tex[unit][c], tt[c]);
    }
}

static void reset(void)
{
    for (int u = 0; u < SGL_MAX_TEXTURE_UNITS; u++) {
        enable_gen(u, 0);
        glActiveTexture(GL_TEXTURE0 + u);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
    }
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_NORMALIZE);
    load_modelview();
}

/* ---- Cases ------------------------------------------------------------------------------------ */

static void test_linear(void)
{
    static const float ps[4] = {1.0f, 2.0f, -0.5f, 0.25f}, pt[4] = {-0.3f, 0.0f, 1.0f, 2.0f};
    static const float pr[4] = {0.0f, 0.0f, 3.0f, -1.0f}, pq[4] = {0.5f, 0.5f, 0.0f, 1.0f};
    sgl_vertex out[NV];
    reset();
    set_gen(0, 0, GL_OBJECT_LINEAR, ps);
    set_gen(0, 1, GL_OBJECT_LINEAR, pt);
    set_gen(0, 2, GL_OBJECT_LINEAR, pr);
    set_gen(0, 3, GL_OBJECT_LINEAR, pq);
    enable_gen(0, 0xf);
    run(out);
    check_unit(out, 0, 0xf, false, "object linear STRQ");
    /* By hand: vertex 1 = (1, 0.5, -0.25, 1): s = 1 + 1 + 0.125 + 0.25 = 2.375. */
    CHECK_NEAR(out[1].tex[0][0], 2.375, TOL);
    /* Object linear does not depend on the modelview. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    sgl_vertex out2[NV];
    run(out2);
    CHECK_NEAR(out2[1].tex[0][0], 2.375, TOL);

    reset();
    set_gen(0, 0, GL_EYE_LINEAR, ps);
    set_gen(0, 1, GL_EYE_LINEAR, pt);
    set_gen(0, 3, GL_EYE_LINEAR, pq);
    enable_gen(0, 0xb); /* S, T and Q; R keeps its current value */
    run(out);
    check_unit(out, 0, 0xb, false, "eye linear STQ");
    /* By hand: identity modelview, plane (0, 0, -1, 0) gives s = -z_eye. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    static const float pz[4] = {0.0f, 0.0f, -1.0f, 0.0f};
    set_gen(0, 0, GL_EYE_LINEAR, pz);
    run(out);
    CHECK_NEAR(out[0].tex[0][0], 4.0, TOL);
    CHECK_NEAR(out[1].tex[0][0], 4.25, TOL);
    CHECK_NEAR(out[0].tex[0][2], 0.75, TOL); /* not generated */
}

static void test_maps(void)
{
    sgl_vertex out[NV];
    reset();
    set_gen(0, 0, GL_SPHERE_MAP, NULL);
    set_gen(0, 1, GL_SPHERE_MAP, NULL);
    enable_gen(0, 0x3);
    run(out);
    check_unit(out, 0, 0x3, false, "sphere map");
    glEnable(GL_NORMALIZE);
    run(out);
    check_unit(out, 0, 0x3, true, "sphere map, GL_NORMALIZE");

    reset();
    for (int c = 0; c < 3; c++)
        set_gen(1, c, GL_REFLECTION_MAP, NULL);
    enable_gen(1, 0x7);
    glEnable(GL_NORMALIZE);
    run(out);
    check_unit(out, 1, 0x7, true, "reflection map");
    check_unit(out, 0, 0x0, true, "unit 0 untouched");

    reset();
    for (int c = 0; c < 3; c++)
        set_gen(2, c, GL_NORMAL_MAP, NULL);
    enable_gen(2, 0x7);
    glEnable(GL_NORMALIZE);
    run(out);
    check_unit(out, 2, 0x7, true, "normal map");
    glDisable(GL_NORMALIZE);
    run(out);
    check_unit(out, 2, 0x7, false, "normal map, not normalized");

    /* By hand, identity modelview, vertex straight ahead at (0, 0, -5), normal n:
     *   n = (0, 0, 1): u = (0, 0, -1), r = (0, 0, 1), m = 4: s = t = 0.5;
     *   n = (0.6, 0, 0.8): n.u = -0.8, r = u + 1.6 n = (0.96, 0, 0.28), m = 2 sqrt(0.96^2 +
     *   1.28^2) = 3.2: s = 0.96 / 3.2 + 0.5 = 0.8, t = 0.5;
     *   n = (1, 0, 0): r = u = (0, 0, -1), m = 0: s = t = 0.5 by transform.c's choice. */
    reset();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    set_gen(0, 0, GL_SPHERE_MAP, NULL);
    set_gen(0, 1, GL_SPHERE_MAP, NULL);
    set_gen(0, 2, GL_REFLECTION_MAP, NULL);
    enable_gen(0, 0x7);
    static const float o[3][4] = {{0, 0, -5, 1}, {0, 0, -5, 1}, {0, 0, -5, 1}};
    static const float n[3][3] = {{0, 0, 1}, {0.6f, 0, 0.8f}, {1, 0, 0}};
    sgl_vertex_input in = {0};
    in.obj = o;
    in.normal = n;
    sgl_vtx_process(ctx, &in, 3, out);
    CHECK_NEAR(out[0].tex[0][0], 0.5, TOL);
    CHECK_NEAR(out[0].tex[0][1], 0.5, TOL);
    CHECK_NEAR(out[0].tex[0][2], 1.0, TOL); /* r_z */
    CHECK_NEAR(out[1].tex[0][0], 0.8, TOL);
    CHECK_NEAR(out[1].tex[0][1], 0.5, TOL);
    CHECK_NEAR(out[1].tex[0][2], 0.28, TOL);
    CHECK_NEAR(out[2].tex[0][0], 0.5, TOL);
    CHECK_NEAR(out[2].tex[0][1], 0.5, TOL);
    CHECK_NEAR(out[2].tex[0][2], -1.0, TOL);
}

/* Texgen comes before the texture matrix; several units at once with different modes. */
static void test_matrix_and_units(void)
{
    static const float ps[4] = {1.0f, 0.0f, 0.0f, 0.5f}, pt[4] = {0.0f, 1.0f, 0.0f, 0.0f};
    sgl_vertex out[NV];
    reset();
    set_gen(0, 0, GL_OBJECT_LINEAR, ps);
    set_gen(0, 1, GL_EYE_LINEAR, pt);
    enable_gen(0, 0x3);
    for (int c = 0; c < 3; c++)
        set_gen(3, c, GL_NORMAL_MAP, NULL);
    enable_gen(3, 0x5); /* S and R from the normal, T current */
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.25f, 0.0f);
    glScalef(2.0f, -1.0f, 1.0f);
    glActiveTexture(GL_TEXTURE3);
    glMatrixMode(GL_TEXTURE);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glActiveTexture(GL_TEXTURE0);
    run(out);
    check_unit(out, 0, 0x3, false, "unit 0 with texture matrix");
    check_unit(out, 3, 0x5, false, "unit 3 with texture matrix");
    check_unit(out, 1, 0x0, false, "unit 1 untouched");
    /* By hand: vertex 0 = object origin: s = 0.5 -> 2 * 0.5 + 0.5 = 1.5. */
    CHECK_NEAR(out[0].tex[0][0], 1.5, TOL);

    /* Disabling generation brings back the current coordinates (the enables are validated). */
    enable_gen(0, 0);
    enable_gen(3, 0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    run(out);
    CHECK_NEAR(out[2].tex[0][0], 0.25, TOL);
    CHECK_NEAR(out[2].tex[0][1], 0.5, TOL);
}

/* sgl_texgen_point (glRasterPos) gives what the vertex stage gives, before the texture matrix. */
static void test_point(void)
{
    static const float ps[4] = {0.5f, -1.0f, 2.0f, 0.1f};
    sgl_vertex out[NV];
    reset();
    set_gen(1, 0, GL_EYE_LINEAR, ps);
    set_gen(1, 1, GL_SPHERE_MAP, NULL);
    set_gen(1, 2, GL_REFLECTION_MAP, NULL);
    set_gen(1, 3, GL_OBJECT_LINEAR, ps);
    enable_gen(1, 0xf);
    run(out);
    for (int i = 0; i < NV; i++) {
        float tex[4] = {0.25f, 0.5f, 0.75f, 1.0f};
        sgl_texgen_point(ctx, 1, objs[i], out[i].eye, out[i].normal, tex);
        for (int c = 0; c < 4; c++)
            CHECK_NEAR(tex[c], out[i].tex[1][c], 1e-6);
    }
    enable_gen(1, 0x2);
    float tex[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    sgl_texgen_point(ctx, 1, objs[1], out[1].eye, out[1].normal, tex);
    CHECK(tex[0] == 0.25f && tex[2] == 0.75f && tex[3] == 1.0f);
    CHECK_NEAR(tex[1], out[1].tex[1][1], 1e-6);
    enable_gen(1, 0);
}

/* Secondary colour of unlit vertices (GL_COLOR_SUM) and the fog coordinate source, through the
 * immediate-mode batch and through arrays. */
static void test_secondary_fog(void)
{
    reset();
    glDisable(GL_LIGHTING);
    glSecondaryColor3f(0.25f, 0.5f, 2.0f); /* clamped to 1 */
    glFogCoordf(7.5f);
    static const float o[2][4] = {{0, 0, -3, 1}, {1, 1, -2, 1}};
    static const float sec[2][4] = {{0.1f, 0.2f, 0.3f, 1.0f}, {-1.0f, 0.5f, 0.75f, 1.0f}};
    static const float fog[2] = {3.0f, -2.0f};
    sgl_vertex out[2];
    sgl_vertex_input in = {0};
    in.obj = o;

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_COLOR_SUM);
    sgl_vtx_process(ctx, &in, 2, out);
    CHECK(out[0].spec[0][0] == 0.0f && out[0].spec[0][1] == 0.0f && out[0].spec[0][2] == 0.0f);
    /* GL_FRAGMENT_DEPTH: |z_eye| */
    CHECK_NEAR(out[0].fog, 3.0, TOL);
    CHECK_NEAR(out[1].fog, 2.0, TOL);

    glEnable(GL_COLOR_SUM);
    ctx->fog.coord_src = GL_FOG_COORDINATE; /* as glFogi(GL_FOG_COORDINATE_SOURCE) stores it */
    sgl_vtx_process(ctx, &in, 2, out);
    CHECK_NEAR(out[0].spec[0][0], 0.25, TOL);
    CHECK_NEAR(out[0].spec[1][1], 0.5, TOL);
    CHECK_NEAR(out[0].spec[0][2], 1.0, TOL);
    CHECK_NEAR(out[0].fog, 7.5, TOL);

    in.secondary = sec;
    in.fog = fog;
    sgl_vtx_process(ctx, &in, 2, out);
    CHECK_NEAR(out[0].spec[0][2], 0.3, TOL);
    CHECK_NEAR(out[1].spec[0][0], 0.0, TOL); /* clamped */
    CHECK_NEAR(out[1].spec[1][2], 0.75, TOL);
    CHECK_NEAR(out[1].fog, -2.0, TOL); /* fog coordinates are used as given */

    /* The immediate-mode batch captures both per vertex. */
    static sgl_vertex seen[4];
    glBegin(GL_POINTS);
    glSecondaryColor3f(0.125f, 0.0f, 0.0f);
    glFogCoordf(1.0f);
    glVertex3f(0, 0, -1);
    glSecondaryColor3ub(0, 255, 0);
    glFogCoordd(2.0);
    glVertex3f(0, 0, -1);
    sgl_vtx_flush_pending(ctx);
    memcpy(seen, ctx->batch.out, 2 * sizeof seen[0]);
    glEnd();
    CHECK_NEAR(seen[0].spec[0][0], 0.125, TOL);
    CHECK_NEAR(seen[0].fog, 1.0, TOL);
    CHECK_NEAR(seen[1].spec[0][1], 1.0, TOL);
    CHECK_NEAR(seen[1].spec[0][0], 0.0, TOL);
    CHECK_NEAR(seen[1].fog, 2.0, TOL);

    /* Back to the defaults. */
    ctx->fog.coord_src = GL_FRAGMENT_DEPTH;
    ctx->dirty |= SGL_DIRTY_RASTER;
    glDisable(GL_COLOR_SUM);
    glSecondaryColor3f(0, 0, 0);
    glFogCoordf(0);
}

int main(void)
{
    OSMesaContext osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!osmesa || !OSMesaMakeCurrent(osmesa, framebuffer, GL_UNSIGNED_BYTE, 16, 16)) {
        printf("cannot create a context\n");
        return 1;
    }
    ctx = sgl_current();
    test_linear();
    test_maps();
    test_matrix_and_units();
    test_point();
    test_secondary_fog();
    CHECK(glGetError() == GL_NO_ERROR);
    OSMesaDestroyContext(osmesa);
    return UNIT_DONE();
}
