/* picking.c - the Red Book's pick square: a 3 x 3 board of squares; a "click" (the 'p' key, or
 * a left mouse press) at a scripted window position renders the board in GL_SELECT mode
 * through gluPickMatrix, reads the hit records, and toggles the colour of the square hit.
 * 'n' moves the pick position to the next square. */
#include <GL/glut.h>

static int board[3][3];
static int pick_x = 40, pick_y = 40; /* window coordinates, y down as in GLUT callbacks */

static void draw_squares(GLenum mode)
{
    for (int i = 0; i < 3; i++) {
        if (mode == GL_SELECT)
            glLoadName((GLuint)i);
        for (int j = 0; j < 3; j++) {
            if (mode == GL_SELECT)
                glPushName((GLuint)j);
            glColor3f(i / 3.0f + 0.2f, j / 3.0f + 0.2f, board[i][j] ? 1.0f : 0.2f);
            glRecti(i, j, i + 1, j + 1);
            if (mode == GL_SELECT)
                glPopName();
        }
    }
}

static void process_hits(GLint hits, const GLuint *buf)
{
    const GLuint *p = buf;
    for (GLint h = 0; h < hits; h++) {
        GLuint names = *p++;
        p += 2; /* z min, z max */
        if (names == 2 && p[0] < 3 && p[1] < 3)
            board[p[0]][p[1]] ^= 1;
        p += names;
    }
}

static void pick(int x, int y)
{
    GLuint buf[64];
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(64, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5, 5, viewport);
    gluOrtho2D(0, 3, 0, 3);
    draw_squares(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    process_hits(glRenderMode(GL_RENDER), buf);
    glutPostRedisplay();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    draw_squares(GL_RENDER);
    glutSwapBuffers();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN)
        pick(x, y);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    if (key == 'p') {
        pick(pick_x, pick_y);
    } else if (key == 'n') {
        pick_x = (pick_x + 85) % 255;
        pick_y = (pick_y + 170) % 255;
        glutPostRedisplay();
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 3, 0, 3);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(255, 255);
    glutCreateWindow("picking");
    glClearColor(0, 0, 0, 1);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
