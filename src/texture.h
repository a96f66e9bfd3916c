/* texture.h - texture objects, their images, per-unit texture environment and texgen state, and
 * the interface of the texturing stages (texture.c: objects and images; texture_sample.c:
 * filtering; texture_env.c: environment functions; transform.c: texgen). */
#ifndef SGL_TEXTURE_H
#define SGL_TEXTURE_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stdint.h>

/* GL_MAX_TEXTURE_UNITS: units with their own coordinates, matrix, environment and bindings. */
#define SGL_MAX_TEXTURE_UNITS 4

/* GL_MAX_TEXTURE_SIZE. 4096 texels a side (the issue asks for at least 4096); level 0 of a
 * 4096x4096 RGBA texture is 64 MiB. A texture has at most log2(4096) + 1 = 13 levels. */
#define SGL_MAX_TEXTURE_SIZE 4096
#define SGL_MAX_TEXTURE_LEVELS 13

/* Texture targets an object can be bound to (index into sgl_tex_unit.bound[]). */
enum { SGL_TEX_1D, SGL_TEX_2D, SGL_TEX_TARGETS };

/* One mipmap level. Colour images are stored as 8-bit RGBA, already expanded the way a sample
 * of the base format reads (spec table 3.15, as Mesa samples them): LUMINANCE -> (L, L, L, 1),
 * LUMINANCE_ALPHA -> (L, L, L, A), INTENSITY -> (I, I, I, I), ALPHA -> (0, 0, 0, A),
 * RGB -> (R, G, B, 1). The environment functions still need base_format (table 3.22 treats an
 * ALPHA texture differently from an RGBA one). Depth images store one float in [0,1] per texel.
 * Texels are row-major, bottom row (t = 0) first, and include the border: texel (i, j) of the
 * image proper (0 <= i < width, 0 <= j < height) is at index (j + border) * (width + 2 border)
 * + (i + border); i = -1 and i = width are border texels when border == 1. */
typedef struct sgl_tex_image {
    int width, height;       /* without the border; 0: the level is not defined */
    int border;              /* 0 or 1 */
    GLenum internal_format;  /* as the application asked (GL_TEXTURE_INTERNAL_FORMAT) */
    GLenum base_format;      /* GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB,
                                GL_RGBA or GL_DEPTH_COMPONENT */
    uint8_t *texels;         /* colour: 4 bytes per texel (NULL for depth images) */
    float *depth;            /* GL_DEPTH_COMPONENT: 1 float per texel (NULL otherwise) */
} sgl_tex_image;

/* A texture object (glGenTextures / glBindTexture). Name 0 of each target is the default
 * texture, owned by the context. */
typedef struct sgl_texture_object {
    GLuint name;
    GLenum target;           /* GL_TEXTURE_1D or GL_TEXTURE_2D once bound; 0 before */
    sgl_tex_image level[SGL_MAX_TEXTURE_LEVELS];
    GLenum min_filter;       /* GL_NEAREST_MIPMAP_LINEAR */
    GLenum mag_filter;       /* GL_LINEAR */
    GLenum wrap_s, wrap_t, wrap_r; /* GL_REPEAT */
    float border_color[4];   /* (0, 0, 0, 0) */
    float min_lod, max_lod;  /* -1000, 1000 */
    int base_level, max_level; /* 0, 1000 */
    float priority;          /* 1 */
    bool generate_mipmap;    /* GL_GENERATE_MIPMAP, false */
    GLenum compare_mode;     /* GL_NONE or GL_COMPARE_R_TO_TEXTURE */
    GLenum compare_func;     /* GL_LEQUAL */
    GLenum depth_mode;       /* GL_DEPTH_TEXTURE_MODE: GL_LUMINANCE */
    /* Derived when the object or its images change (texture.c, sgl_tex_object_validate): */
    bool complete;           /* spec 3.8.10 completeness for its min filter */
    int last_level;          /* last level used by mipmapping: min(max_level, q) */
} sgl_texture_object;

/* GL_COMBINE state of a unit (spec 3.8.13, table 3.20). */
typedef struct sgl_tex_combine {
    GLenum mode_rgb, mode_alpha;       /* GL_MODULATE */
    GLenum source_rgb[3], source_alpha[3]; /* TEXTURE, PREVIOUS, CONSTANT */
    GLenum operand_rgb[3];             /* SRC_COLOR, SRC_COLOR, SRC_ALPHA */
    GLenum operand_alpha[3];           /* SRC_ALPHA x 3 */
    float scale_rgb, scale_alpha;      /* 1, 2 or 4 */
} sgl_tex_combine;

/* Texture coordinate generation of one coordinate (S, T, R or Q) of a unit (spec 2.11.4). */
typedef struct sgl_texgen {
    GLenum mode;             /* GL_EYE_LINEAR default; OBJECT_LINEAR, SPHERE_MAP, REFLECTION_MAP,
                                NORMAL_MAP */
    float object_plane[4];   /* S: (1,0,0,0), T: (0,1,0,0), R, Q: 0 */
    float eye_plane[4];      /* as given, times the inverse modelview at glTexGen time */
} sgl_texgen;

/* Per texture unit state (GL_TEXTURE_BIT part of each unit, and the environment). */
typedef struct sgl_tex_unit {
    sgl_texture_object *bound[SGL_TEX_TARGETS]; /* never NULL: the default object when 0 */
    GLenum env_mode;         /* GL_MODULATE */
    float env_color[4];      /* GL_TEXTURE_ENV_COLOR (0,0,0,0) */
    float lod_bias;          /* GL_TEXTURE_LOD_BIAS (GL_TEXTURE_FILTER_CONTROL) */
    sgl_tex_combine combine;
    sgl_texgen gen[4];       /* S, T, R, Q */
} sgl_tex_unit;

struct sgl_tex_names;        /* name -> object table, texture.c */

/* All texturing state of a context (ctx->tex). Enables of GL_TEXTURE_1D/2D and
 * GL_TEXTURE_GEN_* live in ctx->enable_extra (attrib.h) until they move here. */
typedef struct sgl_texture_state {
    sgl_tex_unit unit[SGL_MAX_TEXTURE_UNITS];
    sgl_texture_object *default_object[SGL_TEX_TARGETS];
    struct sgl_tex_names *names;
    /* Derived at validate (texture.c, sgl_tex_validate): the object each unit samples, NULL when
     * the unit is disabled or its texture incomplete (spec 3.8.16: as if disabled). 2D wins
     * over 1D. */
    const sgl_texture_object *active[SGL_MAX_TEXTURE_UNITS];
    unsigned active_mask;    /* bit u: unit u samples */
} sgl_texture_state;

#endif
