/* mipmap_levels.c - the texture levels gluBuild2DMipmaps and gluBuild1DMipmaps create: for
 * non-power-of-two images (scaled to the power of two GLU picks: 45 -> 32, 23 -> 16, 13 -> 16,
 * 6 -> 8, 5 -> 4), an already power-of-two image, a non-square one and a luminance one, every
 * level's size (glGetTexLevelParameteriv) and texels (glGetTexImage) are printed, with the
 * builder's return value; then the error returns for bad sizes, formats and types, and the
 * *Levels forms. Built against Mesa's GLU and against softgl-glu; glu.mipmap_levels requires
 * equal sizes and texels within 1 (measured: the 2D levels are equal, the 1D builder's rounding
 * differs from Mesa's by one in a few texels). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>

static GLubyte img[64 * 64 * 4], back[64 * 64 * 4];

static void pattern(int n)
{
    unsigned s = 99u;
    for (int i = 0; i < n; i++) {
        s = s * 1664525u + 1013904223u;
        img[i] = (GLubyte)((i % 9 == 0) ? 255 : (s >> 24));
    }
}

static void levels(GLenum target, GLenum format, int nc)
{
    for (int l = 0; l < 12; l++) {
        GLint w = 0, h = 0;
        glGetTexLevelParameteriv(target, l, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(target, l, GL_TEXTURE_HEIGHT, &h);
        if (w == 0)
            break;
        glGetTexImage(target, l, format, GL_UNSIGNED_BYTE, back);
        printf("level %d: %d x %d\n", l, (int)w, (int)h);
        for (int i = 0; i < w * h * nc; i++)
            printf("%u%c", back[i], i % 24 == 23 ? '\n' : ' ');
        printf("\n");
    }
}

static void build2d(const char *what, int w, int h, GLenum format, int nc)
{
    pattern(w * h * nc);
    GLint r = gluBuild2DMipmaps(GL_TEXTURE_2D, format == GL_LUMINANCE ? GL_LUMINANCE : GL_RGBA,
                                w, h, format, GL_UNSIGNED_BYTE, img);
    printf("== %s: %d\n", what, (int)r);
    levels(GL_TEXTURE_2D, format, nc);
}

int main(void)
{
    static GLubyte buf[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16))
        return 1;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLuint tex[8];
    glGenTextures(8, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    build2d("rgba 45 x 23", 45, 23, GL_RGBA, 4);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    build2d("rgba 8 x 8", 8, 8, GL_RGBA, 4);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    build2d("rgb 6 x 5", 6, 5, GL_RGB, 3);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    build2d("luminance 16 x 2", 16, 2, GL_LUMINANCE, 1);
    glBindTexture(GL_TEXTURE_1D, tex[4]);
    pattern(13 * 3);
    printf("== 1d rgb 13: %d\n",
           (int)gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 13, GL_RGB, GL_UNSIGNED_BYTE, img));
    levels(GL_TEXTURE_1D, GL_RGB, 3);
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    pattern(8 * 4 * 4);
    printf("== levels 2..3 of 8 x 4 as level 1: %d\n",
           (int)gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                                       1, 2, 3, img));
    levels(GL_TEXTURE_2D, GL_RGBA, 4);
    printf("== errors\n");
    printf("width 0: %d\n", (int)gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 4, GL_RGBA,
                                                    GL_UNSIGNED_BYTE, img));
    printf("height -1: %d\n", (int)gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, -1, GL_RGBA,
                                                      GL_UNSIGNED_BYTE, img));
    printf("bad format: %d\n", (int)gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA + 99,
                                                       GL_UNSIGNED_BYTE, img));
    printf("bad type: %d\n", (int)gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA,
                                                     GL_RGBA, img));
    printf("1d width 0: %d\n",
           (int)gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 0, GL_RGB, GL_UNSIGNED_BYTE, img));
    printf("levels, base above max: %d\n",
           (int)gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE,
                                       0, 3, 2, img));
    printf("levels, max beyond the last: %d\n",
           (int)gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE,
                                       0, 0, 4, img));
    printf("GL error %d\n", (int)glGetError());
    glDeleteTextures(8, tex);
    OSMesaDestroyContext(ctx);
    return 0;
}
