/* pattern.h — render stage: pigment evaluation (solid, checker, patterns
 * through colour and pigment maps), the pattern functions, and the noise
 * and turbulence they use.  Pure functions of the scene model; safe to call
 * from any number of threads. */
#ifndef PT_RENDER_PATTERN_H
#define PT_RENDER_PATTERN_H

#include <math.h>

#include "scene/scene.h"

/* Magnitude from which every double is an integer (2^52): below it
 * adding and taking away 2^52 rounds to an integer, and a long long holds
 * floor's value exactly. */
#define PATTERN_INT_MIN 4503599627370496.0

/* floor(v) without the libm call (the same double, signed zeros too). */
static inline double pattern_floor(double v)
{
    /* At and above 2^52: an integer already, infinite or NaN. */
    if (!(fabs(v) < PATTERN_INT_MIN))
        return floor(v);
    double i = (double)(long long)v; /* truncates */
    return i > v ? i - 1.0 : i == v ? v : i;
}

/* nearbyint(v) in the default rounding mode (to nearest, ties to even)
 * without the libm call: below 2^52, v + 2^52 - 2^52 rounds so exactly;
 * the result has v's sign, as nearbyint's has. */
static inline double pattern_round(double v)
{
    if (!(fabs(v) < PATTERN_INT_MIN))
        return nearbyint(v);
    double a = (fabs(v) + PATTERN_INT_MIN) - PATTERN_INT_MIN;
    return copysign(a, v);
}

/* Colour of pigment pg at point p, p given in the space the pigment was
 * declared in (pg->trans is applied here). */
Colour pattern_pigment_eval(const Pigment *pg, Vec3 p);

/* Value in [0, 1] of pattern pigment pg (kind PIG_PATTERN) at pattern-space
 * point p (pg->trans already applied): turbulence, the pattern function,
 * frequency and phase, then the wave shape. */
double pattern_value(const Pigment *pg, Vec3 p);

/* The bare pattern function (no turbulence, frequency, phase or wave).  May
 * lie outside [0, 1] (gradient for negative coordinates, marble, wood). */
double pattern_raw(const Pigment *pg, Vec3 p);

/* The wave shape w applied to a value already wrapped into [0, 1]. */
double pattern_wave(WaveKind w, double v);

/* Colour of map m at value v; pigment-map entries are evaluated at p. */
Colour pattern_map_colour(const BlendMap *m, double v, Vec3 p);

/* imagemap.c: the colour (filter, transmit) of image_map im at
 * pattern-space point p. */
Colour pattern_image_colour(const ImageMap *im, Vec3 p);

/* The map a pattern uses when it was given none. */
const BlendMap *pattern_default_map(PatternKind k);

/* noise.c: solid noise in [0, 1] with POV-Ray bozo's distribution of values. */
double pattern_noise(Vec3 p);
/* Vector noise, each component in about [-1, 1], zero on the lattice. */
Vec3 pattern_noise_vector(Vec3 p);
/* agate's built-in turbulence: a scalar in about [-.24, .74]. */
double pattern_agate_turbulence(Vec3 p);
/* Displacement of point p by turbulence t (zero when t->amount is zero). */
Vec3 pattern_turbulence(const Turbulence *t, Vec3 p);
/* The scalar turbulence of t's octaves, omega and lambda at p (its amount
 * not applied), which marble, wood and spiral1 add to their value: in
 * about [-.5, 1.5] with the defaults. */
double pattern_turbulence_scalar(const Turbulence *t, Vec3 p);
/* The portable code alone (the functions above take an AVX2 path where
 * the processor has one, every bit the same): for tests, which compare
 * the two.  pattern_noise_simd tells whether the other path runs. */
double pattern_noise_portable(Vec3 p);
Vec3 pattern_noise_vector_portable(Vec3 p);
Vec3 pattern_turbulence_portable(const Turbulence *t, Vec3 p);
bool pattern_noise_simd(void);

#endif /* PT_RENDER_PATTERN_H */
