/* encode.c — image output stage: gamma encoding and quantisation of the
 * render buffer, matching the bytes POV-Ray 3.7 writes (measured with
 * povray 3.7.0.10 on flat ambient-only squares; see tests/unit/test_image.c).
 */
#include <math.h>
#include <string.h>

#include "image/image.h"

/* The sRGB transfer curve (IEC 61966-2-1): linear segment below this
 * linear-light value, a 1/2.4 power above it. */
#define SRGB_LINEAR_LIMIT 0.0031308
#define SRGB_LINEAR_SLOPE 12.92
#define SRGB_POWER (1.0 / 2.4)
#define SRGB_SCALE 1.055
#define SRGB_OFFSET 0.055

/* Gammas this close to each other are treated as equal so that a file
 * gamma equal to the working gamma writes the buffer values untouched
 * (guards pow(pow(v, g), 1/g) round-off at exact quantisation steps). */
#define GAMMA_SAME_EPS 1e-9

void image_encoder_init(ImageEncoder *enc, double working_gamma,
                        const PtOptions *opt)
{
    int bits = opt->bits_per_channel;
    if (bits <= 0)
        bits = 8;
    if (bits > 16)
        bits = 16;
    enc->working_gamma = working_gamma; /* 0: no gamma handling (legacy scene) */
    enc->file_gamma = opt->file_gamma;
    enc->maxval = (1u << bits) - 1u;
    enc->alpha = opt->output_alpha != 0;
    enc->straight = 1;
    enc->lut_maxval = 0;
}

static double srgb_encode(double lin)
{
    if (lin <= SRGB_LINEAR_LIMIT)
        return SRGB_LINEAR_SLOPE * lin;
    return SRGB_SCALE * pow(lin, SRGB_POWER) - SRGB_OFFSET;
}

double image_encode_value(const ImageEncoder *enc, double v)
{
    double e;
    if (!(v > 0.0)) /* also catches NaN */
        return 0.0;
    if (enc->working_gamma <= 0.0) {
        e = v; /* legacy scene: values go to the file unconverted */
    } else if (enc->file_gamma <= 0.0) {
        double lin = enc->working_gamma == 1.0 ? v : pow(v, enc->working_gamma);
        e = lin >= 1.0 ? 1.0 : srgb_encode(lin);
    } else if (fabs(enc->file_gamma - enc->working_gamma) < GAMMA_SAME_EPS) {
        e = v;
    } else {
        e = pow(v, enc->working_gamma / enc->file_gamma);
    }
    return e > 1.0 ? 1.0 : e;
}

/* POV-Ray 3.7 holds colours as single-precision floats and scales them to
 * the integer range in float arithmetic before rounding: 0.7f * 255 is
 * 178.49999... in exact arithmetic but 178.5f in float, and POV-Ray writes
 * 179 (measured; see test_image.c).  Doing the product in float here gives
 * the same bytes at such exact half steps. */
unsigned image_quantize(double e, unsigned maxval)
{
    float scaled;
    double q;
    if (!(e > 0.0))
        return 0;
    if (e >= 1.0)
        return maxval;
    scaled = (float)e * (float)maxval;
    q = floor((double)scaled + 0.5);
    return q > maxval ? maxval : (unsigned)q;
}

/* Images with fewer pixels than this are encoded without a table: making
 * one costs about 14,000 encodings (255 bisections of some 55 steps), the
 * price of some 4,700 pixels of three samples. */
#define IMAGE_LUT_MIN_PIXELS 8192

/* Sample value of buffer value v, computed. */
static unsigned encode_sample(const ImageEncoder *enc, double v)
{
    return image_quantize(image_encode_value(enc, v), enc->maxval);
}

static uint64_t double_bits(double v)
{
    uint64_t b;
    memcpy(&b, &v, sizeof b);
    return b;
}

static double bits_double(uint64_t b)
{
    double v;
    memcpy(&v, &b, sizeof v);
    return v;
}

/* Each threshold is the least double (their bit patterns order positive
 * doubles as their values) whose sample is b or more, found by bisection
 * between the last double below the previous threshold (sample < b - 1)
 * and 1 (sample maxval).  The samples never decrease as v grows (pow, the
 * sRGB curve, the float product and the rounding all are monotonic; the
 * curve's drop of 3e-8 where its pieces meet lies far from any rounding
 * boundary: 10.31 of 255), so the thresholds give every sample exactly: no
 * difference over every float in [0, 1] for six configurations
 * (test_image.c). */
void image_encoder_tabulate(ImageEncoder *enc, size_t npixels)
{
    enc->lut_maxval = 0;
    if (enc->maxval > IMAGE_LUT_MAX || enc->maxval == 0 || npixels < IMAGE_LUT_MIN_PIXELS)
        return;
    if (encode_sample(enc, 0.0) != 0 || encode_sample(enc, 1.0) != enc->maxval)
        return;
    uint64_t lo = double_bits(0.0), top = double_bits(1.0);
    for (unsigned b = 1; b <= enc->maxval; b++) {
        uint64_t hi = top; /* sample(lo) < b <= sample(hi) */
        while (hi - lo > 1) {
            uint64_t mid = lo + (hi - lo) / 2;
            if (encode_sample(enc, bits_double(mid)) >= b)
                hi = mid;
            else
                lo = mid;
        }
        enc->lut[b - 1] = bits_double(hi);
        lo = hi - 1;
    }
    for (unsigned b = enc->maxval + 1; b <= IMAGE_LUT_MAX; b++)
        enc->lut[b - 1] = INFINITY;
    enc->lut_maxval = enc->maxval;
}

/* The number of thresholds at or below v: its sample (0 for NaN). */
static unsigned lut_sample(const double *lut, double v)
{
    unsigned i = 0;
    for (unsigned step = (IMAGE_LUT_MAX + 1) / 2; step; step >>= 1)
        if (lut[i + step - 1] <= v)
            i += step;
    return i;
}

void image_encode_pixel(const ImageEncoder *enc, const float px[4],
                        unsigned out[4])
{
    double scale = 1.0;
    if (enc->alpha) {
        double a = px[3];
        if (!(a > 0.0))
            a = 0.0;
        if (a > 1.0)
            a = 1.0;
        out[3] = image_quantize(a, enc->maxval);
        if (enc->straight)
            scale = a > 0.0 ? 1.0 / a : 0.0;
    }
    if (enc->lut_maxval != 0 && enc->lut_maxval == enc->maxval) {
        for (int c = 0; c < 3; c++)
            out[c] = lut_sample(enc->lut, px[c] * scale);
        return;
    }
    for (int c = 0; c < 3; c++)
        out[c] = image_quantize(image_encode_value(enc, px[c] * scale),
                                enc->maxval);
}
