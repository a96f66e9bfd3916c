/* matrix.h - 4x4 column-major matrix helpers (the GL convention: m[col*4 + row]). */
#ifndef SGL_MATRIX_H
#define SGL_MATRIX_H

#include <math.h>
#include <stdbool.h>

void sgl_mat4_identity(float m[16]);
/* r = a * b; r may alias a or b. */
void sgl_mat4_mul(float r[16], const float a[16], const float b[16]);
/* out = m * v (v a column vector); out must not alias v. */
void sgl_mat4_xform(float out[4], const float m[16], const float v[4]);
bool sgl_mat4_is_identity(const float m[16]);
/* Inverse of a general 4x4 matrix; false (out untouched) when singular. Computed in double. */
bool sgl_mat4_invert(float out[16], const float m[16]);
/* Inverse transpose of the upper-left 3x3 of m, column-major 3x3; a singular matrix gives zeros. */
void sgl_mat3_normal_matrix(float out[9], const float m[16]);
void sgl_mat4_transpose(float out[16], const float m[16]);

/* Scales v to unit length (v * (1 / sqrt(v.v)) in float); the zero vector stays zero and NaN
 * stays NaN. Inline: per-vertex lighting and per-fragment Phong call it in their loops. */
static inline void sgl_vec3_normalize(float v[3])
{
    float len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (len2 > 0.0f) {
        float s = 1.0f / sqrtf(len2);
        v[0] *= s;
        v[1] *= s;
        v[2] *= s;
    }
}

#endif
