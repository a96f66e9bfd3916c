/* fuzz_target.h - what every input-fuzzing target in tests/fuzz shares: the libFuzzer entry
 * points it defines, a reader that turns the fuzzer's bytes into structured choices, and the
 * switch that keeps the tested code's messages (one per rejected input) off the terminal.
 *
 * Each target (image_fuzzer.c, model_fuzzer.c, glut_env_fuzzer.c, options_fuzzer.c) is built
 * twice: with clang's -fsanitize=fuzzer as a libFuzzer program (SOFTGL_FUZZ=ON), and with
 * replay.c's main() as a program that runs each file of its corpus once, in every build. */
#ifndef SGL_FUZZ_TARGET_H
#define SGL_FUZZ_TARGET_H

#include <stddef.h>
#include <stdio.h>
#include <stdint.h>

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Sends stdout and stderr to /dev/null unless SGL_FUZZ_VERBOSE is set: the parsers report
 * every rejected input, which at thousands of inputs a second would only flood the log.
 * Sanitizer and libFuzzer reports go to file descriptor 2 directly and still show. */
void sgl_fuzz_quiet(void);
/* Where a harness reports a failed check before it aborts: the real stderr. */
FILE *sgl_fuzz_stderr(void);

/* Bytes taken from the front of the input; past its end every read gives zeros, so any
 * input is a complete choice. */
typedef struct sgl_fuzz_bytes {
    const uint8_t *p;
    size_t n;
} sgl_fuzz_bytes;

unsigned sgl_fuzz_u8(sgl_fuzz_bytes *b);
unsigned sgl_fuzz_u16(sgl_fuzz_bytes *b);
uint32_t sgl_fuzz_u32(sgl_fuzz_bytes *b);
/* 0 .. n-1 (n >= 1), from one byte when n <= 256 */
unsigned sgl_fuzz_below(sgl_fuzz_bytes *b, unsigned n);
/* A float: usually a small one in steps of 1/16 (-8 .. 8), sometimes any bit pattern (NaN,
 * infinities, denormals, huge values), as a broken file can hold. */
float sgl_fuzz_float(sgl_fuzz_bytes *b);
/* Up to max bytes: a length byte, then that many bytes (fewer at the input's end). */
size_t sgl_fuzz_take(sgl_fuzz_bytes *b, size_t max, const uint8_t **out);
/* The input as a NUL-terminated copy (NUL bytes inside it stay, as separators for the caller);
 * free() it. NULL when memory ran out. */
char *sgl_fuzz_cstring(const uint8_t *data, size_t size);

#endif
