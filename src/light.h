/* light.h - the lighting equation of the OpenGL 1.5 specification, section 2.14.1. */
#ifndef SGL_LIGHT_H
#define SGL_LIGHT_H

#include "context.h"

/* Recompute ctx->derived.light[], enabled_lights and the light products (called by sgl_validate()
 * when SGL_DIRTY_LIGHT is set). */
void sgl_light_validate(sgl_context *ctx);

/* State of the lighting equation that is fixed for a whole batch of vertices or block of
 * fragments, read from the context once (sgl_light_setup_get) so the per-point code reads no
 * enables. */
typedef struct sgl_light_setup {
    unsigned cm[2];         /* per face: material properties taken from the colour (light.c) */
    bool local_viewer;      /* GL_LIGHT_MODEL_LOCAL_VIEWER */
    bool separate_specular; /* GL_SEPARATE_SPECULAR_COLOR */
    bool mesa_zero_shininess; /* every shininess in use is 0: Mesa's special case (light.c) */
} sgl_light_setup;
void sgl_light_setup_get(const sgl_context *ctx, sgl_light_setup *s);

/* The lighting equation for one point and one face, with the setup s of the current state. This
 * is the one function both per-vertex lighting (sgl_light_vertices) and per-fragment lighting
 * (phong.c, GL_PHONG_WIN) evaluate; arguments as for sgl_light_eval. */
void sgl_light_shade(const sgl_context *ctx, const sgl_light_setup *s, int face,
                     const float eye[4], const float normal[3], const float color[4],
                     float out_color[4], float out_spec[4]);

/* The lighting equation for one point and one face (0 front, 1 back; for the back face the caller
 * passes the normal as given, the function reverses it). eye: eye-space position; normal: unit
 * eye-space normal (already normalized if GL_NORMALIZE); color: the vertex colour, used for the
 * material property selected by glColorMaterial when GL_COLOR_MATERIAL is on. out_color gets the
 * primary colour (with the specular term added when GL_SINGLE_COLOR), out_spec the secondary
 * colour (zero when GL_SINGLE_COLOR). Both clamped to [0,1]. Reads the setup from ctx on every
 * call; loops use sgl_light_setup_get once and sgl_light_shade. */
void sgl_light_eval(const sgl_context *ctx, int face, const float eye[4], const float normal[3],
                    const float color[4], float out_color[4], float out_spec[4]);

/* Light n processed vertices: reads v[i].eye and v[i].normal, writes v[i].color[] and v[i].spec[]
 * (both faces when two-sided lighting is on, otherwise the front result copied to [1]). color[i]
 * is each vertex's colour for colour material. */
void sgl_light_vertices(const sgl_context *ctx, sgl_vertex *v, int n, const float (*color)[4]);

/* GL_COLOR_MATERIAL: copy color into the material properties glColorMaterial selects (called when
 * the current colour changes while GL_COLOR_MATERIAL is enabled, and when it is enabled). */
void sgl_color_material_apply(sgl_context *ctx, const float color[4]);

#endif
