/* phong_spot_two_side.c - per-pixel (Phong) shading with spot lights, two-sided lighting and
 * colour material: a coarse open tube (8 facets over 240 degrees, 2 rows) whose outside faces the
 * viewer on the right and whose inside (back faces) shows through the opening on the left.
 *
 * Two spot lights, one through the opening onto the inside, one onto the outside, with cones
 * (cutoff 40 and 30, exponents 30 and 40: the falloff is smooth, the jump at the cone's edge is
 * below one 8-bit step) smaller than a facet, so per-vertex lighting of the coarse mesh loses
 * or smears them; per fragment they are round. The first one is attenuated. Front faces take
 * their diffuse colour from the vertex colours (glColorMaterial(GL_FRONT, GL_DIFFUSE)); back
 * faces have their own blue material and are lit with the reversed normal. A dim directional
 * light keeps the parts outside the cones visible.
 *
 * The Mesa build is the refinement reference of phong_refine.h (Mesa has no GL_PHONG_WIN).
 * Measured: Phong 99.985% within 2/255, 52.4 dB; the coarse mesh with GL_SMOOTH (-DPR_GOURAUD)
 * fails at 64.4%, 28.4 dB. */
#include "harness.h"
#include "scene_util.h"

#include "phong_refine.h"

#include <math.h>

#define SEGMENTS 8
#define ROWS 2

/* Vertex (segment s, row r) of the tube: radius 1, y from -1 to 1, angle from 0 (facing +z)
 * through 240 degrees towards -x; normals point outwards. */
static void tube_point(int s, int r, double p[3], double n[3])
{
    double a = (240.0 * s / SEGMENTS + 20.0) * SU_PI / 180.0;
    n[0] = sin(a);
    n[1] = 0;
    n[2] = cos(a);
    p[0] = n[0];
    p[1] = -1.0 + 2.0 * r / ROWS;
    p[2] = n[2];
}

static void tube_color(int s, int r, double c[4])
{
    c[0] = 0.9 - 0.08 * s;
    c[1] = 0.3 + 0.3 * r;
    c[2] = 0.2 + 0.07 * s;
    c[3] = 1;
}

static void draw(int w, int h)
{
    static const GLfloat zero[4] = {0, 0, 0, 1};
    static const GLfloat amb[4] = {0.05f, 0.05f, 0.05f, 1};
    static const GLfloat spot_pos[4] = {-1.5f, 1.2f, 2.5f, 1};
    static const GLfloat spot_dir[3] = {0.8f, -1.2f, -3.2f};
    static const GLfloat spot2_pos[4] = {2.0f, 1.5f, 3.0f, 1};
    static const GLfloat spot2_dir[3] = {-1.36f, -1.5f, -2.23f};
    static const GLfloat spot2_col[4] = {0.9f, 1.0f, 1.2f, 1};
    static const GLfloat spot_col[4] = {1.6f, 1.5f, 1.3f, 1};
    static const GLfloat fill_pos[4] = {-0.3f, 1, 0.4f, 0};
    static const GLfloat fill_col[4] = {0.15f, 0.15f, 0.2f, 1};
    static const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1};
    static const GLfloat back_diff[4] = {0.2f, 0.45f, 0.9f, 1};
    static const GLfloat back_spec[4] = {0.5f, 0.5f, 0.6f, 1};
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    su_camera(35, w, h, 5);
    glRotated(25, 1, 0, 0);
    glRotated(-30, 0, 1, 0);
    /* Lights in the rotated frame: one spot shines from the upper front left through the
     * opening onto the inside of the far wall, a second one onto the outside on the right. */
    su_light(GL_LIGHT0, spot_pos, zero, spot_col, spot_col);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 30);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
    su_light(GL_LIGHT1, fill_pos, zero, fill_col, zero);
    su_light(GL_LIGHT2, spot2_pos, zero, spot2_col, spot2_col);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, spot2_dir);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 40);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glMaterialfv(GL_BACK, GL_AMBIENT, back_diff);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_diff);
    glMaterialfv(GL_BACK, GL_SPECULAR, back_spec);
    glMaterialf(GL_BACK, GL_SHININESS, 20);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glShadeModel(PR_SHADE_MODEL);
    for (int r = 0; r < ROWS; r++) {
        for (int s = 0; s < SEGMENTS; s++) {
            /* Corners (s, r), (s + 1, r), (s + 1, r + 1), (s, r + 1): counter-clockwise seen
             * from outside (d/da of the point, crossed with +y, is the outward normal). */
            static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            static const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
            double p[4][3], n[4][3], c[4][4];
            for (int k = 0; k < 4; k++) {
                tube_point(s + corner[k][0], r + corner[k][1], p[k], n[k]);
                tube_color(s + corner[k][0], r + corner[k][1], c[k]);
            }
            for (int t = 0; t < 2; t++) {
                double tp[3][3], tn[3][3], tc[3][4];
                for (int v = 0; v < 3; v++) {
                    for (int k = 0; k < 3; k++) {
                        tp[v][k] = p[tris[t][v]][k];
                        tn[v][k] = n[tris[t][v]][k];
                    }
                    for (int k = 0; k < 4; k++)
                        tc[v][k] = c[tris[t][v]][k];
                }
                pr_triangle((const double(*)[3])tp, (const double(*)[3])tn,
                            (const double(*)[4])tc);
            }
        }
    }
}

const struct scene_desc scene = {.draw = draw};
