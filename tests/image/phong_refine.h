/* phong_refine.h - the reference for GL_WIN_phong_shading scenes (phong_*.c): draw a triangle
 * either as it is, for the softgl build (shaded per fragment with GL_PHONG_WIN), or refined, for
 * the Mesa reference build (IMAGE_MESA), which has no GL_PHONG_WIN.
 *
 * Phong shading interpolates the position, normal and colour linearly over the triangle (in eye
 * space: perspective-correct) and lights every fragment with the renormalized normal. Splitting
 * the triangle into PR_REFINE^2 small ones whose vertices carry exactly those interpolated values,
 * and lighting them per vertex (GL_SMOOTH) with GL_NORMALIZE, converges to that as the pieces
 * shrink; 16 pieces a side leave a few pixels per piece in these scenes, where Gouraud's error on
 * shininess up to 40 is below one 8-bit step. The geometry is the same polyhedron in both builds,
 * so the comparison sees only the shading.
 *
 * Scenes set glShadeModel(PR_SHADE_MODEL) and enable GL_NORMALIZE in both builds. */
#ifndef IMG_PHONG_REFINE_H
#define IMG_PHONG_REFINE_H

#include <GL/gl.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA /* GL_WIN_phong_shading; Mesa's gl.h lacks it */
#endif

#if defined(IMAGE_MESA)
#define PR_REFINE 16
#define PR_SHADE_MODEL GL_SMOOTH
#elif defined(PR_GOURAUD)
/* Build a softgl scene with -DPR_GOURAUD to see that it tells Phong from Gouraud shading: the
 * coarse mesh lit per vertex must fail the comparison. */
#define PR_REFINE 1
#define PR_SHADE_MODEL GL_SMOOTH
#else
#define PR_REFINE 1
#define PR_SHADE_MODEL GL_PHONG_WIN
#endif

/* One triangle, counter-clockwise as seen from its front: positions p, normals n, colours c of
 * its three vertices. Call outside glBegin/glEnd. */
static inline void pr_triangle(const double p[3][3], const double n[3][3], const double c[3][4])
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < PR_REFINE; i++) {
        for (int j = 0; i + j < PR_REFINE; j++) {
            /* Grid point (i, j) has weights ((N-i-j)/N, i/N, j/N) on vertices 0, 1, 2. Pieces
             * (i,j),(i+1,j),(i,j+1) and, off the last diagonal, (i+1,j),(i+1,j+1),(i,j+1) keep
             * the triangle's orientation. A point on an edge shared with a neighbour gets the
             * same bits from both: the same two products summed (IEEE addition commutes), the
             * third weight exactly 0, so the refined mesh has no cracks. */
            const int sub[2][3][2] = {{{i, j}, {i + 1, j}, {i, j + 1}},
                                      {{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
            const int pieces = i + j < PR_REFINE - 1 ? 2 : 1;
            for (int t = 0; t < pieces; t++) {
                for (int v = 0; v < 3; v++) {
                    const double wb = (double)sub[t][v][0] / PR_REFINE;
                    const double wc = (double)sub[t][v][1] / PR_REFINE;
                    const double wa = (double)(PR_REFINE - sub[t][v][0] - sub[t][v][1]) / PR_REFINE;
                    double q[4];
                    for (int k = 0; k < 4; k++)
                        q[k] = wa * c[0][k] + wb * c[1][k] + wc * c[2][k];
                    glColor4dv(q);
                    for (int k = 0; k < 3; k++)
                        q[k] = wa * n[0][k] + wb * n[1][k] + wc * n[2][k];
                    glNormal3dv(q);
                    for (int k = 0; k < 3; k++)
                        q[k] = wa * p[0][k] + wb * p[1][k] + wc * p[2][k];
                    glVertex3dv(q);
                }
            }
        }
    }
    glEnd();
}

#endif
