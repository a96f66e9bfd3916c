/* project.c - GLU matrix helpers: viewing and projection matrices multiplied onto the current GL
 * matrix, and mapping between object and window coordinates (GLU 1.3 specification, chapter 4). */
#include "glu_internal.h"

#include <math.h>
#include <string.h>

#define SGLU_PI 3.14159265358979323846

/* out = a * b, 4x4 column-major (OpenGL's layout: element (row r, column c) at [c * 4 + r]). */
static void mat_mul(double out[16], const double a[16], const double b[16])
{
    double t[16];
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + r] * b[c * 4 + k];
            t[c * 4 + r] = s;
        }
    memcpy(out, t, sizeof t);
}

/* out = m * v (column vector). */
static void mat_vec(double out[4], const double m[16], const double v[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

/* Inverse by Gauss-Jordan elimination with partial pivoting, in double; false when singular
 * (a pivot of exactly 0: GLU reports failure only for truly singular matrices). */
static int mat_invert(double inv[16], const double m[16])
{
    double a[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            a[r][c] = m[c * 4 + r];
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(a[r][col]) > fabs(a[piv][col]))
                piv = r;
        if (a[piv][col] == 0.0)
            return 0;
        if (piv != col)
            for (int c = 0; c < 8; c++) {
                double t = a[col][c];
                a[col][c] = a[piv][c];
                a[piv][c] = t;
            }
        double d = a[col][col];
        for (int c = 0; c < 8; c++)
            a[col][c] /= d;
        for (int r = 0; r < 4; r++) {
            if (r == col || a[r][col] == 0.0)
                continue;
            double f = a[r][col];
            for (int c = 0; c < 8; c++)
                a[r][c] -= f * a[col][c];
        }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            inv[c * 4 + r] = a[r][c + 4];
    return 1;
}

GLAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top)
{
    glOrtho(left, right, bottom, top, -1.0, 1.0);
}

GLAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar)
{
    double half = fovy / 2.0 * SGLU_PI / 180.0;
    double dz = zFar - zNear, s = sin(half);
    /* A degenerate frustum changes nothing (as Mesa's GLU: no GL error either). */
    if (dz == 0.0 || s == 0.0 || aspect == 0.0)
        return;
    double cot = cos(half) / s;
    double m[16] = {0};
    m[0] = cot / aspect;
    m[5] = cot;
    m[10] = -(zFar + zNear) / dz;
    m[11] = -1.0;
    m[14] = -2.0 * zNear * zFar / dz;
    glMultMatrixd(m);
}

static void normalize3f(float v[3])
{
    float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len == 0.0f)
        return;
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
}

static void cross3f(float out[3], const float a[3], const float b[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

GLAPI void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX,
                                GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY,
                                GLdouble upZ)
{
    /* The rotation is computed in float and loaded with glMultMatrixf, as Mesa's GLU does, so
     * the matrices (and the images) agree to the last bit a float can hold. */
    float f[3] = {(float)(centerX - eyeX), (float)(centerY - eyeY), (float)(centerZ - eyeZ)};
    float up[3] = {(float)upX, (float)upY, (float)upZ};
    float s[3], u[3];
    normalize3f(f);
    cross3f(s, f, up);
    normalize3f(s);
    cross3f(u, s, f); /* already unit: s and f are orthonormal */
    float m[16] = {s[0], u[0], -f[0], 0.0f, s[1], u[1], -f[1], 0.0f,
                   s[2], u[2], -f[2], 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
    glMultMatrixf(m);
    glTranslated(-eyeX, -eyeY, -eyeZ);
}

GLAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY,
                                    GLint *viewport)
{
    if (delX <= 0.0 || delY <= 0.0 || !viewport)
        return;
    /* Maps the delX x delY region centred on window (x, y) onto the whole clip volume: translate
     * its centre to the viewport centre, then scale it up to the viewport's size. */
    glTranslatef((float)((viewport[2] - 2.0 * (x - viewport[0])) / delX),
                 (float)((viewport[3] - 2.0 * (y - viewport[1])) / delY), 0.0f);
    glScalef((float)(viewport[2] / delX), (float)(viewport[3] / delY), 1.0f);
}

GLAPI GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ,
                                  const GLdouble *model, const GLdouble *proj, const GLint *view,
                                  GLdouble *winX, GLdouble *winY, GLdouble *winZ)
{
    double o[4] = {objX, objY, objZ, 1.0}, e[4], c[4];
    mat_vec(e, model, o);
    mat_vec(c, proj, e);
    if (c[3] == 0.0)
        return GL_FALSE;
    /* NDC in [-1, 1] to window coordinates; z to [0, 1] (the default depth range: GLU does not
     * read glDepthRange). */
    double nx = c[0] / c[3], ny = c[1] / c[3], nz = c[2] / c[3];
    *winX = view[0] + (nx * 0.5 + 0.5) * view[2];
    *winY = view[1] + (ny * 0.5 + 0.5) * view[3];
    *winZ = nz * 0.5 + 0.5;
    return GL_TRUE;
}

/* The object-space point of clip-space input `in` (already in NDC-like homogeneous form). */
static GLint unproject(const double in[4], const GLdouble *model, const GLdouble *proj,
                       double out[4])
{
    double pm[16], inv[16];
    mat_mul(pm, proj, model);
    if (!mat_invert(inv, pm))
        return GL_FALSE;
    mat_vec(out, inv, in);
    return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ,
                                    const GLdouble *model, const GLdouble *proj,
                                    const GLint *view, GLdouble *objX, GLdouble *objY,
                                    GLdouble *objZ)
{
    double in[4] = {(winX - view[0]) / view[2] * 2.0 - 1.0, (winY - view[1]) / view[3] * 2.0 - 1.0,
                    winZ * 2.0 - 1.0, 1.0};
    double out[4];
    if (!unproject(in, model, proj, out) || out[3] == 0.0)
        return GL_FALSE;
    *objX = out[0] / out[3];
    *objY = out[1] / out[3];
    *objZ = out[2] / out[3];
    return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW,
                                     const GLdouble *model, const GLdouble *proj,
                                     const GLint *view, GLdouble nearVal, GLdouble farVal,
                                     GLdouble *objX, GLdouble *objY, GLdouble *objZ,
                                     GLdouble *objW)
{
    /* winZ is in the depth range [nearVal, farVal] (glDepthRange's values) rather than [0, 1]. */
    double in[4] = {(winX - view[0]) / view[2] * 2.0 - 1.0, (winY - view[1]) / view[3] * 2.0 - 1.0,
                    (winZ - nearVal) / (farVal - nearVal) * 2.0 - 1.0, clipW};
    double out[4];
    if (!unproject(in, model, proj, out))
        return GL_FALSE;
    *objX = out[0];
    *objY = out[1];
    *objZ = out[2];
    *objW = out[3];
    return GL_TRUE;
}
