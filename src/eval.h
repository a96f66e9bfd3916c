/* eval.h - evaluators (OpenGL 1.5 specification, section 5.1): one- and two-dimensional Bezier
 * maps whose values stand in for glVertex, glNormal, glColor, glIndex and glTexCoord when
 * glEvalCoord, glEvalPoint or glEvalMesh runs, and the grids glEvalMesh and glEvalPoint step
 * over. The API layer (api_eval.c) validates and picks the enabled maps; this stage evaluates
 * and hands vertices to primitive assembly (vertex.h). */
#ifndef SGL_EVAL_H
#define SGL_EVAL_H

#include <GL/gl.h>
#include <stdbool.h>

/* GL_MAX_EVAL_ORDER: the most control points per direction. 30, as Mesa 22.3 reports (the
 * specification's minimum is 8); it also bounds the de Casteljau scratch arrays in eval.c. */
#define SGL_MAX_EVAL_ORDER 30

/* The nine maps of each dimension, in the order of their enums: GL_MAP1_COLOR_4 (0x0D90) ...
 * GL_MAP1_VERTEX_4 (0x0D98) and GL_MAP2_COLOR_4 (0x0DB0) ... GL_MAP2_VERTEX_4 (0x0DB8), so that
 * map = target - GL_MAP1_COLOR_4 (or - GL_MAP2_COLOR_4). Bit `map` of an enabled-maps mask is that
 * map's enable. */
enum {
    SGL_EVAL_COLOR4,
    SGL_EVAL_INDEX,
    SGL_EVAL_NORMAL,
    SGL_EVAL_TEX1,
    SGL_EVAL_TEX2,
    SGL_EVAL_TEX3,
    SGL_EVAL_TEX4,
    SGL_EVAL_VERTEX3,
    SGL_EVAL_VERTEX4,
    SGL_EVAL_MAPS
};

typedef struct sgl_eval_map {
    float u1, u2, v1, v2;  /* domain as given to glMap (v1, v2 unused by one-dimensional maps) */
    int uorder, vorder;    /* control points along u and v, 1 ... SGL_MAX_EVAL_ORDER (vorder is 1
                              for one-dimensional maps) */
    float *points;         /* uorder * vorder control points of sgl_eval_components() floats,
                              u-major: point (i, j) starts at (i * vorder + j) * k, the order
                              glGetMap(GL_COEFF) returns them in (Mesa's too); NULL while the map
                              holds its initial single point, sgl_eval_default() */
} sgl_eval_map;

/* The grids of glMapGrid1 and glMapGrid2 (GL_EVAL_BIT, with the map enables). */
typedef struct sgl_eval_grid {
    GLint un1;             /* GL_MAP1_GRID_SEGMENTS (1) */
    float u1[2];           /* GL_MAP1_GRID_DOMAIN (0, 1) */
    GLint un2, vn2;        /* GL_MAP2_GRID_SEGMENTS (1, 1) */
    float u2[2], v2[2];    /* GL_MAP2_GRID_DOMAIN (0, 1, 0, 1) */
} sgl_eval_grid;

typedef struct sgl_eval_state {
    sgl_eval_map map1[SGL_EVAL_MAPS], map2[SGL_EVAL_MAPS];
    sgl_eval_grid grid;
} sgl_eval_state;

struct sgl_context;

void sgl_eval_init(sgl_eval_state *e); /* the initial maps (order 1, domain [0,1]) and grids */
void sgl_eval_free(sgl_eval_state *e);

/* Map index of a glMap target (*dims = 1 or 2), -1 when target names no map. */
int sgl_eval_map_index(GLenum target, int *dims);
/* Floats per control point of a map (4, 1, 3, 1, 2, 3, 4, 3, 4 in enum order). */
int sgl_eval_components(int map);
/* The initial control point of a map (spec table 6.26): colour (1,1,1,1), index 1, normal
 * (0,0,1), texture coordinates and vertices zero with q, w = 1. */
const float *sgl_eval_default(int map);

/* The argument error of glMap1 (dims 1, v arguments ignored) or glMap2, in Mesa's order:
 * GL_INVALID_ENUM for a target of another dimension or none, GL_INVALID_VALUE for an empty domain,
 * a stride shorter than a point, an order outside 1 ... SGL_MAX_EVAL_ORDER, or no points;
 * GL_NO_ERROR with *map set when the arguments are valid. The state checks (glBegin/glEnd, the
 * active texture unit) are the caller's. */
GLenum sgl_eval_map_error(int dims, GLenum target, float u1, float u2, GLint ustride,
                          GLint uorder, float v1, float v2, GLint vstride, GLint vorder,
                          const void *points, int *map);
/* Control points at their strides (in floats, or doubles when fp is NULL) to out in u-major
 * order: uorder * vorder points of k floats, point (i, j) read from i * ustride + j * vstride. */
void sgl_eval_gather(float *out, int k, GLint ustride, GLint uorder, GLint vstride, GLint vorder,
                     const GLfloat *fp, const GLdouble *dp);
/* glMap1 / glMap2 after validation: replaces map `map` of dimension dims with the control points
 * (for dims 1, v1, v2, vstride and vorder are ignored). False when memory ran out, with the map
 * unchanged. */
bool sgl_eval_set(sgl_eval_state *e, int dims, int map, float u1, float u2, GLint ustride,
                  GLint uorder, float v1, float v2, GLint vstride, GLint vorder,
                  const GLfloat *fp, const GLdouble *dp);

/* Map m (index `map`, for its component count and initial point) at domain point u (and v):
 * sgl_eval_components(map) floats to out; for two-dimensional maps also the partial derivatives
 * with respect to the normalized parameters (u - u1) / (u2 - u1) and (v - v1) / (v2 - v1), which
 * differ from those along u and v by positive factors unless a domain is given reversed (either
 * pointer may be NULL). */
void sgl_eval_curve(const sgl_eval_map *m, int map, float u, float *out);
void sgl_eval_surface(const sgl_eval_map *m, int map, float u, float v, float *out, float *du,
                      float *dv);

/* glEvalCoord1 / glEvalCoord2 with the enabled maps of that dimension in `maps` (bit per map) and,
 * for two dimensions, GL_AUTO_NORMAL: evaluates them and issues one vertex as if glIndex, glColor,
 * glNormal, glTexCoord and glVertex had been called with the values, leaving the current values
 * as they were (spec 5.1). Nothing happens without an enabled vertex map, or outside
 * glBegin/glEnd (where glVertex is ignored too). */
void sgl_eval_coord1(struct sgl_context *ctx, unsigned maps, float u);
void sgl_eval_coord2(struct sgl_context *ctx, unsigned maps, bool auto_normal, float u, float v);

/* glEvalPoint1/2 (the grid point i, j) and glEvalMesh1/2 after validation, outside glBegin/glEnd
 * for the meshes: mesh modes are GL_POINT, GL_LINE and (two dimensions) GL_FILL. */
void sgl_eval_point1(struct sgl_context *ctx, unsigned maps, GLint i);
void sgl_eval_point2(struct sgl_context *ctx, unsigned maps, bool auto_normal, GLint i, GLint j);
void sgl_eval_mesh1(struct sgl_context *ctx, unsigned maps, GLenum mode, GLint i1, GLint i2);
void sgl_eval_mesh2(struct sgl_context *ctx, unsigned maps, bool auto_normal, GLenum mode,
                    GLint i1, GLint i2, GLint j1, GLint j2);

/* glGet of GL_MAX_EVAL_ORDER and the grid state: values to v (as double), *is_float for the
 * domains (rounded by glGetIntegerv); 0 when pname is none of them. */
int sgl_eval_get(const struct sgl_context *ctx, GLenum pname, double *v, bool *is_float);

#endif
