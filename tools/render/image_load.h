/* image_load.h - texture decoding for softgl-render: PNG (libpng), JPEG (libjpeg), TGA and BMP
 * (decoded here) files or in-memory data (a model's embedded, still-compressed textures) to
 * 8-bit RGBA rows. */
#ifndef SGL_RENDER_IMAGE_LOAD_H
#define SGL_RENDER_IMAGE_LOAD_H

#include <stddef.h>

/* The largest image any decoder here accepts, checked against the file's header before the
 * pixels are allocated, so that a few bytes claiming a huge size cost neither memory nor time.
 * A side may be up to 4 times GL_MAX_TEXTURE_SIZE (4096; the model loader halves larger images
 * until they fit), the whole image up to 8192 x 8192 pixels: 256 MiB of RGBA, 4 times the
 * largest texture the GL takes. */
#define SGL_IMAGE_MAX_SIDE 16384
#define SGL_IMAGE_MAX_PIXELS (8192L * 8192L)

struct sgl_image {
    int width, height;     /* in pixels, both >= 1 once decoded */
    unsigned char *rgba;   /* width * height * 4 bytes, rows top-down as stored in the file */
};

/* What a failed decode was: the caller treats a corrupt image as bad input but may go on
 * without a texture that is only missing or in a format not read here. */
enum sgl_image_status {
    SGL_IMAGE_OK = 0,
    SGL_IMAGE_BAD,         /* PNG, JPEG, TGA or BMP data that does not decode: truncated,
                              inconsistent or out of range (or out of memory) */
    SGL_IMAGE_UNSUPPORTED, /* none of those (DDS, TIFF...), or a variant not read (BMP with
                              embedded JPEG/PNG, 2 or 64 bits per pixel, OS/2 2.x headers) */
    SGL_IMAGE_MISSING,     /* the file does not exist */
};

/* Decode PNG, JPEG, TGA or BMP data, recognised by content, not by a name: PNG, JPEG and BMP
 * by their signatures, TGA (which has none) when nothing else matched and its 18-byte header
 * is self-consistent. On failure returns the status and writes the reason (no file name, no
 * newline) into err; img is then empty. */
int sgl_image_decode(const unsigned char *data, size_t size, struct sgl_image *img, char *err,
                     size_t err_size);
/* Read and decode a whole file as sgl_image_decode does; a name ending in .tga only makes the
 * reason more specific when the data is not TGA. On failure returns the status with the
 * reason in err. */
int sgl_image_load(const char *path, struct sgl_image *img, char *err, size_t err_size);
void sgl_image_free(struct sgl_image *img);
/* 1 when a w x h image is within the limits above (both sides >= 1), else 0. */
int sgl_image_size_ok(unsigned long w, unsigned long h);

#endif
