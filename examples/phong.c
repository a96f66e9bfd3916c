/* phong.c - Gouraud against per-pixel (Phong) shading, side by side: the same coarse sphere,
 * torus and floor, lit per vertex on the left (GL_SMOOTH) and per fragment on the right
 * (GL_PHONG_WIN, the GL_WIN_phong_shading extension softgl implements), written to a PNG.
 * With few vertices, Gouraud shading shows the facets and loses highlights that fall between
 * vertices; Phong shading interpolates the normal and lights every pixel.
 *     cc phong.c $(pkg-config --cflags --libs softgl) -lpng -lm -o phong
 * Usage: phong [OUTPUT.png] [WIDTHxHEIGHT]   (default phong.png, 1000x500) */
#include "example.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA /* GL_WIN_phong_shading */
#endif

/* One half of the picture: viewport x0..x0+w, the scene shaded with model. */
static void draw_half(int x0, int w, int h, GLenum model)
{
    glViewport(x0, 0, w, h);
    glScissor(x0, 0, w, h);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.12f, 0.14f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    ex_perspective(50, (double)w / h, 1, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -0.4f, -6);
    glRotatef(20, 1, 0, 0);

    /* A warm positional key light close to the floor, a cool directional fill light. */
    GLfloat key_pos[4] = {1.5f, 1.5f, 2.5f, 1}, key_col[4] = {1.0f, 0.92f, 0.8f, 1};
    GLfloat fill_dir[4] = {-4, 2, 1, 0}, fill_col[4] = {0.25f, 0.3f, 0.45f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, key_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, key_col);
    glLightfv(GL_LIGHT0, GL_SPECULAR, key_col);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_col);
    GLfloat global[4] = {0.1f, 0.1f, 0.1f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glShadeModel(model);

    /* The floor: two triangles only. Per vertex, the light's pool on it cannot show. */
    ex_material(0.55f, 0.55f, 0.5f, 0.6f, 30);
    glNormal3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(-3, -1, 2);
    glVertex3f(3, -1, 2);
    glVertex3f(3, -1, -3);
    glVertex3f(-3, -1, 2);
    glVertex3f(3, -1, -3);
    glVertex3f(-3, -1, -3);
    glEnd();

    glPushMatrix();
    glTranslatef(-1.0f, 0, 0);
    ex_material(0.8f, 0.15f, 0.1f, 0.9f, 60);
    ex_sphere(0.9f, 12, 8, GL_TRIANGLE_STRIP);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.2f, -0.25f, 0.3f);
    glRotatef(70, 1, 0, 0);
    ex_material(0.15f, 0.45f, 0.85f, 0.7f, 25);
    ex_torus(0.28f, 0.65f, 10, 16, GL_TRIANGLE_STRIP);
    glPopMatrix();
    glDisable(GL_SCISSOR_TEST);
}

static int draw_frame(int w, int h)
{
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    if (!ext || !strstr(ext, "GL_WIN_phong_shading")) {
        fprintf(stderr, "this GL has no GL_WIN_phong_shading (%s)\n",
                (const char *)glGetString(GL_RENDERER));
        return 1;
    }
    draw_half(0, w / 2, h, GL_SMOOTH);
    draw_half(w / 2, w - w / 2, h, GL_PHONG_WIN);
    return 0;
}

int main(int argc, char **argv)
{
    static const example ex = {"phong.png", 1000, 500, 2, 0, draw_frame,
                               "Gouraud left, Phong right"};
    return example_run(&ex, argc, argv);
}
