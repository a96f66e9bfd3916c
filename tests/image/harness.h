/* harness.h - what an image-test scene exports to the shared harness.
 *
 * Every scene file defines exactly one
 *     const struct scene_desc scene = { .draw = ..., ... };
 * Fields left at zero take the defaults listed beside them, so most scenes
 * only set .draw (and perhaps .width/.height).
 */
#ifndef IMG_HARNESS_H
#define IMG_HARNESS_H

#include <GL/gl.h>
#include <GL/osmesa.h>

/* Depth or stencil bits value meaning "none" (0 already means "default"). */
#define SCENE_NONE (-1)

struct scene_desc {
    /* Renders the scene into the current context; width and height are the
     * framebuffer size in pixels. The harness has already set the viewport
     * to the whole buffer; everything else is GL's initial state. */
    void (*draw)(int width, int height);
    int width;          /* pixels; 0 = 256 */
    int height;         /* pixels; 0 = 256 */
    GLenum format;      /* OSMESA_RGBA (0 = default), _BGRA, _ARGB, _RGB, _BGR */
    int depth_bits;     /* 0 = 24, SCENE_NONE = no depth buffer */
    int stencil_bits;   /* 0 = 8, SCENE_NONE = no stencil buffer */
    int y_down;         /* nonzero: OSMesaPixelStore(OSMESA_Y_UP, 0), row 0 on top */
    int row_length;     /* OSMESA_ROW_LENGTH in pixels; 0 = width (packed) */
    /* Format the Mesa reference build renders with instead of .format, for
     * formats Mesa 22.3 cannot render: OSMESA_BGR is rejected by
     * OSMesaMakeCurrent, and llvmpipe garbles primitives in OSMESA_RGB
     * buffers (softpipe renders them correctly). The PNG still gets alpha
     * 255 when .format has no alpha. 0 = same as .format. */
    GLenum mesa_format;
    int accum_bits;     /* accumulation buffer bits per channel; 0 = none */
    /* Channel type of the client buffer given to OSMesaMakeCurrent:
     * GL_UNSIGNED_BYTE (0 = default), GL_UNSIGNED_SHORT or GL_FLOAT. With the
     * wider types the PNG gets each channel rounded to 8 bits (v / 257, or
     * the float clamped to [0,1] times 255), and the harness also writes the
     * buffer's values at full precision to OUTPUT.png.hp, which run_scene
     * compares with hpcmp in 16-bit units. */
    GLenum type;
    /* With a wider type: the least number of distinct red values the buffer
     * must hold (a gradient finer than 8 bits); the run fails below it.
     * 0 = no check. */
    int min_red_levels;
};

extern const struct scene_desc scene;

#endif
