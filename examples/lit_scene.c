/* lit_scene.c - softgl's example program: a lit, smooth-shaded scene drawn offscreen through the
 * OSMesa API and written to a PNG file. It uses only OpenGL 1.x and OSMesa, so the same source
 * builds against Mesa's OSMesa too:
 *     cc lit_scene.c $(pkg-config --cflags --libs softgl) -lpng -lm -o lit_scene
 * Usage: lit_scene [OUTPUT.png] [WIDTHxHEIGHT]   (default lit_scene.png, 800x600) */
#include "example.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static void draw_scene(int w, int h)
{
    glViewport(0, 0, w, h);
    glClearColor(0.12f, 0.14f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    ex_perspective(60, (double)w / h, 1, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -0.6f, -7);
    glRotatef(20, 1, 0, 0);

    /* A warm key light (positional) and a cool fill light (directional). */
    GLfloat key_pos[4] = {3, 5, 4, 1}, key_col[4] = {1.0f, 0.92f, 0.8f, 1};
    GLfloat fill_dir[4] = {-4, 2, 1, 0}, fill_col[4] = {0.25f, 0.3f, 0.45f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, key_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, key_col);
    glLightfv(GL_LIGHT0, GL_SPECULAR, key_col);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_col);
    GLfloat global[4] = {0.15f, 0.15f, 0.15f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glShadeModel(GL_SMOOTH);

    /* The floor: a grid of quads so the positional light's falloff shows. */
    ex_material(0.55f, 0.55f, 0.5f, 0.1f, 10);
    glNormal3f(0, 1, 0);
    for (int i = -6; i < 6; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = -6; j <= 6; j++) {
            glVertex3f((float)j * 0.5f, -1, (float)(i + 1) * 0.5f);
            glVertex3f((float)j * 0.5f, -1, (float)i * 0.5f);
        }
        glEnd();
    }

    glPushMatrix();
    glTranslatef(-1.2f, 0, 0);
    ex_material(0.8f, 0.15f, 0.1f, 0.9f, 60);
    ex_sphere(1.0f, 48, 32, GL_QUAD_STRIP);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.4f, -0.25f, 0.3f);
    glRotatef(70, 1, 0, 0);
    ex_material(0.15f, 0.45f, 0.85f, 0.7f, 25);
    ex_torus(0.28f, 0.7f, 32, 64, GL_QUAD_STRIP);
    glPopMatrix();
    glFinish();
}

static int draw_frame(int w, int h)
{
    draw_scene(w, h);
    return 0;
}

int main(int argc, char **argv)
{
    static const example ex = {"lit_scene.png", 800, 600, 1, 0, draw_frame,
                               "a lit sphere and torus on a floor"};
    return example_run(&ex, argc, argv);
}
