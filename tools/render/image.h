/* image.h - writing a rendered RGBA buffer as PNG or PPM, atomically (image.c). */
#ifndef SGL_RENDER_IMAGE_H
#define SGL_RENDER_IMAGE_H

#include <stdio.h>

/* Writes the w x h RGBA8 buffer (rows bottom-up, as OSMesa leaves them) to path: binary PPM
 * when path ends in .ppm, PNG otherwise. A missing or regular path gets the image through a
 * random temporary file beside it that is renamed over it, so a failure leaves no partial file
 * and nothing planted under a temporary name is followed; a device or FIFO is written in place
 * and a directory refused (the rules: src/glut/glut_output.h). Returns 0, or 1 after printing
 * one line naming the file and why. */
int render_write_image(const char *path, const unsigned char *rgba, int w, int h);

/* Where a line saying path was written goes: stderr when path is standard output's own file
 * (-o /dev/stdout into a pipe or a file), so the image stream carries nothing else; stdout
 * otherwise. */
FILE *render_note_stream(const char *path);

#endif
