/* glut_output.h - writing an output file that never follows a planted link or replaces a device
 * (glut_output.c). Library-private to softgl-glut (its headless frames); the command-line tools
 * compile glut_output.c in as well, as they do glut_font_data.c, so both keep one rule.
 *
 * What PATH is decides how it is written, as lstat sees it:
 *   - missing, or a regular file: atomically. The data goes to a new temporary file, created
 *     with O_EXCL under a random name in PATH's directory (so nothing planted under a guessable
 *     name is followed and rename() cannot cross file systems), and is flushed, fsynced and
 *     renamed over PATH. A new file gets mode 0666 less the umask, a replaced one keeps its
 *     permission bits. A failure removes the temporary and leaves PATH as it was.
 *   - a character device or a FIFO (/dev/null, /dev/stdout's terminal or pipe, mkfifo): written
 *     in place; the node itself is never replaced.
 *   - a symbolic link: followed by open() (so the kernel's protected_symlinks rules apply) but
 *     never to create a file (a dangling link is refused); what it leads to is written in place,
 *     a regular file truncated first as a shell's > would. A link is never replaced: /dev/stdout
 *     redirected to a file writes that file.
 *   - anything else (a directory, a block device, a socket): refused, nothing is opened. */
#ifndef SGL_GLUT_OUTPUT_H
#define SGL_GLUT_OUTPUT_H

#include <stdio.h>

typedef struct sgl_glut_output {
    FILE *file;       /* where the data goes, opened "wb" */
    char *temp;       /* the temporary renamed over path at commit; NULL when writing in place */
    const char *path; /* the caller's name, not copied: it must live until commit or discard */
    int sync;         /* a regular file: fsync before the rename (devices and FIFOs have none) */
    /* After a failure, why, without the file name (the caller names the file): "is a
     * directory", "cannot write: No space left on device" ... */
    char error[160];
} sgl_glut_output;

/* Opens path for writing as described above. Returns 0, or -1 with out->error set and nothing
 * left open or created. */
int sgl_glut_output_open(sgl_glut_output *out, const char *path);
/* Finishes the file: flush, fsync for a regular file, close, and rename the temporary over
 * path. Returns 0, or -1 with out->error set and the temporary removed. Frees out's resources
 * either way. */
int sgl_glut_output_commit(sgl_glut_output *out);
/* Gives up on the file: closes it and removes the temporary (path is left as it was; a device
 * or a file written in place through a link keeps what was written). */
void sgl_glut_output_discard(sgl_glut_output *out);

#endif
