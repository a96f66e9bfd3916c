/* stencil_ops.c - glStencilFunc / glStencilOp with the depth test: the three
 * operations (stencil fail, depth fail, depth pass) and GL_KEEP, GL_ZERO,
 * GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, a value mask and a write mask,
 * drawn with colour writes off; then every stencil value 0..15 is painted in
 * its own colour through GL_EQUAL tests. */
#include "stencil_common.h"

static void draw(int w, int h)
{
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    su_pixel_space(w, h);
    glEnable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    /* A near square writes depth and stencil 1 (REPLACE on depth pass). */
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_QUADS);
    glVertex3f(60, 60, 0.5f); glVertex3f(200, 60, 0.5f);
    glVertex3f(200, 200, 0.5f); glVertex3f(60, 200, 0.5f);
    glEnd();
    /* Far triangles: INCR where they are hidden (depth fail), INCR + INCR where seen. */
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    glTranslatef(0, 0, 0.8f);
    st_tri(90, 100, 70);
    st_tri(160, 150, 70);
    st_tri(130, 90, 60);
    glLoadIdentity();
    /* Values >= 2 pass LESS against ref 1; those failing are inverted in the low 4 bits. */
    glStencilFunc(GL_LESS, 1, 0xff);
    glStencilMask(0x0f);
    glStencilOp(GL_INVERT, GL_KEEP, GL_DECR);
    st_tri(200, 200, 50);
    st_tri(40, 210, 45);
    /* Value mask: only bit 1 is compared; ZERO where (s & 2) == 2. */
    glStencilMask(0xff);
    glStencilFunc(GL_EQUAL, 2, 0x02);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    st_rect(20, 20, 120, 50);
    st_rect(100, 130, 130, 240);
    glStencilFunc(GL_NOTEQUAL, 3, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    st_tri(220, 60, 30);
    int values[16];
    for (int i = 0; i < 16; i++)
        values[i] = i;
    st_show(w, h, values, 16);
}

const struct scene_desc scene = {.draw = draw};
