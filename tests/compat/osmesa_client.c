/* osmesa_client.c - an ordinary OSMesa program, as its users build it: `cc osmesa_client.c
 * $(pkg-config --cflags --libs osmesa gl libpng)`. It knows nothing of softgl. tests/compat
 * builds it against Mesa's osmesa.pc and runs it unchanged with and without softgl-run, and
 * builds it again against softgl's compat osmesa.pc/gl.pc. Draws a lit, textured, smooth-shaded
 * torus of triangle strips and a red "F" on blue, prints GL_RENDERER, writes OUT.png. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "png_write.h"

enum { W = 160, H = 120 };

static void torus(float R, float r, int nu, int nv)
{
    const float pi = 3.14159265f;
    for (int i = 0; i < nu; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= nv; j++) {
            for (int k = 1; k >= 0; k--) {
                float u = 2 * pi * (float)(i + k) / (float)nu, v = 2 * pi * (float)j / (float)nv;
                float nx = cosf(u) * cosf(v), ny = sinf(u) * cosf(v), nz = sinf(v);
                glNormal3f(nx, ny, nz);
                glTexCoord2f(4.0f * (float)(i + k) / (float)nu, 2.0f * (float)j / (float)nv);
                glVertex3f(R * cosf(u) + r * nx, R * sinf(u) + r * ny, r * nz);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
        return 2;
    }
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    printf("GL_RENDERER=%s\n", (const char *)glGetString(GL_RENDERER));

    glClearColor(0.1f, 0.15f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* the "F", unlit, flat: catches flips and R/B swaps */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(0.9f, 0.1f, 0.1f);
    glRecti(8, 20, 16, 100);
    glRecti(16, 92, 44, 100);
    glRecti(16, 60, 36, 68);

    /* a checker texture, modulated by the lighting */
    static unsigned char tex[16 * 16 * 3];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            int on = ((x / 4) ^ (y / 4)) & 1;
            unsigned char *p = tex + (y * 16 + x) * 3;
            p[0] = on ? 255 : 40;
            p[1] = on ? 230 : 160;
            p[2] = on ? 120 : 60;
        }
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat pos[] = {2, 3, 4, 0}, white[] = {1, 1, 1, 1}, spec[] = {0.6f, 0.6f, 0.6f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glTranslatef(0.4f, 0, -5);
    glRotatef(55, 1, 0.3f, 0);
    torus(1.1f, 0.45f, 32, 16);
    glFinish();

    int rc = compat_write_png(argv[1], buf, W, H);
    OSMesaDestroyContext(ctx);
    return rc == 0 ? 0 : 1;
}
