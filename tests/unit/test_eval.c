/* test_eval.c - the evaluator arithmetic of eval.c against the Bernstein form computed the slow
 * way in double: curves of every order 1 ... 30 at the ends, the middle and outside the domain,
 * surfaces and their partial derivatives (against central differences), reversed domains, the
 * initial maps, and allocation failure leaving a map unchanged. */
#include "alloc.h"
#include "context.h"
#include "eval.h"
#include "unit.h"

#include <string.h>

/* C(n, i) t^i (1 - t)^(n - i), in double. */
static double bernstein(int n, int i, double t)
{
    double c = 1;
    for (int k = 1; k <= i; k++)
        c = c * (n - i + k) / k;
    return c * pow(t, i) * pow(1 - t, n - i);
}

/* Control point i of a test curve: bounded, irregular values in [-2, 2]. */
static float cp_value(int i, int c) { return (float)(2.0 * sin(1.7 * i + 0.9 * c + 0.3)); }

static void curves(void)
{
    static const float ts[] = {0.0f, 1.0f, 0.5f, 0.125f, 0.9f, -0.25f, 1.5f};
    for (int order = 1; order <= SGL_MAX_EVAL_ORDER; order++) {
        float pts[SGL_MAX_EVAL_ORDER * 4];
        for (int i = 0; i < order; i++)
            for (int c = 0; c < 4; c++)
                pts[i * 4 + c] = cp_value(i, c);
        /* Domain [2, 6]: t = (u - 2) / 4. */
        sgl_eval_map m = {.u1 = 2, .u2 = 6, .v1 = 0, .v2 = 1, .uorder = order, .vorder = 1,
                          .points = pts};
        for (size_t k = 0; k < sizeof ts / sizeof ts[0]; k++) {
            float out[4];
            sgl_eval_curve(&m, SGL_EVAL_VERTEX4, 2 + 4 * ts[k], out);
            for (int c = 0; c < 4; c++) {
                double want = 0, mag = 0;
                for (int i = 0; i < order; i++) {
                    want += bernstein(order - 1, i, ts[k]) * pts[i * 4 + c];
                    mag += fabs(bernstein(order - 1, i, ts[k]) * pts[i * 4 + c]);
                }
                /* Inside [0, 1] each de Casteljau step is a convex combination: the error stays
                 * within a few float ulps of the points' size (2) per step. Outside, the sum of
                 * the terms' magnitudes bounds the cancellation. */
                const double eps = (ts[k] >= 0 && ts[k] <= 1 ? 2.0 : mag) * order * 4e-7;
                CHECKF(fabs(out[c] - want) <= eps, "order %d t %g c %d: %.9g want %.9g", order,
                       (double)ts[k], c, (double)out[c], want);
            }
        }
        /* The ends are the end control points exactly. */
        float a[4], b[4];
        sgl_eval_curve(&m, SGL_EVAL_VERTEX4, 2, a);
        sgl_eval_curve(&m, SGL_EVAL_VERTEX4, 6, b);
        CHECK(memcmp(a, &pts[0], sizeof a) == 0);
        CHECK(memcmp(b, &pts[(order - 1) * 4], sizeof b) == 0);
    }
    /* A reversed domain [1, 0] runs the curve backwards. */
    float pts[3] = {0, 10, 40};
    sgl_eval_map m = {.u1 = 1, .u2 = 0, .uorder = 3, .vorder = 1, .points = pts};
    float out;
    sgl_eval_curve(&m, SGL_EVAL_INDEX, 1, &out);
    CHECK(out == 0);
    sgl_eval_curve(&m, SGL_EVAL_INDEX, 0.25f, &out); /* t = 0.75 */
    CHECK_NEAR(out, 2 * 0.75 * 0.25 * 10 + 0.75 * 0.75 * 40, 1e-5);
}

static void surfaces(void)
{
    enum { U = 4, V = 3, K = 3 };
    float pts[U * V * K];
    for (int i = 0; i < U; i++)
        for (int j = 0; j < V; j++)
            for (int c = 0; c < K; c++)
                pts[(i * V + j) * K + c] = cp_value(i * 7 + j, c);
    sgl_eval_map m = {.u1 = -1, .u2 = 1, .v1 = 0, .v2 = 3, .uorder = U, .vorder = V,
                      .points = pts};
    static const float uv[][2] = {{-1, 0}, {1, 3}, {0, 1.5f}, {0.3f, 0.2f}, {-0.8f, 2.9f}};
    for (size_t k = 0; k < sizeof uv / sizeof uv[0]; k++) {
        const double tu = (uv[k][0] + 1) / 2.0, tv = uv[k][1] / 3.0;
        float out[K], du[K], dv[K];
        sgl_eval_surface(&m, SGL_EVAL_VERTEX3, uv[k][0], uv[k][1], out, du, dv);
        for (int c = 0; c < K; c++) {
            double want = 0, wdu = 0, wdv = 0;
            const double h = 1e-6;
            for (int i = 0; i < U; i++)
                for (int j = 0; j < V; j++) {
                    const double p = pts[(i * V + j) * K + c];
                    want += bernstein(U - 1, i, tu) * bernstein(V - 1, j, tv) * p;
                    wdu += (bernstein(U - 1, i, tu + h) - bernstein(U - 1, i, tu - h)) / (2 * h) *
                           bernstein(V - 1, j, tv) * p;
                    wdv += bernstein(U - 1, i, tu) *
                           (bernstein(V - 1, j, tv + h) - bernstein(V - 1, j, tv - h)) / (2 * h) * p;
                }
            CHECK_NEAR(out[c], want, 1e-5);
            /* Derivatives with respect to the normalized parameters (eval.h). */
            CHECK_NEAR(du[c], wdu, 1e-4);
            CHECK_NEAR(dv[c], wdv, 1e-4);
        }
    }
}

static void initial_maps(void)
{
    sgl_eval_state e;
    sgl_eval_init(&e);
    float out[4], du[4], dv[4];
    sgl_eval_curve(&e.map1[SGL_EVAL_COLOR4], SGL_EVAL_COLOR4, 0.3f, out);
    CHECK(out[0] == 1 && out[1] == 1 && out[2] == 1 && out[3] == 1);
    sgl_eval_surface(&e.map2[SGL_EVAL_VERTEX4], SGL_EVAL_VERTEX4, 0.3f, 0.7f, out, du, dv);
    CHECK(out[0] == 0 && out[3] == 1 && du[0] == 0 && dv[3] == 0);
    sgl_eval_surface(&e.map2[SGL_EVAL_NORMAL], SGL_EVAL_NORMAL, 0.3f, 0.7f, out, NULL, NULL);
    CHECK(out[0] == 0 && out[1] == 0 && out[2] == 1);
    int dims;
    CHECK(sgl_eval_map_index(GL_MAP2_TEXTURE_COORD_3, &dims) == SGL_EVAL_TEX3 && dims == 2);
    CHECK(sgl_eval_map_index(GL_MAP1_VERTEX_4, &dims) == SGL_EVAL_VERTEX4 && dims == 1);
    CHECK(sgl_eval_map_index(GL_MAP1_VERTEX_4 + 1, &dims) == -1);
    CHECK(sgl_eval_map_index(GL_MAP2_COLOR_4 - 1, &dims) == -1);

    /* A failed allocation keeps the old map. */
    static const GLfloat p[6] = {1, 2, 3, 4, 5, 6};
    CHECK(sgl_eval_set(&e, 1, SGL_EVAL_VERTEX3, 0, 1, 3, 2, 0, 1, 0, 1, p, NULL));
    sgl_alloc_fail_nth(1);
    CHECK(!sgl_eval_set(&e, 1, SGL_EVAL_VERTEX3, 5, 6, 3, 1, 0, 1, 0, 1, p, NULL));
    CHECK(e.map1[SGL_EVAL_VERTEX3].uorder == 2 && e.map1[SGL_EVAL_VERTEX3].u1 == 0 &&
          e.map1[SGL_EVAL_VERTEX3].points[5] == 6);
    sgl_eval_free(&e);
}

int main(void)
{
    curves();
    surfaces();
    initial_maps();
    return UNIT_DONE();
}
