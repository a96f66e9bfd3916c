/* texgen_util.h - the texture of the texture-coordinate-generation scenes (texgen_*.c,
 * lit_textured_sphere.c): smooth, asymmetric and colour-distinct, so that a wrong coordinate
 * shows as a shifted, flipped or swapped pattern, while linear filtering of a magnified texture
 * keeps the comparison with Mesa free of texel-boundary noise. */
#ifndef IMG_TEXGEN_UTIL_H
#define IMG_TEXGEN_UTIL_H

#include <GL/gl.h>
#include <math.h>

#define TG_SIZE 32

/* Make, bind and load a TG_SIZE^2 RGBA texture on the active unit's GL_TEXTURE_2D: red rises
 * along s, green along t (one period each, smoothly), blue is a soft diagonal band, and a
 * yellow "F" (three bars, hard edges) marks orientation. GL_LINEAR filters, GL_REPEAT. */
static inline GLuint tg_texture(void)
{
    static GLubyte texels[TG_SIZE][TG_SIZE][4];
    for (int j = 0; j < TG_SIZE; j++) {
        for (int i = 0; i < TG_SIZE; i++) {
            double s = (i + 0.5) / TG_SIZE, t = (j + 0.5) / TG_SIZE;
            double r = 0.5 - 0.45 * cos(2 * 3.14159265358979 * s);
            double g = 0.5 - 0.45 * cos(2 * 3.14159265358979 * t);
            double d = s - t;
            double b = 0.15 + 0.7 * exp(-d * d * 20);
            /* The "F": a vertical bar and two horizontal ones, in texels. */
            int f = (i >= 8 && i < 12 && j >= 6 && j < 26) || (i >= 8 && i < 22 && j >= 22 && j < 26) ||
                    (i >= 8 && i < 18 && j >= 14 && j < 18);
            if (f) {
                r = 1.0;
                g = 0.9;
                b = 0.1;
            }
            texels[j][i][0] = (GLubyte)(r * 255 + 0.5);
            texels[j][i][1] = (GLubyte)(g * 255 + 0.5);
            texels[j][i][2] = (GLubyte)(b * 255 + 0.5);
            texels[j][i][3] = 255;
        }
    }
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TG_SIZE, TG_SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return name;
}

/* Set the mode (and, for the linear modes, the plane) of one coordinate. */
static inline void tg_gen(GLenum coord, GLenum mode, GLenum plane_name, float a, float b, float c, float d)
{
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, (GLint)mode);
    if (plane_name) {
        const GLfloat p[4] = {a, b, c, d};
        glTexGenfv(coord, plane_name, p);
    }
}

#endif
