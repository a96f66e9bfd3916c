/* showcase.h - the shading lecture's figures as sheets of labeled panels, rendered live by softgl
 * through the OSMesa API only (showcase.c). */
#ifndef SGL_RENDER_SHOWCASE_H
#define SGL_RENDER_SHOWCASE_H

#include <stdio.h>

#include "options.h"

/* Prints each sheet's name and title, one a line. */
void showcase_list(FILE *f);
/* Renders every sheet (or o->showcase alone) to o->output (default showcase.png). Returns the
 * exit status: 0, 1 after a message (context, output file), 2 for an unknown sheet name. */
int showcase_run(const struct render_opts *o);

#endif
