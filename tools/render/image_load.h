/* image_load.h - texture decoding for softgl-render: PNG (libpng) and JPEG (libjpeg) files or
 * in-memory data (a model's embedded, still-compressed textures) to 8-bit RGBA rows. */
#ifndef SGL_RENDER_IMAGE_LOAD_H
#define SGL_RENDER_IMAGE_LOAD_H

#include <stddef.h>

struct sgl_image {
    int width, height;     /* in pixels, both >= 1 once decoded */
    unsigned char *rgba;   /* width * height * 4 bytes, rows top-down as stored in the file */
};

/* What a failed decode was: the caller treats a corrupt image as bad input but may go on
 * without a texture that is only missing or in a format these libraries do not read. */
enum sgl_image_status {
    SGL_IMAGE_OK = 0,
    SGL_IMAGE_BAD,         /* PNG or JPEG data that does not decode (or out of memory) */
    SGL_IMAGE_UNSUPPORTED, /* neither PNG nor JPEG (TGA, BMP, DDS...) */
    SGL_IMAGE_MISSING,     /* the file does not exist */
};

/* Decode PNG or JPEG data (recognised by its signature, not by a name). On failure returns
 * the status and writes the reason (no file name, no newline) into err. */
int sgl_image_decode(const unsigned char *data, size_t size, struct sgl_image *img, char *err,
                     size_t err_size);
/* Read and decode a whole file; on failure returns the status with the reason in err. */
int sgl_image_load(const char *path, struct sgl_image *img, char *err, size_t err_size);
void sgl_image_free(struct sgl_image *img);

#endif
