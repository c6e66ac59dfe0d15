/* png.c — image output stage: PNG files through libpng, the default format.
 *
 * Written as POV-Ray 3.7 writes them: 8 or 16 bits per sample, RGB or RGBA
 * (straight alpha), a gAMA chunk (1/2.2 for sRGB, else 1/File_Gamma), an
 * sRGB chunk (perceptual intent) when the sRGB curve is used, and sBIT.
 */
#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include "image/image.h"
#include "util/alloc.h"

/* gAMA stores 1/gamma scaled by 100000; POV-Ray writes 45455 for sRGB. */
#define PNG_GAMMA_SRGB 2.2

/* libpng's error callback: keep the message and unwind to the setjmp. */
static void png_fail(png_structp png, png_const_charp msg)
{
    PtError *err = png_get_error_ptr(png);
    if (err)
        image_error(err, PT_ERR_IO, "povtrace: error: PNG: %s", msg);
    png_longjmp(png, 1);
}

static void png_warn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* Number of bits needed for maxval (what sBIT records). */
static unsigned significant_bits(unsigned maxval)
{
    unsigned n = 0;
    for (; maxval; maxval >>= 1)
        n++;
    return n;
}

/* Emit header chunks and rows; libpng errors longjmp out of here to the
 * setjmp in png_write_all (kept in its own frame so no local of this
 * function is live across the longjmp). */
static __attribute__((noinline)) void
png_emit(png_structp png, png_infop info, const float *rgba, int width,
         int height, const ImageEncoder *enc, unsigned char *row)
{
    int bits = enc->maxval > 255 ? 16 : 8;
    int nch = enc->alpha ? 4 : 3;
    unsigned full = bits == 16 ? 65535u : 255u;
    unsigned depth = significant_bits(enc->maxval);
    png_color_8 sig;
    png_text text;

    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, bits,
                 enc->alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (enc->file_gamma <= 0.0) {
        png_set_gAMA(png, info, 1.0 / PNG_GAMMA_SRGB);
        png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    } else {
        png_set_gAMA(png, info, 1.0 / enc->file_gamma);
    }
    memset(&sig, 0, sizeof sig);
    sig.red = sig.green = sig.blue = (png_byte)depth;
    sig.alpha = enc->alpha ? (png_byte)depth : 0;
    png_set_sBIT(png, info, &sig);
    memset(&text, 0, sizeof text);
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = (png_charp) "Software";
    text.text = (png_charp) "povtrace " PT_VERSION_STRING;
    png_set_text(png, info, &text, 1);
    /* One filter, Sub, for every row instead of libpng's choice among all
     * five per row: smaller files and a quicker write (measured at
     * 320x240, default zlib level: basics 9823 -> 9486 bytes and 76.5M ->
     * 55.7M instructions in this function, the showcase 51526 -> 50139
     * bytes, 108M -> 88M; Up, Average, Paeth alone or Sub with Paeth gave
     * larger files).  The pixels are the same. */
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_write_info(png, info);

    for (int y = 0; y < height; y++) {
        const float *src = rgba + (size_t)y * (size_t)width * 4;
        unsigned char *dst = row;
        for (int x = 0; x < width; x++) {
            unsigned s[4];
            image_encode_pixel(enc, src + (size_t)x * 4, s);
            for (int c = 0; c < nch; c++) {
                /* Fewer than 8/16 bits: scale to the full range (sBIT
                 * records the true depth). */
                unsigned v = enc->maxval == full
                                 ? s[c]
                                 : (s[c] * full + enc->maxval / 2) / enc->maxval;
                if (bits == 16) {
                    *dst++ = (unsigned char)(v >> 8);
                    *dst++ = (unsigned char)(v & 0xff);
                } else {
                    *dst++ = (unsigned char)v;
                }
            }
        }
        png_write_row(png, row);
    }
    png_write_end(png, info);
}

/* Write one image to fp.  Returns PT_OK, PT_ERR_NOMEM or PT_ERR_IO (err
 * filled by png_fail). */
static int png_write_all(FILE *fp, const float *rgba, int width, int height,
                         const ImageEncoder *enc, unsigned char *row,
                         PtError *err)
{
    png_structp png;
    png_infop info;

    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, png_fail,
                                  png_warn);
    if (!png) {
        image_error(err, PT_ERR_NOMEM, "povtrace: error: out of memory");
        return PT_ERR_NOMEM;
    }
    info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        image_error(err, PT_ERR_NOMEM, "povtrace: error: out of memory");
        return PT_ERR_NOMEM;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return PT_ERR_IO;
    }
    png_init_io(png, fp);
    png_emit(png, info, rgba, width, height, enc, row);
    png_destroy_write_struct(&png, &info);
    return PT_OK;
}

/* Contract: writes `rgba` (see image.h) to `path` ("-" = stdout) as PNG.
 * Returns PT_OK, PT_ERR_IO (file cannot be opened/written) or
 * PT_ERR_NOMEM; err holds the diagnostic. */
int image_write_png(const char *path, const float *rgba, int width,
                    int height, const ImageEncoder *enc, PtError *err)
{
    int to_stdout = strcmp(path, "-") == 0;
    size_t rowbytes = (size_t)width * 4 * 2;
    unsigned char *row;
    FILE *fp;
    int rc;

    row = pt_malloc(rowbytes);
    if (!row) {
        image_error(err, PT_ERR_NOMEM, "povtrace: error: out of memory");
        return PT_ERR_NOMEM;
    }
    fp = to_stdout ? stdout : fopen(path, "wb");
    if (!fp) {
        image_error(err, PT_ERR_IO, "povtrace: error: cannot write '%s': %s",
                    path, strerror(errno));
        pt_free(row);
        return PT_ERR_IO;
    }
    rc = png_write_all(fp, rgba, width, height, enc, row, err);
    if (to_stdout) {
        if (fflush(fp) != 0 && rc == PT_OK) {
            image_error(err, PT_ERR_IO,
                        "povtrace: error: cannot write to standard output: %s",
                        strerror(errno));
            rc = PT_ERR_IO;
        }
    } else if (fclose(fp) != 0 && rc == PT_OK) {
        image_error(err, PT_ERR_IO, "povtrace: error: cannot write '%s': %s",
                    path, strerror(errno));
        rc = PT_ERR_IO;
    }
    pt_free(row);
    return rc;
}
