/* quadric.c - GLU quadrics: spheres, cylinders (and cones), disks and partial disks as GL
 * primitives, in the draw style, normal mode, orientation and texture-coordinate mode of the
 * quadric object.
 *
 * The vertices, normals, texture coordinates, primitive types and their order are those of
 * Mesa's GLU 9.0 (established by observing it through GL feedback, tests/glu/quadric_dump.c), so
 * that images of programs drawing quadrics match. Coordinates follow GLU's conventions: angle 0
 * points along +y and angles grow towards +x (x = r sin a, y = r cos a); a sphere's stacks run
 * from the +z pole (t = 1) to the -z pole (t = 0); a cylinder's from z = 0 (t = 0) to z = height;
 * s runs from 1 at angle 0 down to 0 at 2 pi. Positions and normals are computed in float, as
 * Mesa's GLU does, and sent with glVertex3f / glNormal3f. */
#include "glu_internal.h"

#include <math.h>
#include <stdlib.h>

#define SGLU_PI 3.14159265358979323846
/* Slices and stacks are clamped below this, as in Mesa's GLU (its per-call angle tables). */
#define CACHE_SIZE 240

GLAPI GLUquadric *GLAPIENTRY gluNewQuadric(void)
{
    GLUquadric *q = malloc(sizeof *q);
    if (!q)
        return NULL;
    q->draw_style = GLU_FILL;
    q->normals = GLU_SMOOTH;
    q->orientation = GLU_OUTSIDE;
    q->texture = GL_FALSE;
    q->error_cb = NULL;
    return q;
}

GLAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric *quad) { free(quad); }

void sglu_quadric_error(GLUquadric *q, GLenum err)
{
    if (q->error_cb)
        q->error_cb(err);
}

GLAPI void GLAPIENTRY gluQuadricCallback(GLUquadric *quad, GLenum which, _GLUfuncptr fn)
{
    if (!quad)
        return;
    /* GLU 1.3 defines only GLU_ERROR for quadrics; any other name is reported (through the
     * callback already set, as Mesa's GLU does). */
    if (which == GLU_ERROR)
        quad->error_cb = (sglu_error_cb)fn;
    else
        sglu_quadric_error(quad, GLU_INVALID_ENUM);
}

GLAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric *quad, GLenum draw)
{
    if (!quad)
        return;
    if (draw != GLU_FILL && draw != GLU_LINE && draw != GLU_SILHOUETTE && draw != GLU_POINT) {
        sglu_quadric_error(quad, GLU_INVALID_ENUM);
        return;
    }
    quad->draw_style = draw;
}

GLAPI void GLAPIENTRY gluQuadricNormals(GLUquadric *quad, GLenum normal)
{
    if (!quad)
        return;
    if (normal != GLU_SMOOTH && normal != GLU_FLAT && normal != GLU_NONE) {
        sglu_quadric_error(quad, GLU_INVALID_ENUM);
        return;
    }
    quad->normals = normal;
}

GLAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric *quad, GLenum orientation)
{
    if (!quad)
        return;
    if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) {
        sglu_quadric_error(quad, GLU_INVALID_ENUM);
        return;
    }
    quad->orientation = orientation;
}

GLAPI void GLAPIENTRY gluQuadricTexture(GLUquadric *quad, GLboolean texture)
{
    if (quad)
        quad->texture = texture;
}

/* Texture coordinates only when the quadric asks for them. */
static void tex(const GLUquadric *q, float s, float t)
{
    if (q->texture)
        glTexCoord2f(s, t);
}

/* ---- Cylinder --------------------------------------------------------------------------------
 * A stack of rings from z = 0 (radius base) to z = height (radius top). The smooth normal at
 * angle a is (h sin a, h cos a, base - top) / length, length the slant height; the flat normal
 * of a face is the smooth normal half a slice before the face's end vertex. */
GLAPI void GLAPIENTRY gluCylinder(GLUquadric *q, GLdouble base, GLdouble top, GLdouble height,
                                  GLint slices, GLint stacks)
{
    if (!q)
        return;
    if (slices >= CACHE_SIZE)
        slices = CACHE_SIZE - 1;
    if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) {
        sglu_quadric_error(q, GLU_INVALID_VALUE);
        return;
    }
    float dr = (float)(base - top);
    float length = sqrtf(dr * dr + (float)(height * height));
    if (length == 0.0f) {
        sglu_quadric_error(q, GLU_INVALID_VALUE);
        return;
    }
    float sgn = q->orientation == GLU_INSIDE ? -1.0f : 1.0f;
    /* GLU_INSIDE turns the radial part of the normals inwards but keeps their z (measured:
     * Mesa's GLU does so; an inside cone's normals are not the negated outside ones). */
    float zn = dr / length, xy = sgn * (float)height / length;
    float sn[CACHE_SIZE], cs[CACHE_SIZE];       /* vertex directions */
    float sn2[CACHE_SIZE], cs2[CACHE_SIZE];     /* smooth normals (scaled by xy) */
    float sn3[CACHE_SIZE], cs3[CACHE_SIZE];     /* flat normals */
    for (int i = 0; i < slices; i++) {
        float a = (float)(2.0 * SGLU_PI * i / slices);
        float a3 = (float)(2.0 * SGLU_PI * (i - 0.5) / slices);
        sn[i] = sinf(a);
        cs[i] = cosf(a);
        sn2[i] = xy * sinf(a);
        cs2[i] = xy * cosf(a);
        sn3[i] = xy * sinf(a3);
        cs3[i] = xy * cosf(a3);
    }
    sn[slices] = sn[0];
    cs[slices] = cs[0];
    sn2[slices] = sn2[0];
    cs2[slices] = cs2[0];
    sn3[slices] = sn3[0];
    cs3[slices] = cs3[0];

    /* Normal of ring vertex i: smooth, or the face normal for GLU_FLAT. */
#define RING_NORMAL(i)                                                                            \
    do {                                                                                          \
        if (q->normals == GLU_FLAT)                                                               \
            glNormal3f(sn3[i], cs3[i], zn);                                                       \
        else if (q->normals == GLU_SMOOTH)                                                        \
            glNormal3f(sn2[i], cs2[i], zn);                                                       \
    } while (0)

    float hf = (float)height, bf = (float)base;
    switch (q->draw_style) {
    case GLU_FILL:
        for (int j = 0; j < stacks; j++) {
            float z0 = j * hf / stacks, z1 = (j + 1) * hf / stacks;
            float r0 = bf - dr * ((float)j / stacks), r1 = bf - dr * ((float)(j + 1) / stacks);
            float t0 = (float)j / stacks, t1 = (float)(j + 1) / stacks;
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                float s = 1.0f - (float)i / slices;
                RING_NORMAL(i);
                if (q->orientation == GLU_OUTSIDE) {
                    tex(q, s, t0);
                    glVertex3f(r0 * sn[i], r0 * cs[i], z0);
                    tex(q, s, t1);
                    glVertex3f(r1 * sn[i], r1 * cs[i], z1);
                } else {
                    tex(q, s, t1);
                    glVertex3f(r1 * sn[i], r1 * cs[i], z1);
                    tex(q, s, t0);
                    glVertex3f(r0 * sn[i], r0 * cs[i], z0);
                }
            }
            glEnd();
        }
        break;
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int i = 0; i < slices; i++) {
            if (q->normals != GLU_NONE)
                glNormal3f(sn2[i], cs2[i], zn);
            for (int j = 0; j <= stacks; j++) {
                float z = j * hf / stacks, r = bf - dr * ((float)j / stacks);
                tex(q, 1.0f - (float)i / slices, (float)j / stacks);
                glVertex3f(r * sn[i], r * cs[i], z);
            }
        }
        glEnd();
        break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
        /* GLU_LINE: every ring and every slice line; GLU_SILHOUETTE: only the two end rings and
         * the slice lines. Rings first (inner ones before the ends for GLU_LINE). */
        for (int pass = q->draw_style == GLU_LINE ? 0 : 1; pass < 2; pass++) {
            int j0 = pass == 0 ? 1 : 0, j1 = pass == 0 ? stacks - 1 : stacks;
            int step = pass == 0 ? 1 : stacks;
            for (int j = j0; j <= j1; j += step) {
                float z = j * hf / stacks, r = bf - dr * ((float)j / stacks);
                glBegin(GL_LINE_STRIP);
                for (int i = 0; i <= slices; i++) {
                    RING_NORMAL(i);
                    tex(q, 1.0f - (float)i / slices, (float)j / stacks);
                    glVertex3f(r * sn[i], r * cs[i], z);
                }
                glEnd();
            }
        }
        for (int i = 0; i < slices; i++) {
            if (q->normals != GLU_NONE)
                glNormal3f(sn2[i], cs2[i], 0.0f);
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) {
                float z = j * hf / stacks, r = bf - dr * ((float)j / stacks);
                tex(q, 1.0f - (float)i / slices, (float)j / stacks);
                glVertex3f(r * sn[i], r * cs[i], z);
            }
            glEnd();
        }
        break;
    default:
        break;
    }
#undef RING_NORMAL
}

/* ---- Disks -----------------------------------------------------------------------------------
 * Rings in the z = 0 plane from the outer radius inwards, normal +z (-z inside), texture
 * coordinates mapping the outer circle onto the unit square's inscribed circle. */
GLAPI void GLAPIENTRY gluPartialDisk(GLUquadric *q, GLdouble inner, GLdouble outer, GLint slices,
                                     GLint loops, GLdouble start, GLdouble sweep)
{
    if (!q)
        return;
    if (slices >= CACHE_SIZE)
        slices = CACHE_SIZE - 1;
    if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) {
        sglu_quadric_error(q, GLU_INVALID_VALUE);
        return;
    }
    /* A sweep beyond a full turn either way is a full turn; a negative one runs the other way
     * from its end, so angles always increase. */
    if (sweep < -360.0 || sweep > 360.0)
        sweep = 360.0;
    if (sweep < 0.0) {
        start += sweep;
        sweep = -sweep;
    }
    int full = sweep == 360.0;
    int radial_lines = full ? slices : slices + 1; /* a full disk does not repeat its seam */
    float ro = (float)outer, dr = (float)(outer - inner);
    float sn[CACHE_SIZE], cs[CACHE_SIZE];
    float a0 = (float)(start / 180.0 * SGLU_PI);
    for (int i = 0; i <= slices; i++) {
        float a = a0 + (float)(SGLU_PI * sweep / 180.0) * i / slices;
        sn[i] = sinf(a);
        cs[i] = cosf(a);
    }
    if (full) {
        sn[slices] = sn[0];
        cs[slices] = cs[0];
    }
    if (q->normals != GLU_NONE)
        glNormal3f(0.0f, 0.0f, q->orientation == GLU_OUTSIDE ? 1.0f : -1.0f);

/* Vertex of ring radius r at angle index i, with its texture coordinate. */
#define DISK_VERTEX(r, i)                                                                         \
    do {                                                                                          \
        float tr_ = (r) / ro / 2.0f;                                                              \
        tex(q, tr_ * sn[i] + 0.5f, tr_ * cs[i] + 0.5f);                                           \
        glVertex3f((r) * sn[i], (r) * cs[i], 0.0f);                                               \
    } while (0)

    switch (q->draw_style) {
    case GLU_FILL: {
        int finish = loops;
        if (inner == 0.0) {
            /* The innermost loop is a fan around the centre. */
            finish = loops - 1;
            glBegin(GL_TRIANGLE_FAN);
            tex(q, 0.5f, 0.5f);
            glVertex3f(0.0f, 0.0f, 0.0f);
            float r = ro - dr * ((float)(loops - 1) / loops);
            if (q->orientation == GLU_OUTSIDE)
                for (int i = slices; i >= 0; i--)
                    DISK_VERTEX(r, i);
            else
                for (int i = 0; i <= slices; i++)
                    DISK_VERTEX(r, i);
            glEnd();
        }
        for (int j = 0; j < finish; j++) {
            float r0 = ro - dr * ((float)j / loops), r1 = ro - dr * ((float)(j + 1) / loops);
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (q->orientation == GLU_OUTSIDE) {
                    DISK_VERTEX(r0, i);
                    DISK_VERTEX(r1, i);
                } else {
                    DISK_VERTEX(r1, i);
                    DISK_VERTEX(r0, i);
                }
            }
            glEnd();
        }
        break;
    }
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int i = 0; i < radial_lines; i++)
            for (int j = 0; j <= loops; j++) {
                float r = ro - dr * ((float)j / loops);
                DISK_VERTEX(r, i);
            }
        glEnd();
        break;
    case GLU_LINE:
        if (inner == outer) {
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++)
                DISK_VERTEX((float)inner, i);
            glEnd();
            break;
        }
        for (int j = 0; j <= loops; j++) {
            float r = ro - dr * ((float)j / loops);
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++)
                DISK_VERTEX(r, i);
            glEnd();
        }
        for (int i = 0; i < radial_lines; i++) {
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= loops; j++) {
                float r = ro - dr * ((float)j / loops);
                DISK_VERTEX(r, i);
            }
            glEnd();
        }
        break;
    case GLU_SILHOUETTE:
        if (!full)
            for (int i = 0; i <= slices; i += slices) {
                glBegin(GL_LINE_STRIP);
                for (int j = 0; j <= loops; j++) {
                    float r = ro - dr * ((float)j / loops);
                    DISK_VERTEX(r, i);
                }
                glEnd();
            }
        for (int j = 0; j <= loops; j += loops) {
            float r = ro - dr * ((float)j / loops);
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++)
                DISK_VERTEX(r, i);
            glEnd();
            if (inner == outer)
                break;
        }
        break;
    default:
        break;
    }
#undef DISK_VERTEX
}

GLAPI void GLAPIENTRY gluDisk(GLUquadric *q, GLdouble inner, GLdouble outer, GLint slices,
                              GLint loops)
{
    gluPartialDisk(q, inner, outer, slices, loops, 0.0, 360.0);
}

/* ---- Sphere ----------------------------------------------------------------------------------
 * Stack j is at polar angle pi j / stacks from +z, slice i at azimuth 2 pi i / slices. Without
 * texture coordinates the two polar stacks are triangle fans around the poles; with them every
 * stack is a quad strip (a pole needs a different s for each adjacent vertex). */
GLAPI void GLAPIENTRY gluSphere(GLUquadric *q, GLdouble radius, GLint slices, GLint stacks)
{
    if (!q)
        return;
    if (slices >= CACHE_SIZE)
        slices = CACHE_SIZE - 1;
    if (stacks >= CACHE_SIZE)
        stacks = CACHE_SIZE - 1;
    if (slices < 2 || stacks < 1 || radius < 0.0) {
        sglu_quadric_error(q, GLU_INVALID_VALUE);
        return;
    }
    float rf = (float)radius, sgn = q->orientation == GLU_INSIDE ? -1.0f : 1.0f;
    float sa[CACHE_SIZE], ca[CACHE_SIZE];   /* azimuth of slice i */
    float sa3[CACHE_SIZE], ca3[CACHE_SIZE]; /* azimuth half a slice before i (flat normals) */
    float sb[CACHE_SIZE], cb[CACHE_SIZE];   /* ring radius and z of stack j (times radius) */
    float sb2[CACHE_SIZE], cb2[CACHE_SIZE]; /* smooth normal polar terms (signed) */
    float sb3[CACHE_SIZE], cb3[CACHE_SIZE]; /* flat normal polar terms, half a stack before j */
    for (int i = 0; i < slices; i++) {
        float a = (float)(2.0 * SGLU_PI * i / slices);
        float a3 = (float)(2.0 * SGLU_PI * (i - 0.5) / slices);
        sa[i] = sinf(a);
        ca[i] = cosf(a);
        sa3[i] = sinf(a3);
        ca3[i] = cosf(a3);
    }
    for (int j = 0; j <= stacks; j++) {
        float b = (float)(SGLU_PI * j / stacks);
        float b3 = (float)(SGLU_PI * (j - 0.5) / stacks);
        sb2[j] = sgn * sinf(b);
        cb2[j] = sgn * cosf(b);
        sb3[j] = sgn * sinf(b3);
        cb3[j] = sgn * cosf(b3);
        sb[j] = rf * sinf(b);
        cb[j] = rf * cosf(b);
    }
    sb[0] = 0.0f; /* the poles are exact points */
    sb[stacks] = 0.0f;
    sa[slices] = sa[0];
    ca[slices] = ca[0];
    sa3[slices] = sa3[0];
    ca3[slices] = ca3[0];
    int outside = q->orientation == GLU_OUTSIDE;
    GLenum nm = q->normals;

    switch (q->draw_style) {
    case GLU_FILL: {
        int start = 0, finish = stacks;
        if (!q->texture) {
            start = 1;
            finish = stacks - 1;
            /* Fan around the +z pole. */
            float ps = nm == GLU_FLAT ? sb3[1] : sb2[1], pc = nm == GLU_FLAT ? cb3[1] : cb2[1];
            if (nm == GLU_SMOOTH)
                glNormal3f(sa[0] * sb2[0], ca[0] * sb2[0], cb2[0]);
            glBegin(GL_TRIANGLE_FAN);
            glVertex3f(0.0f, 0.0f, rf);
            for (int k = 0; k <= slices; k++) {
                int i = outside ? slices - k : k;
                if (nm == GLU_SMOOTH)
                    glNormal3f(sa[i] * ps, ca[i] * ps, pc);
                else if (nm == GLU_FLAT && (!outside || i != slices))
                    glNormal3f(outside ? sa3[i + 1] * ps : sa3[i] * ps,
                               outside ? ca3[i + 1] * ps : ca3[i] * ps, pc);
                glVertex3f(sb[1] * sa[i], sb[1] * ca[i], cb[1]);
            }
            glEnd();
            /* Fan around the -z pole. */
            ps = nm == GLU_FLAT ? sb3[stacks] : sb2[stacks - 1];
            pc = nm == GLU_FLAT ? cb3[stacks] : cb2[stacks - 1];
            if (nm == GLU_SMOOTH)
                glNormal3f(sa[0] * sb2[stacks], ca[0] * sb2[stacks], cb2[stacks]);
            glBegin(GL_TRIANGLE_FAN);
            glVertex3f(0.0f, 0.0f, -rf);
            for (int k = 0; k <= slices; k++) {
                int i = outside ? k : slices - k;
                if (nm == GLU_SMOOTH)
                    glNormal3f(sa[i] * ps, ca[i] * ps, pc);
                else if (nm == GLU_FLAT && (outside || i != slices))
                    glNormal3f(outside ? sa3[i] * ps : sa3[i + 1] * ps,
                               outside ? ca3[i] * ps : ca3[i + 1] * ps, pc);
                glVertex3f(sb[stacks - 1] * sa[i], sb[stacks - 1] * ca[i], cb[stacks - 1]);
            }
            glEnd();
        }
        for (int j = start; j < finish; j++) {
            /* The ring further from +z (j + 1) first for GLU_OUTSIDE. */
            int ja = outside ? j + 1 : j, jb = outside ? j : j + 1;
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                float s = 1.0f - (float)i / slices;
                if (nm == GLU_SMOOTH)
                    glNormal3f(sa[i] * sb2[ja], ca[i] * sb2[ja], cb2[ja]);
                tex(q, s, 1.0f - (float)ja / stacks);
                glVertex3f(sb[ja] * sa[i], sb[ja] * ca[i], cb[ja]);
                if (nm == GLU_SMOOTH)
                    glNormal3f(sa[i] * sb2[jb], ca[i] * sb2[jb], cb2[jb]);
                else if (nm == GLU_FLAT)
                    glNormal3f(sa3[i] * sb3[j + 1], ca3[i] * sb3[j + 1], cb3[j + 1]);
                tex(q, s, 1.0f - (float)jb / stacks);
                glVertex3f(sb[jb] * sa[i], sb[jb] * ca[i], cb[jb]);
            }
            glEnd();
        }
        break;
    }
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int j = 0; j <= stacks; j++)
            for (int i = 0; i < slices; i++) {
                if (nm != GLU_NONE)
                    glNormal3f(sa[i] * sb2[j], ca[i] * sb2[j], cb2[j]);
                tex(q, 1.0f - (float)i / slices, 1.0f - (float)j / stacks);
                glVertex3f(sb[j] * sa[i], sb[j] * ca[i], cb[j]);
            }
        glEnd();
        break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
        /* GLU_SILHOUETTE draws what GLU_LINE draws (measured). Flat normals: the rings take the
         * face azimuth (half a slice back), the meridians the face polar angle (half a stack
         * back). */
        for (int j = 1; j < stacks; j++) {
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (nm == GLU_SMOOTH)
                    glNormal3f(sa[i] * sb2[j], ca[i] * sb2[j], cb2[j]);
                else if (nm == GLU_FLAT)
                    glNormal3f(sa3[i] * sb2[j], ca3[i] * sb2[j], cb2[j]);
                tex(q, 1.0f - (float)i / slices, 1.0f - (float)j / stacks);
                glVertex3f(sb[j] * sa[i], sb[j] * ca[i], cb[j]);
            }
            glEnd();
        }
        for (int i = 0; i < slices; i++) {
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) {
                if (nm == GLU_SMOOTH)
                    glNormal3f(sa[i] * sb2[j], ca[i] * sb2[j], cb2[j]);
                else if (nm == GLU_FLAT)
                    glNormal3f(sa[i] * sb3[j], ca[i] * sb3[j], cb3[j]);
                tex(q, 1.0f - (float)i / slices, 1.0f - (float)j / stacks);
                glVertex3f(sb[j] * sa[i], sb[j] * ca[i], cb[j]);
            }
            glEnd();
        }
        break;
    default:
        break;
    }
}
