/* image.h - writing a rendered RGBA buffer as PNG or PPM, atomically (image.c). */
#ifndef SGL_RENDER_IMAGE_H
#define SGL_RENDER_IMAGE_H

/* Writes the w x h RGBA8 buffer (rows bottom-up, as OSMesa leaves them) to path: binary PPM
 * when path ends in .ppm, PNG otherwise. A missing or regular path gets the image through a
 * random temporary file beside it that is renamed over it, so a failure leaves no partial file
 * and nothing planted under a temporary name is followed; a device or FIFO is written in place
 * and a directory refused (the rules: src/glut/glut_output.h). Returns 0, or 1 after printing
 * one line naming the file and why. */
int render_write_image(const char *path, const unsigned char *rgba, int w, int h);

#endif
