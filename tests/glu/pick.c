/* pick.c - picking with gluPickMatrix and GL_SELECT: a scene of named quadrics and polygons (a
 * name hierarchy with glPushName/glLoadName/glPopName, one object drawn from a display list,
 * one behind another, one culled away) picked at several window positions and with several
 * region sizes; every hit record is printed (names, min and max z as unsigned integers). Built
 * against Mesa (OSMesa + libGLU) and against softgl + softgl-glu; glu.pick requires the same
 * records (z within 1e-5 relative: clipping interpolates in float, so the last bits of a clipped
 * vertex's z may differ). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>

enum { W = 160, H = 120 };
static GLuint sel[512];
static GLUquadric *quad;
static GLuint list;

static void scene(void)
{
    glInitNames();
    glPushName(1); /* sphere on the left */
    glPushMatrix();
    glTranslatef(-1.5f, 0.3f, 0.0f);
    gluSphere(quad, 0.7, 12, 8);
    glPopMatrix();
    glLoadName(2); /* a cone and its base disk, sub-names 20 and 21 */
    glPushMatrix();
    glTranslatef(0.6f, -0.6f, -0.5f);
    glRotatef(-80.0f, 1.0f, 0.0f, 0.0f);
    glPushName(20);
    gluCylinder(quad, 0.6, 0.0, 1.4, 10, 3);
    glLoadName(21);
    gluQuadricOrientation(quad, GLU_INSIDE);
    gluDisk(quad, 0.0, 0.6, 10, 2);
    gluQuadricOrientation(quad, GLU_OUTSIDE);
    glPopName();
    glPopMatrix();
    glLoadName(3); /* a square behind everything */
    glBegin(GL_QUADS);
    glVertex3f(-3.0f, -2.0f, -3.0f);
    glVertex3f(3.0f, -2.0f, -3.0f);
    glVertex3f(3.0f, 2.0f, -3.0f);
    glVertex3f(-3.0f, 2.0f, -3.0f);
    glEnd();
    glLoadName(4); /* a partial disk from a display list, in front on the right */
    glCallList(list);
    glLoadName(5); /* a back-facing triangle: culled, never hit */
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, 1.0f, 1.0f);
    glVertex3f(0.0f, 1.6f, 1.0f);
    glVertex3f(0.5f, 1.0f, 1.0f);
    glEnd();
    glLoadName(6); /* a line and points */
    glBegin(GL_LINES);
    glVertex3f(-2.5f, -1.5f, 0.5f);
    glVertex3f(2.5f, -1.2f, -0.5f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(-2.0f, 1.5f, 0.0f);
    glEnd();
    glPopName();
}

static void pick(double x, double y, double dx, double dy)
{
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glSelectBuffer(512, sel);
    glRenderMode(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(x, y, dx, dy, vp);
    gluPerspective(45.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    scene();
    GLint hits = glRenderMode(GL_RENDER);
    printf("== pick at %g %g size %g x %g: %d hits\n", x, y, dx, dy, (int)hits);
    GLuint *p = sel;
    for (GLint h = 0; h < hits; h++) {
        GLuint n = *p++;
        printf("names %u z %u %u:", n, p[0], p[1]);
        p += 2;
        for (GLuint k = 0; k < n; k++)
            printf(" %u", *p++);
        printf("\n");
    }
}

int main(void)
{
    static GLubyte buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    quad = gluNewQuadric();
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushMatrix();
    glTranslatef(1.6f, 0.8f, 1.0f);
    gluPartialDisk(quad, 0.2, 0.5, 8, 2, 30.0, 200.0);
    glPopMatrix();
    glEndList();
    glEnable(GL_CULL_FACE);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.0, 0.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    for (int y = 8; y < H; y += 16)
        for (int x = 8; x < W; x += 16)
            pick(x + 0.5, y + 0.5, 5.0, 5.0);
    pick(80.0, 60.0, 1.0, 1.0);
    pick(80.0, 60.0, 160.0, 120.0); /* the whole view */
    pick(30.0, 90.0, 40.0, 10.0);
    pick(-50.0, -50.0, 5.0, 5.0); /* outside the viewport: no hits */
    /* Hit records that do not fit: -1. */
    glSelectBuffer(6, sel);
    glRenderMode(GL_SELECT);
    scene();
    printf("== overflow: %d\n", (int)glRenderMode(GL_RENDER));
    printf("GL error %d\n", (int)glGetError());
    gluDeleteQuadric(quad);
    OSMesaDestroyContext(ctx);
    return 0;
}
