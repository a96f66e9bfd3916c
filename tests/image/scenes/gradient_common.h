/* gradient_common.h - the scene of gradient_u16.c and gradient_float.c: ramps finer than 8 bits
 * and a blended, lit sphere over them. */
#ifndef GRADIENT_COMMON_H
#define GRADIENT_COMMON_H

static void gradient_draw(int w, int h)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    su_pixel_space(w, h);
    /* Colour linear in x and y over the whole buffer: the split into triangles does not show. */
    glBegin(GL_TRIANGLES);
    glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(0, 0);
    glColor4f(1.0f, 0.0f, 0.5f, 0.5f);
    glVertex2f((float)w, 0);
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
    glVertex2f((float)w, (float)h);
    glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(0, 0);
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
    glVertex2f((float)w, (float)h);
    glColor4f(0.0f, 1.0f, 0.5f, 0.5f);
    glVertex2f(0, (float)h);
    glEnd();

    /* A lit sphere on the right, half transparent. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-(double)w / h, (double)w / h, -1, 1, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(4.5f, 0, 0);
    static const GLfloat pos[4] = {-1, 1, 2, 0}, white[4] = {1, 1, 1, 1};
    static const GLfloat amb[4] = {0.1f, 0.1f, 0.1f, 1}, mat[4] = {0.3f, 0.6f, 0.9f, 0.6f};
    su_light(GL_LIGHT0, pos, amb, white, white);
    su_material(GL_FRONT, mat, mat, white, 32);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    su_sphere(0.8, 48, 24);
    glDisable(GL_BLEND);
    glDisable(GL_LIGHTING);
}

#endif
