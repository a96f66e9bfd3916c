/* model.c - softgl-render MODEL: imports any file assimp reads, walks its node hierarchy with
 * the GL matrix stack, draws its meshes as vertex arrays with GL materials and textures, and
 * frames it with the file's camera and lights or with a bounding sphere and three-point light. */
/* clock_gettime and isatty (POSIX), hidden by -std=c11 otherwise */
#define _POSIX_C_SOURCE 200809L

#include "model.h"

#include "image.h"
#include "image_load.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA /* GL_WIN_phong_shading: softgl's per-pixel lighting */
#endif

#define PI 3.14159265358979323846
#define DEFAULT_WIDTH 800
#define DEFAULT_HEIGHT 600

/* Vertex arrays point straight into assimp's arrays, which holds only for a float build. */
_Static_assert(sizeof(struct aiVector3D) == 3 * sizeof(float), "assimp built with double ai_real");
_Static_assert(sizeof(struct aiColor4D) == 4 * sizeof(float), "assimp built with double ai_real");

/* One mesh's faces split by primitive (assimp's triangulation leaves points and lines alone),
 * as GL index arrays built once at load time. */
struct mesh_gl {
    GLuint *tri, *line, *point;
    unsigned ntri, nline, npoint; /* index counts (3, 2 and 1 per face) */
};

struct model {
    const char *path;            /* the file, for messages */
    const struct aiScene *scene; /* owned: aiReleaseImport */
    struct mesh_gl *meshes;      /* scene->mNumMeshes */
    GLuint *textures;            /* per material: its diffuse texture, 0 if none */
    float center[3], radius;     /* bounding sphere in world (root node) coordinates */
    unsigned long triangles;     /* drawn per frame, for -v */
};

/* ---- loading ---- */

static int build_indices(struct model *m)
{
    const struct aiScene *s = m->scene;
    m->meshes = calloc(s->mNumMeshes, sizeof *m->meshes);
    if (!m->meshes)
        return 1;
    for (unsigned i = 0; i < s->mNumMeshes; i++) {
        const struct aiMesh *mesh = s->mMeshes[i];
        struct mesh_gl *g = &m->meshes[i];
        unsigned n[4] = {0, 0, 0, 0};
        for (unsigned f = 0; f < mesh->mNumFaces; f++)
            if (mesh->mFaces[f].mNumIndices >= 1 && mesh->mFaces[f].mNumIndices <= 3)
                n[mesh->mFaces[f].mNumIndices]++;
        g->point = malloc((n[1] + 1) * sizeof(GLuint));
        g->line = malloc((2 * n[2] + 1) * sizeof(GLuint));
        g->tri = malloc((3 * n[3] + 1) * sizeof(GLuint));
        if (!g->point || !g->line || !g->tri)
            return 1;
        for (unsigned f = 0; f < mesh->mNumFaces; f++) {
            const struct aiFace *face = &mesh->mFaces[f];
            GLuint *dst = face->mNumIndices == 3   ? g->tri + g->ntri
                          : face->mNumIndices == 2 ? g->line + g->nline
                          : face->mNumIndices == 1 ? g->point + g->npoint
                                                   : NULL;
            if (!dst) /* a polygon assimp could not triangulate: skipped */
                continue;
            for (unsigned k = 0; k < face->mNumIndices; k++)
                dst[k] = face->mIndices[k];
            *(face->mNumIndices == 3 ? &g->ntri : face->mNumIndices == 2 ? &g->nline : &g->npoint) +=
                face->mNumIndices;
        }
        m->triangles += g->ntri / 3;
    }
    return 0;
}

/* aiMatrix4x4 is row-major with the translation in a4, b4, c4; GL wants column-major. */
static void to_gl(const struct aiMatrix4x4 *a, GLfloat m[16])
{
    const float r[16] = {a->a1, a->a2, a->a3, a->a4, a->b1, a->b2, a->b3, a->b4,
                         a->c1, a->c2, a->c3, a->c4, a->d1, a->d2, a->d3, a->d4};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            m[4 * j + i] = r[4 * i + j];
}

/* p' = M p for a column-major M and a point (w = 1) or direction (w = 0). */
static void xform(const GLfloat m[16], const float p[3], float w, float out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i] * w;
}

static void mul(const GLfloat a[16], const GLfloat b[16], GLfloat out[16])
{
    GLfloat r[16];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            float s = 0;
            for (int k = 0; k < 4; k++)
                s += a[4 * k + i] * b[4 * j + k];
            r[4 * j + i] = s;
        }
    memcpy(out, r, sizeof r);
}

/* Visits every vertex reached through the hierarchy in world space (a mesh instanced by two
 * nodes counts twice), leaving out non-finite coordinates (broken files). With r2 NULL it grows
 * the box lo..hi, else it raises *r2 to the largest squared distance from centre c. */
static void bounds_node(const struct aiScene *s, const struct aiNode *node, const GLfloat parent[16],
                        float lo[3], float hi[3], const float c[3], float *r2)
{
    GLfloat local[16], world[16];
    to_gl(&node->mTransformation, local);
    mul(parent, local, world);
    for (unsigned i = 0; i < node->mNumMeshes; i++) {
        if (node->mMeshes[i] >= s->mNumMeshes)
            continue;
        const struct aiMesh *mesh = s->mMeshes[node->mMeshes[i]];
        for (unsigned v = 0; v < mesh->mNumVertices; v++) {
            float p[3] = {mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z}, q[3];
            xform(world, p, 1, q);
            if (!isfinite(q[0]) || !isfinite(q[1]) || !isfinite(q[2]))
                continue;
            if (r2) {
                float d[3] = {q[0] - c[0], q[1] - c[1], q[2] - c[2]};
                *r2 = fmaxf(*r2, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                continue;
            }
            for (int k = 0; k < 3; k++) {
                lo[k] = fminf(lo[k], q[k]);
                hi[k] = fmaxf(hi[k], q[k]);
            }
        }
    }
    for (unsigned i = 0; i < node->mNumChildren; i++)
        bounds_node(s, node->mChildren[i], world, lo, hi, c, r2);
}

/* The bounding sphere: centred on the box, through the farthest vertex. Not the smallest
 * sphere, but at most sqrt(3) times it and usually close, which framing only shows as margin. */
static void compute_bounds(struct model *m)
{
    static const GLfloat identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    bounds_node(m->scene, m->scene->mRootNode, identity, lo, hi, NULL, NULL);
    if (!(lo[0] <= hi[0])) { /* no finite vertex: frame the unit sphere */
        m->center[0] = m->center[1] = m->center[2] = 0;
        m->radius = 1;
        return;
    }
    for (int k = 0; k < 3; k++)
        m->center[k] = 0.5f * (lo[k] + hi[k]);
    float r2 = 0;
    bounds_node(m->scene, m->scene->mRootNode, identity, lo, hi, m->center, &r2);
    /* A single point gets a unit radius so the view is defined. */
    m->radius = r2 > 0 ? sqrtf(r2) : 1;
}

/* Where a texture file names its image: relative to the model's directory unless absolute;
 * Windows separators (common in OBJ/MTL and 3DS files) become '/'. */
static void texture_path(const char *model, const char *tex, char *out, size_t size)
{
    char rel[1024];
    snprintf(rel, sizeof rel, "%s", tex);
    for (char *c = rel; *c; c++)
        if (*c == '\\')
            *c = '/';
    const char *slash = strrchr(model, '/');
    if (rel[0] == '/' || !slash)
        snprintf(out, size, "%s", rel);
    else
        snprintf(out, size, "%.*s/%s", (int)(slash - model), model, rel);
}

/* The embedded texture a material path names: "*N" indexes scene->mTextures, other names
 * match an embedded texture's file name (glTF binary and FBX do both). */
static const struct aiTexture *embedded(const struct aiScene *s, const char *name)
{
    if (name[0] == '*') {
        char *end;
        unsigned long i = strtoul(name + 1, &end, 10);
        return *end == '\0' && i < s->mNumTextures ? s->mTextures[i] : NULL;
    }
    for (unsigned i = 0; i < s->mNumTextures; i++)
        if (strcmp(s->mTextures[i]->mFilename.data, name) == 0)
            return s->mTextures[i];
    return NULL;
}

/* Decodes one embedded texture: compressed file data (mHeight == 0, mWidth bytes) or raw
 * BGRA texels. */
static int decode_embedded(const struct aiTexture *t, struct sgl_image *img, char *err, size_t n)
{
    if (t->mHeight == 0)
        return sgl_image_decode((const unsigned char *)t->pcData, t->mWidth, img, err, n);
    if (t->mWidth > 16384 || t->mHeight > 16384) {
        snprintf(err, n, "embedded texture %ux%u too large", t->mWidth, t->mHeight);
        return 1;
    }
    img->width = (int)t->mWidth;
    img->height = (int)t->mHeight;
    img->rgba = malloc((size_t)t->mWidth * t->mHeight * 4);
    if (!img->rgba) {
        snprintf(err, n, "out of memory");
        return 1;
    }
    for (size_t i = 0; i < (size_t)t->mWidth * t->mHeight; i++) {
        img->rgba[4 * i] = t->pcData[i].r;
        img->rgba[4 * i + 1] = t->pcData[i].g;
        img->rgba[4 * i + 2] = t->pcData[i].b;
        img->rgba[4 * i + 3] = t->pcData[i].a;
    }
    return 0;
}

/* Uploads an image as a mipmapped, repeating texture. Image rows are top-down while assimp's
 * texture coordinates put v = 0 at the bottom (it converts glTF's top-left origin), so rows
 * are flipped to GL's bottom-up order. gluBuild2DMipmaps rescales any size to a power of two. */
static GLuint upload(struct sgl_image *img)
{
    size_t row = (size_t)img->width * 4;
    unsigned char tmp[4 * 1024];
    for (int y = 0; y < img->height / 2; y++) {
        unsigned char *a = img->rgba + (size_t)y * row;
        unsigned char *b = img->rgba + (size_t)(img->height - 1 - y) * row;
        for (size_t off = 0; off < row; off += sizeof tmp) {
            size_t k = row - off < sizeof tmp ? row - off : sizeof tmp;
            memcpy(tmp, a + off, k);
            memcpy(a + off, b + off, k);
            memcpy(b + off, tmp, k);
        }
    }
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, img->width, img->height, GL_RGBA, GL_UNSIGNED_BYTE,
                      img->rgba);
    glBindTexture(GL_TEXTURE_2D, 0);
    return tex;
}

/* Every material's first diffuse texture, decoded and uploaded (needs the GL context). A
 * texture file that exists but does not decode is bad input and fails the render; one that is
 * missing (test models name a path on the exporter's disk) or in a format libpng and libjpeg
 * do not read is reported on one line and the material is drawn untextured. A name that does
 * not resolve next to the model is retried as its base name there. */
static int load_textures(struct model *m)
{
    const struct aiScene *s = m->scene;
    m->textures = calloc(s->mNumMaterials ? s->mNumMaterials : 1, sizeof *m->textures);
    if (!m->textures) {
        fprintf(stderr, "softgl-render: %s: out of memory\n", m->path);
        return 1;
    }
    for (unsigned i = 0; i < s->mNumMaterials; i++) {
        struct aiString name;
        if (aiGetMaterialTexture(s->mMaterials[i], aiTextureType_DIFFUSE, 0, &name, NULL, NULL,
                                 NULL, NULL, NULL, NULL) != aiReturn_SUCCESS || name.length == 0)
            continue;
        struct sgl_image img;
        char err[256], file[2048];
        const struct aiTexture *t = embedded(s, name.data);
        int rc;
        if (t) {
            snprintf(file, sizeof file, "%s (embedded texture %s)", m->path, name.data);
            rc = decode_embedded(t, &img, err, sizeof err);
        } else {
            texture_path(m->path, name.data, file, sizeof file);
            rc = sgl_image_load(file, &img, err, sizeof err);
            const char *base = strrchr(file, '/');
            if (rc == SGL_IMAGE_MISSING && base) {
                char alt[2048], alt_err[256];
                texture_path(m->path, base + 1, alt, sizeof alt);
                int alt_rc = strcmp(alt, file) != 0
                                 ? sgl_image_load(alt, &img, alt_err, sizeof alt_err)
                                 : SGL_IMAGE_MISSING;
                if (alt_rc != SGL_IMAGE_MISSING) { /* found there: its result counts */
                    rc = alt_rc;
                    snprintf(file, sizeof file, "%s", alt);
                    snprintf(err, sizeof err, "%s", alt_err);
                }
            }
        }
        if (rc == SGL_IMAGE_MISSING || rc == SGL_IMAGE_UNSUPPORTED) {
            fprintf(stderr, "softgl-render: %s: texture %s: %s; drawn without it\n", m->path,
                    file, err);
            continue;
        }
        if (rc) {
            fprintf(stderr, "softgl-render: %s: texture %s: %s\n", m->path, file, err);
            sgl_image_free(&img);
            return 1;
        }
        m->textures[i] = upload(&img);
        sgl_image_free(&img);
    }
    return 0;
}

/* Imports the file. Missing files are caught before assimp so the message is the system's;
 * assimp's own message (one line, stripped of its newline) says why it rejected a file. */
static int load_model(struct model *m, const char *path)
{
    memset(m, 0, sizeof *m);
    m->path = path;
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "softgl-render: %s: %s\n", path, strerror(errno));
        return 1;
    }
    fclose(f);
    unsigned flags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                     aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                     aiProcess_ValidateDataStructure | aiProcess_FindInvalidData;
    m->scene = aiImportFile(path, flags);
    if (!m->scene) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", aiGetErrorString());
        for (char *c = msg; *c; c++)
            if (*c == '\n' || *c == '\r')
                *c = ' ';
        size_t n = strlen(msg);
        while (n && msg[n - 1] == ' ')
            msg[--n] = '\0';
        fprintf(stderr, "softgl-render: %s: assimp cannot import it: %s%s\n", path,
                strstr(msg, "bad_alloc") ? "it asks for more memory than there is, " : "",
                n ? msg : "unknown error");
        return 1;
    }
    if ((m->scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !m->scene->mRootNode ||
        m->scene->mNumMeshes == 0) {
        fprintf(stderr, "softgl-render: %s: the file holds no meshes to render\n", path);
        return 1;
    }
    if (build_indices(m)) {
        fprintf(stderr, "softgl-render: %s: out of memory\n", path);
        return 1;
    }
    compute_bounds(m);
    return 0;
}

static void free_model(struct model *m)
{
    if (m->meshes)
        for (unsigned i = 0; i < m->scene->mNumMeshes; i++) {
            free(m->meshes[i].tri);
            free(m->meshes[i].line);
            free(m->meshes[i].point);
        }
    free(m->meshes);
    free(m->textures);
    if (m->scene)
        aiReleaseImport(m->scene);
}

/* ---- camera and lights ---- */

static const struct aiNode *find_node(const struct aiNode *n, const struct aiString *name)
{
    if (strcmp(n->mName.data, name->data) == 0)
        return n;
    for (unsigned i = 0; i < n->mNumChildren; i++) {
        const struct aiNode *r = find_node(n->mChildren[i], name);
        if (r)
            return r;
    }
    return NULL;
}

/* A node's transform to world space: the product of its ancestors' transforms. */
static void node_world(const struct aiNode *n, GLfloat out[16])
{
    static const GLfloat identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    memcpy(out, identity, sizeof identity);
    for (; n; n = n->mParent) {
        GLfloat local[16];
        to_gl(&n->mTransformation, local);
        mul(local, out, out);
    }
}

/* The file's first camera, when there is one and the user did not ask for an orbit view or a
 * turntable. Sets both matrices; returns 0 if the file has no usable camera. */
static int file_camera(const struct model *m, const struct render_opts *o, int w, int h)
{
    const struct aiScene *s = m->scene;
    if (s->mNumCameras == 0 || o->view_set || o->frames > 0)
        return 0;
    const struct aiCamera *c = s->mCameras[0];
    const struct aiNode *n = find_node(s->mRootNode, &c->mName);
    GLfloat world[16];
    node_world(n, world);
    /* assimp's glTF 2 importer (5.x, assimp issue #5054) copies the camera node's translation
     * into mPosition, which is meant to be relative to the node, and stores glTF's vertical
     * field of view times the aspect ratio as mHorizontalFOV, a full angle; undo both. */
    const char *ext = strrchr(m->path, '.');
    int gltf = ext && (strcasecmp(ext, ".gltf") == 0 || strcasecmp(ext, ".glb") == 0);
    float pos[3] = {c->mPosition.x, c->mPosition.y, c->mPosition.z};
    if (gltf)
        pos[0] = pos[1] = pos[2] = 0;
    float look[3] = {c->mLookAt.x, c->mLookAt.y, c->mLookAt.z};
    float up[3] = {c->mUp.x, c->mUp.y, c->mUp.z}, eye[3], dir[3], wup[3];
    xform(world, pos, 1, eye);
    xform(world, look, 0, dir);
    xform(world, up, 0, wup);
    double aspect = (double)w / h;
    /* assimp's mHorizontalFOV is the half angle, in radians, across the width. */
    double hfov = c->mHorizontalFOV > 0 && c->mHorizontalFOV < PI / 2 ? c->mHorizontalFOV
                                                                        : 0.4;
    double fovy = 2 * atan(tan(hfov) / aspect) * 180 / PI;
    if (gltf && c->mAspect > 0)
        fovy = c->mHorizontalFOV / c->mAspect * 180 / PI;
    if (!(fovy >= 1 && fovy <= 170)) /* a degenerate or absurd camera: a normal lens */
        fovy = 40;
    double znear = c->mClipPlaneNear > 0 ? c->mClipPlaneNear : m->radius * 0.01;
    double zfar = c->mClipPlaneFar > znear ? c->mClipPlaneFar : znear + 100 * m->radius;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* An orthographic camera in the file (assimp: mOrthographicWidth, the half width) stays
     * orthographic; --projection ortho on a perspective camera frames the bounding sphere. */
    if (c->mOrthographicWidth > 0) {
        double hw = c->mOrthographicWidth;
        glOrtho(-hw, hw, -hw / aspect, hw / aspect, znear, zfar);
    } else if (o->projection == RENDER_ORTHO) {
        glOrtho(-m->radius * aspect, m->radius * aspect, -m->radius, m->radius, znear, zfar);
    } else {
        gluPerspective(fovy, aspect, znear, zfar);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(eye[0], eye[1], eye[2], eye[0] + dir[0], eye[1] + dir[1], eye[2] + dir[2], wup[0],
              wup[1], wup[2]);
    return 1;
}

/* Frames the bounding sphere: the camera orbits the centre at azimuth az (about +y, 0 looking
 * down -z) and elevation el, far enough that the sphere fits the narrower field of view. */
static void orbit_camera(const struct model *m, const struct render_opts *o, float az, float el,
                         int w, int h)
{
    double aspect = (double)w / h, r = m->radius;
    double fovy = (o->fov > 0 && o->fov < 180 ? o->fov : 40) * PI / 180;
    double half = atan(tan(fovy / 2) * (aspect < 1 ? aspect : 1));
    double d = 1.05 * r / sin(half); /* 5% margin */
    double znear = d - 1.5 * r > 0.01 * d ? d - 1.5 * r : 0.01 * d, zfar = d + 1.5 * r;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (o->projection == RENDER_ORTHO) {
        double hh = 1.05 * r / (aspect < 1 ? aspect : 1);
        glOrtho(-hh * aspect, hh * aspect, -hh, hh, znear, zfar);
    } else {
        gluPerspective(fovy * 180 / PI, aspect, znear, zfar);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    double a = az * PI / 180, e = el * PI / 180;
    double ex = m->center[0] + d * cos(e) * sin(a), ey = m->center[1] + d * sin(e),
           ez = m->center[2] + d * cos(e) * cos(a);
    gluLookAt(ex, ey, ez, m->center[0], m->center[1], m->center[2], 0, 1, 0);
}

static void light_colour(GLenum l, float r, float g, float b)
{
    GLfloat c[4] = {r, g, b, 1};
    glLightfv(l, GL_DIFFUSE, c);
    glLightfv(l, GL_SPECULAR, c);
}

/* Lights, with the camera already on the modelview stack. --light positions are in eye space;
 * file lights sit on their nodes in world space; otherwise a three-point setup in eye space:
 * a warm key above left, a dim cool fill right, a rim light from behind. */
static void set_lights(const struct model *m, const struct render_opts *o)
{
    for (int i = 0; i < RENDER_MAX_LIGHTS; i++)
        glDisable(GL_LIGHT0 + i);
    GLfloat ambient[4] = {0.15f, 0.15f, 0.15f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    const struct aiScene *s = m->scene;
    if (o->nlights > 0) {
        glPushMatrix();
        glLoadIdentity();
        for (int i = 0; i < o->nlights && i < RENDER_MAX_LIGHTS; i++) {
            glLightfv(GL_LIGHT0 + i, GL_POSITION, o->lights[i]);
            light_colour(GL_LIGHT0 + i, 0.9f, 0.9f, 0.9f);
            glEnable(GL_LIGHT0 + i);
        }
        glPopMatrix();
        return;
    }
    int used = 0;
    for (unsigned i = 0; i < s->mNumLights && used < RENDER_MAX_LIGHTS; i++) {
        const struct aiLight *li = s->mLights[i];
        if (li->mType != aiLightSource_DIRECTIONAL && li->mType != aiLightSource_POINT &&
            li->mType != aiLightSource_SPOT)
            continue; /* ambient and area lights have no GL 1.x counterpart */
        GLenum l = GL_LIGHT0 + used++;
        GLfloat world[16];
        node_world(find_node(s->mRootNode, &li->mName), world);
        glPushMatrix();
        glMultMatrixf(world);
        GLfloat pos[4] = {li->mPosition.x, li->mPosition.y, li->mPosition.z, 1};
        GLfloat dir[3] = {li->mDirection.x, li->mDirection.y, li->mDirection.z};
        if (li->mType == aiLightSource_DIRECTIONAL) { /* GL wants the direction to the light */
            GLfloat to[4] = {-dir[0], -dir[1], -dir[2], 0};
            glLightfv(l, GL_POSITION, to);
        } else {
            glLightfv(l, GL_POSITION, pos);
        }
        float cutoff = 180;
        if (li->mType == aiLightSource_SPOT) {
            glLightfv(l, GL_SPOT_DIRECTION, dir);
            /* assimp's cone angle is the full angle in radians, GL's cutoff the half in degrees */
            cutoff = (float)(li->mAngleOuterCone * 0.5 * 180 / PI);
            cutoff = cutoff > 0 && cutoff <= 90 ? cutoff : 90;
        }
        glLightf(l, GL_SPOT_CUTOFF, cutoff);
        glPopMatrix();
        /* glTF and FBX lights carry their intensity in the colour (assimp multiplies it in),
         * often far above 1; GL would clamp every lit pixel to white, so the brightest
         * component is scaled down to 1, keeping the light's hue. */
        const struct aiColor3D *cols[3] = {&li->mColorDiffuse, &li->mColorSpecular,
                                           &li->mColorAmbient};
        float peak = 1;
        for (int k = 0; k < 3; k++)
            peak = fmaxf(peak, fmaxf(cols[k]->r, fmaxf(cols[k]->g, cols[k]->b)));
        GLfloat diffuse[4] = {li->mColorDiffuse.r / peak, li->mColorDiffuse.g / peak,
                              li->mColorDiffuse.b / peak, 1};
        GLfloat specular[4] = {li->mColorSpecular.r / peak, li->mColorSpecular.g / peak,
                               li->mColorSpecular.b / peak, 1};
        GLfloat amb[4] = {li->mColorAmbient.r / peak, li->mColorAmbient.g / peak,
                          li->mColorAmbient.b / peak, 1};
        glLightfv(l, GL_DIFFUSE, diffuse);
        glLightfv(l, GL_SPECULAR, specular);
        glLightfv(l, GL_AMBIENT, amb);
        if (li->mType != aiLightSource_DIRECTIONAL) {
            /* GL rejects negative factors; all zero (some exporters) would divide by zero */
            float c = fmaxf(li->mAttenuationConstant, 0), lin = fmaxf(li->mAttenuationLinear, 0),
                  q = fmaxf(li->mAttenuationQuadratic, 0);
            if (c + lin + q <= 0)
                c = 1;
            glLightf(l, GL_CONSTANT_ATTENUATION, c);
            glLightf(l, GL_LINEAR_ATTENUATION, lin);
            glLightf(l, GL_QUADRATIC_ATTENUATION, q);
        }
        glEnable(l);
    }
    if (used > 0)
        return;
    static const GLfloat key[4] = {-0.6f, 0.7f, 0.8f, 0}, fill[4] = {0.8f, 0.1f, 0.6f, 0},
                         rim[4] = {0.1f, 0.6f, -1.0f, 0};
    glPushMatrix();
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glLightfv(GL_LIGHT2, GL_POSITION, rim);
    glPopMatrix();
    light_colour(GL_LIGHT0, 0.9f, 0.85f, 0.78f);
    light_colour(GL_LIGHT1, 0.3f, 0.34f, 0.42f);
    light_colour(GL_LIGHT2, 0.45f, 0.45f, 0.5f);
    for (int i = 0; i < 3; i++)
        glEnable(GL_LIGHT0 + i);
}

/* ---- drawing ---- */

static void get_colour(const struct aiMaterial *mat, const char *key, unsigned type,
                       unsigned index, GLfloat out[4], const GLfloat fallback[4])
{
    struct aiColor4D c;
    if (aiGetMaterialColor(mat, key, type, index, &c) == aiReturn_SUCCESS) {
        out[0] = c.r;
        out[1] = c.g;
        out[2] = c.b;
        out[3] = 1;
    } else {
        memcpy(out, fallback, 4 * sizeof(GLfloat));
    }
}

/* The material's colours as GL material parameters; returns the diffuse colour (for the
 * unlit wireframe). A material without an ambient colour reflects ambient as it does diffuse
 * light, GL's own assumption; shininess is clamped to GL's 0..128. */
static void set_material(const struct aiMaterial *mat, GLfloat diffuse[4])
{
    static const GLfloat grey[4] = {0.8f, 0.8f, 0.8f, 1}, black[4] = {0, 0, 0, 1};
    GLfloat ambient[4], specular[4], emission[4];
    get_colour(mat, AI_MATKEY_COLOR_DIFFUSE, diffuse, grey);
    get_colour(mat, AI_MATKEY_COLOR_AMBIENT, ambient, diffuse);
    get_colour(mat, AI_MATKEY_COLOR_SPECULAR, specular, black);
    get_colour(mat, AI_MATKEY_COLOR_EMISSIVE, emission, black);
    float opacity = 1, shininess = 0;
    if (aiGetMaterialFloatArray(mat, AI_MATKEY_OPACITY, &opacity, NULL) == aiReturn_SUCCESS &&
        opacity >= 0 && opacity <= 1)
        diffuse[3] = opacity;
    aiGetMaterialFloatArray(mat, AI_MATKEY_SHININESS, &shininess, NULL);
    shininess = shininess > 0 ? (shininess < 128 ? shininess : 128) : 0;
    if (shininess < 1) /* a specular colour without an exponent lights the whole surface */
        memcpy(specular, black, sizeof specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

/* What a pass draws: the lit surface, or flat unlit polygons/lines for the line modes. */
enum pass { PASS_LIT, PASS_LINES, PASS_FILL_BACKGROUND };

static void draw_mesh(const struct model *m, unsigned index, const struct render_opts *o,
                      enum pass pass)
{
    const struct aiMesh *mesh = m->scene->mMeshes[index];
    const struct mesh_gl *g = &m->meshes[index];
    GLfloat diffuse[4] = {0.8f, 0.8f, 0.8f, 1};
    GLuint tex = 0;
    if (mesh->mMaterialIndex < m->scene->mNumMaterials) {
        if (pass == PASS_LIT)
            set_material(m->scene->mMaterials[mesh->mMaterialIndex], diffuse);
        else
            get_colour(m->scene->mMaterials[mesh->mMaterialIndex], AI_MATKEY_COLOR_DIFFUSE,
                       diffuse, (const GLfloat[4]){0.8f, 0.8f, 0.8f, 1});
        tex = m->textures[mesh->mMaterialIndex];
    }
    if (pass == PASS_LINES)
        glColor4fv(diffuse);
    glVertexPointer(3, GL_FLOAT, sizeof(struct aiVector3D), mesh->mVertices);
    glEnableClientState(GL_VERTEX_ARRAY);
    int lit = pass == PASS_LIT, normals = lit && mesh->mNormals;
    if (normals) {
        glNormalPointer(GL_FLOAT, sizeof(struct aiVector3D), mesh->mNormals);
        glEnableClientState(GL_NORMAL_ARRAY);
    }
    int colours = lit && mesh->mColors[0];
    if (colours) { /* vertex colours replace the material's ambient and diffuse */
        glColorPointer(4, GL_FLOAT, sizeof(struct aiColor4D), mesh->mColors[0]);
        glEnableClientState(GL_COLOR_ARRAY);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    }
    int textured = lit && tex && !o->no_texture && mesh->mTextureCoords[0];
    if (textured) { /* GL_MODULATE: the texture scales the lit colour */
        glTexCoordPointer(2, GL_FLOAT, sizeof(struct aiVector3D), mesh->mTextureCoords[0]);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
    }
    if (g->ntri)
        glDrawElements(GL_TRIANGLES, (GLsizei)g->ntri, GL_UNSIGNED_INT, g->tri);
    if (pass != PASS_FILL_BACKGROUND) {
        if (g->nline)
            glDrawElements(GL_LINES, (GLsizei)g->nline, GL_UNSIGNED_INT, g->line);
        if (g->npoint)
            glDrawElements(GL_POINTS, (GLsizei)g->npoint, GL_UNSIGNED_INT, g->point);
    }
    if (textured) {
        glDisable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, 0);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    if (colours) {
        glDisable(GL_COLOR_MATERIAL);
        glDisableClientState(GL_COLOR_ARRAY);
    }
    if (normals)
        glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* Hierarchical modeling: each node's transform multiplies its parent's on the matrix stack.
 * The stack is only 32 deep in GL 1.x, so deeper hierarchies multiply into a saved matrix. */
static void draw_node(const struct model *m, const struct aiNode *node, const struct render_opts *o,
                      enum pass pass, int depth)
{
    GLfloat local[16];
    to_gl(&node->mTransformation, local);
    GLfloat saved[16];
    int push = depth < 28;
    if (push)
        glPushMatrix();
    else
        glGetFloatv(GL_MODELVIEW_MATRIX, saved);
    glMultMatrixf(local);
    for (unsigned i = 0; i < node->mNumMeshes; i++)
        if (node->mMeshes[i] < m->scene->mNumMeshes)
            draw_mesh(m, node->mMeshes[i], o, pass);
    for (unsigned c = 0; c < node->mNumChildren; c++)
        draw_node(m, node->mChildren[c], o, pass, depth + 1);
    if (push)
        glPopMatrix();
    else
        glLoadMatrixf(saved);
}

static void draw_frame(const struct model *m, const struct render_opts *o, float az, int w, int h)
{
    GLfloat bg[4] = {0.12f, 0.14f, 0.2f, 1};
    if (o->background_set)
        memcpy(bg, o->background, sizeof bg);
    glViewport(0, 0, w, h);
    glClearColor(bg[0], bg[1], bg[2], bg[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE); /* node transforms may scale */
    if (o->cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    /* Without culling, back faces show through open meshes and inconsistent windings; light
     * them as their own side. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, o->cull ? GL_FALSE : GL_TRUE);
    if (!file_camera(m, o, w, h))
        orbit_camera(m, o, az, o->view_set ? o->elevation : 20, w, h);
    set_lights(m, o);

    switch (o->shading) {
    case RENDER_WIRE:
        glDisable(GL_LIGHTING);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        draw_node(m, m->scene->mRootNode, o, PASS_LINES, 0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        break;
    case RENDER_HIDDEN_LINE:
        /* Fill with the background colour, pushed back in depth, then the edges on top. */
        glDisable(GL_LIGHTING);
        glColor4fv(bg);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1, 1);
        draw_node(m, m->scene->mRootNode, o, PASS_FILL_BACKGROUND, 0);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        draw_node(m, m->scene->mRootNode, o, PASS_LINES, 0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        break;
    default:
        glEnable(GL_LIGHTING);
        glShadeModel(o->shading == RENDER_FLAT    ? GL_FLAT
                     : o->shading == RENDER_PHONG ? GL_PHONG_WIN
                                                  : GL_SMOOTH);
        draw_node(m, m->scene->mRootNode, o, PASS_LIT, 0);
        glShadeModel(GL_SMOOTH);
        break;
    }
    glFinish();
}

/* ---- the command ---- */

/* AddressSanitizer maps terabytes of shadow memory, so an address-space limit would break it. */
#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif

/* Some broken files make assimp reserve memory for the count their header claims (assimp's
 * invalid/OutOfMemory.off asks for ~10^12 vertices). With Linux overcommit that does not fail
 * but slowly fills memory; a cap on the address space (physical memory, at most 8 GiB, never
 * raising a lower limit) turns it into std::bad_alloc, which assimp reports as an error. */
static void limit_memory(void)
{
#ifndef UNDER_ASAN
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    rlim_t cap = (rlim_t)8 << 30;
    if (pages > 0 && page > 0 && (rlim_t)pages * (rlim_t)page < cap)
        cap = (rlim_t)pages * (rlim_t)page;
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) == 0 && (rl.rlim_cur == RLIM_INFINITY || rl.rlim_cur > cap)) {
        rl.rlim_cur = cap;
        setrlimit(RLIMIT_AS, &rl);
    }
#endif
}

/* FILE.png -> FILE_007.png: the frame number goes before the extension. */
static void frame_name(const char *out, int frame, char *buf, size_t size)
{
    const char *dot = strrchr(out, '.'), *slash = strrchr(out, '/');
    if (!dot || (slash && dot < slash))
        snprintf(buf, size, "%s_%03d", out, frame);
    else
        snprintf(buf, size, "%.*s_%03d%s", (int)(dot - out), out, frame, dot);
}

/* MODEL's base name with .png, in the current directory. */
static void default_output(const char *model, char *buf, size_t size)
{
    const char *base = strrchr(model, '/');
    base = base ? base + 1 : model;
    const char *dot = strrchr(base, '.');
    int n = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
    snprintf(buf, size, "%.*s.png", n, base);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

int sgl_render_model(const struct render_opts *o)
{
    int w = o->width > 0 ? o->width : DEFAULT_WIDTH, h = o->height > 0 ? o->height : DEFAULT_HEIGHT;
    char out[4096];
    if (o->output)
        snprintf(out, sizeof out, "%s", o->output);
    else
        default_output(o->model, out, sizeof out);
    if (o->shadows || o->passes)
        fprintf(stderr, "softgl-render: note: %s not implemented for models yet; ignored\n",
                o->shadows ? "--shadows" : "--passes");

    limit_memory();
    double t0 = now();
    struct model m;
    if (load_model(&m, o->model)) {
        free_model(&m);
        return 1;
    }
    double t_load = now() - t0;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = malloc((size_t)w * (size_t)h * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "softgl-render: cannot create an OSMesa context of %dx%d\n", w, h);
        if (ctx)
            OSMesaDestroyContext(ctx);
        free(buf);
        free_model(&m);
        return 1;
    }
    int rc = load_textures(&m);
    int first = 0, last = 0;
    if (o->frames > 0) {
        first = o->frame_first >= 0 ? o->frame_first : 0;
        last = o->frame_last >= 0 && o->frame_last < o->frames ? o->frame_last : o->frames - 1;
    }
    int progress = o->frames > 0 && isatty(2);
    float az0 = o->view_set ? o->azimuth : 30;
    for (int f = first; rc == 0 && f <= last; f++) {
        /* The turntable's angle depends only on the frame number, so frames rendered on
         * different machines (--frame-range) are the same images. */
        float az = o->frames > 0 ? az0 + 360.0f * (float)f / (float)o->frames : az0;
        char name[4200];
        if (o->frames > 0)
            frame_name(out, f, name, sizeof name);
        else
            snprintf(name, sizeof name, "%s", out);
        double t = now();
        draw_frame(&m, o, az, w, h);
        double t_draw = now() - t;
        rc = render_write_image(name, buf, w, h);
        if (rc == 0 && o->verbose)
            fprintf(stderr, "softgl-render: %s: %lu triangles, load %.3f s, render %.3f s\n", name,
                    m.triangles, t_load, t_draw);
        if (progress) {
            int done = f - first + 1, total = last - first + 1, bar = 40 * done / total;
            fprintf(stderr, "\r[%.*s%*s] %d/%d", bar, "========================================",
                    40 - bar, "", done, total);
            if (done == total)
                fputc('\n', stderr);
        }
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    free_model(&m);
    return rc;
}
