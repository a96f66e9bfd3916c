/* showcase.c - the shading lecture rendered live: sheets of panels laid out with glViewport and
 * glScissor in one framebuffer, each labeled with glBitmap text. Only OSMesa and GL 1.x calls
 * (the teapot is softgl-glut's glut_shapes.c, compiled in: plain GL too), so the same source
 * links to softgl or to Mesa's OSMesa. */
#include "showcase.h"

#include <GL/gl.h>
#include <GL/glut.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "text.h"

/* The Phong sheet's reference: the Mesa build (RENDER_REFERENCE) splits each triangle of the
 * Phong panel into 16x16 Gouraud pieces carrying the interpolated positions and normals, as the
 * image tests' Phong scenes do; the softgl build draws the triangles as they are. */
#ifdef RENDER_REFERENCE
#define IMAGE_MESA
#endif
#include "phong_refine.h"

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA /* GL_WIN_phong_shading */
#endif
#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8 /* GL 1.2 */
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#define GL_SINGLE_COLOR 0x81F9
#endif

#define PI 3.14159265358979323846

/* Layout, in pixels: a sheet is a title strip above rows of square panels, each panel with a
 * label strip under it. The canvas is as wide as the widest sheet. */
enum { PANEL = 200, LABEL_H = 20, TITLE_H = 26, CELL_H = PANEL + LABEL_H };

static const float bg[3] = {0.93f, 0.93f, 0.90f};      /* panel background: light paper */
static const float page[3] = {1, 1, 1};                /* between panels */
static const float ink[3] = {0.05f, 0.05f, 0.1f};      /* labels */
static const float title_ink[3] = {0.45f, 0.05f, 0.05f};

/* ---- geometry and state helpers ---------------------------------------------------------- */

/* A sphere of radius r centred on the origin: stacks latitude quad strips with unit normals and
 * (longitude, latitude) texture coordinates. */
static void sphere(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = PI * i / stacks - PI / 2, t1 = PI * (i + 1) / stacks - PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * PI * j / slices;
            for (int k = 1; k >= 0; k--) {
                double t = k ? t1 : t0;
                float x = (float)(cos(t) * cos(p)), y = (float)sin(t), z = (float)(-cos(t) * sin(p));
                glNormal3f(x, y, z);
                glTexCoord2f(4.0f * j / slices, 2.0f * (i + k) / stacks);
                glVertex3f(r * x, r * y, r * z);
            }
        }
        glEnd();
    }
}

/* The same sphere as explicit triangles, each drawn through pr_triangle (phong_refine.h): two
 * per latitude-longitude cell, one at the poles, counter-clockwise seen from outside. */
static void sphere_triangles(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++)
        for (int j = 0; j < slices; j++) {
            double v[4][3]; /* the cell's corners (i, j), (i, j+1), (i+1, j+1), (i+1, j) */
            for (int k = 0; k < 4; k++) {
                int ii = i + (k >= 2), jj = j + (k == 1 || k == 2);
                double t = PI * ii / stacks - PI / 2, p = 2 * PI * jj / slices;
                v[k][0] = cos(t) * cos(p), v[k][1] = sin(t), v[k][2] = -cos(t) * sin(p);
            }
            static const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (int t = 0; t < 2; t++) {
                if ((i == 0 && t == 0) || (i == stacks - 1 && t == 1))
                    continue; /* the cell's pole edge has collapsed to a point */
                double pos[3][3], nrm[3][3], col[3][4] = {{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}};
                for (int k = 0; k < 3; k++)
                    for (int c = 0; c < 3; c++) {
                        nrm[k][c] = v[tri[t][k]][c];
                        pos[k][c] = r * v[tri[t][k]][c];
                    }
                pr_triangle(pos, nrm, col);
            }
        }
}

/* The floor y = 0 over [-s, s]^2 as n x n quads (fine enough for per-vertex lighting to show a
 * positional light's fall-off), normal up, the texture repeating every 4 units. */
static void floor_grid(float s, int n)
{
    glNormal3f(0, 1, 0);
    for (int i = 0; i < n; i++) {
        float z0 = -s + 2 * s * i / n, z1 = -s + 2 * s * (i + 1) / n;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= n; j++) {
            float x = -s + 2 * s * j / n;
            glTexCoord2f(x / 4, z1 / 4);
            glVertex3f(x, 0, z1);
            glTexCoord2f(x / 4, z0 / 4);
            glVertex3f(x, 0, z0);
        }
        glEnd();
    }
}

static void material(const float diffuse[3], float rho_a, float rho_d, float rho_s, float f)
{
    GLfloat a[4] = {rho_a * diffuse[0], rho_a * diffuse[1], rho_a * diffuse[2], 1};
    GLfloat d[4] = {rho_d * diffuse[0], rho_d * diffuse[1], rho_d * diffuse[2], 1};
    GLfloat s[4] = {rho_s, rho_s, rho_s, 1};
    GLfloat e[4] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, f);
}

/* A white light at pos (eye space when the modelview is the view, as set by camera()). */
static void light(GLenum l, const float pos[4], float intensity)
{
    GLfloat zero[4] = {0, 0, 0, 1}, c[4] = {intensity, intensity, intensity, 1};
    glLightfv(l, GL_POSITION, pos);
    glLightfv(l, GL_AMBIENT, zero);
    glLightfv(l, GL_DIFFUSE, c);
    glLightfv(l, GL_SPECULAR, c);
    glEnable(l);
}

static void global_ambient(float a)
{
    GLfloat c[4] = {a, a, a, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, c);
}

/* Perspective projection (vertical fov, degrees) and a camera orbiting the point c at distance
 * dist, azimuth az and elevation el (degrees), looking at it. */
static void camera(float fov, float az, float el, float dist, const float c[3])
{
    double t = tan(fov * PI / 360) * 0.1;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-t, t, -t, t, 0.1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -dist);
    glRotatef(el, 1, 0, 0);
    glRotatef(-az, 0, 1, 0);
    glTranslatef(-c[0], -c[1], -c[2]);
}

/* The state every panel starts from: what the previous panel changed is put back. */
static void reset_state(void)
{
    glDisable(GL_LIGHTING);
    for (int i = 0; i < 8; i++)
        glDisable(GL_LIGHT0 + i);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CULL_FACE);
    glDisable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    global_ambient(0);
    glColor3f(1, 1, 1);
}

/* ---- sheet 1: the seven steps on one scene ------------------------------------------------ */

static const float teapot_col[3] = {0.85f, 0.35f, 0.15f};
static const float ball_col[3] = {0.2f, 0.45f, 0.85f};
static const float floor_col[3] = {0.75f, 0.75f, 0.7f};
static const float key_light[4] = {-2.5f, 5.0f, 3.0f, 1}; /* world space, casts the shadow */
static const float fill_light[4] = {4.0f, 2.5f, -1.0f, 1};
static GLuint checker_tex;

/* The teapot standing on the floor at x = -0.75 (GLUT's teapot of size s reaches 1.575 s / 2
 * below its origin) and the ball at x = 1.35; lit chooses whether materials are set. */
static void step_objects(int lit, int specular)
{
    glPushMatrix();
    glTranslatef(-0.75f, 0.63f, 0);
    glRotatef(-30, 0, 1, 0);
    if (lit)
        material(teapot_col, 0.2f, 0.9f, specular ? 0.7f : 0, 40);
    glutSolidTeapot(0.8);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.35f, 0.6f, 0.4f);
    if (lit)
        material(ball_col, 0.2f, 0.9f, specular ? 0.8f : 0, 60);
    sphere(0.6f, 32, 20);
    glPopMatrix();
}

/* Projection from the point light l onto the plane p . x = 0 (column-major): every point goes
 * to where the ray from the light through it meets the plane. */
static void shadow_matrix(const float p[4], const float l[4], GLfloat m[16])
{
    float d = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            m[c * 4 + r] = (r == c ? d : 0.0f) - l[r] * p[c];
}

static void make_checker(void)
{
    GLubyte img[64][64][3];
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int on = ((x / 8) ^ (y / 8)) & 1;
            img[y][x][0] = on ? 250 : 60;
            img[y][x][1] = on ? 245 : 90;
            img[y][x][2] = on ? 230 : 140;
        }
    glGenTextures(1, &checker_tex);
    glBindTexture(GL_TEXTURE_2D, checker_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
}

static const char *const step_names[7] = {"wireframe", "hidden lines removed", "flat shading",
    "smooth shading", "specular highlights", "shadows", "texture"};

static void steps_panel(int i, char *label, size_t n)
{
    static const float centre[3] = {0.2f, 0.5f, 0};
    snprintf(label, n, "%d %s", i + 1, step_names[i]);
    camera(40, 20, 25, 6.2f, centre);
    if (i <= 1) { /* line drawings, unlit */
        if (i == 1) {
            /* Hidden-line removal: fill the depth buffer with the surfaces in the background
             * colour, pushed back a little so that their own edges pass the depth test. */
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1, 1);
            glColor3fv(bg);
            floor_grid(2.5f, 8);
            step_objects(0, 0);
            glDisable(GL_POLYGON_OFFSET_FILL);
            glDepthFunc(GL_LEQUAL);
        } else {
            glDisable(GL_DEPTH_TEST);
        }
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glColor3f(0.3f, 0.3f, 0.3f);
        floor_grid(2.5f, 8);
        glColor3f(0.55f, 0.15f, 0.05f);
        step_objects(0, 0);
        return;
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE); /* the teapot's scale */
    global_ambient(0.25f);
    light(GL_LIGHT0, key_light, 0.85f);
    light(GL_LIGHT1, fill_light, 0.35f);
    glShadeModel(i == 2 ? GL_FLAT : GL_SMOOTH);
    int specular = i >= 4, shadows = i >= 5, texture = i >= 6;
    if (texture) {
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        /* Highlights added after the texture, so they stay white on dark squares (GL 1.2). */
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        while (glGetError() != GL_NO_ERROR)
            ; /* a GL 1.1 without it just modulates the highlights too */
    }
    material(floor_col, 0.3f, 0.8f, 0, 1);
    if (shadows) { /* the floor writes stencil 1 where a shadow may fall */
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    }
    floor_grid(2.5f, 24);
    if (shadows) {
        /* Each shadow pixel needs stencil 1 and increments it, so overlapping shadow polygons
         * darken the floor once. Depth writes off: the objects drawn next still cover it. */
        static const float ground[4] = {0, 1, 0, -0.002f}; /* just above the floor */
        GLfloat m[16];
        shadow_matrix(ground, key_light, m);
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        glDisable(GL_LIGHTING);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor4f(0, 0, 0, 0.45f);
        glPushMatrix();
        glMultMatrixf(m);
        step_objects(0, 0);
        glPopMatrix();
        glDisable(GL_BLEND);
        glDisable(GL_STENCIL_TEST);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_LIGHTING);
        if (texture)
            glEnable(GL_TEXTURE_2D);
    }
    step_objects(1, specular);
}

/* ---- sheets 2-4: the coefficients of the reflection model --------------------------------- */

static const float sphere_col[3] = {0.95f, 0.55f, 0.25f};
static const float light_dir[4] = {-1.0f, 1.2f, 1.5f, 0}; /* directional, upper left front */

static void one_sphere_scene(void)
{
    static const float origin[3] = {0, 0, 0};
    camera(30, 0, 0, 4.2f, origin);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, light_dir, 1);
}

static const float rho_d_values[6] = {0, 0.2f, 0.4f, 0.6f, 0.8f, 1};

static void diffuse_panel(int i, char *label, size_t n)
{
    snprintf(label, n, "rho_d = %.1f", rho_d_values[i]);
    one_sphere_scene();
    material(sphere_col, 0, rho_d_values[i], 0, 1);
    sphere(1, 64, 48);
}

static const float f_values[6] = {1, 5, 20, 50, 128, 200};
static const float rho_s_values[3] = {0.25f, 0.5f, 0.75f};
static const float spec_col[3] = {0.25f, 0.35f, 0.75f};

static void specular_panel(int i, char *label, size_t n)
{
    float f = f_values[i % 6], rs = rho_s_values[i / 6];
    snprintf(label, n, "f=%g rho_s=%.2f", f, rs);
    one_sphere_scene();
    if (f <= 128) {
        material(spec_col, 0, 0.6f, rs, f);
        sphere(1, 64, 48);
        return;
    }
    /* GL caps the exponent at 128. cos^200 = (cos^100)^2: draw the specular term alone with
     * f/2 and sqrt(rho_s), multiply the framebuffer by a second, identical pass, then add the
     * diffuse term; finally paint the background behind the sphere (depth still 1 there). */
    float half = sqrtf(rs);
    GLfloat black[4] = {0, 0, 0, 1};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    material(black, 0, 0, half, f / 2);
    sphere(1, 64, 48);
    glEnable(GL_BLEND);
    glDepthFunc(GL_LEQUAL);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    sphere(1, 64, 48);
    glBlendFunc(GL_ONE, GL_ONE);
    material(spec_col, 0, 0.6f, 0, 1);
    sphere(1, 64, 48);
    glDisable(GL_BLEND);
    glDisable(GL_LIGHTING);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3fv(bg);
    /* At window depth 0.99995: behind the sphere, in front of the cleared depth 1. */
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, 0.9999f);
    glVertex3f(1, -1, 0.9999f);
    glVertex3f(1, 1, 0.9999f);
    glVertex3f(-1, 1, 0.9999f);
    glEnd();
    glDepthMask(GL_TRUE);
    glClearColor(bg[0], bg[1], bg[2], 1);
}

static void ambient_panel(int i, char *label, size_t n)
{
    float ra = 0.1f * i;
    snprintf(label, n, "rho_a = %.1f", ra);
    one_sphere_scene();
    global_ambient(1);
    material(sphere_col, ra, 0.5f, 0, 1);
    sphere(1, 64, 48);
}

/* ---- sheet 5: kinds of light source -------------------------------------------------------- */

static void lights_panel(int i, char *label, size_t n)
{
    static const float centre[3] = {0, 0.3f, 0};
    static const float white[3] = {1, 1, 1};
    static const char *const names[7] = {"positional w=1", "directional w=0",
        "spot 30deg exp 0", "spot 30deg exp 40", "no attenuation", "linear atten.",
        "quadratic atten."};
    snprintf(label, n, "%s", names[i]);
    camera(40, 0, 55, 6.5f, centre);
    glEnable(GL_LIGHTING);
    float pos[4] = {0, 1.2f, 0, 1};
    if (i == 1)
        pos[3] = 0;
    if (i == 2 || i == 3)
        pos[1] = 2.0f;
    light(GL_LIGHT0, pos, 1);
    if (i == 2 || i == 3) {
        GLfloat down[3] = {0, -1, 0};
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, i == 3 ? 40.0f : 0.0f);
    } else {
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    }
    /* 1 / (kc + kl d + kq d^2), d the distance to the light in eye space */
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, i == 5 || i == 6 ? 0.3f : 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, i == 5 ? 0.6f : 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, i == 6 ? 0.5f : 0.0f);
    material(white, 0, 0.85f, 0, 1);
    floor_grid(5.0f, 100);
    glPushMatrix();
    glTranslatef(0.9f, 0.35f, 0.8f);
    material(ball_col, 0, 0.9f, 0.5f, 30);
    sphere(0.35f, 24, 16);
    glPopMatrix();
    if (pos[3] != 0) { /* mark the source */
        glDisable(GL_LIGHTING);
        glColor3f(1, 0.9f, 0.2f);
        glPushMatrix();
        glTranslatef(pos[0], pos[1], pos[2]);
        sphere(0.07f, 12, 8);
        glPopMatrix();
    }
}

/* ---- sheet 6: Gouraud against per-pixel Phong ---------------------------------------------- */

static int have_phong;

static void phong_panel(int i, char *label, size_t n)
{
    static const char *const names[3] = {"Gouraud 12x8", "Phong 12x8", "Gouraud 96x64 (ref.)"};
#ifdef RENDER_REFERENCE
    /* The reference build (Mesa) draws per-pixel Phong's stand-in (the refined triangles) under
     * the same label, so the two sheets compare pixel for pixel. */
    snprintf(label, n, "%s", names[i]);
#else
    snprintf(label, n, "%s%s", names[i], i == 1 && !have_phong ? " (n/a)" : "");
#endif
    one_sphere_scene();
    global_ambient(0.15f);
    material(sphere_col, 0.5f, 0.7f, 0.8f, 60);
    glEnable(GL_NORMALIZE); /* the refined pieces' normals are interpolated, not unit */
    if (i == 1 && have_phong)
        glShadeModel(GL_PHONG_WIN);
    if (i == 1) /* Phong, or in the Mesa build its refined Gouraud stand-in */
        sphere_triangles(1, 12, 8);
    else if (i == 2)
        sphere(1, 96, 64);
    else
        sphere(1, 12, 8);
}

/* ---- the sheets ---------------------------------------------------------------------------- */

struct sheet {
    const char *name;  /* --showcase NAME */
    const char *title; /* printed above the panels */
    int cols, rows;
    void (*panel)(int i, char *label, size_t n); /* draws panel i (row-major), names it */
};

static const struct sheet sheets[] = {
    {"steps", "1. Seven steps: a teapot and a sphere on a floor, two lights", 7, 1, steps_panel},
    {"diffuse", "2. Diffuse reflection coefficient rho_d", 6, 1, diffuse_panel},
    {"specular", "3. Specular exponent f (columns) against rho_s (rows)", 6, 3, specular_panel},
    {"ambient", "4. Ambient coefficient rho_a (diffuse 0.5)", 8, 1, ambient_panel},
    {"lights", "5. Positional, directional and spot sources; attenuation", 7, 1, lights_panel},
    {"phong", "6. Gouraud against per-pixel Phong on a coarse sphere", 3, 1, phong_panel},
};
enum { NSHEETS = sizeof sheets / sizeof *sheets };

void showcase_list(FILE *f)
{
    for (int i = 0; i < NSHEETS; i++)
        fprintf(f, "%-9s %s\n", sheets[i].name, sheets[i].title);
}

static int sheet_height(const struct sheet *s) { return TITLE_H + s->rows * CELL_H; }

/* Draws sheet s with its top edge at window row top of the w x h canvas. */
static void draw_sheet(const struct sheet *s, int w, int h, int top)
{
    int x0 = (w - s->cols * PANEL) / 2;
    text_draw(w, h, 8, top - TITLE_H + 8, title_ink, s->title);
    for (int i = 0; i < s->cols * s->rows; i++) {
        int px = x0 + (i % s->cols) * PANEL, py = top - TITLE_H - (i / s->cols + 1) * CELL_H + LABEL_H;
        char label[64];
        reset_state();
        glViewport(px, py, PANEL, PANEL);
        glEnable(GL_SCISSOR_TEST);
        /* one pixel of page colour between neighbours */
        glScissor(px + 1, py + 1, PANEL - 2, PANEL - 2);
        glClearColor(bg[0], bg[1], bg[2], 1);
        glClearDepth(1);
        glClearStencil(0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        s->panel(i, label, sizeof label);
        glDisable(GL_SCISSOR_TEST);
        reset_state();
        int tw = text_width(label);
        text_draw(w, h, px + (PANEL - tw) / 2, py - LABEL_H + 6, ink, label);
    }
}

int showcase_run(const struct render_opts *o)
{
    const struct sheet *only = NULL;
    if (o->showcase) {
        for (int i = 0; i < NSHEETS; i++)
            if (!strcmp(o->showcase, sheets[i].name))
                only = &sheets[i];
        if (!only) {
            fprintf(stderr, "softgl-render: --showcase %s: no such sheet; --list names them\n",
                    o->showcase);
            return 2;
        }
    }
    int w = 0, h = 0;
    for (int i = 0; i < NSHEETS; i++)
        if (!only || only == &sheets[i]) {
            if (sheets[i].cols * PANEL + 16 > w)
                w = sheets[i].cols * PANEL + 16;
            h += sheet_height(&sheets[i]);
        }
    h += 8;
    const char *out = o->output ? o->output : "showcase.png";

    /* 24 depth bits, 8 stencil bits for the planar shadows */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = malloc((size_t)w * (size_t)h * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "softgl-render: cannot create an OSMesa context of %dx%d\n", w, h);
        if (ctx)
            OSMesaDestroyContext(ctx);
        free(buf);
        return 1;
    }
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    have_phong = ext && strstr(ext, "GL_WIN_phong_shading") != NULL;
    make_checker();
    glClearColor(page[0], page[1], page[2], 1);
    glClear(GL_COLOR_BUFFER_BIT);
    int top = h - 4;
    for (int i = 0; i < NSHEETS; i++)
        if (!only || only == &sheets[i]) {
            draw_sheet(&sheets[i], w, h, top);
            top -= sheet_height(&sheets[i]);
        }
    glFinish();
    GLenum err = glGetError();
    if (err != GL_NO_ERROR)
        fprintf(stderr, "softgl-render: warning: GL error 0x%04x while drawing the showcase\n", err);
    int rc = render_write_image(out, buf, w, h);
    if (rc == 0)
        fprintf(render_note_stream(out), "wrote %s (%dx%d): %s, rendered by %s\n", out, w, h,
                only ? only->title : "the shading lecture's figures",
                (const char *)glGetString(GL_RENDERER));
    glDeleteTextures(1, &checker_tex);
    OSMesaDestroyContext(ctx);
    free(buf);
    return rc;
}
