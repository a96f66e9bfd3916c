/* rasterpos_lit_clip.c - glRasterPos transforms, clips and lights like a vertex (spec 2.13):
 * a 9x7 grid of raster positions on a sphere seen in perspective, each marked by a solid 6x6
 * glBitmap in the raster colour, which comes from lighting the point with the current normal
 * (set to the sphere normal before each glRasterPos) and colour material. Left half: one
 * directional white light plus a red positional light. Right half: two-sided lighting is
 * irrelevant (raster positions use the front material), a user clip plane x < 0.55 removes the
 * column on the right, and positions beyond the far plane or outside the frustum (the points of
 * an outer ring) give an invalid raster position, so their bitmaps draw nothing. The depth test
 * is on: marks are drawn at the raster z. Bottom strip: unlit raster colours from glColor with
 * GL_COLOR_MATERIAL off, and a glColor issued after glRasterPos, which must not change them.
 *
 * The camera translation is in the projection matrix and the modelview is the identity: Mesa
 * 22.3.6 lights raster positions with the object-space position against the eye-space light
 * positions (measured: with a translated modelview a positional light lights the wrong side),
 * a Mesa bug this scene keeps out of the comparison by making both spaces the same. */
#include "harness.h"
#include "scene_util.h"

#include <math.h>

static const GLubyte square[6] = {0xFC, 0xFC, 0xFC, 0xFC, 0xFC, 0xFC};

static void mark(void)
{
    glBitmap(6, 6, 3, 3, 0, 0, square);
}

static void sphere_marks(double cx)
{
    for (int i = 0; i < 9; i++)
        for (int j = 0; j < 7; j++) {
            double th = -1.2 + 2.4 * i / 8.0, ph = -1.0 + 2.0 * j / 6.0;
            double nx = sin(th) * cos(ph), ny = sin(ph), nz = cos(th) * cos(ph);
            glNormal3d(nx, ny, nz);
            glColor3d(0.4 + 0.6 * i / 8.0, 0.8, 0.4 + 0.6 * j / 6.0);
            glRasterPos3d(cx + nx, ny, nz);
            mark();
        }
    /* An outer ring: some points leave the frustum (invalid, no mark) */
    for (int k = 0; k < 16; k++) {
        double a = 2 * SU_PI * k / 16.0;
        glNormal3d(0, 0, 1);
        glColor3f(1, 1, 1);
        glRasterPos3d(cx + 1.9 * cos(a), 1.9 * sin(a), 0.3 * (k % 3));
        mark();
    }
}

static void draw(int w, int h)
{
    (void)w;
    (void)h;
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.1, 1.1, -0.75, 0.75, 2, 7);
    glTranslatef(0, 0.25f, -4.5f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat white[4] = {1, 1, 1, 1}, red[4] = {1, 0.2f, 0.1f, 1}, amb[4] = {0.1f, 0.1f, 0.1f, 1};
    GLfloat dir[4] = {-0.4f, 0.6f, 1, 0}, pos[4] = {2.5f, -1, 1.5f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT1, GL_AMBIENT, amb);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);

    sphere_marks(-1.15);

    GLdouble plane[4] = {-1, 0, 0, 1.7}; /* keeps eye x < 1.7: the right column goes */
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    sphere_marks(1.15);
    glDisable(GL_CLIP_PLANE0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

    /* Unlit strip along the bottom. */
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    for (int i = 0; i < 10; i++) {
        glColor3f(i / 9.0f, 1 - i / 9.0f, 0.5f);
        glRasterPos3f(-1.6f + 0.35f * i, -1.45f, 0);
        glColor3f(0, 0, 0);
        mark();
    }
}

const struct scene_desc scene = {.draw = draw, .width = 256, .height = 176};
