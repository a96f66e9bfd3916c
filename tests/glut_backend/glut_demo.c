/* glut_demo.c - the GLUT program the backend tests drive: its frame shows its input state, and it
 * logs every callback on stdout, so a test can check both what was delivered and what was drawn.
 *   background: black, turned red / green / blue by the keys r, g, b;
 *   a white square, 20% of the window, moved by the arrow keys (tenths of the window);
 *   a yellow bar along the bottom-left edge whose length counts the mouse clicks;
 *   a magenta marker in the top-left corner (catches vertical flips).
 * The drawing depends only on that state and the window size, never on time, so a frame in a
 * real window can be compared with the headless frame of the same state. Timers fire every 50
 * ms and are logged with GLUT_ELAPSED_TIME; q or Esc leaves the main loop.
 * Arguments (after GLUT's own): [number of timer ticks [initial width height [single]]]; with
 * "single" the window is single-buffered and display ends with glFlush instead of a swap. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static float bg[3];
static int sx = 4, sy = 4, clicks, ticks;
static int max_ticks = 4;
static int single;

static void display(void)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    glClearColor(bg[0], bg[1], bg[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glRecti(sx * w / 10, sy * h / 10, sx * w / 10 + w / 5, sy * h / 10 + h / 5);
    glColor3f(1, 1, 0);
    glRecti(0, 0, 6 + clicks * 10, 4);
    glColor3f(1, 0, 1);
    glRecti(0, h - 6, 6, h);
    if (single)
        glFlush();
    else
        glutSwapBuffers();
    printf("display %dx%d\n", w, h);
    fflush(stdout);
}

static void reshape(int w, int h)
{
    printf("reshape %d %d\n", w, h);
    fflush(stdout);
    glViewport(0, 0, w, h);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    printf("key %d mods %d\n", key, glutGetModifiers());
    fflush(stdout);
    switch (key) {
    case 'r': bg[0] = 1; bg[1] = bg[2] = 0; break;
    case 'g': bg[1] = 1; bg[0] = bg[2] = 0; break;
    case 'b': bg[2] = 1; bg[0] = bg[1] = 0; break;
    case 'q': case 27: glutLeaveMainLoop(); return;
    default: break;
    }
    glutPostRedisplay();
}

static void keyboard_up(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    printf("key up %d\n", key);
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    printf("special %d\n", key);
    fflush(stdout);
    switch (key) {
    case GLUT_KEY_LEFT: if (sx > 0) sx--; break;
    case GLUT_KEY_RIGHT: if (sx < 8) sx++; break;
    case GLUT_KEY_UP: if (sy < 8) sy++; break;
    case GLUT_KEY_DOWN: if (sy > 0) sy--; break;
    default: break;
    }
    glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    printf("mouse %d %s %d %d\n", button, state == GLUT_DOWN ? "down" : "up", x, y);
    fflush(stdout);
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN)
        clicks++;
    glutPostRedisplay();
}

static void motion(int x, int y)
{
    printf("motion %d %d\n", x, y);
    fflush(stdout);
}

static void passive(int x, int y)
{
    printf("passive %d %d\n", x, y);
    fflush(stdout);
}

static void timer(int value)
{
    printf("timer %d at %d\n", value, glutGet(GLUT_ELAPSED_TIME));
    fflush(stdout);
    if (++ticks < max_ticks)
        glutTimerFunc(50, timer, value + 1);
}

static void visibility(int state)
{
    printf("visibility %d\n", state);
    fflush(stdout);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc > 1)
        max_ticks = atoi(argv[1]);
    glutInitWindowSize(argc > 3 ? atoi(argv[2]) : 160, argc > 3 ? atoi(argv[3]) : 120);
    /* a position on the screen: without one freeglut puts the window at (-1, -1) on a display
     * without a window manager, one pixel row and column off the screen */
    glutInitWindowPosition(30, 40);
    single = argc > 4 && strcmp(argv[4], "single") == 0;
    glutInitDisplayMode(GLUT_RGB | (single ? GLUT_SINGLE : GLUT_DOUBLE) | GLUT_DEPTH);
    glutCreateWindow("glut_demo");
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutVisibilityFunc(visibility);
    glutTimerFunc(50, timer, 1);
    glutMainLoop();
    printf("main loop returned\n");
    return 0;
}
