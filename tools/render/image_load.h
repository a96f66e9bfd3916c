/* image_load.h - texture decoding for softgl-render: PNG (libpng), JPEG (libjpeg), TGA and BMP
 * (decoded here) files or in-memory data (a model's embedded, still-compressed textures) to
 * 8-bit RGBA rows. */
#ifndef SGL_RENDER_IMAGE_LOAD_H
#define SGL_RENDER_IMAGE_LOAD_H

#include <stddef.h>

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

#endif
