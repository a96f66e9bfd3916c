/* tex_quadric.c - a textured GLU quadric: a checkerboard texture (built in memory, GL_NEAREST,
 * GL_MODULATE with lighting) on a gluSphere and a gluCylinder with generated texture
 * coordinates (gluQuadricTexture). */
#include <GL/glut.h>

#define CHECK 64
static GLubyte image[CHECK][CHECK][4];
static GLUquadric *quad;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0, 1, 5, 0, 0, 0, 0, 1, 0);
    glPushMatrix();
    glTranslatef(-0.9f, 0, 0);
    glRotatef(-70, 1, 0, 0);
    gluSphere(quad, 0.9, 24, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.1f, -0.8f, 0);
    glRotatef(-90, 1, 0, 0);
    gluCylinder(quad, 0.6, 0.3, 1.6, 20, 4);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    static const GLfloat pos[] = {1, 1, 2, 0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("textured quadric");
    for (int i = 0; i < CHECK; i++)
        for (int j = 0; j < CHECK; j++) {
            int c = ((i & 8) == 0) ^ ((j & 8) == 0);
            image[i][j][0] = (GLubyte)(c ? 255 : 40);
            image[i][j][1] = (GLubyte)(c ? 230 : 60);
            image[i][j][2] = (GLubyte)(c ? 120 : 200);
            image[i][j][3] = 255;
        }
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK, CHECK, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    gluQuadricTexture(quad, GL_TRUE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
