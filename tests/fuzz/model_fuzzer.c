/* model_fuzzer.c - softgl-render's model code after the import (tools/render/model.c): a scene
 * built in memory from the fuzzer's bytes, shaped as assimp hands one over, goes through
 * model_from_scene (index arrays, bounds), model_load_textures (material texture paths, the
 * embedded "*N" and by-name textures, files relative to the model, the decoder, the upload)
 * and model_draw at a tiny size (file camera, light conversion, every shading, shadows and term
 * passes), in a fresh OSMesa context per input.
 *
 * Why not assimp's importers on fuzzed files: their crashes are assimp's and would stop this
 * target on the same bug forever; the assimp-testmodels sweep (tests/render) covers the real
 * importers. The scene keeps what assimp's aiProcess_ValidateDataStructure guarantees (face
 * indices below the vertex count, at least one vertex, face, mesh and material, well-formed
 * material properties) and leaves the rest free: counts, names that do or do not match a node,
 * deep hierarchies, out-of-range mesh references, NaN and huge floats, any texture name.
 *
 * Texture files are read from a private temporary directory (made at start, removed at exit)
 * holding small PNG, BMP and TGA files and a broken one; fuzzed names are kept inside it (no
 * absolute names, no ".."), so no input reads the rest of the file system.
 * A property besides "no crash" is checked: drawing makes no GL error (invalid values converted
 * from file data), since finding 6 of README.md is fixed (coordinates beyond about 1e19 gave an
 * infinite bounding radius and a failing glFrustum; such models are now refused).
 * SGL_FUZZ_GL_ERRORS=0 turns the check off. */
#define _POSIX_C_SOURCE 200809L

#include "fuzz_target.h"

#include "model.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAX_SIZE 32 /* framebuffer pixels per side */

/* ---- the temporary texture directory ---- */

static char dir[256];
static int check_gl_errors; /* SGL_FUZZ_GL_ERRORS=1 */
static const char *const files[] = {"tex.png", "tex.bmp", "tex.tga", "bad.png", "sub/tex.bmp"};

static void write_file(const char *name, const void *data, size_t n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, n, f) != n || fclose(f) != 0) {
        fprintf(stderr, "model_fuzzer: cannot write %s\n", path);
        abort();
    }
}

static void remove_dir(void)
{
    char path[512];
    for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        unlink(path);
    }
    snprintf(path, sizeof path, "%s/sub", dir);
    rmdir(path);
    rmdir(dir);
}

/* 2x2 textures: a PNG from libpng, a 24-bit BMP and an uncompressed true-colour TGA by hand. */
static void make_textures(void)
{
    static const unsigned char px[16] = {255, 0, 0, 255, 0, 255, 0, 255,
                                         0, 0, 255, 255, 255, 255, 255, 128};
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = pi.height = 2;
    pi.format = PNG_FORMAT_RGBA;
    unsigned char png[512];
    png_alloc_size_t png_size = sizeof png;
    if (!png_image_write_to_memory(&pi, png, &png_size, 0, px, 0, NULL)) {
        fprintf(stderr, "model_fuzzer: libpng cannot write a 2x2 PNG\n");
        abort();
    }
    write_file("tex.png", png, png_size);
    write_file("bad.png", png, png_size / 2); /* truncated: a corrupt texture */
    /* BMP: 14-byte file header, 40-byte info header, rows of 6 bytes padded to 8, bottom-up */
    unsigned char bmp[70] = {'B', 'M', 70, 0, 0, 0, 0, 0, 0, 0, 54, 0, 0, 0, 40, 0, 0, 0,
                             2, 0, 0, 0, 2, 0, 0, 0, 1, 0, 24, 0};
    for (int i = 0; i < 4; i++) {
        unsigned char *o = bmp + 54 + (i / 2) * 8 + (i % 2) * 3;
        o[0] = px[4 * i + 2], o[1] = px[4 * i + 1], o[2] = px[4 * i];
    }
    write_file("tex.bmp", bmp, sizeof bmp);
    write_file("sub/tex.bmp", bmp, sizeof bmp);
    /* TGA type 2, 32 bits, 8 alpha bits, top-down */
    unsigned char tga[18 + 16] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 32, 0x28};
    for (int i = 0; i < 4; i++) {
        unsigned char *o = tga + 18 + 4 * i;
        o[0] = px[4 * i + 2], o[1] = px[4 * i + 1], o[2] = px[4 * i], o[3] = px[4 * i + 3];
    }
    write_file("tex.tga", tga, sizeof tga);
}

/* ---- the scene ---- */

/* Every allocation of one input's scene, freed together at its end. */
static void **owned;
static size_t nowned, capowned;

static void *alloc(size_t n)
{
    if (nowned == capowned) {
        capowned = capowned ? 2 * capowned : 64;
        owned = realloc(owned, capowned * sizeof *owned);
        if (!owned)
            abort();
    }
    void *p = calloc(1, n ? n : 1);
    if (!p)
        abort();
    return owned[nowned++] = p;
}

static void free_all(void)
{
    while (nowned)
        free(owned[--nowned]);
}

static void set_string(struct aiString *s, const char *text, size_t n)
{
    if (n >= sizeof s->data)
        n = sizeof s->data - 1;
    memcpy(s->data, text, n);
    s->data[n] = '\0';
    s->length = (ai_uint32)n;
}

/* Node, camera and light names come from a few, so that some match and some do not. */
static void pick_name(sgl_fuzz_bytes *b, struct aiString *s)
{
    char name[8];
    snprintf(name, sizeof name, "n%u", sgl_fuzz_below(b, 8));
    set_string(s, name, strlen(name));
}

static void vec3(sgl_fuzz_bytes *b, struct aiVector3D *v)
{
    v->x = sgl_fuzz_float(b);
    v->y = sgl_fuzz_float(b);
    v->z = sgl_fuzz_float(b);
}

static void colour3(sgl_fuzz_bytes *b, struct aiColor3D *c)
{
    c->r = sgl_fuzz_float(b);
    c->g = sgl_fuzz_float(b);
    c->b = sgl_fuzz_float(b);
}

/* A property laid out as assimp's aiMaterial::AddProperty stores it. */
static struct aiMaterialProperty *property(const char *key, unsigned semantic, unsigned index,
                                           enum aiPropertyTypeInfo type, const void *data,
                                           unsigned n)
{
    struct aiMaterialProperty *p = alloc(sizeof *p);
    set_string(&p->mKey, key, strlen(key));
    p->mSemantic = semantic;
    p->mIndex = index;
    p->mType = type;
    p->mDataLength = n;
    p->mData = alloc(n);
    memcpy(p->mData, data, n);
    return p;
}

static struct aiMaterialProperty *float_property(sgl_fuzz_bytes *b, const char *key, unsigned n)
{
    float v[4];
    for (unsigned i = 0; i < n; i++)
        v[i] = sgl_fuzz_float(b);
    return property(key, 0, 0, aiPTI_Float, v, n * (unsigned)sizeof(float));
}

/* A texture name: an embedded "*N" (N possibly past the end), an embedded texture's file
 * name, one of the directory's files (with Windows separators, a missing directory that the
 * loader retries without, absolute), fuzzed text kept relative, or one too long for a path. */
static size_t texture_name(sgl_fuzz_bytes *b, const struct aiScene *s, char *out, size_t size)
{
    static const char *const names[] = {"tex.png", "tex.bmp", "tex.tga", "bad.png",
                                        "sub\\tex.bmp", "sub/tex.bmp", "gone/tex.png",
                                        "nothere.png", "sub", "", "*", "*0x"};
    switch (sgl_fuzz_below(b, 6)) {
    case 0:
        return (size_t)snprintf(out, size, "*%u", sgl_fuzz_below(b, 5));
    case 1:
        if (s->mNumTextures) {
            const struct aiString *f = &s->mTextures[sgl_fuzz_below(b, s->mNumTextures)]->mFilename;
            return (size_t)snprintf(out, size, "%s", f->data);
        }
        return (size_t)snprintf(out, size, "tex.png");
    case 2:
        return (size_t)snprintf(out, size, "%s", names[sgl_fuzz_below(b, 12)]);
    case 3:
        return (size_t)snprintf(out, size, "%s/%s", dir, files[sgl_fuzz_below(b, 5)]);
    case 4: {
        const uint8_t *t;
        size_t n = sgl_fuzz_take(b, 255, &t), k = 0;
        for (size_t i = 0; i < n && k + 1 < size; i++) {
            char c = (char)t[i];
            if (c == '\0' || (k == 0 && (c == '/' || c == '\\')) ||
                (c == '.' && k > 0 && out[k - 1] == '.'))
                continue; /* nothing absolute, no way up out of the directory */
            out[k++] = c;
        }
        out[k] = '\0';
        return k;
    }
    default: { /* longer than the loader's 1024-byte name buffer: it truncates */
        size_t n = 1000 + sgl_fuzz_below(b, 23);
        memset(out, 'a', n);
        memcpy(out + n - 8, "/tex.png", 8);
        out[n] = '\0';
        return n;
    }
    }
}

static void build_textures(sgl_fuzz_bytes *b, struct aiScene *s)
{
    s->mNumTextures = sgl_fuzz_below(b, 4);
    s->mTextures = alloc(s->mNumTextures * sizeof *s->mTextures);
    for (unsigned i = 0; i < s->mNumTextures; i++) {
        struct aiTexture *t = s->mTextures[i] = alloc(sizeof *t);
        if (sgl_fuzz_u8(b) & 1) { /* compressed file data, for the decoder */
            size_t n = sgl_fuzz_u16(b) % 2048;
            if (n > b->n)
                n = b->n;
            t->mWidth = (unsigned)n;
            t->pcData = alloc(n);
            memcpy(t->pcData, b->p, n);
            b->p += n;
            b->n -= n;
            memcpy(t->achFormatHint, "png", 4);
        } else { /* raw BGRA texels */
            t->mWidth = 1 + sgl_fuzz_below(b, 8);
            t->mHeight = 1 + sgl_fuzz_below(b, 8);
            t->pcData = alloc((size_t)t->mWidth * t->mHeight * sizeof *t->pcData);
            for (unsigned k = 0; k < t->mWidth * t->mHeight; k++) {
                t->pcData[k].b = (unsigned char)sgl_fuzz_u8(b);
                t->pcData[k].g = (unsigned char)sgl_fuzz_u8(b);
                t->pcData[k].r = (unsigned char)sgl_fuzz_u8(b);
                t->pcData[k].a = (unsigned char)sgl_fuzz_u8(b);
            }
            memcpy(t->achFormatHint, "rgba8888", 9);
        }
        char name[32];
        snprintf(name, sizeof name, "%s%u.png", sgl_fuzz_u8(b) & 1 ? "emb/" : "", i);
        set_string(&t->mFilename, name, strlen(name));
    }
}

static void build_materials(sgl_fuzz_bytes *b, struct aiScene *s)
{
    static const char *const colours[] = {"$clr.diffuse", "$clr.ambient", "$clr.specular",
                                          "$clr.emissive"};
    s->mNumMaterials = 1 + sgl_fuzz_below(b, 4);
    s->mMaterials = alloc(s->mNumMaterials * sizeof *s->mMaterials);
    for (unsigned i = 0; i < s->mNumMaterials; i++) {
        struct aiMaterial *m = s->mMaterials[i] = alloc(sizeof *m);
        m->mProperties = alloc(8 * sizeof *m->mProperties);
        m->mNumAllocated = 8;
        unsigned which = sgl_fuzz_u8(b);
        for (int k = 0; k < 4; k++)
            if (which >> k & 1)
                m->mProperties[m->mNumProperties++] =
                    float_property(b, colours[k], 3 + (sgl_fuzz_u8(b) & 1));
        if (which & 16)
            m->mProperties[m->mNumProperties++] = float_property(b, "$mat.opacity", 1);
        if (which & 32)
            m->mProperties[m->mNumProperties++] = float_property(b, "$mat.shininess", 1);
        if (which & 192) { /* a texture: diffuse slot 0 is the one drawn */
            char text[1100];
            size_t n = texture_name(b, s, text, sizeof text);
            if (n >= sizeof ((struct aiString *)0)->data)
                n = sizeof ((struct aiString *)0)->data - 1; /* what an aiString holds */
            unsigned char data[4 + 1024];
            ai_uint32 len = (ai_uint32)n;
            memcpy(data, &len, 4);
            memcpy(data + 4, text, n);
            data[4 + n] = '\0';
            unsigned semantic = (which & 192) == 192 ? aiTextureType_SPECULAR : aiTextureType_DIFFUSE;
            m->mProperties[m->mNumProperties++] =
                property("$tex.file", semantic, (which & 192) == 128, aiPTI_String, data,
                         (unsigned)n + 5);
        }
    }
}

static void build_meshes(sgl_fuzz_bytes *b, struct aiScene *s)
{
    s->mNumMeshes = 1 + sgl_fuzz_below(b, 4);
    s->mMeshes = alloc(s->mNumMeshes * sizeof *s->mMeshes);
    for (unsigned i = 0; i < s->mNumMeshes; i++) {
        struct aiMesh *m = s->mMeshes[i] = alloc(sizeof *m);
        unsigned nv = m->mNumVertices = 1 + sgl_fuzz_below(b, 48);
        unsigned parts = sgl_fuzz_u8(b);
        m->mVertices = alloc(nv * sizeof *m->mVertices);
        for (unsigned v = 0; v < nv; v++)
            vec3(b, &m->mVertices[v]);
        if (parts & 1) {
            m->mNormals = alloc(nv * sizeof *m->mNormals);
            for (unsigned v = 0; v < nv; v++)
                vec3(b, &m->mNormals[v]);
        }
        if (parts & 2) {
            m->mColors[0] = alloc(nv * sizeof *m->mColors[0]);
            for (unsigned v = 0; v < nv; v++) {
                struct aiColor4D *c = &m->mColors[0][v];
                c->r = sgl_fuzz_float(b), c->g = sgl_fuzz_float(b), c->b = sgl_fuzz_float(b);
                c->a = sgl_fuzz_float(b);
            }
        }
        if (parts & 4) {
            m->mTextureCoords[0] = alloc(nv * sizeof *m->mTextureCoords[0]);
            m->mNumUVComponents[0] = 2;
            for (unsigned v = 0; v < nv; v++)
                vec3(b, &m->mTextureCoords[0][v]);
        }
        m->mNumFaces = 1 + sgl_fuzz_below(b, 32);
        m->mFaces = alloc(m->mNumFaces * sizeof *m->mFaces);
        for (unsigned f = 0; f < m->mNumFaces; f++) {
            struct aiFace *face = &m->mFaces[f];
            face->mNumIndices = 1 + sgl_fuzz_below(b, 4); /* 4: a polygon left untriangulated */
            face->mIndices = alloc(face->mNumIndices * sizeof *face->mIndices);
            for (unsigned k = 0; k < face->mNumIndices; k++)
                face->mIndices[k] = sgl_fuzz_below(b, nv);
            m->mPrimitiveTypes |= face->mNumIndices == 1   ? aiPrimitiveType_POINT
                                  : face->mNumIndices == 2 ? aiPrimitiveType_LINE
                                  : face->mNumIndices == 3 ? aiPrimitiveType_TRIANGLE
                                                           : aiPrimitiveType_POLYGON;
        }
        /* one past the last material now and then: model.c checks the index */
        m->mMaterialIndex = sgl_fuzz_below(b, s->mNumMaterials + (parts >> 7));
    }
}

static void transform(sgl_fuzz_bytes *b, struct aiMatrix4x4 *t)
{
    static const struct aiMatrix4x4 id = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    *t = id;
    switch (sgl_fuzz_below(b, 4)) {
    case 0:
        break;
    case 1: /* translation */
        t->a4 = sgl_fuzz_float(b), t->b4 = sgl_fuzz_float(b), t->c4 = sgl_fuzz_float(b);
        break;
    case 2: /* scale, maybe zero or negative */
        t->a1 = sgl_fuzz_float(b), t->b2 = sgl_fuzz_float(b), t->c3 = sgl_fuzz_float(b);
        break;
    default: {
        float *e = &t->a1;
        for (int i = 0; i < 16; i++)
            e[i] = sgl_fuzz_float(b);
    }
    }
}

/* A tree of up to 48 nodes, each under an earlier one; chains make it deep enough for the
 * drawing's fallback past GL's 32-deep matrix stack. */
static void build_nodes(sgl_fuzz_bytes *b, struct aiScene *s)
{
    unsigned n = 1 + sgl_fuzz_below(b, 48);
    struct aiNode **nodes = alloc(n * sizeof *nodes);
    unsigned *parent = alloc(n * sizeof *parent);
    for (unsigned i = 0; i < n; i++) {
        struct aiNode *node = nodes[i] = alloc(sizeof *node);
        pick_name(b, &node->mName);
        transform(b, &node->mTransformation);
        node->mNumMeshes = sgl_fuzz_below(b, 4);
        node->mMeshes = alloc(node->mNumMeshes * sizeof *node->mMeshes);
        for (unsigned k = 0; k < node->mNumMeshes; k++)
            node->mMeshes[k] = sgl_fuzz_below(b, s->mNumMeshes + 1); /* one past the end too */
        if (i > 0) {
            parent[i] = sgl_fuzz_u8(b) & 1 ? i - 1 : sgl_fuzz_below(b, i);
            nodes[parent[i]]->mNumChildren++;
            node->mParent = nodes[parent[i]];
        }
    }
    for (unsigned i = 0; i < n; i++) {
        nodes[i]->mChildren = alloc(nodes[i]->mNumChildren * sizeof *nodes[i]->mChildren);
        nodes[i]->mNumChildren = 0;
    }
    for (unsigned i = 1; i < n; i++) {
        struct aiNode *p = nodes[parent[i]];
        p->mChildren[p->mNumChildren++] = nodes[i];
    }
    s->mRootNode = nodes[0];
}

static void build_cameras_lights(sgl_fuzz_bytes *b, struct aiScene *s)
{
    s->mNumCameras = sgl_fuzz_below(b, 3);
    s->mCameras = alloc(s->mNumCameras * sizeof *s->mCameras);
    for (unsigned i = 0; i < s->mNumCameras; i++) {
        struct aiCamera *c = s->mCameras[i] = alloc(sizeof *c);
        pick_name(b, &c->mName);
        vec3(b, &c->mPosition);
        vec3(b, &c->mUp);
        vec3(b, &c->mLookAt);
        c->mHorizontalFOV = sgl_fuzz_float(b);
        c->mClipPlaneNear = sgl_fuzz_float(b);
        c->mClipPlaneFar = sgl_fuzz_float(b);
        c->mAspect = sgl_fuzz_float(b);
        c->mOrthographicWidth = sgl_fuzz_u8(b) & 1 ? sgl_fuzz_float(b) : 0;
    }
    s->mNumLights = sgl_fuzz_below(b, 11); /* more than GL's 8 */
    s->mLights = alloc(s->mNumLights * sizeof *s->mLights);
    for (unsigned i = 0; i < s->mNumLights; i++) {
        struct aiLight *l = s->mLights[i] = alloc(sizeof *l);
        pick_name(b, &l->mName);
        l->mType = (enum aiLightSourceType)sgl_fuzz_below(b, 6); /* undefined .. area */
        vec3(b, &l->mPosition);
        vec3(b, &l->mDirection);
        vec3(b, &l->mUp);
        l->mAttenuationConstant = sgl_fuzz_float(b);
        l->mAttenuationLinear = sgl_fuzz_float(b);
        l->mAttenuationQuadratic = sgl_fuzz_float(b);
        colour3(b, &l->mColorDiffuse);
        colour3(b, &l->mColorSpecular);
        colour3(b, &l->mColorAmbient);
        l->mAngleInnerCone = sgl_fuzz_float(b);
        l->mAngleOuterCone = sgl_fuzz_float(b);
    }
}

/* ---- the view and the draw ---- */

/* The view within the ranges softgl-render's options and softgl-view's keys keep it in: the
 * user's values are checked there; the file's are what this target is about. */
static void build_view(sgl_fuzz_bytes *b, struct model_view *v)
{
    static const unsigned terms[] = {MODEL_TERM_ALL, MODEL_TERM_AMBIENT, MODEL_TERM_DIFFUSE,
                                     MODEL_TERM_SPECULAR, MODEL_TERM_SHADOW};
    memset(v, 0, sizeof *v);
    v->shading = (enum render_shading)sgl_fuzz_below(b, 5);
    v->projection = sgl_fuzz_u8(b) & 1 ? RENDER_ORTHO : RENDER_PERSPECTIVE;
    v->azimuth = (float)sgl_fuzz_u16(b) / 16 - 2048;       /* degrees, any turn */
    v->elevation = (float)sgl_fuzz_below(b, 181) - 90;     /* -90..90 (--view) */
    v->zoom = 0.05f + (float)sgl_fuzz_u8(b) / 255 * 19.95f; /* softgl-view's 0.05..20 */
    v->fov = 1 + (float)sgl_fuzz_below(b, 179);            /* --fov 1..179 */
    unsigned flags = sgl_fuzz_u8(b);
    v->file_camera = flags & 1;
    v->texture = flags >> 1 & 1;
    v->shadows = flags >> 2 & 1;
    v->cull = flags >> 3 & 1;
    v->terms = terms[sgl_fuzz_below(b, 5)];
    v->lights_off = sgl_fuzz_u8(b);
    /* user lights as softgl-render's --light gives them: finite, W 0 or 1 */
    v->nlights = flags >> 4 & 1 ? (int)sgl_fuzz_below(b, RENDER_MAX_LIGHTS + 1) : 0;
    for (int i = 0; i < v->nlights; i++) {
        for (int k = 0; k < 3; k++)
            v->lights[i][k] = (float)((int)sgl_fuzz_u8(b) - 128) / 8;
        v->lights[i][3] = (float)(sgl_fuzz_u8(b) & 1);
    }
    for (int k = 0; k < 4; k++)
        v->background[k] = (float)sgl_fuzz_u8(b) / 255;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const paths[] = {"model.obj", "model.gltf", "model.GLB", "sub/model.dae",
                                        "model"};
    sgl_fuzz_bytes b = {data, size};
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, paths[sgl_fuzz_below(&b, 5)]);
    struct aiScene *s = alloc(sizeof *s);
    build_textures(&b, s);
    build_materials(&b, s);
    build_meshes(&b, s);
    build_nodes(&b, s);
    build_cameras_lights(&b, s);
    struct model_view v;
    build_view(&b, &v);
    int w = 1 + (int)sgl_fuzz_below(&b, MAX_SIZE), h = 1 + (int)sgl_fuzz_below(&b, MAX_SIZE);

    struct model *m = model_from_scene("model_fuzzer", path, s);
    if (!m) { /* there always is a mesh: refused as too large to frame (model.c), with a message */
        free_all();
        return 0;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *pixels = malloc((size_t)MAX_SIZE * MAX_SIZE * 4);
    if (!ctx || !pixels || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(sgl_fuzz_stderr(), "model_fuzzer: no OSMesa context\n");
        abort();
    }
    /* a texture that fails to decode ends softgl-render there (exit 1); the viewer and the
     * fuzzer go on drawing without the remaining ones */
    model_load_textures(m);
    model_light_count(m, &v);
    model_triangles(m);
    while (glGetError() != GL_NO_ERROR)
        ;
    model_draw(m, &v, w, h);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR && check_gl_errors) {
        fprintf(sgl_fuzz_stderr(), "model_fuzzer: model_draw left GL error 0x%04x\n", e);
        abort();
    }
    model_free(m);
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    free(pixels);
    free_all();
    return 0;
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/sgl-model-fuzz-XXXXXX", tmp && strlen(tmp) < 160 ? tmp : "/tmp");
    char sub[512];
    if (!mkdtemp(dir)) {
        perror("model_fuzzer: temporary directory");
        abort();
    }
    snprintf(sub, sizeof sub, "%s/sub", dir);
    if (mkdir(sub, 0700) != 0) {
        perror("model_fuzzer: temporary directory");
        abort();
    }
    atexit(remove_dir);
    const char *gl_errors = getenv("SGL_FUZZ_GL_ERRORS");
    check_gl_errors = !(gl_errors && strcmp(gl_errors, "0") == 0);
    make_textures();
    sgl_fuzz_quiet();
    return 0;
}
