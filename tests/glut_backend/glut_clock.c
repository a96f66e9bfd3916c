/* glut_clock.c - a program that waits for time to pass inside its callbacks, as a benchmark-style
 * demo calibrating its load does, run on the headless virtual clock. With the argument "wait" the
 * display callback of frame step 3 draws triangles until GLUT_ELAPSED_TIME has moved 500 ms on
 * from its first reading, and timer 2 waits 20 ms the same way; without it every callback reads
 * the clock once. It prints each display's first reading, each timer's, the triangle count and
 * where the waits ended, for clock_test.sh to compare exactly. */
#include <GL/freeglut.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

/* the display callback of this frame step waits WAIT_MS (ms); timer 2, armed then, waits
 * TIMER_WAIT_MS (ms). Triangle n is drawn in cell (n % COLUMNS, n / COLUMNS) of CELL x CELL
 * pixels, so the frame shows the count: 500 cells fit the 125x100 window. */
enum { WAIT_STEP = 3, WAIT_MS = 500, TIMER_WAIT_MS = 20, CELL = 5, COLUMNS = 25 };

static int step; /* frame step: one window, so one display call per step */
static bool wait_mode;

static void timer(int value)
{
    int t0 = glutGet(GLUT_ELAPSED_TIME), t1 = t0, queries = 0;
    if (wait_mode && value == 2)
        for (; t1 - t0 < TIMER_WAIT_MS; queries++)
            t1 = glutGet(GLUT_ELAPSED_TIME);
    printf("timer %d at %d ms", value, t0);
    if (queries)
        printf(", waited until %d ms in %d more queries", t1, queries);
    printf("\n");
}

static void display(void)
{
    int t0 = glutGet(GLUT_ELAPSED_TIME);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, glutGet(GLUT_WINDOW_WIDTH), 0, glutGet(GLUT_WINDOW_HEIGHT), -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    printf("step %d: display at %d ms", step, t0);
    if (step == WAIT_STEP) {
        if (wait_mode) {
            int t1, n = 0;
            glColor3f(1, 0, 0);
            glBegin(GL_TRIANGLES);
            while ((t1 = glutGet(GLUT_ELAPSED_TIME)) - t0 < WAIT_MS) {
                int x = n % COLUMNS * CELL, y = n / COLUMNS * CELL;
                glVertex2i(x, y);
                glVertex2i(x + CELL, y);
                glVertex2i(x, y + CELL);
                n++;
            }
            glEnd();
            printf(", %d triangles until %d ms", n, t1);
        }
        /* due 50 ms after the clock as the wait left it */
        glutTimerFunc(50, timer, 2);
    }
    printf("\n");
    glutSwapBuffers();
    step++;
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    wait_mode = argc > 1 && strcmp(argv[1], "wait") == 0;
    printf("before the loop: %d ms\n", glutGet(GLUT_ELAPSED_TIME));
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(COLUMNS * CELL, 100);
    glutCreateWindow("clock");
    glutDisplayFunc(display);
    glutTimerFunc(100, timer, 1);
    glutMainLoop();
    return 0;
}
