/* scale_image.c - gluScaleImage output, printed byte by byte (or value by value), for shrinking,
 * enlarging, exact halving, mixed directions, several formats and types, and the pixel store
 * modes GLU reads (alignment, row length, skips, byte swapping); plus its error returns. Built
 * against Mesa's GLU and against softgl-glu; glu.scale_image requires equal output. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

static unsigned char in[4096], out[16384];

static void fill(int n)
{
    /* A deterministic pattern with every byte value and steep edges. */
    unsigned s = 12345u;
    for (int i = 0; i < n; i++) {
        s = s * 1103515245u + 12345u;
        in[i] = (unsigned char)((i % 7 == 0) ? 255 : (i % 5 == 0) ? 0 : (s >> 16));
    }
}

static void run(const char *what, GLenum format, int wi, int hi, GLenum ti, int wo, int ho,
                GLenum to, int out_bytes)
{
    memset(out, 0xAB, sizeof out);
    GLint r = gluScaleImage(format, wi, hi, ti, in, wo, ho, to, out);
    printf("== %s: %d -> %d\n", what, r, out_bytes);
    for (int i = 0; i < out_bytes + 4; i++) /* and a few past the end: untouched */
        printf("%u%c", out[i], i % 32 == 31 ? '\n' : ' ');
    printf("\n");
}

int main(void)
{
    static GLubyte buf[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16))
        return 1;
    fill(sizeof in);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    run("rgb shrink 7x5 -> 3x2", GL_RGB, 7, 5, GL_UNSIGNED_BYTE, 3, 2, GL_UNSIGNED_BYTE, 18);
    run("rgb enlarge 3x2 -> 8x5", GL_RGB, 3, 2, GL_UNSIGNED_BYTE, 8, 5, GL_UNSIGNED_BYTE, 120);
    run("rgba halve 8x6 -> 4x3", GL_RGBA, 8, 6, GL_UNSIGNED_BYTE, 4, 3, GL_UNSIGNED_BYTE, 48);
    run("rgba npot 5x3 -> 4x4", GL_RGBA, 5, 3, GL_UNSIGNED_BYTE, 4, 4, GL_UNSIGNED_BYTE, 64);
    run("luminance 9x1 -> 4x3", GL_LUMINANCE, 9, 1, GL_UNSIGNED_BYTE, 4, 3, GL_UNSIGNED_BYTE, 12);
    run("la 6x6 -> 4x9", GL_LUMINANCE_ALPHA, 6, 6, GL_UNSIGNED_BYTE, 4, 9, GL_UNSIGNED_BYTE, 72);
    run("alpha 4x4 -> 1x1", GL_ALPHA, 4, 4, GL_UNSIGNED_BYTE, 1, 1, GL_UNSIGNED_BYTE, 1);
    run("bgra 3x3 -> 5x2", GL_BGRA, 3, 3, GL_UNSIGNED_BYTE, 5, 2, GL_UNSIGNED_BYTE, 40);
    run("ubyte -> ushort", GL_RGB, 5, 4, GL_UNSIGNED_BYTE, 3, 3, GL_UNSIGNED_SHORT, 54);
    run("ushort -> ubyte", GL_LUMINANCE, 8, 4, GL_UNSIGNED_SHORT, 3, 2, GL_UNSIGNED_BYTE, 6);
    run("ushort 4x4 -> 2x2", GL_RGBA, 4, 4, GL_UNSIGNED_SHORT, 2, 2, GL_UNSIGNED_SHORT, 32);
    /* Pixel store: padded rows, a row length, skips, swapped bytes. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    run("aligned rgb 5x3 -> 3x3", GL_RGB, 5, 3, GL_UNSIGNED_BYTE, 3, 3, GL_UNSIGNED_BYTE, 48);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    run("row length and skips", GL_RGB, 4, 3, GL_UNSIGNED_BYTE, 3, 2, GL_UNSIGNED_BYTE, 64);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    run("swapped ushort", GL_LUMINANCE, 4, 2, GL_UNSIGNED_SHORT, 2, 3, GL_UNSIGNED_SHORT, 12);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    /* Errors: sizes, format, type; a zero size does nothing. */
    run("negative size", GL_RGB, -1, 2, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE, 0);
    run("bad format", GL_RGB + 100, 2, 2, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE, 0);
    run("bad type", GL_RGB, 2, 2, GL_RGB, 2, 2, GL_UNSIGNED_BYTE, 0);
    run("zero size", GL_RGB, 0, 2, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}
