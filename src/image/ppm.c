/* ppm.c — image output stage: binary PPM (P6), POV-Ray's +FP format.
 * 8 bits per sample, or 16 (big-endian, maxval 65535) with +FP16; no alpha.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "image/image.h"
#include "util/alloc.h"

/* Contract: writes `rgba` to `path` ("-" = stdout) as P6; the alpha
 * channel, if asked for, is ignored (PPM has none) and the colour is
 * written as composited over black.  Returns PT_OK or PT_ERR_IO/NOMEM. */
int image_write_ppm(const char *path, const float *rgba, int width,
                    int height, const ImageEncoder *enc_in, PtError *err)
{
    ImageEncoder enc = *enc_in;
    int to_stdout = strcmp(path, "-") == 0;
    int wide;
    size_t rowbytes;
    unsigned char *row;
    FILE *fp;
    int ok;

    enc.alpha = 0;
    wide = enc.maxval > 255;
    rowbytes = (size_t)width * 3 * (wide ? 2 : 1);
    row = pt_malloc(rowbytes ? rowbytes : 1);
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
    ok = fprintf(fp, "P6\n%d %d\n%u\n", width, height, enc.maxval) > 0;
    for (int y = 0; ok && y < height; y++) {
        const float *src = rgba + (size_t)y * (size_t)width * 4;
        unsigned char *dst = row;
        for (int x = 0; x < width; x++) {
            unsigned s[4];
            image_encode_pixel(&enc, src + (size_t)x * 4, s);
            for (int c = 0; c < 3; c++) {
                if (wide)
                    *dst++ = (unsigned char)(s[c] >> 8);
                *dst++ = (unsigned char)(s[c] & 0xff);
            }
        }
        ok = fwrite(row, 1, rowbytes, fp) == rowbytes;
    }
    if (to_stdout)
        ok = fflush(fp) == 0 && ok;
    else
        ok = fclose(fp) == 0 && ok;
    pt_free(row);
    if (!ok) {
        image_error(err, PT_ERR_IO, "povtrace: error: cannot write '%s': %s",
                    to_stdout ? "standard output" : path, strerror(errno));
        return PT_ERR_IO;
    }
    return PT_OK;
}
