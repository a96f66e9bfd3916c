/* project.c - the GLU matrix helpers and projections: the matrices gluPerspective, gluLookAt,
 * gluOrtho2D and gluPickMatrix multiply onto GL's (read back with glGetDoublev), gluProject,
 * gluUnProject and gluUnProject4 results, their failure returns (singular matrices, w = 0), and
 * round trips object -> window -> object over a grid of points (checked here: the program fails
 * when one is off by more than 1e-9 relative). Built against Mesa's GLU and against
 * softgl-glu; glu.project requires equal output. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>

static void print_matrix(const char *what, GLenum pname)
{
    GLdouble m[16];
    glGetDoublev(pname, m);
    printf("== %s\n", what);
    for (int i = 0; i < 16; i++)
        printf("%.7g%c", m[i], i % 4 == 3 ? '\n' : ' ');
}

static int round_trips(const GLdouble *model, const GLdouble *proj, const GLint *view)
{
    int bad = 0;
    double worst = 0.0;
    for (int i = 0; i < 125; i++) {
        double o[3] = {-2.0 + (i % 5), -1.5 + (i / 5 % 5) * 0.75, -1.0 + (i / 25) * 0.5};
        GLdouble wx, wy, wz, ox, oy, oz;
        if (!gluProject(o[0], o[1], o[2], model, proj, view, &wx, &wy, &wz) ||
            !gluUnProject(wx, wy, wz, model, proj, view, &ox, &oy, &oz)) {
            bad++;
            continue;
        }
        double e = fmax(fabs(ox - o[0]), fmax(fabs(oy - o[1]), fabs(oz - o[2])));
        worst = fmax(worst, e);
    }
    printf("round trips: %d failed, worst error %s\n", bad, worst <= 1e-9 ? "<= 1e-9" : "TOO BIG");
    if (worst > 1e-9)
        fprintf(stderr, "project: round trip error %g\n", worst);
    return bad == 0 && worst <= 1e-9;
}

int main(void)
{
    static GLubyte buf[64 * 48 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 48))
        return 1;
    int ok = 1;
    glMatrixMode(GL_PROJECTION);
    gluPerspective(50.0, 4.0 / 3.0, 0.5, 40.0);
    print_matrix("gluPerspective(50, 4/3, 0.5, 40)", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    gluPerspective(30.0, 1.0, 2.0, 2.0); /* zNear == zFar: no change */
    gluPerspective(0.0, 1.0, 1.0, 2.0);  /* fovy 0: no change */
    gluPerspective(60.0, 0.0, 1.0, 2.0); /* aspect 0: no change */
    print_matrix("degenerate gluPerspective", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    gluOrtho2D(-3.0, 5.0, -1.0, 2.0);
    print_matrix("gluOrtho2D(-3, 5, -1, 2)", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    GLint vp[4] = {10, 5, 200, 100};
    gluPickMatrix(60.0, 40.0, 5.0, 3.0, vp);
    print_matrix("gluPickMatrix(60, 40, 5, 3, {10, 5, 200, 100})", GL_PROJECTION_MATRIX);
    gluPickMatrix(60.0, 40.0, 0.0, 3.0, vp); /* degenerate region: no change */
    print_matrix("after a degenerate gluPickMatrix", GL_PROJECTION_MATRIX);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(3.0, 4.0, 5.0, 0.5, -0.5, 0.0, 0.0, 1.0, 0.0);
    print_matrix("gluLookAt(3,4,5, 0.5,-0.5,0, 0,1,0)", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, -2.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0);
    print_matrix("gluLookAt(0,0,-2, 0,0,0, 1,1,0)", GL_MODELVIEW_MATRIX);

    /* Projections through a perspective camera. */
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(20.0f, 1.0f, 0.5f, 0.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.5, 1.0, 30.0);
    GLdouble model[16], proj[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, model);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    GLint view[4] = {0, 0, 64, 48};
    printf("== gluProject / gluUnProject\n");
    static const double pts[][3] = {{0, 0, 0}, {1, -1, 0.5}, {-2, 1.5, -1}, {0.25, 0.75, 2}};
    for (int i = 0; i < 4; i++) {
        GLdouble wx = 0, wy = 0, wz = 0, ox = 0, oy = 0, oz = 0;
        GLint r1 = gluProject(pts[i][0], pts[i][1], pts[i][2], model, proj, view, &wx, &wy, &wz);
        GLint r2 = gluUnProject(wx, wy, wz, model, proj, view, &ox, &oy, &oz);
        printf("%d %.6f %.6f %.8f | %d %.6f %.6f %.6f\n", r1, wx, wy, wz, r2, ox, oy, oz);
    }
    GLdouble x = 0, y = 0, z = 0, w = 0;
    GLint r = gluUnProject4(20.0, 30.0, 0.25, 1.0, model, proj, view, 0.0, 1.0, &x, &y, &z, &w);
    printf("gluUnProject4: %d %.6f %.6f %.6f %.6f\n", r, x, y, z, w);
    r = gluUnProject4(20.0, 30.0, 0.6, 2.0, model, proj, view, 0.2, 0.8, &x, &y, &z, &w);
    printf("gluUnProject4 (depth range 0.2..0.8, w 2): %d %.6f %.6f %.6f %.6f\n", r, x, y, z, w);
    /* Failures: a point on the eye plane (clip w 0), a singular matrix. */
    GLdouble ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLdouble flat_w[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0};
    printf("w == 0: gluProject %d\n", gluProject(1, 2, 3, ident, flat_w, view, &x, &y, &z));
    GLdouble singular[16] = {1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1};
    printf("singular: gluUnProject %d gluUnProject4 %d\n",
           gluUnProject(1, 2, 0.5, singular, ident, view, &x, &y, &z),
           gluUnProject4(1, 2, 0.5, 1, singular, ident, view, 0, 1, &x, &y, &z, &w));
    ok &= round_trips(model, proj, view);
    printf("GL error %d\n", (int)glGetError());
    OSMesaDestroyContext(ctx);
    return ok ? 0 : 1;
}
