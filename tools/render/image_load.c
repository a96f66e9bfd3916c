/* image_load.c - decodes a model's textures, PNG with libpng's simplified API and JPEG with
 * libjpeg, to RGBA8; every failure comes back as a reason string, never as a crash or exit. */
#include "image_load.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* RENDER_HAVE_JPEG: set by the build when libjpeg is found (Debian libjpeg-dev); without it
 * JPEG textures fail with a message saying so. jpeglib.h needs stdio.h first. */
#ifdef RENDER_HAVE_JPEG
#include <jpeglib.h>
#include <jerror.h>
#endif

/* Larger sides than this are certainly a corrupt header; they would also overflow the
 * width * height * 4 byte count on 32-bit size_t. */
#define MAX_SIDE 16384

static int decode_png(const unsigned char *data, size_t size, struct sgl_image *img, char *err,
                      size_t err_size)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&pi, data, size)) {
        snprintf(err, err_size, "bad PNG data (%s)", pi.message);
        return SGL_IMAGE_BAD;
    }
    if (pi.width < 1 || pi.height < 1 || pi.width > MAX_SIDE || pi.height > MAX_SIDE) {
        snprintf(err, err_size, "PNG size %ux%u out of range", pi.width, pi.height);
        png_image_free(&pi);
        return SGL_IMAGE_BAD;
    }
    pi.format = PNG_FORMAT_RGBA;
    unsigned char *rgba = malloc(PNG_IMAGE_SIZE(pi));
    if (!rgba) {
        snprintf(err, err_size, "out of memory for a %ux%u PNG", pi.width, pi.height);
        png_image_free(&pi);
        return SGL_IMAGE_BAD;
    }
    if (!png_image_finish_read(&pi, NULL, rgba, 0, NULL)) {
        snprintf(err, err_size, "bad PNG data (%s)", pi.message);
        free(rgba);
        png_image_free(&pi);
        return SGL_IMAGE_BAD;
    }
    img->width = (int)pi.width;
    img->height = (int)pi.height;
    img->rgba = rgba;
    return 0;
}

#ifdef RENDER_HAVE_JPEG
/* libjpeg reports errors through error_exit, which must not return: jump back to the decoder
 * with the library's message kept for the caller. */
struct jpeg_err {
    struct jpeg_error_mgr mgr;
    jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
    int truncated; /* the data ended early: libjpeg pads with grey and only warns */
};

static void jpeg_fail(j_common_ptr cinfo)
{
    struct jpeg_err *je = (struct jpeg_err *)cinfo->err;
    je->mgr.format_message(cinfo, je->message);
    longjmp(je->jump, 1);
}

/* Warnings (level -1) about corrupt but decodable data are not fatal and stay quiet, as in
 * any viewer; a truncated file is bad input, though, since half the texture would be grey. */
static void jpeg_quiet(j_common_ptr cinfo, int level)
{
    struct jpeg_err *je = (struct jpeg_err *)cinfo->err;
    if (level < 0 && je->mgr.msg_code == JWRN_JPEG_EOF)
        je->truncated = 1;
}

static int decode_jpeg(const unsigned char *data, size_t size, struct sgl_image *img, char *err,
                       size_t err_size)
{
    struct jpeg_decompress_struct cinfo;
    struct jpeg_err je;
    /* volatile: assigned between setjmp and a possible longjmp, read after it. */
    unsigned char *volatile rgba = NULL;
    unsigned char *volatile row = NULL;
    cinfo.err = jpeg_std_error(&je.mgr);
    je.mgr.error_exit = jpeg_fail;
    je.mgr.emit_message = jpeg_quiet;
    je.truncated = 0;
    if (setjmp(je.jump)) {
        snprintf(err, err_size, "bad JPEG data (%s)", je.message);
        jpeg_destroy_decompress(&cinfo);
        free(rgba);
        free(row);
        return SGL_IMAGE_BAD;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, data, (unsigned long)size);
    jpeg_read_header(&cinfo, TRUE);
    cinfo.out_color_space = JCS_RGB; /* libjpeg converts greyscale and YCbCr; CMYK fails */
    jpeg_start_decompress(&cinfo);
    unsigned w = cinfo.output_width, h = cinfo.output_height;
    if (w < 1 || h < 1 || w > MAX_SIDE || h > MAX_SIDE || cinfo.output_components != 3) {
        snprintf(err, err_size, "JPEG size %ux%u or %d components unsupported", w, h,
                 cinfo.output_components);
        jpeg_destroy_decompress(&cinfo);
        return SGL_IMAGE_BAD;
    }
    rgba = malloc((size_t)w * h * 4);
    row = malloc((size_t)w * 3);
    if (!rgba || !row) {
        snprintf(err, err_size, "out of memory for a %ux%u JPEG", w, h);
        jpeg_destroy_decompress(&cinfo);
        free(rgba);
        free(row);
        return SGL_IMAGE_BAD;
    }
    while (cinfo.output_scanline < h) {
        unsigned y = cinfo.output_scanline;
        JSAMPROW rows[1] = {row};
        jpeg_read_scanlines(&cinfo, rows, 1);
        unsigned char *d = rgba + (size_t)y * w * 4;
        for (unsigned x = 0; x < w; x++) {
            d[4 * x] = row[3 * x];
            d[4 * x + 1] = row[3 * x + 1];
            d[4 * x + 2] = row[3 * x + 2];
            d[4 * x + 3] = 255;
        }
    }
    jpeg_finish_decompress(&cinfo);
    jpeg_destroy_decompress(&cinfo);
    free(row);
    if (je.truncated) {
        snprintf(err, err_size, "bad JPEG data (the file ends early)");
        free(rgba);
        return SGL_IMAGE_BAD;
    }
    img->width = (int)w;
    img->height = (int)h;
    img->rgba = rgba;
    return 0;
}
#else
static int decode_jpeg(const unsigned char *data, size_t size, struct sgl_image *img, char *err,
                       size_t err_size)
{
    (void)data;
    (void)size;
    (void)img;
    snprintf(err, err_size, "JPEG image, but softgl-render was built without libjpeg");
    return SGL_IMAGE_UNSUPPORTED;
}
#endif

int sgl_image_decode(const unsigned char *data, size_t size, struct sgl_image *img, char *err,
                     size_t err_size)
{
    static const unsigned char png_sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    img->width = img->height = 0;
    img->rgba = NULL;
    if (size >= 8 && memcmp(data, png_sig, 8) == 0)
        return decode_png(data, size, img, err, err_size);
    if (size >= 3 && data[0] == 0xff && data[1] == 0xd8 && data[2] == 0xff)
        return decode_jpeg(data, size, img, err, err_size);
    snprintf(err, err_size, "not a PNG or JPEG image (the only formats read)");
    return SGL_IMAGE_UNSUPPORTED;
}

int sgl_image_load(const char *path, struct sgl_image *img, char *err, size_t err_size)
{
    img->width = img->height = 0;
    img->rgba = NULL;
    FILE *f = fopen(path, "rb");
    if (!f) {
        int missing = errno == ENOENT || errno == ENOTDIR;
        snprintf(err, err_size, "%s", strerror(errno));
        return missing ? SGL_IMAGE_MISSING : SGL_IMAGE_BAD;
    }
    unsigned char *data = NULL;
    size_t size = 0, cap = 0;
    for (;;) {
        if (size == cap) {
            size_t ncap = cap ? cap * 2 : 65536;
            unsigned char *n = realloc(data, ncap);
            if (!n) {
                snprintf(err, err_size, "out of memory reading the file");
                free(data);
                fclose(f);
                return SGL_IMAGE_BAD;
            }
            data = n;
            cap = ncap;
        }
        size_t got = fread(data + size, 1, cap - size, f);
        size += got;
        if (got == 0)
            break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        snprintf(err, err_size, "read error");
        free(data);
        return SGL_IMAGE_BAD;
    }
    int rc = sgl_image_decode(data, size, img, err, err_size);
    free(data);
    return rc;
}

void sgl_image_free(struct sgl_image *img)
{
    free(img->rgba);
    img->rgba = NULL;
    img->width = img->height = 0;
}
