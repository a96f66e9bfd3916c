/* thresholds.h - the pass criteria of the image test suite, in one place.
 *
 * A candidate image passes when BOTH hold against the Mesa llvmpipe
 * reference:
 *   - at least IMG_MIN_SHARE of the pixels have every channel (R, G, B, A)
 *     within IMG_TOL of the reference, and
 *   - the PSNR over R, G and B is at least IMG_MIN_PSNR_DB.
 *
 * These are the project's thresholds. They sit above the measured noise
 * floor between Mesa llvmpipe and Mesa softpipe (see README.md): two
 * conformant rasterizers differ by about that much on the same scene, so a
 * tighter bound would fail correct code and a looser one would hide bugs.
 * Never loosen them to make a test pass; fix the renderer or the scene.
 */
#ifndef IMG_THRESHOLDS_H
#define IMG_THRESHOLDS_H

/* Per-channel tolerance in 8-bit units: 2/255 absorbs one rounding step
 * each way (float-to-unorm conversion and interpolation rounding) plus
 * one step of accumulated lighting error. */
#define IMG_TOL 2

/* Share of pixels that must be within IMG_TOL: 1% leaves room for edge
 * pixels that a different but conformant sample position or sub-pixel
 * precision moves by one pixel. */
#define IMG_MIN_SHARE 0.99

/* 35 dB over RGB is an RMS error of about 4.5/255: edge differences are
 * allowed, a systematically wrong colour or a shifted object is not. */
#define IMG_MIN_PSNR_DB 35.0

/* Full-precision comparison of 16-bit and float colour buffers (hpcmp.c),
 * in 16-bit units (1/65535), where the 8-bit comparison above cannot see
 * whether the low bits are right.
 * IMG_HP_TOL: a quarter of an 8-bit step (257 units). A value that went
 * through 8 bits somewhere is off by up to 128 units and fails; softgl and
 * llvmpipe interpolate and light in float and differ by at most a few units
 * (measured: 2/65535 on gradient_u16, 0.7 on gradient_float).
 * IMG_HP_MIN_SHARE: as IMG_MIN_SHARE, for the same edge pixels.
 * IMG_HP_MAX: no bound on the largest difference, as in the 8-bit
 * comparison: an edge pixel may differ by the full range. */
#define IMG_HP_TOL 64
#define IMG_HP_MIN_SHARE 0.99
#define IMG_HP_MAX 65535.0

#endif
