/* model.h - a model file imported through assimp and drawn with GL 1.x (model.c), shared by
 * softgl-render MODEL (model_render.c) and softgl-view (tools/view). */
#ifndef SGL_RENDER_MODEL_H
#define SGL_RENDER_MODEL_H

#include "options.h"

#define MODEL_DEFAULT_AZIMUTH 30 /* degrees: the orbit camera without --view */

struct model; /* opaque: the imported scene, its GL index arrays, textures and bounds */

/* The light terms a draw adds up (model_view.terms), for --passes. */
enum model_term {
    MODEL_TERM_AMBIENT = 1,  /* global and per-light ambient, and the material's emission */
    MODEL_TERM_DIFFUSE = 2,
    MODEL_TERM_SPECULAR = 4,
    MODEL_TERM_ALL = 7,
    MODEL_TERM_SHADOW = 8    /* alone: white where the key light reaches, black in its shadow */
};

/* How a frame is drawn: everything that softgl-render's options and softgl-view's keys set. */
struct model_view {
    enum render_shading shading;
    enum render_projection projection;
    float azimuth, elevation; /* orbit camera, degrees (0,0 looks down -z from +z) */
    float zoom;               /* orbit distance factor; 1 frames the bounding sphere */
    float fov;                /* vertical field of view, degrees */
    int file_camera;          /* use the file's first camera, when it has one */
    int nlights;              /* user lights (eye space); 0: the file's lights or three-point */
    float lights[RENDER_MAX_LIGHTS][4];
    unsigned lights_off;      /* bit i switches light i off (softgl-view's keys) */
    float background[4];
    int texture, shadows, cull;
    unsigned terms;           /* enum model_term bits; MODEL_TERM_ALL normally */
};

/* Caps the process's address space (physical memory, at most 8 GiB; not under ASan) so that a
 * broken file whose header asks assimp for absurd amounts of memory fails to import instead of
 * filling memory; model_load's child process inherits the cap. Call once before model_load. */
void model_limit_memory(void);
/* Imports path: first in a child process with a time limit (60 s, SOFTGL_IMPORT_TIMEOUT) and
 * no core file, so that a file assimp crashes or hangs on is a failure like any other, then,
 * once the child succeeded, in this process. Call it before any thread or window exists (it
 * forks). On failure prints one line "prog: path: reason" and returns NULL. */
struct model *model_load(const char *prog, const char *path);
/* Decodes and uploads the textures; needs the GL context current. Returns 0, or 1 after one
 * line naming the texture file and why (missing or unsupported ones only warn). */
int model_load_textures(struct model *m);
void model_free(struct model *m);
/* For tests/fuzz: a model of a scene the caller built in memory and keeps (model_free leaves
 * it alone), checked as model_load checks an imported one; NULL if it has no meshes or is too
 * large to frame (a message said so). */
struct aiScene;
struct model *model_from_scene(const char *prog, const char *path, const struct aiScene *scene);

unsigned long model_triangles(const struct model *m); /* drawn per frame */
int model_light_count(const struct model *m, const struct model_view *v); /* lights in use */

/* The view softgl-render's options describe, for turntable azimuth az (degrees). */
void model_view_from_opts(struct model_view *v, const struct render_opts *o, float az);

/* Draws one frame into the current w x h framebuffer (viewport, clear, camera, lights,
 * shadows) and leaves the GL state as it found it apart from the buffers. With shadows or
 * MODEL_TERM_SHADOW the framebuffer must have a depth buffer; the shadow map is rendered into
 * it first (GL 1.x has no offscreen targets) and copied to a depth texture. */
void model_draw(struct model *m, const struct model_view *v, int w, int h);

#endif
