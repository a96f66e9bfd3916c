/* tex_formats.c - glTexImage2D with every client format and type: 10 formats x 7 component
 * types, then the packed types with the formats they allow (3_3_2, 5_6_5 and their _REV forms
 * with RGB; 4_4_4_4, 5_5_5_1, 8_8_8_8, 10_10_10_2 and their _REV forms with RGBA and BGRA),
 * one 4x4 texture each, drawn with GL_REPLACE and GL_NEAREST in a grid of cells (reading order,
 * top left first).
 *
 * The client data are the same bytes for every cell (a fixed pseudo-random sequence), so each
 * cell shows how that format/type unpacks them: signed types give negative values for half
 * the bytes, clamped to 0 when stored. Internal format GL_RGBA keeps every channel, alpha
 * included (written to the framebuffer as it is). Texel boundaries fall between pixel
 * centres (6 pixels a texel). */
#include "harness.h"
#include "scene_util.h"

#include <string.h>

static const struct {
    GLenum format, type;
} cells[] = {
#define BASIC(f)                                                                                  \
    {f, GL_UNSIGNED_BYTE}, {f, GL_BYTE}, {f, GL_UNSIGNED_SHORT}, {f, GL_SHORT},                   \
        {f, GL_UNSIGNED_INT}, {f, GL_INT}, {f, GL_FLOAT}
    BASIC(GL_RGBA), BASIC(GL_RGB), BASIC(GL_BGRA), BASIC(GL_BGR), BASIC(GL_LUMINANCE),
    BASIC(GL_LUMINANCE_ALPHA), BASIC(GL_ALPHA), BASIC(GL_RED), BASIC(GL_GREEN), BASIC(GL_BLUE),
#undef BASIC
    {GL_RGB, GL_UNSIGNED_BYTE_3_3_2}, {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV},
    {GL_RGB, GL_UNSIGNED_SHORT_5_6_5}, {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV},
#define PACKED(f)                                                                                 \
    {f, GL_UNSIGNED_SHORT_4_4_4_4}, {f, GL_UNSIGNED_SHORT_4_4_4_4_REV},                           \
        {f, GL_UNSIGNED_SHORT_5_5_5_1}, {f, GL_UNSIGNED_SHORT_1_5_5_5_REV},                       \
        {f, GL_UNSIGNED_INT_8_8_8_8}, {f, GL_UNSIGNED_INT_8_8_8_8_REV},                           \
        {f, GL_UNSIGNED_INT_10_10_10_2}, {f, GL_UNSIGNED_INT_2_10_10_10_REV}
    PACKED(GL_RGBA), PACKED(GL_BGRA),
#undef PACKED
};

enum { COLS = 10, ROWS = 9, CELL = 25, TEX = 4, SIDE = 24 };

static void draw(int w, int h)
{
    /* 4x4 texels of at most 4 components of at most 4 bytes: 256 bytes. Floats get values in
     * [-0.25, 1.25] instead of raw bytes (random bit patterns would be NaN or huge). */
    static GLubyte bytes[TEX * TEX * 4 * 4];
    static GLfloat floats[TEX * TEX * 4];
    unsigned x = 12345;
    for (size_t i = 0; i < sizeof bytes; i++) {
        x = x * 1103515245u + 12345u;
        bytes[i] = (GLubyte)(x >> 16);
    }
    for (int i = 0; i < TEX * TEX * 4; i++)
        floats[i] = -0.25f + 1.5f * (float)bytes[i] / 255.0f;

    glClearColor(0.3f, 0.3f, 0.35f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    su_pixel_space(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (size_t k = 0; k < sizeof cells / sizeof cells[0]; k++) {
        const void *src = cells[k].type == GL_FLOAT ? (const void *)floats : (const void *)bytes;
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, cells[k].format, cells[k].type, src);
        int col = (int)k % COLS, row = (int)k / COLS;
        float x0 = (float)(3 + col * CELL), y0 = (float)(h - 3 - (row + 1) * CELL + 1);
        float x1 = x0 + SIDE, y1 = y0 + SIDE;
        glBegin(GL_TRIANGLES);
        glTexCoord2f(0, 0); glVertex2f(x0, y0);
        glTexCoord2f(1, 0); glVertex2f(x1, y0);
        glTexCoord2f(1, 1); glVertex2f(x1, y1);
        glTexCoord2f(0, 0); glVertex2f(x0, y0);
        glTexCoord2f(1, 1); glVertex2f(x1, y1);
        glTexCoord2f(0, 1); glVertex2f(x0, y1);
        glEnd();
    }
}

const struct scene_desc scene = {.draw = draw};
