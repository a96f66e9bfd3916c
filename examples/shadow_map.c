/* shadow_map.c - shadows with a depth texture, the classic shadow-buffer technique in OpenGL
 * 1.4 terms, drawn offscreen through the OSMesa API and written to a PNG file:
 *   1. render the scene's depth from the light into the framebuffer (colour writes off,
 *      polygon offset against self-shadowing) and copy it into a GL_DEPTH_COMPONENT texture
 *      with glCopyTexImage2D;
 *   2. render from the camera; GL_EYE_LINEAR texgen gives each fragment its world position
 *      (eye planes specified under the camera's view matrix), and the texture matrix
 *      bias * light projection * light view turns it into shadow-map coordinates (s/q, t/q)
 *      and depth from the light (r/q);
 *   3. GL_COMPARE_R_TO_TEXTURE compares r/q with the stored depth (1 lit, 0 shadowed; with
 *      GL_LINEAR four comparisons are filtered, softening the edge) and GL_COMBINE
 *      interpolates between the lit colour and a dark shadow colour by the result.
 * Only OpenGL 1.x and OSMesa, so the same source builds against Mesa's OSMesa too:
 *     cc shadow_map.c $(pkg-config --cflags --libs softgl) -lpng -lm -o shadow_map
 * Usage: shadow_map [OUTPUT.png] [WIDTHxHEIGHT]   (default shadow_map.png, 800x600) */
#include "example.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const GLfloat light_pos[4] = {3.0f, 6.0f, 2.5f, 1};

/* Multiply the current matrix by a viewing transform (like gluLookAt). */
static void look_at(double ex, double ey, double ez, double cx, double cy, double cz, double ux,
                    double uy, double uz)
{
    double f[3] = {cx - ex, cy - ey, cz - ez}, up[3] = {ux, uy, uz}, s[3], u[3];
    double n = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; i++)
        f[i] /= n;
    s[0] = f[1] * up[2] - f[2] * up[1];
    s[1] = f[2] * up[0] - f[0] * up[2];
    s[2] = f[0] * up[1] - f[1] * up[0];
    n = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; i++)
        s[i] /= n;
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    GLdouble m[16] = {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0,
                      s[2], u[2], -f[2], 0, 0,    0,    0,     1};
    glMultMatrixd(m);
    glTranslated(-ex, -ey, -ez);
}

static void material(float r, float g, float b)
{
    GLfloat c[4] = {r, g, b, 1}, spec[4] = {0.3f, 0.3f, 0.3f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
}

/* An axis-aligned box of the given full extents, centred on the origin. */
static void box(float sx, float sy, float sz)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    float h[3] = {sx / 2, sy / 2, sz / 2};
    glBegin(GL_TRIANGLES);
    for (int f = 0; f < 6; f++) {
        int a = f / 2, b = (a + 1) % 3, c = (a + 2) % 3;
        float sg = n[f][a];
        float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        float v[4][3];
        for (int k = 0; k < 4; k++) {
            v[k][a] = sg * h[a];
            /* Counter-clockwise seen from outside: swap the in-plane axes on negative faces. */
            v[k][b] = corner[k][sg > 0 ? 0 : 1] * h[b];
            v[k][c] = corner[k][sg > 0 ? 1 : 0] * h[c];
        }
        static const int tri[6] = {0, 1, 2, 0, 2, 3};
        glNormal3fv(n[f]);
        for (int k = 0; k < 6; k++)
            glVertex3fv(v[tri[k]]);
    }
    glEnd();
}

static void objects(void)
{
    /* Floor: a 10x10 grid at y = 0, normal +y. */
    material(0.85f, 0.85f, 0.8f);
    glNormal3f(0, 1, 0);
    for (int i = 0; i < 20; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= 20; j++) {
            glVertex3f(-5 + 0.5f * (float)j, 0, -5 + 0.5f * (float)(i + 1));
            glVertex3f(-5 + 0.5f * (float)j, 0, -5 + 0.5f * (float)i);
        }
        glEnd();
    }
    glPushMatrix();
    glTranslatef(-1.0f, 0.75f, 0.3f);
    glRotatef(25, 0, 1, 0);
    material(0.9f, 0.3f, 0.2f);
    box(1.2f, 1.5f, 1.2f);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.3f, 0.9f, 0.6f);
    material(0.2f, 0.5f, 0.9f);
    ex_sphere(0.9f, 48, 32, GL_TRIANGLE_STRIP);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.2f, 2.4f, -0.8f);
    material(0.3f, 0.8f, 0.3f);
    ex_sphere(0.35f, 32, 20, GL_TRIANGLE_STRIP);
    glPopMatrix();
}

static void light_projection(void)
{
    ex_perspective(55, 1, 3, 15);
}

static void light_view(void)
{
    look_at(light_pos[0], light_pos[1], light_pos[2], 0, 0.5, 0, 0, 1, 0);
}

static void draw_scene(int w, int h)
{
    /* The shadow map is a square of the framebuffer: the largest power of two that fits, at
     * most 1024 texels a side. */
    int size = 1;
    while (size * 2 <= w && size * 2 <= h && size < 1024)
        size *= 2;

    /* 1. Depth from the light. */
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, size, size);
    glClear(GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    light_projection();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_view();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    objects();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, size, size, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);

    /* 2. The camera, with texgen giving world coordinates. */
    glViewport(0, 0, w, h);
    glClearColor(0.12f, 0.13f, 0.22f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    ex_perspective(40, (double)w / h, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    look_at(-2.0, 5.0, 9.0, 0, 0.6, 0, 0, 1, 0);
    static const GLfloat planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                   GL_TEXTURE_GEN_Q};
    for (int i = 0; i < 4; i++) {
        glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coords[i], GL_EYE_PLANE, planes[i]); /* times the inverse view matrix */
        glEnable(gens[i]);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f); /* clip coordinates [-1,1] to texture/depth [0,1] */
    glScalef(0.5f, 0.5f, 0.5f);
    light_projection();
    light_view();
    glMatrixMode(GL_MODELVIEW);

    static const GLfloat white[4] = {1, 1, 1, 1}, amb[4] = {0.2f, 0.2f, 0.22f, 1};
    static const GLfloat shadow[4] = {0.1f, 0.1f, 0.18f, 1};
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);

    /* 3. colour = lit * visible + shadow colour * (1 - visible). */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, shadow);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
    objects();
    glDeleteTextures(1, &tex);
    glFinish();
}

static int draw_frame(int w, int h)
{
    draw_scene(w, h);
    return 0;
}

int main(int argc, char **argv)
{
    static const example ex = {"shadow_map.png", 800, 600, 1, 0, draw_frame,
                               "shadows from a depth texture"};
    return example_run(&ex, argc, argv);
}
