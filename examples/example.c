/* example.c - the main() of the example programs: arguments, OSMesa context, PNG output
 * (softgl-render's writer, tools/render/image.c). */
#include "example.h"

#include "image.h" /* tools/render: PNG output, never through a planted link or over a device */

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

/* A sphere of radius r as latitude quad strips with per-vertex normals. */
void ex_sphere(float r, int slices, int stacks, GLenum strip)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = PI * i / stacks - PI / 2, t1 = PI * (i + 1) / stacks - PI / 2;
        glBegin(strip);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * PI * j / slices;
            for (int k = 1; k >= 0; k--) {
                double t = k ? t1 : t0;
                float x = (float)(cos(t) * cos(p)), y = (float)sin(t), z = (float)(cos(t) * sin(p));
                glNormal3f(x, y, z);
                glVertex3f(r * x, r * y, r * z);
            }
        }
        glEnd();
    }
}

/* A torus around the z axis: tube radius r, ring radius R. */
void ex_torus(float r, float R, int sides, int rings, GLenum strip)
{
    for (int i = 0; i < rings; i++) {
        glBegin(strip);
        for (int j = 0; j <= sides; j++) {
            for (int k = 0; k <= 1; k++) {
                double u = 2 * PI * (i + k) / rings, v = 2 * PI * j / sides;
                float nx = (float)(cos(v) * cos(u)), ny = (float)(cos(v) * sin(u)), nz = (float)sin(v);
                glNormal3f(nx, ny, nz);
                glVertex3f((float)((R + r * cos(v)) * cos(u)), (float)((R + r * cos(v)) * sin(u)),
                           r * nz);
            }
        }
        glEnd();
    }
}

void ex_material(float r, float g, float b, float spec, float shininess)
{
    GLfloat diffuse[4] = {r, g, b, 1}, ambient[4] = {r * 0.3f, g * 0.3f, b * 0.3f, 1};
    GLfloat specular[4] = {spec, spec, spec, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

void ex_perspective(double fovy, double aspect, double znear, double zfar)
{
    double t = znear * tan(fovy * PI / 360.0), r = t * aspect;
    glFrustum(-r, r, -t, t, znear, zfar);
}

/* "WIDTHxHEIGHT", each side 1..8192 (w at least min_w) pixels. strtol, not sscanf's %d, so an
 * overflowing side (4294967297) saturates and is refused instead of wrapping to 1. */
static int parse_size(const char *s, int min_w, int *w, int *h)
{
    char *end;
    if (*s < '0' || *s > '9')
        return -1;
    long lw = strtol(s, &end, 10);
    if (*end != 'x' || end[1] < '0' || end[1] > '9')
        return -1;
    long lh = strtol(end + 1, &end, 10);
    if (*end || lw < min_w || lh < 1 || lw > 8192 || lh > 8192)
        return -1;
    *w = (int)lw, *h = (int)lh;
    return 0;
}

int example_run(const example *ex, int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : ex->default_output;
    int w = ex->width, h = ex->height;
    if (argc > 3 || (argc > 2 && parse_size(argv[2], ex->min_width, &w, &h) < 0)) {
        fprintf(stderr, "usage: %s [OUTPUT.png] [WIDTHxHEIGHT]\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, ex->stencil_bits, 0, NULL);
    unsigned char *buf = malloc((size_t)w * (size_t)h * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cannot create an OSMesa context of %dx%d\n", w, h);
        if (ctx)
            OSMesaDestroyContext(ctx);
        free(buf);
        return 1;
    }
    int rc = ex->draw(w, h);
    if (rc == 0) {
        glFinish();
        rc = render_write_image(out, buf, w, h);
    }
    if (rc == 0)
        fprintf(render_note_stream(out), "wrote %s (%dx%d): %s, rendered by %s\n", out, w, h,
                ex->what, (const char *)glGetString(GL_RENDERER));
    OSMesaDestroyContext(ctx);
    free(buf);
    return rc;
}
