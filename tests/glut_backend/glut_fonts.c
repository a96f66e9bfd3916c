/* glut_fonts.c - draws every character of the 8x13 and 9x15 bitmap fonts with
 * glutBitmapCharacter in a 16x16 grid per font (cell origin at x = 20 + 20 * (c % 16),
 * y = 20 + 24 * (c / 16) + 400 * font, GL window coordinates), and a two-line glutBitmapString
 * starting at (20, 830),
 * reads the window back and writes it as a binary PPM (argv[1]); prints the font metrics and the
 * raster positions text leaves behind. Built unchanged against softgl-glut and freeglut + Mesa, so
 * the test can compare both glyph by glyph. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

#define W 360
#define H 860

static const char *out_path;

static void display(void)
{
    void *fonts[2] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15};
    glClearColor(0, 0, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 0);
    for (int f = 0; f < 2; f++) {
        printf("font %d: width('A') %d width(0) %d height %d length(\"ab\\ncde\") %d\n", f,
               glutBitmapWidth(fonts[f], 'A'), glutBitmapWidth(fonts[f], 0),
               glutBitmapHeight(fonts[f]),
               glutBitmapLength(fonts[f], (const unsigned char *)"ab\ncde"));
        for (int c = 0; c < 256; c++) {
            glRasterPos2i(20 + (c % 16) * 20, 20 + (c / 16) * 24 + f * 400);
            glutBitmapCharacter(fonts[f], c);
            if (c == 0 || c == 'A' || c == 255) {
                GLfloat rp[4];
                glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
                printf("  after %d: %g %g\n", c, rp[0], rp[1]);
            }
        }
    }
    glRasterPos2i(20, 830);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"Hi\nthere");
    GLfloat rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    printf("after string: %g %g\n", rp[0], rp[1]);
    glFinish();
    static unsigned char px[W * H * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, px);
    FILE *o = fopen(out_path, "wb");
    if (!o) {
        perror(out_path);
        exit(2);
    }
    fprintf(o, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--)
        fwrite(px + (size_t)y * W * 3, 1, W * 3, o);
    fclose(o);
    fflush(stdout);
    exit(0);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: glut_fonts OUT.ppm\n");
        return 2;
    }
    out_path = argv[1];
    glutInitWindowSize(W, H);
    glutInitWindowPosition(0, 0);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutCreateWindow("glut_fonts");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
