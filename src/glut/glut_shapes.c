/* glut_shapes.c - the GLUT geometric shapes (sphere, cone, cylinder, torus, cube, the Platonic
 * solids, the rhombic dodecahedron, the Sierpinski sponge, and Newell's teapot, teacup and
 * teaspoon), drawn with the same vertices, normals, texture coordinates, primitive types and
 * primitive order as freeglut 3.4, so that a program's images match freeglut + Mesa.
 *
 * The geometry was derived from the mathematics of each shape and checked by observation: every
 * GL call freeglut makes for each shape was recorded (tests/glut/shape_geometry.sh does it again
 * in the test suite) and the streams compared value by value. What that showed, and what this
 * file reproduces:
 *   - every shape goes through client vertex arrays of GLfloat (glVertexPointer /
 *     glNormalPointer, glTexCoordPointer for the solid teapot, teacup and teaspoon), enabled
 *     before and disabled after the draw; no display lists, no immediate mode, no other state;
 *   - angles come from float circle tables (sinf/cosf of i * (2 pi / n) computed in float), and
 *     radii and heights of cones and cylinders are stepped by repeated float addition, so the
 *     last bits match too (a cone's apex ring is then a few 1e-8 off the axis, as in freeglut);
 *   - solids are triangle strips (round shapes) or triangles (polyhedra, tea set); wire shapes
 *     are line loops per ring and per face, line strips along meridians and patch lines, or
 *     GL_LINES.
 * The arrays are built per call in memory from malloc (the shapes run in the application, outside
 * the GL library); if an allocation fails the shape is not drawn. */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Every shape is public API (the library hides other symbols). freeglut_std.h declares the
 * classic shapes with FGAPI; the freeglut extras below are declared here the same way, so they
 * are exported whether or not freeglut_ext.h lists them. */
#ifndef FGAPI
#define FGAPI extern
#endif
FGAPI void FGAPIENTRY glutWireCylinder(double radius, double height, GLint slices, GLint stacks);
FGAPI void FGAPIENTRY glutSolidCylinder(double radius, double height, GLint slices, GLint stacks);
FGAPI void FGAPIENTRY glutWireRhombicDodecahedron(void);
FGAPI void FGAPIENTRY glutSolidRhombicDodecahedron(void);
FGAPI void FGAPIENTRY glutWireTeacup(double size);
FGAPI void FGAPIENTRY glutSolidTeacup(double size);
FGAPI void FGAPIENTRY glutWireTeaspoon(double size);
FGAPI void FGAPIENTRY glutSolidTeaspoon(double size);
FGAPI void FGAPIENTRY glutWireSierpinskiSponge(int num_levels, double offset[3], double scale);
FGAPI void FGAPIENTRY glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale);

/* pi as a float constant: freeglut's tables start from the float nearest pi, and C11 has no
 * M_PI. */
#define SHAPE_PI 3.14159265358979323846f

/* ---- drawing from arrays ---------------------------------------------------------------------
 * arrays_on enables the vertex and normal arrays (and texture coordinates when tex is not NULL)
 * and points them at the shape's data; arrays_off disables them again after the draws, as
 * freeglut does, whatever they were before (other enabled arrays are left alone, as there). */

static void arrays_on(const GLfloat *vert, const GLfloat *norm, const GLfloat *tex)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, vert);
    glNormalPointer(GL_FLOAT, 0, norm);
    if (tex) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, tex);
    }
}

static void arrays_off(int tex)
{
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    if (tex)
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

/* Memory for the vertex data of one call: nv vertices (3 + 3 floats, and 2 texture floats when
 * tex) and ni indices. One block, freed by the caller with free(). */
struct shape_mem {
    GLfloat *vert, *norm, *tex;
    GLushort *idx;
};

static void *shape_alloc(struct shape_mem *m, size_t nv, int tex, size_t ni)
{
    size_t nf = nv * (tex ? 8 : 6);
    char *p = malloc(nf * sizeof(GLfloat) + ni * sizeof(GLushort));
    if (!p)
        return NULL;
    m->vert = (GLfloat *)p;
    m->norm = m->vert + 3 * nv;
    m->tex = tex ? m->norm + 3 * nv : NULL;
    m->idx = (GLushort *)(p + nf * sizeof(GLfloat));
    return p;
}

/* Circle table of n + 1 entries: sin and cos of 2 pi i / n for i = 0..n, the last equal to the
 * first so strips close exactly. The angle step is a float and each angle is step * i in float
 * (what freeglut's values show); sign -1 runs the circle clockwise (negated sines). */
static int circle_table(GLfloat **sint, GLfloat **cost, int n, int sign)
{
    *sint = malloc(2 * ((size_t)n + 1) * sizeof(GLfloat));
    if (!*sint)
        return 0;
    *cost = *sint + n + 1;
    const float angle = 2 * SHAPE_PI / (float)n;
    for (int i = 0; i < n; i++) {
        (*sint)[i] = (float)sign * sinf(angle * (float)i);
        (*cost)[i] = cosf(angle * (float)i);
    }
    (*sint)[n] = (*sint)[0];
    (*cost)[n] = (*cost)[0];
    return 1;
}

static void set3(GLfloat *p, float x, float y, float z)
{
    p[0] = x;
    p[1] = y;
    p[2] = z;
}

/* Sizes. Indices are GLushort, as freeglut's: a shape of more than 65536 vertices has its
 * indices wrap (mod 65536), which freeglut does too, with a warning; the image is then garbage
 * in both, but the same garbage. Beyond SHAPE_MAX_VERTS (16M vertices, 384 MB of arrays) the
 * request is treated like the failed allocation it would be in freeglut: nothing is drawn.
 * Slice and stack counts are checked against SHAPE_MAX_SIDE first, so the vertex and index
 * counts computed from them cannot overflow an int. */
#define SHAPE_MAX_VERTS (1L << 24)
#define SHAPE_MAX_SIDE (1L << 24)

/* Whether a shape named fn with parameters a, b (slices and stacks, or sides and rings) and nv
 * vertices is drawn; warns when its indices will wrap. */
static int shape_size_ok(const char *fn, long a, long b, long long nv)
{
    if (a > SHAPE_MAX_SIDE || b > SHAPE_MAX_SIDE || nv > SHAPE_MAX_VERTS)
        return 0;
    if (nv > 65536)
        fprintf(stderr, "softgl-glut: %s: too many slices or stacks requested, indices will wrap\n",
                fn);
    return 1;
}

/* ---- sphere ----------------------------------------------------------------------------------
 * Vertices: the north pole (0, 0, r), stacks - 1 rings of slices vertices from north to south,
 * the south pole. Ring i lies at polar angle pi i / stacks (a table of 2 stacks entries),
 * slices run clockwise seen from +z, starting on +x. Normals are the unit directions. */

static int sphere_build(struct shape_mem *m, float radius, int slices, int stacks, int *nv)
{
    GLfloat *s1, *c1, *s2, *c2;
    *nv = slices * (stacks - 1) + 2;
    if (!circle_table(&s1, &c1, slices, -1))
        return 0;
    if (!circle_table(&s2, &c2, 2 * stacks, 1)) {
        free(s1);
        return 0;
    }
    size_t ni = 2 * ((size_t)slices + 1) * (size_t)stacks;
    void *blk = shape_alloc(m, (size_t)*nv, 0, ni);
    if (blk) {
        set3(m->vert, 0, 0, radius);
        set3(m->norm, 0, 0, 1);
        int k = 1;
        for (int i = 1; i < stacks; i++)
            for (int j = 0; j < slices; j++, k++) {
                float x = c1[j] * s2[i], y = s1[j] * s2[i], z = c2[i];
                set3(m->norm + 3 * k, x, y, z);
                set3(m->vert + 3 * k, x * radius, y * radius, z * radius);
            }
        set3(m->vert + 3 * k, 0, 0, -radius);
        set3(m->norm + 3 * k, 0, 0, -1);
    }
    free(s1);
    free(s2);
    return blk != NULL;
}

void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks)
{
    struct shape_mem m;
    int nv;
    if (slices < 1 || stacks < 2 ||
        !shape_size_ok(__func__, slices, stacks, (long long)slices * (stacks - 1) + 2) ||
        !sphere_build(&m, (float)radius, slices, stacks, &nv))
        return;
    /* Strips: north cap alternates ring 1 and the pole, the bands alternate the lower and the
     * upper ring, the south cap alternates the pole and the last ring; each closes back on its
     * first slice. */
    GLushort *ix = m.idx;
    int per = 2 * (slices + 1);
    for (int j = 0; j <= slices; j++) {
        *ix++ = (GLushort)(1 + j % slices);
        *ix++ = 0;
    }
    for (int i = 1; i < stacks - 1; i++) {
        int up = 1 + (i - 1) * slices, lo = up + slices;
        for (int j = 0; j <= slices; j++) {
            *ix++ = (GLushort)(lo + j % slices);
            *ix++ = (GLushort)(up + j % slices);
        }
    }
    int last = 1 + (stacks - 2) * slices;
    for (int j = 0; j <= slices; j++) {
        *ix++ = (GLushort)(nv - 1);
        *ix++ = (GLushort)(last + j % slices);
    }
    arrays_on(m.vert, m.norm, NULL);
    for (int i = 0; i < stacks; i++)
        glDrawElements(GL_TRIANGLE_STRIP, per, GL_UNSIGNED_SHORT, m.idx + (size_t)i * per);
    arrays_off(0);
    free(m.vert);
}

void glutWireSphere(GLdouble radius, GLint slices, GLint stacks)
{
    struct shape_mem m;
    int nv;
    if (slices < 1 || stacks < 2 ||
        !shape_size_ok(__func__, slices, stacks, (long long)slices * (stacks - 1) + 2) ||
        !sphere_build(&m, (float)radius, slices, stacks, &nv))
        return;
    /* Meridians (pole, one vertex per ring, pole) first, then one loop per ring. The index block
     * holds slices * (stacks + 1) meridian indices, then the rings are drawn straight from the
     * vertex order. */
    GLushort *ix = m.idx;
    for (int j = 0; j < slices; j++) {
        *ix++ = 0;
        for (int i = 1; i < stacks; i++)
            *ix++ = (GLushort)(1 + (i - 1) * slices + j);
        *ix++ = (GLushort)(nv - 1);
    }
    GLushort *ring = ix;
    for (int k = 1; k < nv - 1; k++)
        *ix++ = (GLushort)k;
    arrays_on(m.vert, m.norm, NULL);
    for (int j = 0; j < slices; j++)
        glDrawElements(GL_LINE_STRIP, stacks + 1, GL_UNSIGNED_SHORT, m.idx + (size_t)j * (stacks + 1));
    for (int i = 1; i < stacks; i++)
        glDrawElements(GL_LINE_LOOP, slices, GL_UNSIGNED_SHORT, ring + (size_t)(i - 1) * slices);
    arrays_off(0);
    free(m.vert);
}

/* ---- cone and cylinder -----------------------------------------------------------------------
 * Both: vertex 0 is the base centre, 1..slices the base ring (normal -z), then stacks + 1 side
 * rings from z = 0 upwards with the side normals (the cylinder adds a top ring with normal +z
 * and the top centre). The cone's radius shrinks by base / stacks per ring and z grows by
 * height / stacks, both by float addition (as observed: the apex ring is not exactly on the
 * axis). */

static int round_build(struct shape_mem *m, float base, float height, int slices, int stacks,
                       int cylinder, int *nv, size_t ni)
{
    GLfloat *st, *ct;
    *nv = 1 + slices * (stacks + 2) + (cylinder ? slices + 1 : 0);
    if (!circle_table(&st, &ct, slices, -1))
        return 0;
    void *blk = shape_alloc(m, (size_t)*nv, 0, ni);
    if (blk) {
        const float zstep = height / (float)stacks;
        const float rstep = cylinder ? 0.0f : base / (float)stacks;
        /* The side normal leans out of the xy plane by the cone's half angle. */
        const float len = sqrtf(height * height + base * base);
        const float cosn = cylinder ? 1.0f : height / len, sinn = cylinder ? 0.0f : base / len;
        set3(m->vert, 0, 0, 0);
        set3(m->norm, 0, 0, -1);
        int k = 1;
        for (int j = 0; j < slices; j++, k++) {
            set3(m->vert + 3 * k, ct[j] * base, st[j] * base, 0);
            set3(m->norm + 3 * k, 0, 0, -1);
        }
        float z = 0, r = base;
        for (int i = 0; i <= stacks; i++) {
            for (int j = 0; j < slices; j++, k++) {
                set3(m->vert + 3 * k, ct[j] * r, st[j] * r, z);
                set3(m->norm + 3 * k, ct[j] * cosn, st[j] * cosn, sinn);
            }
            z += zstep;
            r -= rstep;
        }
        if (cylinder) {
            for (int j = 0; j < slices; j++, k++) {
                set3(m->vert + 3 * k, ct[j] * base, st[j] * base, height);
                set3(m->norm + 3 * k, 0, 0, 1);
            }
            set3(m->vert + 3 * k, 0, 0, height);
            set3(m->norm + 3 * k, 0, 0, 1);
        }
    }
    free(st);
    return blk != NULL;
}

/* Vertex count of a cone or cylinder, for the size check before anything is computed in int. */
static long long round_verts(int slices, int stacks, int cylinder)
{
    return 1 + (long long)slices * (stacks + 2) + (cylinder ? slices + 1 : 0);
}

static void round_solid(const char *fn, float base, float height, int slices, int stacks,
                        int cylinder)
{
    struct shape_mem m;
    int nv;
    if (slices < 1 || stacks < 1 ||
        !shape_size_ok(fn, slices, stacks, round_verts(slices, stacks, cylinder)))
        return;
    int strips = stacks + 1 + (cylinder ? 1 : 0), per = 2 * (slices + 1);
    if (!round_build(&m, base, height, slices, stacks, cylinder, &nv, (size_t)strips * per))
        return;
    GLushort *ix = m.idx;
    for (int j = 0; j <= slices; j++) { /* base disk: centre, ring */
        *ix++ = 0;
        *ix++ = (GLushort)(1 + j % slices);
    }
    for (int i = 0; i < stacks; i++) { /* side bands: lower ring, upper ring */
        int lo = 1 + slices * (i + 1), up = lo + slices;
        for (int j = 0; j <= slices; j++) {
            *ix++ = (GLushort)(lo + j % slices);
            *ix++ = (GLushort)(up + j % slices);
        }
    }
    if (cylinder) { /* top disk: ring, centre */
        int top = 1 + slices * (stacks + 2);
        for (int j = 0; j <= slices; j++) {
            *ix++ = (GLushort)(top + j % slices);
            *ix++ = (GLushort)(nv - 1);
        }
    }
    arrays_on(m.vert, m.norm, NULL);
    for (int s = 0; s < strips; s++)
        glDrawElements(GL_TRIANGLE_STRIP, per, GL_UNSIGNED_SHORT, m.idx + (size_t)s * per);
    arrays_off(0);
    free(m.vert);
}

static void round_wire(const char *fn, float base, float height, int slices, int stacks,
                       int cylinder)
{
    struct shape_mem m;
    int nv;
    if (slices < 1 || stacks < 1 ||
        !shape_size_ok(fn, slices, stacks, round_verts(slices, stacks, cylinder)))
        return;
    /* The cone's loops stop below the apex ring (a loop there would be a dot); the cylinder
     * draws all stacks + 1. */
    int loops = cylinder ? stacks + 1 : stacks;
    if (!round_build(&m, base, height, slices, stacks, cylinder, &nv,
                     2 * (size_t)slices + (size_t)loops * slices))
        return;
    GLushort *ix = m.idx;
    int side0 = 1 + slices, apex = side0 + stacks * slices;
    for (int j = 0; j < slices; j++) { /* one line per slice, bottom ring to top ring */
        *ix++ = (GLushort)(side0 + j);
        *ix++ = (GLushort)(apex + j);
    }
    for (int i = 0; i < loops * slices; i++)
        *ix++ = (GLushort)(side0 + i);
    arrays_on(m.vert, m.norm, NULL);
    glDrawElements(GL_LINES, 2 * slices, GL_UNSIGNED_SHORT, m.idx);
    for (int i = 0; i < loops; i++)
        glDrawElements(GL_LINE_LOOP, slices, GL_UNSIGNED_SHORT, m.idx + 2 * (size_t)slices + (size_t)i * slices);
    arrays_off(0);
    free(m.vert);
}

void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks)
{
    round_solid(__func__, (float)base, (float)height, slices, stacks, 0);
}

void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks)
{
    round_wire(__func__, (float)base, (float)height, slices, stacks, 0);
}

void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks)
{
    round_solid(__func__, (float)radius, (float)height, slices, stacks, 1);
}

void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks)
{
    round_wire(__func__, (float)radius, (float)height, slices, stacks, 1);
}

/* ---- torus -----------------------------------------------------------------------------------
 * Vertex (ring j, side i) at index j * sides + i: the ring angle phi runs counter-clockwise
 * about +z from +x, the side angle theta clockwise (negated sines), starting on the outer
 * equator. Position ((R + r cos theta) cos phi, (R + r cos theta) sin phi, r sin theta), normal
 * (cos theta cos phi, cos theta sin phi, sin theta). */

static int torus_build(struct shape_mem *m, float rin, float rout, int sides, int rings,
                       size_t ni)
{
    GLfloat *sp, *cp, *stt, *ctt;
    if (!circle_table(&sp, &cp, rings, 1))
        return 0;
    if (!circle_table(&stt, &ctt, sides, -1)) {
        free(sp);
        return 0;
    }
    void *blk = shape_alloc(m, (size_t)sides * rings, 0, ni);
    if (blk) {
        int k = 0;
        for (int j = 0; j < rings; j++)
            for (int i = 0; i < sides; i++, k++) {
                float d = rout + rin * ctt[i];
                set3(m->vert + 3 * k, cp[j] * d, sp[j] * d, rin * stt[i]);
                set3(m->norm + 3 * k, cp[j] * ctt[i], sp[j] * ctt[i], stt[i]);
            }
    }
    free(sp);
    free(stt);
    return blk != NULL;
}

void glutSolidTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings)
{
    struct shape_mem m;
    if (sides < 2 || rings < 2 || !shape_size_ok(__func__, sides, rings, (long long)sides * rings))
        return;
    int per = 2 * (rings + 1);
    if (!torus_build(&m, (float)innerRadius, (float)outerRadius, sides, rings, (size_t)sides * per))
        return;
    /* One strip per side band, walking around the rings: (ring j, side i), (ring j, side i+1). */
    GLushort *ix = m.idx;
    for (int i = 0; i < sides; i++)
        for (int j = 0; j <= rings; j++) {
            int r = (j % rings) * sides;
            *ix++ = (GLushort)(r + i);
            *ix++ = (GLushort)(r + (i + 1) % sides);
        }
    arrays_on(m.vert, m.norm, NULL);
    for (int i = 0; i < sides; i++)
        glDrawElements(GL_TRIANGLE_STRIP, per, GL_UNSIGNED_SHORT, m.idx + (size_t)i * per);
    arrays_off(0);
    free(m.vert);
}

void glutWireTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings)
{
    struct shape_mem m;
    if (sides < 2 || rings < 2 || !shape_size_ok(__func__, sides, rings, (long long)sides * rings) ||
        !torus_build(&m, (float)innerRadius, (float)outerRadius, sides, rings,
                     2 * (size_t)sides * rings))
        return;
    /* A loop around the tube at every ring (vertex order), then a loop around the axis at every
     * side. */
    GLushort *ix = m.idx;
    for (int k = 0; k < sides * rings; k++)
        *ix++ = (GLushort)k;
    for (int i = 0; i < sides; i++)
        for (int j = 0; j < rings; j++)
            *ix++ = (GLushort)(j * sides + i);
    arrays_on(m.vert, m.norm, NULL);
    for (int j = 0; j < rings; j++)
        glDrawElements(GL_LINE_LOOP, sides, GL_UNSIGNED_SHORT, m.idx + (size_t)j * sides);
    for (int i = 0; i < sides; i++)
        glDrawElements(GL_LINE_LOOP, rings, GL_UNSIGNED_SHORT,
                       m.idx + (size_t)sides * rings + (size_t)i * rings);
    arrays_off(0);
    free(m.vert);
}

/* ---- polyhedra -------------------------------------------------------------------------------
 * Each is a table of unique vertices, one normal per face and the faces' vertex indices
 * (counter-clockwise seen from outside). The vertex array repeats each face's vertices with the
 * face normal (flat faces); solids draw triangles (a quadrilateral face as 0,1,2 0,2,3, a
 * pentagon as 0,1,2 0,2,4 4,2,3, freeglut's split), wire shapes one line loop per face. */

/* Regular tetrahedron with circumradius 1, one vertex on +x: the others at x = -1/3 on a circle
 * of radius sqrt(8/9). Face normals are the negated opposite vertices. */
static const GLfloat tet_vert[4][3] = {
    {-0.333333343f, 0.942809045f, 0},
    {-0.333333343f, -0.471404523f, -0.816496611f},
    {-0.333333343f, -0.471404523f, 0.816496611f},
    {1, 0, 0},
};
static const GLfloat tet_norm[4][3] = {
    {-1, 0, 0},
    {0.333333343f, -0.942809045f, 0},
    {0.333333343f, 0.471404523f, -0.816496611f},
    {0.333333343f, 0.471404523f, 0.816496611f},
};
static const GLubyte tet_face[4][3] = {{0, 1, 2}, {3, 2, 1}, {3, 1, 0}, {3, 0, 2}};

/* Regular octahedron: the unit points on the axes; normals (+-1, +-1, +-1) / sqrt(3). */
static const GLfloat oct_vert[6][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {-1, 0, 0},
};
#define OCT_S 0.577350259f /* 1 / sqrt(3) */
static const GLfloat oct_norm[8][3] = {
    {OCT_S, OCT_S, OCT_S},   {OCT_S, OCT_S, -OCT_S},   {OCT_S, -OCT_S, OCT_S},
    {OCT_S, -OCT_S, -OCT_S}, {-OCT_S, OCT_S, OCT_S},   {-OCT_S, OCT_S, -OCT_S},
    {-OCT_S, -OCT_S, OCT_S}, {-OCT_S, -OCT_S, -OCT_S},
};
static const GLubyte oct_face[8][3] = {
    {0, 1, 2}, {0, 3, 1}, {0, 2, 4}, {0, 4, 3}, {5, 2, 1}, {5, 1, 3}, {5, 4, 2}, {5, 3, 4},
};

/* Regular dodecahedron of circumradius sqrt(3): the cube (+-1, +-1, +-1) and the cyclic
 * permutations of (0, +-1/phi, +-phi), phi the golden ratio; normals point at the centres of
 * the faces, (0, +-1, +-phi) permuted and normalized. */
static const GLfloat dod_vert[20][3] = {
    {0, 1.61803401f, 0.618034005f},
    {-1, 1, 1},
    {-0.618034005f, 0, 1.61803401f},
    {0.618034005f, 0, 1.61803401f},
    {1, 1, 1},
    {0, 1.61803401f, -0.618034005f},
    {1, 1, -1},
    {0.618034005f, 0, -1.61803401f},
    {-0.618034005f, 0, -1.61803401f},
    {-1, 1, -1},
    {0, -1.61803401f, 0.618034005f},
    {1, -1, 1},
    {-1, -1, 1},
    {0, -1.61803401f, -0.618034005f},
    {-1, -1, -1},
    {1, -1, -1},
    {1.61803401f, -0.618034005f, 0},
    {1.61803401f, 0.618034005f, 0},
    {-1.61803401f, 0.618034005f, 0},
    {-1.61803401f, -0.618034005f, 0},
};
static const GLfloat dod_norm[12][3] = {
    {0, 0.525731087f, 0.850650787f},
    {0, 0.525731087f, -0.850650787f},
    {0, -0.525731087f, 0.850650787f},
    {0, -0.525731087f, -0.850650787f},
    {0.850650787f, 0, 0.525731087f},
    {-0.850650787f, 0, 0.525731087f},
    {0.850650787f, 0, -0.525731087f},
    {-0.850650787f, 0, -0.525731087f},
    {0.525731087f, 0.850650787f, 0},
    {0.525731087f, -0.850650787f, 0},
    {-0.525731087f, 0.850650787f, 0},
    {-0.525731087f, -0.850650787f, 0},
};
static const GLubyte dod_face[12][5] = {
    {0, 1, 2, 3, 4},
    {5, 6, 7, 8, 9},
    {10, 11, 3, 2, 12},
    {13, 14, 8, 7, 15},
    {3, 11, 16, 17, 4},
    {2, 1, 18, 19, 12},
    {7, 6, 17, 16, 15},
    {8, 14, 19, 18, 9},
    {17, 6, 5, 0, 4},
    {16, 11, 10, 13, 15},
    {18, 1, 0, 5, 9},
    {19, 14, 13, 10, 12},
};

/* Regular icosahedron of circumradius 1: two poles on the x axis and two pentagonal rings at
 * x = +-1/sqrt(5) of radius 2/sqrt(5), turned by 36 degrees against each other; the normals are
 * the normalized face centres. */
static const GLfloat ico_vert[12][3] = {
    {1, 0, 0},
    {0.44721359f, 0.89442718f, 0},
    {0.44721359f, 0.276393205f, 0.850650787f},
    {0.44721359f, -0.723606825f, 0.525731087f},
    {0.44721359f, -0.723606825f, -0.525731087f},
    {0.44721359f, 0.276393205f, -0.850650787f},
    {-0.44721359f, 0.723606825f, 0.525731087f},
    {-0.44721359f, -0.276393205f, 0.850650787f},
    {-0.44721359f, -0.89442718f, 0},
    {-0.44721359f, -0.276393205f, -0.850650787f},
    {-0.44721359f, 0.723606825f, -0.525731087f},
    {-1, 0, 0},
};
static const GLfloat ico_norm[20][3] = {
    {0.760845184f, 0.470228195f, 0.3416408f},
    {0.760845184f, -0.179611191f, 0.55278641f},
    {0.760845184f, -0.581234038f, 0},
    {0.760845184f, -0.179611191f, -0.55278641f},
    {0.760845184f, 0.470228195f, -0.3416408f},
    {0.179611191f, 0.760845184f, 0.55278641f},
    {0.179611191f, -0.290617019f, 0.89442718f},
    {0.179611191f, -0.94045639f, 0},
    {0.179611191f, -0.290617019f, -0.89442718f},
    {0.179611191f, 0.760845184f, -0.55278641f},
    {-0.179611191f, 0.94045639f, 0},
    {-0.179611191f, 0.290617019f, 0.89442718f},
    {-0.179611191f, -0.760845184f, 0.55278641f},
    {-0.179611191f, -0.760845184f, -0.55278641f},
    {-0.179611191f, 0.290617019f, -0.89442718f},
    {-0.760845184f, 0.179611191f, -0.55278641f},
    {-0.760845184f, 0.581234038f, 0},
    {-0.760845184f, 0.179611191f, 0.55278641f},
    {-0.760845184f, -0.470228195f, 0.3416408f},
    {-0.760845184f, -0.470228195f, -0.3416408f},
};
static const GLubyte ico_face[20][3] = {
    {0, 1, 2},
    {0, 2, 3},
    {0, 3, 4},
    {0, 4, 5},
    {0, 5, 1},
    {1, 6, 2},
    {2, 7, 3},
    {3, 8, 4},
    {4, 9, 5},
    {5, 10, 1},
    {1, 10, 6},
    {2, 6, 7},
    {3, 7, 8},
    {4, 8, 9},
    {5, 9, 10},
    {11, 10, 9},
    {11, 6, 10},
    {11, 7, 6},
    {11, 8, 7},
    {11, 9, 8},
};

/* Rhombic dodecahedron: 14 vertices, the poles (0, 0, +-1), eight at z = +-1/2 on a circle of
 * radius 1/sqrt(2) (on the axes) and four on the equator at (+-1, +-1, 0)/sqrt(2); 12 rhombic
 * faces, four round each pole and four standing on the equator. */
static const GLfloat rd_vert[14][3] = {
    {0, 0, 1},
    {0.707106769f, 0, 0.5f},
    {0.707106769f, 0.707106769f, 0},
    {0, 0.707106769f, 0.5f},
    {-0.707106769f, 0.707106769f, 0},
    {-0.707106769f, 0, 0.5f},
    {-0.707106769f, -0.707106769f, 0},
    {0, -0.707106769f, 0.5f},
    {0.707106769f, -0.707106769f, 0},
    {0, 0.707106769f, -0.5f},
    {-0.707106769f, 0, -0.5f},
    {0, -0.707106769f, -0.5f},
    {0.707106769f, 0, -0.5f},
    {0, 0, -1},
};
static const GLfloat rd_norm[12][3] = {
    {0.353553385f, 0.353553385f, 0.5f},
    {-0.353553385f, 0.353553385f, 0.5f},
    {-0.353553385f, -0.353553385f, 0.5f},
    {0.353553385f, -0.353553385f, 0.5f},
    {0, 1, 0},
    {-1, 0, 0},
    {0, -1, 0},
    {1, 0, 0},
    {0.353553385f, 0.353553385f, -0.5f},
    {-0.353553385f, 0.353553385f, -0.5f},
    {-0.353553385f, -0.353553385f, -0.5f},
    {0.353553385f, -0.353553385f, -0.5f},
};
static const GLubyte rd_face[12][4] = {
    {0, 1, 2, 3},
    {0, 3, 4, 5},
    {0, 5, 6, 7},
    {0, 7, 8, 1},
    {2, 9, 4, 3},
    {4, 10, 6, 5},
    {6, 11, 8, 7},
    {8, 12, 2, 1},
    {2, 12, 13, 9},
    {4, 9, 13, 10},
    {6, 10, 13, 11},
    {8, 11, 13, 12},
};

/* Draws a polyhedron: nf faces of nper vertices from the tables (face-major GLubyte indices). */
static void polyhedron(const GLfloat (*vert)[3], const GLfloat (*norm)[3], const GLubyte *face,
                       int nf, int nper, int solid)
{
    /* The triangles of one face, as offsets into its vertices. */
    static const GLubyte tri3[] = {0, 1, 2};
    static const GLubyte tri4[] = {0, 1, 2, 0, 2, 3};
    static const GLubyte tri5[] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
    const GLubyte *tri = nper == 3 ? tri3 : nper == 4 ? tri4 : tri5;
    const int ntri = 3 * (nper - 2);
    struct shape_mem m;
    size_t nv = (size_t)nf * nper;
    if (!shape_alloc(&m, nv, 0, nper > 3 ? (size_t)nf * ntri : 0))
        return;
    for (int f = 0; f < nf; f++)
        for (int i = 0; i < nper; i++) {
            const GLfloat *v = vert[face[f * nper + i]];
            set3(m.vert + 3 * (f * nper + i), v[0], v[1], v[2]);
            set3(m.norm + 3 * (f * nper + i), norm[f][0], norm[f][1], norm[f][2]);
        }
    arrays_on(m.vert, m.norm, NULL);
    if (!solid) {
        for (int f = 0; f < nf; f++)
            glDrawArrays(GL_LINE_LOOP, f * nper, nper);
    } else if (nper == 3) {
        glDrawArrays(GL_TRIANGLES, 0, (GLsizei)nv);
    } else {
        for (int f = 0; f < nf; f++)
            for (int i = 0; i < ntri; i++)
                m.idx[f * ntri + i] = (GLushort)(f * nper + tri[i]);
        glDrawElements(GL_TRIANGLES, nf * ntri, GL_UNSIGNED_SHORT, m.idx);
    }
    arrays_off(0);
    free(m.vert);
}

#define POLY(name, solid) \
    polyhedron(name##_vert, name##_norm, &name##_face[0][0], \
               (int)(sizeof name##_face / sizeof name##_face[0]), \
               (int)(sizeof name##_face[0] / sizeof name##_face[0][0]), solid)

void glutWireTetrahedron(void) { POLY(tet, 0); }
void glutSolidTetrahedron(void) { POLY(tet, 1); }
void glutWireOctahedron(void) { POLY(oct, 0); }
void glutSolidOctahedron(void) { POLY(oct, 1); }
void glutWireDodecahedron(void) { POLY(dod, 0); }
void glutSolidDodecahedron(void) { POLY(dod, 1); }
void glutWireIcosahedron(void) { POLY(ico, 0); }
void glutSolidIcosahedron(void) { POLY(ico, 1); }
void glutWireRhombicDodecahedron(void) { POLY(rd, 0); }
void glutSolidRhombicDodecahedron(void) { POLY(rd, 1); }

/* ---- Sierpinski sponge -----------------------------------------------------------------------
 * freeglut's "sponge" is the Sierpinski tetrahedron: level 0 is the tetrahedron above scaled
 * by `scale` about `offset`; level n is four level n - 1 sponges of half the scale, centred on
 * half-way to the corners (1, 0, 0), then the y, +z and -z corners (tet_vert 3, 0, 2, 1: the
 * order freeglut's stream shows), depth first. Faces and normals as the tetrahedron's; one
 * vertex array for the whole sponge. Offsets and positions are computed in float, which makes
 * levels 0 and 1 bit-identical to freeglut (deeper levels differ in the last bit of a few
 * coordinates: freeglut accumulates its offsets in some other order). */

static const int sponge_order[4] = {3, 0, 2, 1};

static void sponge_fill(const struct shape_mem *m, int level, const double off[3], double scale,
                        int *k)
{
    if (level == 0) {
        for (int f = 0; f < 4; f++)
            for (int i = 0; i < 3; i++, (*k)++) {
                const GLfloat *v = tet_vert[tet_face[f][i]];
                set3(m->vert + 3 * *k, (float)off[0] + (float)scale * v[0],
                     (float)off[1] + (float)scale * v[1], (float)off[2] + (float)scale * v[2]);
                set3(m->norm + 3 * *k, tet_norm[f][0], tet_norm[f][1], tet_norm[f][2]);
            }
        return;
    }
    const float half = (float)scale / 2;
    for (int c = 0; c < 4; c++) {
        const GLfloat *v = tet_vert[sponge_order[c]];
        const double sub[3] = {(float)off[0] + half * v[0], (float)off[1] + half * v[1],
                               (float)off[2] + half * v[2]};
        sponge_fill(m, level - 1, sub, half, k);
    }
}

static void sponge(int levels, const double offset[3], double scale, int solid)
{
    /* 12 vertices per tetrahedron, 4^levels tetrahedra: level 10 is the largest under
     * SHAPE_MAX_VERTS. */
    if (levels < 0 || levels > 10 || !offset)
        return;
    long nv = 12L << (2 * levels);
    struct shape_mem m;
    if (!shape_alloc(&m, (size_t)nv, 0, 0))
        return;
    int k = 0;
    sponge_fill(&m, levels, offset, scale, &k);
    arrays_on(m.vert, m.norm, NULL);
    if (solid) {
        glDrawArrays(GL_TRIANGLES, 0, (GLsizei)nv);
    } else {
        for (long f = 0; f < nv / 3; f++)
            glDrawArrays(GL_LINE_LOOP, (GLint)(f * 3), 3);
    }
    arrays_off(0);
    free(m.vert);
}

void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale)
{
    sponge(num_levels, offset, scale, 0);
}

void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale)
{
    sponge(num_levels, offset, scale, 1);
}

/* ---- cube ------------------------------------------------------------------------------------
 * Six faces (+z, +x, +y, -x, -y, -z), four corners each, of the cube with edge `size` centred
 * on the origin; solid as two triangles per face (0,1,2 0,2,3), wire as a loop per face. */

static const GLfloat cube_corner[24][3] = {
    {1, 1, 1},   {-1, 1, 1},   {-1, -1, 1},  {1, -1, 1},   /* +z */
    {1, 1, 1},   {1, -1, 1},   {1, -1, -1},  {1, 1, -1},   /* +x */
    {1, 1, 1},   {1, 1, -1},   {-1, 1, -1},  {-1, 1, 1},   /* +y */
    {-1, 1, 1},  {-1, 1, -1},  {-1, -1, -1}, {-1, -1, 1},  /* -x */
    {-1, -1, -1}, {1, -1, -1}, {1, -1, 1},   {-1, -1, 1},  /* -y */
    {1, -1, -1}, {-1, -1, -1}, {-1, 1, -1},  {1, 1, -1},   /* -z */
};
static const GLfloat cube_norm[6][3] = {
    {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1},
};

static void cube(float size, int solid)
{
    GLfloat vert[24][3], norm[24][3];
    GLushort idx[36];
    const float h = size / 2;
    for (int k = 0; k < 24; k++) {
        set3(vert[k], cube_corner[k][0] * h, cube_corner[k][1] * h, cube_corner[k][2] * h);
        set3(norm[k], cube_norm[k / 4][0], cube_norm[k / 4][1], cube_norm[k / 4][2]);
    }
    for (int f = 0; f < 6; f++) {
        static const GLubyte tri4[] = {0, 1, 2, 0, 2, 3};
        for (int i = 0; i < 6; i++)
            idx[f * 6 + i] = (GLushort)(f * 4 + tri4[i]);
    }
    arrays_on(&vert[0][0], &norm[0][0], NULL);
    if (solid) {
        glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, idx);
    } else {
        for (int f = 0; f < 6; f++)
            glDrawArrays(GL_LINE_LOOP, f * 4, 4);
    }
    arrays_off(0);
}

void glutWireCube(GLdouble size) { cube((float)size, 0); }
void glutSolidCube(GLdouble size) { cube((float)size, 1); }

/* ---- teapot ----------------------------------------------------------------------------------
 * Martin Newell's Utah teapot (public domain): 32 bicubic Bezier patches (rim, body, handle,
 * spout, lid, bottom) in Newell's coordinates (z up, the teapot stands on z = 0 and is 3.15
 * high). The control points below were recovered from freeglut's evaluated patches (an exact
 * inversion of the Bernstein grid) and are Newell's values.
 *
 * freeglut's tessellation, as observed: each patch is evaluated on a grid of 8 x 8 points for
 * the solid teapot (u, v = i/7, j/7) and 10 x 10 for the wire one (i/9, j/9), vertex i * n + j;
 * the position is Newell's point turned to y up ((x, z - 1.575, -y), centred on the origin
 * vertically) times size / 2; the normal is the unit dP/dv x dP/du (where that vanishes, at the
 * two points on the axis where a patch collapses, the axis direction); the solid teapot also
 * has texture coordinates (u, v) and draws two triangles per grid cell, (i,j) (i+1,j) (i+1,j+1)
 * and (i,j) (i+1,j+1) (i,j+1); the wire teapot draws each patch's lines of constant v, for all
 * patches, then its lines of constant u. Neither changes the front face. */
static const GLfloat teapot_cp[294][3] = {
    {1.4f, 0, 2.4f}, {1.4f, -0.784f, 2.4f}, {0.784f, -1.4f, 2.4f},
    {0, -1.4f, 2.4f}, {1.3375f, 0, 2.53125f}, {1.3375f, -0.749f, 2.53125f},
    {0.749f, -1.3375f, 2.53125f}, {0, -1.3375f, 2.53125f}, {1.4375f, 0, 2.53125f},
    {1.4375f, -0.805f, 2.53125f}, {0.805f, -1.4375f, 2.53125f}, {0, -1.4375f, 2.53125f},
    {1.5f, 0, 2.4f}, {1.5f, -0.84f, 2.4f}, {0.84f, -1.5f, 2.4f},
    {0, -1.5f, 2.4f}, {0, 1.4f, 2.4f}, {0.784f, 1.4f, 2.4f},
    {1.4f, 0.784f, 2.4f}, {0, 1.3375f, 2.53125f}, {0.749f, 1.3375f, 2.53125f},
    {1.3375f, 0.749f, 2.53125f}, {0, 1.4375f, 2.53125f}, {0.805f, 1.4375f, 2.53125f},
    {1.4375f, 0.805f, 2.53125f}, {0, 1.5f, 2.4f}, {0.84f, 1.5f, 2.4f},
    {1.5f, 0.84f, 2.4f}, {-1.4f, 0, 2.4f}, {-1.4f, 0.784f, 2.4f},
    {-0.784f, 1.4f, 2.4f}, {-1.3375f, 0, 2.53125f}, {-1.3375f, 0.749f, 2.53125f},
    {-0.749f, 1.3375f, 2.53125f}, {-1.4375f, 0, 2.53125f}, {-1.4375f, 0.805f, 2.53125f},
    {-0.805f, 1.4375f, 2.53125f}, {-1.5f, 0, 2.4f}, {-1.5f, 0.84f, 2.4f},
    {-0.84f, 1.5f, 2.4f}, {-0.784f, -1.4f, 2.4f}, {-1.4f, -0.784f, 2.4f},
    {-0.749f, -1.3375f, 2.53125f}, {-1.3375f, -0.749f, 2.53125f}, {-0.805f, -1.4375f, 2.53125f},
    {-1.4375f, -0.805f, 2.53125f}, {-0.84f, -1.5f, 2.4f}, {-1.5f, -0.84f, 2.4f},
    {1.75f, 0, 1.875f}, {1.75f, -0.98f, 1.875f}, {0.98f, -1.75f, 1.875f},
    {0, -1.75f, 1.875f}, {2, 0, 1.35f}, {2, -1.12f, 1.35f},
    {1.12f, -2, 1.35f}, {0, -2, 1.35f}, {2, 0, 0.9f},
    {2, -1.12f, 0.9f}, {1.12f, -2, 0.9f}, {0, -2, 0.9f},
    {0, 1.75f, 1.875f}, {0.98f, 1.75f, 1.875f}, {1.75f, 0.98f, 1.875f},
    {0, 2, 1.35f}, {1.12f, 2, 1.35f}, {2, 1.12f, 1.35f},
    {0, 2, 0.9f}, {1.12f, 2, 0.9f}, {2, 1.12f, 0.9f},
    {-1.75f, 0, 1.875f}, {-1.75f, 0.98f, 1.875f}, {-0.98f, 1.75f, 1.875f},
    {-2, 0, 1.35f}, {-2, 1.12f, 1.35f}, {-1.12f, 2, 1.35f},
    {-2, 0, 0.9f}, {-2, 1.12f, 0.9f}, {-1.12f, 2, 0.9f},
    {-0.98f, -1.75f, 1.875f}, {-1.75f, -0.98f, 1.875f}, {-1.12f, -2, 1.35f},
    {-2, -1.12f, 1.35f}, {-1.12f, -2, 0.9f}, {-2, -1.12f, 0.9f},
    {2, 0, 0.45f}, {2, -1.12f, 0.45f}, {1.12f, -2, 0.45f},
    {0, -2, 0.45f}, {1.5f, 0, 0.225f}, {1.5f, -0.84f, 0.225f},
    {0.84f, -1.5f, 0.225f}, {0, -1.5f, 0.225f}, {1.5f, 0, 0.15f},
    {1.5f, -0.84f, 0.15f}, {0.84f, -1.5f, 0.15f}, {0, -1.5f, 0.15f},
    {0, 2, 0.45f}, {1.12f, 2, 0.45f}, {2, 1.12f, 0.45f},
    {0, 1.5f, 0.225f}, {0.84f, 1.5f, 0.225f}, {1.5f, 0.84f, 0.225f},
    {0, 1.5f, 0.15f}, {0.84f, 1.5f, 0.15f}, {1.5f, 0.84f, 0.15f},
    {-2, 0, 0.45f}, {-2, 1.12f, 0.45f}, {-1.12f, 2, 0.45f},
    {-1.5f, 0, 0.225f}, {-1.5f, 0.84f, 0.225f}, {-0.84f, 1.5f, 0.225f},
    {-1.5f, 0, 0.15f}, {-1.5f, 0.84f, 0.15f}, {-0.84f, 1.5f, 0.15f},
    {-1.12f, -2, 0.45f}, {-2, -1.12f, 0.45f}, {-0.84f, -1.5f, 0.225f},
    {-1.5f, -0.84f, 0.225f}, {-0.84f, -1.5f, 0.15f}, {-1.5f, -0.84f, 0.15f},
    {0, 0, 3.15f}, {0, -0.002f, 3.15f}, {0.002f, 0, 3.15f},
    {0.8f, 0, 3.15f}, {0.8f, -0.45f, 3.15f}, {0.45f, -0.8f, 3.15f},
    {0, -0.8f, 3.15f}, {0, 0, 2.85f}, {0.2f, 0, 2.7f},
    {0.2f, -0.112f, 2.7f}, {0.112f, -0.2f, 2.7f}, {0, -0.2f, 2.7f},
    {0, 0.002f, 3.15f}, {0, 0.8f, 3.15f}, {0.45f, 0.8f, 3.15f},
    {0.8f, 0.45f, 3.15f}, {0, 0.2f, 2.7f}, {0.112f, 0.2f, 2.7f},
    {0.2f, 0.112f, 2.7f}, {-0.002f, 0, 3.15f}, {-0.8f, 0, 3.15f},
    {-0.8f, 0.45f, 3.15f}, {-0.45f, 0.8f, 3.15f}, {-0.2f, 0, 2.7f},
    {-0.2f, 0.112f, 2.7f}, {-0.112f, 0.2f, 2.7f}, {-0.45f, -0.8f, 3.15f},
    {-0.8f, -0.45f, 3.15f}, {-0.112f, -0.2f, 2.7f}, {-0.2f, -0.112f, 2.7f},
    {0.4f, 0, 2.55f}, {0.4f, -0.224f, 2.55f}, {0.224f, -0.4f, 2.55f},
    {0, -0.4f, 2.55f}, {1.3f, 0, 2.55f}, {1.3f, -0.728f, 2.55f},
    {0.728f, -1.3f, 2.55f}, {0, -1.3f, 2.55f}, {1.3f, 0, 2.4f},
    {1.3f, -0.728f, 2.4f}, {0.728f, -1.3f, 2.4f}, {0, -1.3f, 2.4f},
    {0, 0.4f, 2.55f}, {0.224f, 0.4f, 2.55f}, {0.4f, 0.224f, 2.55f},
    {0, 1.3f, 2.55f}, {0.728f, 1.3f, 2.55f}, {1.3f, 0.728f, 2.55f},
    {0, 1.3f, 2.4f}, {0.728f, 1.3f, 2.4f}, {1.3f, 0.728f, 2.4f},
    {-0.4f, 0, 2.55f}, {-0.4f, 0.224f, 2.55f}, {-0.224f, 0.4f, 2.55f},
    {-1.3f, 0, 2.55f}, {-1.3f, 0.728f, 2.55f}, {-0.728f, 1.3f, 2.55f},
    {-1.3f, 0, 2.4f}, {-1.3f, 0.728f, 2.4f}, {-0.728f, 1.3f, 2.4f},
    {-0.224f, -0.4f, 2.55f}, {-0.4f, -0.224f, 2.55f}, {-0.728f, -1.3f, 2.55f},
    {-1.3f, -0.728f, 2.55f}, {-0.728f, -1.3f, 2.4f}, {-1.3f, -0.728f, 2.4f},
    {0, 0, 0}, {0, -1.425f, 0}, {0.798f, -1.425f, 0},
    {1.425f, -0.798f, 0}, {1.425f, 0, 0}, {0, -1.5f, 0.075f},
    {0.84f, -1.5f, 0.075f}, {1.5f, -0.84f, 0.075f}, {1.5f, 0, 0.075f},
    {1.425f, 0.798f, 0}, {0.798f, 1.425f, 0}, {0, 1.425f, 0},
    {1.5f, 0.84f, 0.075f}, {0.84f, 1.5f, 0.075f}, {0, 1.5f, 0.075f},
    {-0.798f, 1.425f, 0}, {-1.425f, 0.798f, 0}, {-1.425f, 0, 0},
    {-0.84f, 1.5f, 0.075f}, {-1.5f, 0.84f, 0.075f}, {-1.5f, 0, 0.075f},
    {-1.425f, -0.798f, 0}, {-0.798f, -1.425f, 0}, {-1.5f, -0.84f, 0.075f},
    {-0.84f, -1.5f, 0.075f}, {-1.6f, 0, 2.025f}, {-1.6f, -0.3f, 2.025f},
    {-1.5f, -0.3f, 2.25f}, {-1.5f, 0, 2.25f}, {-2.3f, 0, 2.025f},
    {-2.3f, -0.3f, 2.025f}, {-2.5f, -0.3f, 2.25f}, {-2.5f, 0, 2.25f},
    {-2.7f, 0, 2.025f}, {-2.7f, -0.3f, 2.025f}, {-3, -0.3f, 2.25f},
    {-3, 0, 2.25f}, {-2.7f, 0, 1.8f}, {-2.7f, -0.3f, 1.8f},
    {-3, -0.3f, 1.8f}, {-3, 0, 1.8f}, {-2.7f, 0.3f, 1.8f},
    {-3, 0.3f, 1.8f}, {-2.7f, 0.3f, 2.025f}, {-3, 0.3f, 2.25f},
    {-2.3f, 0.3f, 2.025f}, {-2.5f, 0.3f, 2.25f}, {-1.6f, 0.3f, 2.025f},
    {-1.5f, 0.3f, 2.25f}, {-2.7f, 0, 1.575f}, {-2.7f, -0.3f, 1.575f},
    {-3, -0.3f, 1.35f}, {-3, 0, 1.35f}, {-2.5f, 0, 1.125f},
    {-2.5f, -0.3f, 1.125f}, {-2.65f, -0.3f, 0.9375f}, {-2.65f, 0, 0.9375f},
    {-2, -0.3f, 0.9f}, {-1.9f, -0.3f, 0.6f}, {-1.9f, 0, 0.6f},
    {-2, 0.3f, 0.9f}, {-1.9f, 0.3f, 0.6f}, {-2.5f, 0.3f, 1.125f},
    {-2.65f, 0.3f, 0.9375f}, {-2.7f, 0.3f, 1.575f}, {-3, 0.3f, 1.35f},
    {1.7f, 0, 1.425f}, {1.7f, -0.66f, 1.425f}, {1.7f, -0.66f, 0.6f},
    {1.7f, 0, 0.6f}, {2.6f, 0, 1.425f}, {2.6f, -0.66f, 1.425f},
    {3.1f, -0.66f, 0.825f}, {3.1f, 0, 0.825f}, {2.3f, 0, 2.1f},
    {2.3f, -0.25f, 2.1f}, {2.4f, -0.25f, 2.025f}, {2.4f, 0, 2.025f},
    {2.7f, 0, 2.4f}, {2.7f, -0.25f, 2.4f}, {3.3f, -0.25f, 2.4f},
    {3.3f, 0, 2.4f}, {2.7f, 0.25f, 2.4f}, {3.3f, 0.25f, 2.4f},
    {2.3f, 0.25f, 2.1f}, {2.4f, 0.25f, 2.025f}, {2.6f, 0.66f, 1.425f},
    {3.1f, 0.66f, 0.825f}, {1.7f, 0.66f, 1.425f}, {1.7f, 0.66f, 0.6f},
    {2.8f, 0, 2.475f}, {2.8f, -0.25f, 2.475f}, {3.525f, -0.25f, 2.49375f},
    {3.525f, 0, 2.49375f}, {2.9f, 0, 2.475f}, {2.9f, -0.15f, 2.475f},
    {3.45f, -0.15f, 2.5125f}, {3.45f, 0, 2.5125f}, {2.8f, 0, 2.4f},
    {2.8f, -0.15f, 2.4f}, {3.2f, -0.15f, 2.4f}, {3.2f, 0, 2.4f},
    {2.8f, 0.15f, 2.4f}, {3.2f, 0.15f, 2.4f}, {2.9f, 0.15f, 2.475f},
    {3.45f, 0.15f, 2.5125f}, {2.8f, 0.25f, 2.475f}, {3.525f, 0.25f, 2.49375f},
};
static const GLushort teapot_patch[32][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},
    {16, 17, 18, 0, 19, 20, 21, 4, 22, 23, 24, 8, 25, 26, 27, 12},
    {28, 29, 30, 16, 31, 32, 33, 19, 34, 35, 36, 22, 37, 38, 39, 25},
    {3, 40, 41, 28, 7, 42, 43, 31, 11, 44, 45, 34, 15, 46, 47, 37},
    {12, 13, 14, 15, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59},
    {25, 26, 27, 12, 60, 61, 62, 48, 63, 64, 65, 52, 66, 67, 68, 56},
    {37, 38, 39, 25, 69, 70, 71, 60, 72, 73, 74, 63, 75, 76, 77, 66},
    {15, 46, 47, 37, 51, 78, 79, 69, 55, 80, 81, 72, 59, 82, 83, 75},
    {56, 57, 58, 59, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95},
    {66, 67, 68, 56, 96, 97, 98, 84, 99, 100, 101, 88, 102, 103, 104, 92},
    {75, 76, 77, 66, 105, 106, 107, 96, 108, 109, 110, 99, 111, 112, 113, 102},
    {59, 82, 83, 75, 87, 114, 115, 105, 91, 116, 117, 108, 95, 118, 119, 111},
    {120, 121, 122, 120, 123, 124, 125, 126, 127, 127, 127, 127, 128, 129, 130, 131},
    {120, 122, 132, 120, 133, 134, 135, 123, 127, 127, 127, 127, 136, 137, 138, 128},
    {120, 132, 139, 120, 140, 141, 142, 133, 127, 127, 127, 127, 143, 144, 145, 136},
    {120, 139, 121, 120, 126, 146, 147, 140, 127, 127, 127, 127, 131, 148, 149, 143},
    {128, 129, 130, 131, 150, 151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161},
    {136, 137, 138, 128, 162, 163, 164, 150, 165, 166, 167, 154, 168, 169, 170, 158},
    {143, 144, 145, 136, 171, 172, 173, 162, 174, 175, 176, 165, 177, 178, 179, 168},
    {131, 148, 149, 143, 153, 180, 181, 171, 157, 182, 183, 174, 161, 184, 185, 177},
    {186, 186, 186, 186, 187, 188, 189, 190, 191, 192, 193, 194, 95, 94, 93, 92},
    {186, 186, 186, 186, 190, 195, 196, 197, 194, 198, 199, 200, 92, 104, 103, 102},
    {186, 186, 186, 186, 197, 201, 202, 203, 200, 204, 205, 206, 102, 113, 112, 111},
    {186, 186, 186, 186, 203, 207, 208, 187, 206, 209, 210, 191, 111, 119, 118, 95},
    {211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226},
    {223, 227, 228, 226, 219, 229, 230, 222, 215, 231, 232, 218, 211, 233, 234, 214},
    {223, 224, 225, 226, 235, 236, 237, 238, 239, 240, 241, 242, 75, 243, 244, 245},
    {75, 246, 247, 245, 239, 248, 249, 242, 235, 250, 251, 238, 223, 227, 228, 226},
    {252, 253, 254, 255, 256, 257, 258, 259, 260, 261, 262, 263, 264, 265, 266, 267},
    {264, 268, 269, 267, 260, 270, 271, 263, 256, 272, 273, 259, 252, 274, 275, 255},
    {264, 265, 266, 267, 276, 277, 278, 279, 280, 281, 282, 283, 284, 285, 286, 287},
    {284, 288, 289, 287, 280, 290, 291, 283, 276, 292, 293, 279, 264, 268, 269, 267},
};

/* The teacup (26 patches) and teaspoon (16 patches) that Newell modelled with the teapot, as
 * freeglut draws them (freeglut extensions): their control points were recovered the same way
 * from freeglut's evaluated patches, and are kept in GLUT's frame (y up, size 1) since that is
 * where they come out as exact six-decimal values. */
static const GLfloat teacup_cp[251][3] = {
    {0.28841f, 0.242352f, 0}, {0.28841f, 0.242352f, 0.16151f}, {0.16151f, 0.242352f, 0.28841f},
    {0, 0.242352f, 0.28841f}, {0.28841f, 0.322466f, 0}, {0.28841f, 0.322466f, 0.16151f},
    {0.16151f, 0.322466f, 0.28841f}, {0, 0.322466f, 0.28841f}, {0.320454f, 0.322466f, 0},
    {0.320454f, 0.322466f, 0.179454f}, {0.179454f, 0.322466f, 0.320454f}, {0, 0.322466f, 0.320454f},
    {0.320454f, 0.242352f, 0}, {0.320454f, 0.242352f, 0.179454f}, {0.179454f, 0.242352f, 0.320454f},
    {0, 0.242352f, 0.320454f}, {0, 0.242352f, -0.28841f}, {0.16151f, 0.242352f, -0.28841f},
    {0.28841f, 0.242352f, -0.16151f}, {0, 0.322466f, -0.28841f}, {0.16151f, 0.322466f, -0.28841f},
    {0.28841f, 0.322466f, -0.16151f}, {0, 0.322466f, -0.320454f}, {0.179454f, 0.322466f, -0.320454f},
    {0.320454f, 0.322466f, -0.179454f}, {0, 0.242352f, -0.320454f}, {0.179454f, 0.242352f, -0.320454f},
    {0.320454f, 0.242352f, -0.179454f}, {-0.28841f, 0.242352f, 0}, {-0.28841f, 0.242352f, -0.16151f},
    {-0.16151f, 0.242352f, -0.28841f}, {-0.28841f, 0.322466f, 0}, {-0.28841f, 0.322466f, -0.16151f},
    {-0.16151f, 0.322466f, -0.28841f}, {-0.320454f, 0.322466f, 0}, {-0.320454f, 0.322466f, -0.179454f},
    {-0.179454f, 0.322466f, -0.320454f}, {-0.320454f, 0.242352f, 0}, {-0.320454f, 0.242352f, -0.179454f},
    {-0.179454f, 0.242352f, -0.320454f}, {-0.16151f, 0.242352f, 0.28841f}, {-0.28841f, 0.242352f, 0.16151f},
    {-0.16151f, 0.322466f, 0.28841f}, {-0.28841f, 0.322466f, 0.16151f}, {-0.179454f, 0.322466f, 0.320454f},
    {-0.320454f, 0.322466f, 0.179454f}, {-0.179454f, 0.242352f, 0.320454f}, {-0.320454f, 0.242352f, 0.179454f},
    {0.320454f, 0.082126f, 0}, {0.320454f, 0.082126f, 0.179454f}, {0.179454f, 0.082126f, 0.320454f},
    {0, 0.082126f, 0.320454f}, {0.320454f, -0.110148f, 0}, {0.320454f, -0.110148f, 0.179454f},
    {0.179454f, -0.110148f, 0.320454f}, {0, -0.110148f, 0.320454f}, {0.224318f, -0.270374f, 0},
    {0.224318f, -0.270374f, 0.125618f}, {0.125618f, -0.270374f, 0.224318f}, {0, -0.270374f, 0.224318f},
    {0, 0.082126f, -0.320454f}, {0.179454f, 0.082126f, -0.320454f}, {0.320454f, 0.082126f, -0.179454f},
    {0, -0.110148f, -0.320454f}, {0.179454f, -0.110148f, -0.320454f}, {0.320454f, -0.110148f, -0.179454f},
    {0, -0.270374f, -0.224318f}, {0.125618f, -0.270374f, -0.224318f}, {0.224318f, -0.270374f, -0.125618f},
    {-0.320454f, 0.082126f, 0}, {-0.320454f, 0.082126f, -0.179454f}, {-0.179454f, 0.082126f, -0.320454f},
    {-0.320454f, -0.110148f, 0}, {-0.320454f, -0.110148f, -0.179454f}, {-0.179454f, -0.110148f, -0.320454f},
    {-0.224318f, -0.270374f, 0}, {-0.224318f, -0.270374f, -0.125618f}, {-0.125618f, -0.270374f, -0.224318f},
    {-0.179454f, 0.082126f, 0.320454f}, {-0.320454f, 0.082126f, 0.179454f}, {-0.179454f, -0.110148f, 0.320454f},
    {-0.320454f, -0.110148f, 0.179454f}, {-0.125618f, -0.270374f, 0.224318f}, {-0.224318f, -0.270374f, 0.125618f},
    {0.192272f, -0.270374f, 0}, {0.192272f, -0.270374f, 0.107672f}, {0.107672f, -0.270374f, 0.192272f},
    {0, -0.270374f, 0.192272f}, {0.28841f, -0.110148f, 0}, {0.28841f, -0.110148f, 0.16151f},
    {0.16151f, -0.110148f, 0.28841f}, {0, -0.110148f, 0.28841f}, {0.28841f, 0.082126f, 0},
    {0.28841f, 0.082126f, 0.16151f}, {0.16151f, 0.082126f, 0.28841f}, {0, 0.082126f, 0.28841f},
    {0, -0.270374f, -0.192272f}, {0.107672f, -0.270374f, -0.192272f}, {0.192272f, -0.270374f, -0.107672f},
    {0, -0.110148f, -0.28841f}, {0.16151f, -0.110148f, -0.28841f}, {0.28841f, -0.110148f, -0.16151f},
    {0, 0.082126f, -0.28841f}, {0.16151f, 0.082126f, -0.28841f}, {0.28841f, 0.082126f, -0.16151f},
    {-0.192272f, -0.270374f, 0}, {-0.192272f, -0.270374f, -0.107672f}, {-0.107672f, -0.270374f, -0.192272f},
    {-0.28841f, -0.110148f, 0}, {-0.28841f, -0.110148f, -0.16151f}, {-0.16151f, -0.110148f, -0.28841f},
    {-0.28841f, 0.082126f, 0}, {-0.28841f, 0.082126f, -0.16151f}, {-0.16151f, 0.082126f, -0.28841f},
    {-0.107672f, -0.270374f, 0.192272f}, {-0.192272f, -0.270374f, 0.107672f}, {-0.16151f, -0.110148f, 0.28841f},
    {-0.28841f, -0.110148f, 0.16151f}, {-0.16151f, 0.082126f, 0.28841f}, {-0.28841f, 0.082126f, 0.16151f},
    {0.384546f, -0.270374f, 0}, {0.384546f, -0.270374f, 0.215346f}, {0.215346f, -0.270374f, 0.384546f},
    {0, -0.270374f, 0.384546f}, {0.512728f, -0.206284f, 0}, {0.512728f, -0.206284f, 0.287128f},
    {0.287128f, -0.206284f, 0.512728f}, {0, -0.206284f, 0.512728f}, {0.64091f, -0.206284f, 0},
    {0.64091f, -0.206284f, 0.35891f}, {0.35891f, -0.206284f, 0.64091f}, {0, -0.206284f, 0.64091f},
    {0, -0.270374f, -0.384546f}, {0.215346f, -0.270374f, -0.384546f}, {0.384546f, -0.270374f, -0.215346f},
    {0, -0.206284f, -0.512728f}, {0.287128f, -0.206284f, -0.512728f}, {0.512728f, -0.206284f, -0.287128f},
    {0, -0.206284f, -0.64091f}, {0.35891f, -0.206284f, -0.64091f}, {0.64091f, -0.206284f, -0.35891f},
    {-0.384546f, -0.270374f, 0}, {-0.384546f, -0.270374f, -0.215346f}, {-0.215346f, -0.270374f, -0.384546f},
    {-0.512728f, -0.206284f, 0}, {-0.512728f, -0.206284f, -0.287128f}, {-0.287128f, -0.206284f, -0.512728f},
    {-0.64091f, -0.206284f, 0}, {-0.64091f, -0.206284f, -0.35891f}, {-0.35891f, -0.206284f, -0.64091f},
    {-0.215346f, -0.270374f, 0.384546f}, {-0.384546f, -0.270374f, 0.215346f}, {-0.287128f, -0.206284f, 0.512728f},
    {-0.512728f, -0.206284f, 0.287128f}, {-0.35891f, -0.206284f, 0.64091f}, {-0.64091f, -0.206284f, 0.35891f},
    {0.705f, -0.206284f, 0}, {0.705f, -0.206284f, 0.3948f}, {0.3948f, -0.206284f, 0.705f},
    {0, -0.206284f, 0.705f}, {0.705f, -0.23833f, 0}, {0.705f, -0.23833f, 0.3948f},
    {0.3948f, -0.23833f, 0.705f}, {0, -0.23833f, 0.705f}, {0.64091f, -0.23833f, 0},
    {0.64091f, -0.23833f, 0.35891f}, {0.35891f, -0.23833f, 0.64091f}, {0, -0.23833f, 0.64091f},
    {0, -0.206284f, -0.705f}, {0.3948f, -0.206284f, -0.705f}, {0.705f, -0.206284f, -0.3948f},
    {0, -0.23833f, -0.705f}, {0.3948f, -0.23833f, -0.705f}, {0.705f, -0.23833f, -0.3948f},
    {0, -0.23833f, -0.64091f}, {0.35891f, -0.23833f, -0.64091f}, {0.64091f, -0.23833f, -0.35891f},
    {-0.705f, -0.206284f, 0}, {-0.705f, -0.206284f, -0.3948f}, {-0.3948f, -0.206284f, -0.705f},
    {-0.705f, -0.23833f, 0}, {-0.705f, -0.23833f, -0.3948f}, {-0.3948f, -0.23833f, -0.705f},
    {-0.64091f, -0.23833f, 0}, {-0.64091f, -0.23833f, -0.35891f}, {-0.35891f, -0.23833f, -0.64091f},
    {-0.3948f, -0.206284f, 0.705f}, {-0.705f, -0.206284f, 0.3948f}, {-0.3948f, -0.23833f, 0.705f},
    {-0.705f, -0.23833f, 0.3948f}, {-0.35891f, -0.23833f, 0.64091f}, {-0.64091f, -0.23833f, 0.35891f},
    {0.512728f, -0.23833f, 0}, {0.512728f, -0.23833f, 0.287128f}, {0.287128f, -0.23833f, 0.512728f},
    {0, -0.23833f, 0.512728f}, {0.384546f, -0.30242f, 0}, {0.384546f, -0.30242f, 0.215346f},
    {0.215346f, -0.30242f, 0.384546f}, {0, -0.30242f, 0.384546f}, {0.224318f, -0.30242f, 0},
    {0.224318f, -0.30242f, 0.125618f}, {0.125618f, -0.30242f, 0.224318f}, {0, -0.30242f, 0.224318f},
    {0, -0.23833f, -0.512728f}, {0.287128f, -0.23833f, -0.512728f}, {0.512728f, -0.23833f, -0.287128f},
    {0, -0.30242f, -0.384546f}, {0.215346f, -0.30242f, -0.384546f}, {0.384546f, -0.30242f, -0.215346f},
    {0, -0.30242f, -0.224318f}, {0.125618f, -0.30242f, -0.224318f}, {0.224318f, -0.30242f, -0.125618f},
    {-0.512728f, -0.23833f, 0}, {-0.512728f, -0.23833f, -0.287128f}, {-0.287128f, -0.23833f, -0.512728f},
    {-0.384546f, -0.30242f, 0}, {-0.384546f, -0.30242f, -0.215346f}, {-0.215346f, -0.30242f, -0.384546f},
    {-0.224318f, -0.30242f, 0}, {-0.224318f, -0.30242f, -0.125618f}, {-0.125618f, -0.30242f, -0.224318f},
    {-0.287128f, -0.23833f, 0.512728f}, {-0.512728f, -0.23833f, 0.287128f}, {-0.215346f, -0.30242f, 0.384546f},
    {-0.384546f, -0.30242f, 0.215346f}, {-0.125618f, -0.30242f, 0.224318f}, {-0.224318f, -0.30242f, 0.125618f},
    {-0.320454f, 0.194284f, 0}, {-0.320454f, 0.194284f, 0.032046f}, {-0.320454f, 0.242352f, 0.032046f},
    {-0.544772f, 0.306444f, 0}, {-0.544772f, 0.306444f, 0.032046f}, {-0.576818f, 0.370534f, 0.032046f},
    {-0.576818f, 0.370534f, 0}, {-0.544772f, 0.066102f, 0}, {-0.544772f, 0.066102f, 0.032046f},
    {-0.64091f, 0.034058f, 0.032046f}, {-0.64091f, 0.034058f, 0}, {-0.28841f, -0.046056f, 0},
    {-0.28841f, -0.046056f, 0.032046f}, {-0.28841f, -0.094124f, 0.032046f}, {-0.28841f, -0.094124f, 0},
    {-0.28841f, -0.046056f, -0.032046f}, {-0.28841f, -0.094124f, -0.032046f}, {-0.544772f, 0.066102f, -0.032046f},
    {-0.64091f, 0.034058f, -0.032046f}, {-0.544772f, 0.306444f, -0.032046f}, {-0.576818f, 0.370534f, -0.032046f},
    {-0.320454f, 0.194284f, -0.032046f}, {-0.320454f, 0.242352f, -0.032046f},
};
static const GLushort teacup_patch[26][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},
    {16, 17, 18, 0, 19, 20, 21, 4, 22, 23, 24, 8, 25, 26, 27, 12},
    {28, 29, 30, 16, 31, 32, 33, 19, 34, 35, 36, 22, 37, 38, 39, 25},
    {3, 40, 41, 28, 7, 42, 43, 31, 11, 44, 45, 34, 15, 46, 47, 37},
    {12, 13, 14, 15, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59},
    {25, 26, 27, 12, 60, 61, 62, 48, 63, 64, 65, 52, 66, 67, 68, 56},
    {37, 38, 39, 25, 69, 70, 71, 60, 72, 73, 74, 63, 75, 76, 77, 66},
    {15, 46, 47, 37, 51, 78, 79, 69, 55, 80, 81, 72, 59, 82, 83, 75},
    {84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 0, 1, 2, 3},
    {96, 97, 98, 84, 99, 100, 101, 88, 102, 103, 104, 92, 16, 17, 18, 0},
    {105, 106, 107, 96, 108, 109, 110, 99, 111, 112, 113, 102, 28, 29, 30, 16},
    {87, 114, 115, 105, 91, 116, 117, 108, 95, 118, 119, 111, 3, 40, 41, 28},
    {56, 57, 58, 59, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131},
    {66, 67, 68, 56, 132, 133, 134, 120, 135, 136, 137, 124, 138, 139, 140, 128},
    {75, 76, 77, 66, 141, 142, 143, 132, 144, 145, 146, 135, 147, 148, 149, 138},
    {59, 82, 83, 75, 123, 150, 151, 141, 127, 152, 153, 144, 131, 154, 155, 147},
    {128, 129, 130, 131, 156, 157, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167},
    {138, 139, 140, 128, 168, 169, 170, 156, 171, 172, 173, 160, 174, 175, 176, 164},
    {147, 148, 149, 138, 177, 178, 179, 168, 180, 181, 182, 171, 183, 184, 185, 174},
    {131, 154, 155, 147, 159, 186, 187, 177, 163, 188, 189, 180, 167, 190, 191, 183},
    {164, 165, 166, 167, 192, 193, 194, 195, 196, 197, 198, 199, 200, 201, 202, 203},
    {174, 175, 176, 164, 204, 205, 206, 192, 207, 208, 209, 196, 210, 211, 212, 200},
    {183, 184, 185, 174, 213, 214, 215, 204, 216, 217, 218, 207, 219, 220, 221, 210},
    {167, 190, 191, 183, 195, 222, 223, 213, 199, 224, 225, 216, 203, 226, 227, 219},
    {228, 229, 230, 37, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242},
    {239, 243, 244, 242, 235, 245, 246, 238, 231, 247, 248, 234, 228, 249, 250, 37},
};
static const GLfloat teaspoon_cp[144][3] = {
    {-0.075536f, -0.00629f, 0}, {-0.031474f, -0.056646f, 0}, {0.031474f, -0.056646f, 0},
    {0.075536f, -0.00629f, 0}, {-0.075536f, -0.00629f, -0.067146f}, {-0.031474f, -0.056646f, -0.067146f},
    {0.031474f, -0.056646f, -0.067146f}, {0.075536f, -0.00629f, -0.067146f}, {-0.037768f, 0.0063f, -0.144776f},
    {-0.015702f, -0.031368f, -0.125892f}, {0.015702f, -0.031368f, -0.125892f}, {0.037768f, 0.0063f, -0.144776f},
    {0, 0.0063f, -0.144776f}, {0, -0.00629f, -0.138482f}, {0.086552f, 0.0063f, 0},
    {0.100714f, 0.009448f, 0}, {0.088124f, -0.00629f, 0}, {0.086552f, 0.0063f, -0.067146f},
    {0.100714f, 0.009448f, -0.067146f}, {0.088124f, -0.00629f, -0.067146f}, {0.043284f, 0.015716f, -0.149498f},
    {0.050358f, 0.017316f, -0.155792f}, {0.044062f, 0.0063f, -0.151072f}, {0, 0.009448f, -0.14635f},
    {0, 0.009448f, -0.152646f}, {0, 0.0063f, -0.151072f}, {-0.088124f, -0.00629f, 0},
    {-0.100714f, 0.009448f, 0}, {-0.086552f, 0.0063f, 0}, {-0.088124f, -0.00629f, -0.067146f},
    {-0.100714f, 0.009448f, -0.067146f}, {-0.086552f, 0.0063f, -0.067146f}, {-0.044062f, 0.0063f, -0.151072f},
    {-0.050358f, 0.017316f, -0.155792f}, {-0.043284f, 0.015716f, -0.149498f}, {0.037768f, -0.069236f, 0},
    {-0.037768f, -0.069236f, 0}, {0.037768f, -0.069236f, -0.067146f}, {-0.037768f, -0.069236f, -0.067146f},
    {0.018884f, -0.037762f, -0.132188f}, {-0.018884f, -0.037762f, -0.132188f}, {0, -0.00629f, -0.144776f},
    {-0.009442f, 0.044068f, 0.17625f}, {-0.003932f, 0.044068f, 0.17625f}, {0.003932f, 0.044068f, 0.17625f},
    {0.009442f, 0.044068f, 0.17625f}, {-0.009442f, 0.033576f, 0.113304f}, {-0.003932f, 0.033576f, 0.113304f},
    {0.003932f, 0.033576f, 0.113304f}, {0.009442f, 0.033576f, 0.113304f}, {-0.075536f, -0.00629f, 0.100714f},
    {-0.031474f, -0.056646f, 0.100714f}, {0.031474f, -0.056646f, 0.100714f}, {0.075536f, -0.00629f, 0.100714f},
    {0.01082f, 0.044068f, 0.17625f}, {0.01259f, 0.038954f, 0.17625f}, {0.011016f, 0.037774f, 0.17625f},
    {0.01082f, 0.033576f, 0.113304f}, {0.01259f, 0.028462f, 0.113304f}, {0.011016f, 0.027282f, 0.113304f},
    {0.086552f, 0.0063f, 0.100714f}, {0.100714f, 0.009448f, 0.100714f}, {0.088124f, -0.00629f, 0.100714f},
    {0.00472f, 0.033052f, 0.17625f}, {-0.005506f, 0.031478f, 0.17625f}, {-0.011016f, 0.037774f, 0.17625f},
    {0.00472f, 0.02256f, 0.113304f}, {-0.005506f, 0.020986f, 0.113304f}, {-0.011016f, 0.027282f, 0.113304f},
    {0.037768f, -0.069236f, 0.100714f}, {-0.037768f, -0.069236f, 0.100714f}, {-0.088124f, -0.00629f, 0.100714f},
    {-0.012392f, 0.039346f, 0.17625f}, {-0.01082f, 0.044068f, 0.17625f}, {-0.012392f, 0.028854f, 0.113304f},
    {-0.01082f, 0.033576f, 0.113304f}, {-0.100714f, 0.009448f, 0.100714f}, {-0.086552f, 0.0063f, 0.100714f},
    {-0.031474f, 0.031478f, 0.604286f}, {-0.006294f, 0.037774f, 0.604286f}, {0.006294f, 0.037774f, 0.604286f},
    {0.031474f, 0.031478f, 0.604286f}, {-0.031474f, 0.044068f, 0.478392f}, {-0.006294f, 0.050362f, 0.478392f},
    {0.006294f, 0.050362f, 0.478392f}, {0.031474f, 0.044068f, 0.478392f}, {-0.009442f, 0.069246f, 0.327296f},
    {-0.003932f, 0.069246f, 0.327296f}, {0.003932f, 0.069246f, 0.327296f}, {0.009442f, 0.069246f, 0.327296f},
    {0.037768f, 0.029904f, 0.604286f}, {0.037768f, 0.017316f, 0.604286f}, {0.031474f, 0.01889f, 0.604286f},
    {0.037768f, 0.042494f, 0.478392f}, {0.037768f, 0.029904f, 0.478392f}, {0.031474f, 0.031478f, 0.478392f},
    {0.01082f, 0.069246f, 0.327322f}, {0.01259f, 0.064132f, 0.327296f}, {0.011016f, 0.062952f, 0.327296f},
    {0.006294f, 0.025184f, 0.604286f}, {-0.006294f, 0.025184f, 0.604286f}, {-0.031474f, 0.01889f, 0.604286f},
    {0.006294f, 0.037774f, 0.478392f}, {-0.006294f, 0.037774f, 0.478392f}, {-0.031474f, 0.031478f, 0.478392f},
    {0.00472f, 0.05823f, 0.327322f}, {-0.005506f, 0.056658f, 0.327296f}, {-0.011016f, 0.062952f, 0.327296f},
    {-0.037768f, 0.017316f, 0.604286f}, {-0.037768f, 0.029904f, 0.604286f}, {-0.037768f, 0.029904f, 0.478392f},
    {-0.037768f, 0.042494f, 0.478392f}, {-0.012392f, 0.064526f, 0.327322f}, {-0.01082f, 0.069246f, 0.327322f},
    {-0.000252f, 0.01889f, 0.705f}, {0.000252f, 0.01889f, 0.705f}, {0, 0.01889f, 0.705f},
    {-0.03802f, 0.01889f, 0.704748f}, {0.000252f, 0.01889f, 0.704748f}, {0, 0.01889f, 0.704748f},
    {0.037768f, 0.01889f, 0.704748f}, {-0.031474f, 0.026442f, 0.654642f}, {-0.006294f, 0.032738f, 0.654642f},
    {0.006294f, 0.032738f, 0.654642f}, {0.031474f, 0.026442f, 0.654642f}, {0.000252f, 0.0063f, 0.705f},
    {0.04721f, 0.01889f, 0.704748f}, {0.047462f, 0.0063f, 0.704748f}, {0.03802f, 0.0063f, 0.704748f},
    {0.037768f, 0.02487f, 0.654642f}, {0.037768f, 0.01228f, 0.654642f}, {0.031474f, 0.013854f, 0.654642f},
    {-0.000252f, 0.0063f, 0.705f}, {0.000252f, 0.0063f, 0.704748f}, {-0.000252f, 0.0063f, 0.704748f},
    {-0.03802f, 0.0063f, 0.704748f}, {0.006294f, 0.020148f, 0.654642f}, {-0.006294f, 0.020148f, 0.654642f},
    {-0.031474f, 0.013854f, 0.654642f}, {-0.000378f, 0.01889f, 0.705f}, {-0.047462f, 0.0063f, 0.704748f},
    {-0.047588f, 0.01889f, 0.704748f}, {-0.037768f, 0.01228f, 0.654642f}, {-0.037768f, 0.02487f, 0.654642f},
};
static const GLushort teaspoon_patch[16][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 13, 12},
    {3, 14, 15, 16, 7, 17, 18, 19, 11, 20, 21, 22, 12, 23, 24, 25},
    {26, 27, 28, 0, 29, 30, 31, 4, 32, 33, 34, 8, 25, 24, 23, 12},
    {16, 35, 36, 26, 19, 37, 38, 29, 22, 39, 40, 32, 25, 41, 41, 25},
    {42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 0, 1, 2, 3},
    {45, 54, 55, 56, 49, 57, 58, 59, 53, 60, 61, 62, 3, 14, 15, 16},
    {56, 63, 64, 65, 59, 66, 67, 68, 62, 69, 70, 71, 16, 35, 36, 26},
    {65, 72, 73, 42, 68, 74, 75, 46, 71, 76, 77, 50, 26, 27, 28, 0},
    {78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42, 43, 44, 45},
    {81, 90, 91, 92, 85, 93, 94, 95, 89, 96, 97, 98, 45, 54, 55, 56},
    {92, 99, 100, 101, 95, 102, 103, 104, 98, 105, 106, 107, 56, 63, 64, 65},
    {101, 108, 109, 78, 104, 110, 111, 82, 107, 112, 113, 86, 65, 72, 73, 42},
    {114, 115, 116, 116, 117, 118, 119, 120, 121, 122, 123, 124, 78, 79, 80, 81},
    {116, 116, 125, 125, 120, 126, 127, 128, 124, 129, 130, 131, 81, 90, 91, 92},
    {125, 125, 132, 132, 128, 133, 134, 135, 131, 136, 137, 138, 92, 99, 100, 101},
    {132, 132, 139, 114, 135, 140, 141, 117, 138, 142, 143, 121, 101, 108, 109, 78},
};

/* One tea set object: its control points, its patches (4 x 4 indices, row a = the u direction)
 * and the frame they are in. */
struct teaset {
    const GLfloat (*cp)[3];
    const GLushort (*patch)[16];
    int npatch;
    int newell; /* Newell's frame: z up, base at 0, scale 1/2 (the teapot); else GLUT's frame */
};
static const struct teaset teapot_set = {teapot_cp, teapot_patch, 32, 1};
static const struct teaset teacup_set = {teacup_cp, teacup_patch, 26, 0};
static const struct teaset teaspoon_set = {teaspoon_cp, teaspoon_patch, 16, 0};

#define TEASET_SOLID_N 8 /* grid points per patch side, solid (u, v = i/7) */
#define TEASET_WIRE_N 10 /* and wire (i/9) */

/* Cubic Bernstein weights at t and their derivatives. */
static void bernstein(double t, double b[4], double d[4])
{
    const double s = 1 - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

/* Position (GLUT's frame, size 1 before the teapot's 1/2) and unit normal of patch p at (u, v).
 * Evaluated in double: near the teaspoon's tips the two derivatives differ by a factor 100 and
 * their cross product loses most of its float digits, while freeglut's normals there are the
 * exact ones to 1e-4 (positions agree either way, to 6e-6). */
static void teaset_eval(const struct teaset *set, int p, double u, double v, float pos[3],
                        float nrm[3])
{
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    double P[3] = {0, 0, 0}, Pu[3] = {0, 0, 0}, Pv[3] = {0, 0, 0};
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) {
            const GLfloat *c = set->cp[set->patch[p][a * 4 + b]];
            /* Newell (x, y, z) to y up: (x, z, -y). */
            const double q[3] = {c[0], set->newell ? c[2] : c[1], set->newell ? -c[1] : c[2]};
            for (int k = 0; k < 3; k++) {
                P[k] += bu[a] * bv[b] * q[k];
                Pu[k] += du[a] * bv[b] * q[k];
                Pv[k] += bu[a] * dv[b] * q[k];
            }
        }
    double n[3] = {Pv[1] * Pu[2] - Pv[2] * Pu[1], Pv[2] * Pu[0] - Pv[0] * Pu[2],
                   Pv[0] * Pu[1] - Pv[1] * Pu[0]};
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    /* A collapsed edge makes one derivative vanish or nearly: the teapot's bottom centre, where
     * a row of control points coincides, and the top of its lid's knob, where Newell's points
     * are 0.002 apart (the cross product there points down into the lid). The normal there is
     * the axis of revolution, pointing the way the normals just inside the patch do, which is
     * what freeglut gives: (0, 1, 0) on the knob, (0, -1, 0) under the bottom. The threshold
     * on the ratio of the derivatives' lengths lies between the cases observed in freeglut's
     * streams: 0 and 8.5e-4 (the teapot's bottom and knob, replaced) and 5.2e-3 and up (the
     * teaspoon's tips, whose exact normals freeglut keeps). */
    double lu = sqrt(Pu[0] * Pu[0] + Pu[1] * Pu[1] + Pu[2] * Pu[2]);
    double lv = sqrt(Pv[0] * Pv[0] + Pv[1] * Pv[1] + Pv[2] * Pv[2]);
    if (lu < 2e-3 * lv || lv < 2e-3 * lu) {
        float inner[3], ipos[3];
        teaset_eval(set, p, u < 0.5 ? u + 0.01 : u - 0.01, v < 0.5 ? v + 0.01 : v - 0.01, ipos,
                    inner);
        n[0] = 0;
        n[1] = inner[1] < 0 ? -1.0 : 1.0;
        n[2] = 0;
    } else {
        for (int k = 0; k < 3; k++)
            n[k] /= len;
    }
    if (set->newell)
        P[1] -= 1.575; /* half the teapot's height: centred vertically */
    for (int k = 0; k < 3; k++) {
        pos[k] = (float)P[k];
        nrm[k] = (float)n[k];
    }
}

/* Fills the vertex arrays of all patches on an n x n grid, scaled by size (by size / 2 in
 * Newell's units, the teapot). */
static void teaset_grid(const struct teaset *set, const struct shape_mem *m, int n, float size)
{
    const float scale = set->newell ? size / 2 : size;
    int k = 0;
    for (int p = 0; p < set->npatch; p++)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++, k++) {
                /* the texture coordinates are these float parameters, as freeglut's */
                float u = (float)i / (float)(n - 1), v = (float)j / (float)(n - 1), pos[3], nrm[3];
                teaset_eval(set, p, u, v, pos, nrm);
                set3(m->vert + 3 * k, pos[0] * scale, pos[1] * scale, pos[2] * scale);
                set3(m->norm + 3 * k, nrm[0], nrm[1], nrm[2]);
                if (m->tex) {
                    m->tex[2 * k] = u;
                    m->tex[2 * k + 1] = v;
                }
            }
}

static void teaset_solid(const struct teaset *set, float size)
{
    enum { N = TEASET_SOLID_N, PER_PATCH = (N - 1) * (N - 1) * 6 };
    struct shape_mem m;
    const int np = set->npatch;
    if (!shape_alloc(&m, (size_t)np * N * N, 1, (size_t)np * PER_PATCH))
        return;
    teaset_grid(set, &m, N, size);
    GLushort *ix = m.idx;
    for (int p = 0; p < np; p++)
        for (int i = 0; i < N - 1; i++)
            for (int j = 0; j < N - 1; j++) {
                int a = p * N * N + i * N + j, b = a + N;
                const int tri[6] = {a, b, b + 1, a, b + 1, a + 1};
                for (int t = 0; t < 6; t++)
                    *ix++ = (GLushort)tri[t];
            }
    arrays_on(m.vert, m.norm, m.tex);
    glDrawElements(GL_TRIANGLES, np * PER_PATCH, GL_UNSIGNED_SHORT, m.idx);
    arrays_off(1);
    free(m.vert);
}

static void teaset_wire(const struct teaset *set, float size)
{
    enum { N = TEASET_WIRE_N };
    struct shape_mem m;
    const int np = set->npatch;
    if (!shape_alloc(&m, (size_t)np * N * N, 0, (size_t)np * N * N * 2))
        return;
    teaset_grid(set, &m, N, size);
    GLushort *ix = m.idx;
    for (int p = 0; p < np; p++) /* lines of constant v: i varies */
        for (int j = 0; j < N; j++)
            for (int i = 0; i < N; i++)
                *ix++ = (GLushort)(p * N * N + i * N + j);
    for (int k = 0; k < np * N * N; k++) /* lines of constant u: vertex order */
        *ix++ = (GLushort)k;
    arrays_on(m.vert, m.norm, NULL);
    for (int s = 0; s < 2 * np * N; s++)
        glDrawElements(GL_LINE_STRIP, N, GL_UNSIGNED_SHORT, m.idx + (size_t)s * N);
    arrays_off(0);
    free(m.vert);
}

void glutSolidTeapot(GLdouble size) { teaset_solid(&teapot_set, (float)size); }
void glutWireTeapot(GLdouble size) { teaset_wire(&teapot_set, (float)size); }
void glutSolidTeacup(GLdouble size) { teaset_solid(&teacup_set, (float)size); }
void glutWireTeacup(GLdouble size) { teaset_wire(&teacup_set, (float)size); }
void glutSolidTeaspoon(GLdouble size) { teaset_solid(&teaspoon_set, (float)size); }
void glutWireTeaspoon(GLdouble size) { teaset_wire(&teaspoon_set, (float)size); }
