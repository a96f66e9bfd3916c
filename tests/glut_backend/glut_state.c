/* glut_state.c - GLUT bookkeeping in the headless backend, logged for an exact comparison with
 * glut_state.expected: menus (entries, submenus, changes, removal, destruction), two windows and the
 * current window, window size / position / full screen / hide and show requests, titles,
 * glutGetModifiers outside a callback, timers of equal due time firing in creation order, a
 * 0 ms timer re-armed from its callback firing once per frame step, the idle callback, and the
 * frames of the second window written with a -w2 suffix, and the close callbacks run when
 * glutMainLoop returns. */
#include <GL/freeglut.h>
#include <stdio.h>

static int win1, win2, idles, zero_timer_fires;

static void display1(void)
{
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    printf("display 1: %dx%d at %d ms\n", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT),
           glutGet(GLUT_ELAPSED_TIME));
}

static void display2(void)
{
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    printf("display 2: current %d\n", glutGetWindow());
}

static void reshape(int w, int h)
{
    printf("reshape %d: %d %d\n", glutGetWindow(), w, h);
    glViewport(0, 0, w, h);
}

static void menu(int value)
{
    printf("menu %d\n", value);
}

static void timer(int v)
{
    printf("timer %d at %d\n", v, glutGet(GLUT_ELAPSED_TIME));
    if (v == 3) { /* full screen and back between frames */
        glutSetWindow(win1);
        glutFullScreen();
        printf("full screen requested: %dx%d\n", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    }
    if (v == 4) {
        glutSetWindow(win1);
        glutLeaveFullScreen();
        glutHideWindow();
        glutSetWindow(win2);
        glutPositionWindow(7, 8);
        printf("window 2 at %d %d\n", glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y));
    }
}

static void zero_timer(int v)
{
    if (++zero_timer_fires < 3)
        glutTimerFunc(0, zero_timer, v);
    printf("zero timer %d at %d\n", zero_timer_fires, glutGet(GLUT_ELAPSED_TIME));
}

static void close_cb(void)
{
    printf("close %d\n", glutGetWindow());
}

static void idle(void)
{
    idles++;
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    printf("elapsed before the loop %d, modifiers outside a callback %d\n",
           glutGet(GLUT_ELAPSED_TIME), glutGetModifiers());
    printf("screen %dx%d (%dx%d mm)\n", glutGet(GLUT_SCREEN_WIDTH), glutGet(GLUT_SCREEN_HEIGHT),
           glutGet(GLUT_SCREEN_WIDTH_MM), glutGet(GLUT_SCREEN_HEIGHT_MM));
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(40, 30);
    win1 = glutCreateWindow("one");
    glutDisplayFunc(display1);
    glutReshapeFunc(reshape);
    glutCloseFunc(close_cb);
    int sub = glutCreateMenu(menu);
    glutAddMenuEntry("a", 1);
    glutAddMenuEntry("b", 2);
    int top = glutCreateMenu(menu);
    glutAddMenuEntry("c", 3);
    glutAddSubMenu("sub", sub);
    glutAddMenuEntry("d", 4);
    printf("menus %d %d, current %d with %d items\n", sub, top, glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS));
    glutChangeToMenuEntry(2, "e", 5);
    glutRemoveMenuItem(1);
    printf("after change and remove: %d items\n", glutGet(GLUT_MENU_NUM_ITEMS));
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutSetMenu(sub);
    printf("current menu %d with %d items\n", glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS));
    glutDestroyMenu(sub);
    printf("after destroy: current menu %d\n", glutGetMenu());
    glutInitWindowSize(20, 10);
    win2 = glutCreateWindow("two");
    glutSetWindowTitle("two, renamed");
    glutDisplayFunc(display2);
    glutReshapeFunc(reshape);
    glutCloseFunc(close_cb);
    printf("windows %d %d, current %d\n", win1, win2, glutGetWindow());
    glutSetWindow(win1);
    glutReshapeWindow(50, 40);
    printf("current %d, size now %dx%d\n", glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    glutTimerFunc(30, timer, 2);
    glutTimerFunc(20, timer, 1);
    glutTimerFunc(30, timer, 3);
    glutTimerFunc(60, timer, 4);
    glutTimerFunc(0, zero_timer, 0);
    glutIdleFunc(idle);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutMainLoop();
    printf("main loop returned after %d idle calls\n", idles);
    return 0;
}
