/* image.h — image output stage: internal interface of src/image.
 *
 * The render buffer is width*height*4 floats, row 0 at the top, RGB in the
 * scene's working gamma space and *premultiplied* by alpha (the colour as it
 * looks composited over black, which is what POV-Ray shows without +UA), A in
 * [0,1] linear.  Writers turn it into file samples:
 *   - without alpha: encode RGB as is;
 *   - with alpha (+UA) for straight-alpha formats (PNG, TGA, BMP, as POV-Ray
 *     3.7): encode RGB/A (0 where A == 0), and A linearly;
 *   - for associated-alpha formats (EXR, TIFF): RGB as is, A linearly.
 */
#ifndef PT_IMAGE_H
#define PT_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#include "povtrace.h"

/* Largest maxval (8 bits) given a table of thresholds by
 * image_encoder_tabulate; deeper samples are always computed. */
#define IMAGE_LUT_MAX 255

/* How buffer values become file values. */
typedef struct ImageEncoder {
    double working_gamma; /* gamma of the buffer's space; 1.0 = linear     */
    double file_gamma;    /* <= 0: the sRGB transfer curve; else a power   */
    unsigned maxval;      /* 255 or 65535 (or 2^bits - 1)                  */
    int alpha;            /* write an alpha channel                        */
    int straight;         /* with alpha: divide colour by alpha first      */
    /* The maxval lut was made for (0: no table; a writer that changes
     * maxval afterwards so falls back to computing); lut[b - 1] is the
     * least buffer value that encodes to b or more (+inf past maxval). */
    unsigned lut_maxval;
    double lut[IMAGE_LUT_MAX];
} ImageEncoder;

/* Fill an encoder from render options; maxval from bits_per_channel
 * (clamped to 1..16), straight alpha as POV-Ray's PNG writer. */
void image_encoder_init(ImageEncoder *enc, double working_gamma,
                        const PtOptions *opt);

/* Convert one buffer colour value (working gamma space) to the encoded
 * value in [0,1] (clipped), applying file_gamma. */
double image_encode_value(const ImageEncoder *enc, double v);

/* Quantise an encoded value in [0,1] to 0..maxval, rounding to nearest
 * (POV-Ray 3.7 rounds, it does not dither by default). */
unsigned image_quantize(double e, unsigned maxval);

/* Tabulate enc's colour encoding when an image of `npixels` pixels makes
 * it pay (maxval <= IMAGE_LUT_MAX and enough pixels): image_encode_pixel
 * then finds each sample by a binary search instead of pow, with the same
 * result (the table holds the exact thresholds of the computed encoding,
 * found by bisection).  Call after the last change to enc's gammas and
 * maxval; a later change of maxval disables the table. */
void image_encoder_tabulate(ImageEncoder *enc, size_t npixels);

/* Encode one RGBA buffer pixel to integer samples out[0..2] (+ out[3]
 * when enc->alpha). */
void image_encode_pixel(const ImageEncoder *enc, const float px[4],
                        unsigned out[4]);

/* Format writers.  `path` "-" means standard output.  Each returns PT_OK
 * or fills err. */
int image_write_png(const char *path, const float *rgba, int width,
                    int height, const ImageEncoder *enc, PtError *err);
int image_write_ppm(const char *path, const float *rgba, int width,
                    int height, const ImageEncoder *enc, PtError *err);
/* Every other format, through the OpenImageIO module (loaded on demand). */
int image_write_oiio(const char *path, PtFormat fmt, const float *rgba,
                     int width, int height, double working_gamma,
                     const PtOptions *opt, PtError *err);

/* The OpenImageIO module's entry point `entry` (oiio.c): the module is
 * looked for in $POVTRACE_OIIO_MODULE, next to the program, then in the
 * installed location.  NULL when not found; `where` (size n) then lists the
 * places looked in and image_oiio_load_failure() says why a module file
 * that exists did not load ("" if none did). */
void *image_oiio_symbol(const char *entry, char *where, size_t n);
const char *image_oiio_load_failure(void);

/* The format a file name's extension names, PT_FMT_AUTO if none known. */
PtFormat image_format_from_name(const char *path);
/* The usual extension of a format, with the dot (".png"). */
const char *image_format_extension(PtFormat fmt);

/* printf-style fill of a PtError. */
void image_error(PtError *err, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
