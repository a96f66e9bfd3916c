/* model_render.c - softgl-render MODEL: one image, a --frames turntable, and the --passes term
 * images, rendered offscreen through the OSMesa API (softgl's or Mesa's) with model.c. */
/* clock_gettime and isatty (POSIX), hidden by -std=c11 otherwise */
#define _POSIX_C_SOURCE 200809L

#include "model_render.h"

#include "image.h"
#include "model.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define DEFAULT_WIDTH 800
#define DEFAULT_HEIGHT 600

/* FILE.png -> FILE<suffix>.png: the suffix (_007, _diffuse) goes before the extension. */
static void insert_suffix(const char *out, const char *suffix, char *buf, size_t size)
{
    const char *dot = strrchr(out, '.'), *slash = strrchr(out, '/');
    if (!dot || (slash && dot < slash))
        snprintf(buf, size, "%s%s", out, suffix);
    else
        snprintf(buf, size, "%.*s%s%s", (int)(dot - out), out, suffix, dot);
}

/* MODEL's base name with .png, in the current directory. */
static void default_output(const char *model, char *buf, size_t size)
{
    const char *base = strrchr(model, '/');
    base = base ? base + 1 : model;
    const char *dot = strrchr(base, '.');
    int n = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
    snprintf(buf, size, "%.*s.png", n, base);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* The --passes images: each term alone, on black, and the key light's shadow mask. */
static const struct {
    const char *suffix;
    unsigned terms;
} term_passes[] = {{"_ambient", MODEL_TERM_AMBIENT},
                   {"_diffuse", MODEL_TERM_DIFFUSE},
                   {"_specular", MODEL_TERM_SPECULAR},
                   {"_shadow", MODEL_TERM_SHADOW}};

int sgl_render_model(const char *prog, const struct render_opts *o)
{
    int w = o->width > 0 ? o->width : DEFAULT_WIDTH, h = o->height > 0 ? o->height : DEFAULT_HEIGHT;
    char out[4096];
    if (o->output)
        snprintf(out, sizeof out, "%s", o->output);
    else
        default_output(o->model, out, sizeof out);

    model_limit_memory();
    double t0 = now();
    struct model *m = model_load(prog, o->model);
    if (!m)
        return 1;
    double t_load = now() - t0;
    /* RGBA with 24 depth bits: the shadow map is rendered into this depth buffer. */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = malloc((size_t)w * (size_t)h * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "%s: cannot create an OSMesa context of %dx%d\n", prog, w, h);
        if (ctx)
            OSMesaDestroyContext(ctx);
        free(buf);
        model_free(m);
        return 1;
    }
    int rc = model_load_textures(m);
    int first = 0, last = 0;
    if (o->frames > 0) {
        first = o->frame_first >= 0 ? o->frame_first : 0;
        last = o->frame_last >= 0 && o->frame_last < o->frames ? o->frame_last : o->frames - 1;
    }
    int progress = o->frames > 0 && isatty(2);
    float az0 = o->view_set ? o->azimuth : MODEL_DEFAULT_AZIMUTH;
    int npasses = o->passes ? (int)(sizeof term_passes / sizeof *term_passes) : 0;
    for (int f = first; rc == 0 && f <= last; f++) {
        /* The turntable's angle depends only on the frame number, so frames rendered on
         * different machines (--frame-range) are the same images. */
        float az = o->frames > 0 ? az0 + 360.0f * (float)f / (float)o->frames : az0;
        char name[4200], frame_suffix[16] = "";
        if (o->frames > 0)
            snprintf(frame_suffix, sizeof frame_suffix, "_%03d", f);
        insert_suffix(out, frame_suffix, name, sizeof name);
        struct model_view v;
        model_view_from_opts(&v, o, az);
        double t = now();
        model_draw(m, &v, w, h);
        double t_draw = now() - t;
        rc = render_write_image(name, buf, w, h);
        if (rc == 0 && o->verbose)
            fprintf(stderr, "%s: %s: %lu triangles, load %.3f s, render %.3f s\n", prog, name,
                    model_triangles(m), t_load, t_draw);
        for (int p = 0; rc == 0 && p < npasses; p++) {
            char suffix[64], pass_name[4300];
            snprintf(suffix, sizeof suffix, "%s%s", frame_suffix, term_passes[p].suffix);
            insert_suffix(out, suffix, pass_name, sizeof pass_name);
            v.terms = term_passes[p].terms;
            model_draw(m, &v, w, h);
            rc = render_write_image(pass_name, buf, w, h);
        }
        if (progress) {
            int done = f - first + 1, total = last - first + 1, bar = 40 * done / total;
            fprintf(stderr, "\r[%.*s%*s] %d/%d", bar, "========================================",
                    40 - bar, "", done, total);
            if (done == total || rc)
                fputc('\n', stderr);
        }
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    model_free(m);
    return rc;
}
