/* fuzz_util.c - the byte reader and output switch of fuzz_target.h. */
#include "fuzz_target.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static FILE *real_stderr;

FILE *sgl_fuzz_stderr(void)
{
    return real_stderr ? real_stderr : stderr;
}

void sgl_fuzz_quiet(void)
{
    real_stderr = stderr;
    if (getenv("SGL_FUZZ_VERBOSE"))
        return;
    /* glibc's stdout and stderr are assignable; the descriptors stay open for the sanitizers */
    FILE *null = fopen("/dev/null", "w");
    if (null) {
        stdout = null;
        stderr = null;
    }
}

unsigned sgl_fuzz_u8(sgl_fuzz_bytes *b)
{
    if (!b->n)
        return 0;
    b->n--;
    return *b->p++;
}

unsigned sgl_fuzz_u16(sgl_fuzz_bytes *b)
{
    unsigned lo = sgl_fuzz_u8(b);
    return lo | sgl_fuzz_u8(b) << 8;
}

uint32_t sgl_fuzz_u32(sgl_fuzz_bytes *b)
{
    uint32_t lo = sgl_fuzz_u16(b);
    return lo | (uint32_t)sgl_fuzz_u16(b) << 16;
}

unsigned sgl_fuzz_below(sgl_fuzz_bytes *b, unsigned n)
{
    return (n <= 256 ? sgl_fuzz_u8(b) : sgl_fuzz_u32(b)) % n;
}

float sgl_fuzz_float(sgl_fuzz_bytes *b)
{
    unsigned k = sgl_fuzz_u8(b);
    if (k != 0xff)
        return (float)((int)k - 128) / 16.0f;
    uint32_t bits = sgl_fuzz_u32(b);
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

size_t sgl_fuzz_take(sgl_fuzz_bytes *b, size_t max, const uint8_t **out)
{
    size_t n = sgl_fuzz_u8(b);
    if (n > max)
        n = max;
    if (n > b->n)
        n = b->n;
    *out = b->p;
    b->p += n;
    b->n -= n;
    return n;
}

char *sgl_fuzz_cstring(const uint8_t *data, size_t size)
{
    char *s = malloc(size + 1);
    if (!s)
        return NULL;
    memcpy(s, data, size);
    s[size] = '\0';
    return s;
}
