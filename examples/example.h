/* example.h - what the example programs share: parse [OUTPUT.png] [WIDTHxHEIGHT], make an OSMesa
 * context on a client buffer, draw, write the buffer as a PNG (example.c). */
#ifndef EXAMPLE_H
#define EXAMPLE_H

typedef struct example {
    const char *default_output; /* PNG written when no OUTPUT is given */
    int width, height;          /* default size in pixels */
    int min_width;              /* smallest width accepted (side-by-side examples need 2) */
    int stencil_bits;           /* 0 or 8 */
    /* Draws the frame into the current context; returns 0, or 1 after printing why not. */
    int (*draw)(int width, int height);
    const char *what;           /* printed after "wrote FILE (WxH)" */
} example;

/* The whole main(): returns the exit status (0, 1 on failure, 2 for bad usage). */
int example_run(const example *ex, int argc, char **argv);

#endif
