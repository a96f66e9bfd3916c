/* fog_coord.c - GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE (spec 3.10): the fog coordinate
 * of each vertex is the glFogCoord / fog coordinate array value, interpolated, instead of the
 * eye distance.
 *
 * Three bands with linear fog (start 0, end 10) over the same flat strip at constant depth, so
 * the eye distance would fog them uniformly: the top band's fog coordinates rise from 0 to 10
 * left to right (immediate mode), the middle one's come from a fog coordinate array and include
 * values at start and above end (clamped fog factor), the bottom one uses GL_FRAGMENT_DEPTH
 * again for comparison.
 *
 * No negative fog coordinates: Mesa 22.3 (llvmpipe) takes |c| per vertex (measured: c from -4 to
 * 4 along an edge fogs it uniformly as c = 4), where the specification uses c as given, as
 * softgl does (transform.c). */
#define GL_GLEXT_PROTOTYPES /* glFogCoord* are GL 1.4: Mesa's gl.h declares them through glext.h */
#include "harness.h"
#include "scene_util.h"

static void strip(double y0, double y1, const float *fog)
{
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 8; i++) {
        double x = -0.9 + 1.8 * i / 8;
        glColor3f(0.9f - 0.1f * (float)i, 0.3f, 0.1f + 0.1f * (float)i);
        if (fog)
            glFogCoordf(fog[i]);
        glVertex3d(x, y0, -3);
        glVertex3d(x, y1, -3);
    }
    glEnd();
}

static void draw(int w, int h)
{
    static const GLfloat fog_color[4] = {0.6f, 0.7f, 0.9f, 1};
    static const float ramp[9] = {0, 1.25f, 2.5f, 3.75f, 5, 6.25f, 7.5f, 8.75f, 10};
    static GLfloat verts[18][3], cols[18][3], fogs[18];
    static const float arr_fog[9] = {0.5f, 0, 3, 1, 8, 12, 5, 2, 20};
    (void)w;
    (void)h;
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glScaled(2, 2, 1);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    glFogfv(GL_FOG_COLOR, fog_color);

    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    strip(0.35, 0.9, ramp);

    for (int i = 0; i <= 8; i++) {
        for (int k = 0; k < 2; k++) {
            int v = 2 * i + k;
            verts[v][0] = -0.9f + 1.8f * (float)i / 8;
            verts[v][1] = k ? 0.25f : -0.25f;
            verts[v][2] = -3;
            cols[v][0] = 0.2f;
            cols[v][1] = 0.5f + 0.05f * (float)i;
            cols[v][2] = 0.3f;
            fogs[v] = arr_fog[i];
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, verts);
    glColorPointer(3, GL_FLOAT, 0, cols);
    glFogCoordPointer(GL_FLOAT, 0, fogs);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 18);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    strip(-0.9, -0.35, NULL);
}

const struct scene_desc scene = {.draw = draw};
