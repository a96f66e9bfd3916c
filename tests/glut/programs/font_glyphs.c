/* font_glyphs.c - every printable character (32..126) of GLUT_BITMAP_8_BY_13 and
 * GLUT_BITMAP_9_BY_15 on a 12 x 18 pixel grid, white on black: any glyph, origin or advance
 * that differs from freeglut's shows in its own cell. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    for (int f = 0; f < 2; f++)
        for (int c = 32; c < 127; c++) {
            int k = c - 32, x = 2 + (k % 16) * 12, y = 4 + (k / 16) * 18 + f * 110;
            glRasterPos2i(x, y);
            glutBitmapCharacter(f ? GLUT_BITMAP_9_BY_15 : GLUT_BITMAP_8_BY_13, c);
        }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, w, 0, h);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(200, 220);
    glutCreateWindow("glyphs");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
