/* glut_output.c - output files written without following planted links or replacing device
 * nodes: a random O_EXCL temporary renamed over a regular file, in place for devices and FIFOs
 * (the rules are in glut_output.h). */
/* lstat, fchmod, fsync, fdopen: POSIX 2008 beside C11 (the tools compile this file too, without
 * the library's -D_POSIX_C_SOURCE) */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include "glut_output.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* Attempts at a fresh temporary name before giving up. A collision needs a file already there
 * under one of 2^64 names, so only someone planting names on purpose ever causes a retry; the
 * bound keeps that from looping forever. */
#define OUTPUT_TEMP_ATTEMPTS 64

static int fail(sgl_glut_output *out, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(sgl_glut_output *out, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out->error, sizeof out->error, fmt, ap);
    va_end(ap);
    return -1;
}

static const char *kind_name(mode_t m)
{
    return S_ISDIR(m) ? "a directory" : S_ISBLK(m) ? "a block device" : S_ISSOCK(m) ? "a socket"
                                                                             : "not a file";
}

/* 64 bits that differ between calls, threads, processes and runs: a counter, the clock, the
 * process id and a stack address, through splitmix64's finalizer. Not a secret: O_EXCL, not
 * the name, is what keeps a planted file from being used; the mixing only makes a collision
 * (and so a retry) rare. */
static uint64_t temp_bits(void)
{
    static atomic_uint_fast64_t counter;
    struct timespec ts = {0, 0};
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t z = (uint64_t)atomic_fetch_add(&counter, 1) * 0x9e3779b97f4a7c15u;
    z ^= (uint64_t)ts.tv_sec << 30 ^ (uint64_t)ts.tv_nsec ^ (uint64_t)getpid() << 40;
    z ^= (uint64_t)(uintptr_t)&ts;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* PATH is missing or a regular file: a new temporary beside it. keep_mode: PATH exists and the
 * new file takes its permission bits (mode); otherwise open() gives 0666 less the umask, as for
 * any newly created file. */
static int open_temp(sgl_glut_output *out, int keep_mode, mode_t mode)
{
    const char *slash = strrchr(out->path, '/');
    size_t dir_len = slash ? (size_t)(slash - out->path) + 1 : 0;
    /* directory, ".softgl-", 16 hex digits, ".tmp", NUL: the name never depends on PATH's own
     * length, so a file name near NAME_MAX still gets a temporary */
    size_t size = dir_len + 8 + 16 + 4 + 1;
    out->temp = malloc(size);
    if (!out->temp)
        return fail(out, "out of memory");
    int fd = -1;
    for (int attempt = 0; attempt < OUTPUT_TEMP_ATTEMPTS && fd < 0; attempt++) {
        snprintf(out->temp, size, "%.*s.softgl-%016llx.tmp", (int)dir_len, out->path,
                 (unsigned long long)temp_bits());
        /* O_EXCL: fails on anything already there, a symbolic link included, never follows */
        fd = open(out->temp, O_WRONLY | O_CREAT | O_EXCL | O_NOCTTY | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    if (fd < 0) {
        int e = errno;
        free(out->temp);
        out->temp = NULL;
        return fail(out, "cannot create a temporary file in its directory: %s", strerror(e));
    }
    if ((keep_mode && fchmod(fd, mode) != 0) || !(out->file = fdopen(fd, "wb"))) {
        int e = errno;
        close(fd);
        unlink(out->temp);
        free(out->temp);
        out->temp = NULL;
        return fail(out, "cannot set up a temporary file: %s", strerror(e));
    }
    out->sync = 1;
    return 0;
}

/* PATH is a character device, a FIFO, or a link (via_link) to be followed: written in place. */
static int open_in_place(sgl_glut_output *out, int via_link)
{
    /* Without a link, O_NOFOLLOW keeps to the node lstat saw, should a link replace it since.
     * Never O_CREAT: a dangling link is not followed to create its target. A FIFO's open waits
     * for a reader, as any writer's does. */
    int fd = open(out->path, O_WRONLY | O_NOCTTY | O_CLOEXEC | (via_link ? 0 : O_NOFOLLOW));
    if (fd < 0) {
        if (via_link && errno == ENOENT)
            return fail(out, "is a symbolic link to a missing file (not followed to create it)");
        return fail(out, "cannot open: %s", strerror(errno));
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int e = errno;
        close(fd);
        return fail(out, "cannot open: %s", strerror(e));
    }
    if (!S_ISREG(st.st_mode) && !S_ISCHR(st.st_mode) && !S_ISFIFO(st.st_mode)) {
        close(fd);
        return fail(out, "%s %s, not a file to write", via_link ? "leads to" : "is",
                    kind_name(st.st_mode));
    }
    /* a regular file behind a link: rewritten from the start, as > would */
    if (S_ISREG(st.st_mode) && ftruncate(fd, 0) != 0) {
        int e = errno;
        close(fd);
        return fail(out, "cannot truncate: %s", strerror(e));
    }
    if (!(out->file = fdopen(fd, "wb"))) {
        int e = errno;
        close(fd);
        return fail(out, "cannot open: %s", strerror(e));
    }
    out->sync = S_ISREG(st.st_mode);
    return 0;
}

int sgl_glut_output_open(sgl_glut_output *out, const char *path)
{
    memset(out, 0, sizeof *out);
    out->path = path;
    struct stat st;
    if (lstat(path, &st) != 0) {
        if (errno != ENOENT) /* ENOTDIR, EACCES, ENAMETOOLONG, ELOOP... */
            return fail(out, "cannot write: %s", strerror(errno));
        return open_temp(out, 0, 0);
    }
    if (S_ISREG(st.st_mode))
        return open_temp(out, 1, st.st_mode & 0777);
    if (S_ISLNK(st.st_mode) || S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
        return open_in_place(out, S_ISLNK(st.st_mode));
    return fail(out, "is %s, not a file to write", kind_name(st.st_mode));
}

int sgl_glut_output_commit(sgl_glut_output *out)
{
    int rc = 0;
    errno = 0;
    /* ferror: a write that failed earlier (the buffer filled on /dev/full) left its mark there;
     * the flush then usually fails again with the reason in errno */
    int bad = ferror(out->file);
    bad |= fflush(out->file) != 0;
    if (bad || (out->sync && fsync(fileno(out->file)) != 0))
        rc = fail(out, "cannot write: %s", errno ? strerror(errno) : "write error");
    if (fclose(out->file) != 0 && rc == 0)
        rc = fail(out, "cannot write: %s", strerror(errno));
    out->file = NULL;
    if (out->temp) {
        if (rc == 0 && rename(out->temp, out->path) != 0)
            rc = fail(out, "cannot rename a temporary file over it: %s", strerror(errno));
        if (rc != 0)
            unlink(out->temp);
        free(out->temp);
        out->temp = NULL;
    }
    return rc;
}

void sgl_glut_output_discard(sgl_glut_output *out)
{
    if (out->file)
        fclose(out->file);
    out->file = NULL;
    if (out->temp) {
        unlink(out->temp);
        free(out->temp);
        out->temp = NULL;
    }
}
