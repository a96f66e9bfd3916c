/* quadric_dump.c - prints the geometry a GLU draws for a table of quadrics, through GL feedback.
 *
 * Built against Mesa's OSMesa twice: once with Mesa's libGLU, once with softgl-glu's sources
 * (compiled for Mesa's GL), so both GLUs are observed through the same GL. Every quadric is drawn
 * in GL_FEEDBACK mode with GL_4D_COLOR_TEXTURE twice: once as it is (the texture coordinates
 * GLU sends) and once with GL_NORMAL_MAP texture generation (so the "texture coordinates" are the
 * eye-space normals GLU sends; the modelview is the identity). glu_geometry.cmake compares the two
 * listings number by number. Output: one line per feedback token with its values. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#ifndef GL_NORMAL_MAP
#define GL_NORMAL_MAP 0x8511
#endif

#define FB_SIZE (1 << 20)
static GLfloat fb[FB_SIZE];

enum { SPHERE, CYLINDER, DISK, PARTIAL };

static const struct config {
    const char *name;
    int shape;
    double a, b, c;  /* sphere: radius; cylinder: base, top, height; disk: inner, outer */
    int slices, stacks; /* stacks or loops */
    double start, sweep;
} configs[] = {
    {"sphere", SPHERE, 1.0, 0, 0, 8, 5, 0, 0},
    {"sphere_small", SPHERE, 0.7, 0, 0, 3, 2, 0, 0},
    {"sphere_one_stack", SPHERE, 0.7, 0, 0, 4, 1, 0, 0},
    {"cylinder", CYLINDER, 1.0, 0.5, 1.5, 7, 3, 0, 0},
    {"cone", CYLINDER, 0.8, 0.0, 1.0, 5, 2, 0, 0},
    {"cylinder_flat", CYLINDER, 0.6, 0.6, 1.0, 6, 1, 0, 0},
    {"disk", DISK, 0.0, 1.0, 0, 6, 3, 0, 0},
    {"annulus", DISK, 0.3, 1.0, 0, 5, 2, 0, 0},
    {"partial", PARTIAL, 0.2, 0.9, 0, 6, 2, 30.0, 135.0},
    {"partial_neg", PARTIAL, 0.0, 0.9, 0, 5, 2, 200.0, -90.0},
    {"partial_full", PARTIAL, 0.4, 1.0, 0, 4, 1, 10.0, 400.0},
};

static const GLenum styles[] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
static const GLenum normals[] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE};
static const GLenum orients[] = {GLU_OUTSIDE, GLU_INSIDE};

static void draw(GLUquadric *q, const struct config *c)
{
    switch (c->shape) {
    case SPHERE: gluSphere(q, c->a, c->slices, c->stacks); break;
    case CYLINDER: gluCylinder(q, c->a, c->b, c->c, c->slices, c->stacks); break;
    case DISK: gluDisk(q, c->a, c->b, c->slices, c->stacks); break;
    default: gluPartialDisk(q, c->a, c->b, c->slices, c->stacks, c->start, c->sweep); break;
    }
}

static void print_vertex(const GLfloat *v)
{
    /* x, y, z, w, r, g, b, a, s, t, r, q: window x, y in a 1000 x 1000 viewport over [-2, 2]. */
    printf(" (%.4f %.4f %.4f | %.5f %.5f %.5f %.5f)", v[0], v[1], v[2], v[8], v[9], v[10], v[11]);
}

static void dump(int n)
{
    int i = 0;
    while (i < n) {
        int tok = (int)fb[i++];
        switch (tok) {
        case GL_POINT_TOKEN: printf("P"); print_vertex(&fb[i]); i += 12; break;
        case GL_LINE_TOKEN: printf("L"); print_vertex(&fb[i]); print_vertex(&fb[i + 12]); i += 24; break;
        case GL_LINE_RESET_TOKEN: printf("LR"); print_vertex(&fb[i]); print_vertex(&fb[i + 12]); i += 24; break;
        case GL_POLYGON_TOKEN: {
            int k = (int)fb[i++];
            printf("T%d", k);
            for (int j = 0; j < k; j++, i += 12)
                print_vertex(&fb[i]);
            break;
        }
        default: printf("token %d\n", tok); return;
        }
        printf("\n");
    }
}

int main(void)
{
    static GLubyte buf[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64))
        return 1;
    glViewport(0, 0, 1000, 1000);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-2, 2, -2, 2, -3, 3);
    glMatrixMode(GL_MODELVIEW);
    glFeedbackBuffer(FB_SIZE, GL_4D_COLOR_TEXTURE, fb);
    /* Mesa generates texture coordinates only for a unit with a complete texture. */
    static const GLubyte white[4] = {255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    GLUquadric *q = gluNewQuadric();
    for (size_t c = 0; c < sizeof configs / sizeof configs[0]; c++)
        for (int s = 0; s < 4; s++)
            for (int nm = 0; nm < 3; nm++)
                for (int o = 0; o < 2; o++)
                    for (int pass = 0; pass < 3; pass++) {
                        /* pass 0: texture off; 1: GLU_TRUE texture coordinates; 2: normals */
                        gluQuadricDrawStyle(q, styles[s]);
                        gluQuadricNormals(q, normals[nm]);
                        gluQuadricOrientation(q, orients[o]);
                        gluQuadricTexture(q, pass == 1);
                        glTexCoord4f(9, 9, 9, 9);
                        glNormal3f(0.25f, 0.5f, 0.75f); /* shows through with GLU_NONE */
                        if (pass == 2) {
                            GLint m = GL_NORMAL_MAP;
                            glTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &m);
                            glTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &m);
                            glTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &m);
                            glEnable(GL_TEXTURE_GEN_S);
                            glEnable(GL_TEXTURE_GEN_T);
                            glEnable(GL_TEXTURE_GEN_R);
                            glEnable(GL_TEXTURE_2D);
                        }
                        glRenderMode(GL_FEEDBACK);
                        draw(q, &configs[c]);
                        int n = glRenderMode(GL_RENDER);
                        glDisable(GL_TEXTURE_GEN_S);
                        glDisable(GL_TEXTURE_GEN_T);
                        glDisable(GL_TEXTURE_GEN_R);
                        glDisable(GL_TEXTURE_2D);
                        /* Mesa's GLU sends normals from tables it never filled for flat
                         * points and flat silhouettes of spheres and cylinders (stale stack
                         * memory: the values change from run to run): not comparable. */
                        int undefined = pass == 2 && normals[nm] == GLU_FLAT &&
                                        configs[c].shape <= CYLINDER &&
                                        (styles[s] == GLU_POINT || styles[s] == GLU_SILHOUETTE);
                        printf("== %s style %d normals %d orient %d pass %d%s: %d\n",
                               configs[c].name, styles[s], normals[nm], orients[o], pass,
                               undefined ? " undefined" : "", n);
                        dump(n);
                    }
    gluDeleteQuadric(q);
    printf("error %d\n", (int)glGetError());
    OSMesaDestroyContext(ctx);
    return 0;
}
