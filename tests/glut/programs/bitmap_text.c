/* bitmap_text.c - bitmap text with the GLUT fonts: lines in GLUT_BITMAP_8_BY_13 and
 * GLUT_BITMAP_9_BY_15 placed with glRasterPos2i in a pixel-exact orthographic projection, in
 * several colours, with a box around each line sized by glutBitmapWidth. Each key typed
 * (scripted) is appended to the last line.
 *
 * The strings leave out the 10 ASCII glyphs whose shape differs between the public-domain X11
 * misc-fixed fonts softgl-glut ships and freeglut's older copies of them (' * - $ 7 B D E F `;
 * tests/glut_backend/fonts_expected.txt pins that exact set, and font_glyphs draws all 95), so
 * this comparison with freeglut checks placement, advance, colour and clipping of every other
 * glyph. */
#include <GL/glut.h>
#include <string.h>

static char typed[64] = "typed: ";

static int text_width(void *font, const char *s)
{
    int w = 0;
    for (; *s; s++)
        w += glutBitmapWidth(font, *s);
    return w;
}

/* The box in grey, then the text in `color`: glRasterPos latches the current colour. */
static void line(void *font, int x, int y, const char *s, float r, float g, float b)
{
    int w = text_width(font, s);
    glColor3f(0.4f, 0.4f, 0.5f);
    glBegin(GL_LINE_LOOP); /* on pixel centres: no rasterization freedom */
    glVertex2f(x - 2.5f, y - 4.5f);
    glVertex2f(x + w + 1.5f, y - 4.5f);
    glVertex2f(x + w + 1.5f, y + 13.5f);
    glVertex2f(x - 2.5f, y + 13.5f);
    glEnd();
    glColor3f(r, g, b);
    glRasterPos2i(x, y);
    for (; *s; s++)
        glutBitmapCharacter(font, *s);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    line(GLUT_BITMAP_8_BY_13, 10, 220, "Hello, GLUT 8x13!", 1, 1, 1);
    line(GLUT_BITMAP_9_BY_15, 10, 190, "9x15: {fox} [jumps]", 1, 0.8f, 0.2f);
    line(GLUT_BITMAP_8_BY_13, 10, 160, "0123456 89 +/=<>", 0.3f, 1, 0.4f);
    line(GLUT_BITMAP_9_BY_15, 10, 130, "ACGHIJKLMNOPQRSTUVWXYZ", 0.5f, 0.7f, 1);
    line(GLUT_BITMAP_8_BY_13, 10, 100, "the quick brown fox", 1, 0.4f, 0.4f);
    line(GLUT_BITMAP_9_BY_15, 10, 40, typed, 1, 1, 1);
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    size_t n = strlen(typed);
    if (n + 1 < sizeof typed && key >= ' ' && key < 127) {
        typed[n] = (char)key;
        typed[n + 1] = 0;
        glutPostRedisplay();
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, w, 0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("bitmap text");
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
