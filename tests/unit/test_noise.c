/* test_noise.c — tests of the render stage's noise (src/render/noise.c)
 * and what is built on it in pattern.c (bozo, granite, agate and its
 * turbulence, pattern turbulence): povtrace's values against values
 * POV-Ray 3.7 printed at 200 random points (tests/unit/noise_povray.inc,
 * written by scripts/measure-noise.py --samples; the points reach
 * +-20000, past the noise's hash offset of 10000).  The tolerance is
 * NOISE_TOL: the model reproduced POV-Ray to 1e-14 when it was measured,
 * and a wrong table entry, hash or blend is off by 1e-3 or more. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "render/pattern.h"
#include "scene/scene.h"

#include "check.h"
#include "noise_povray.inc"

/* Largest accepted |povtrace - POV-Ray|. */
#define NOISE_TOL 1e-9

static Pigment pat(PatternKind k)
{
    Pigment p = {.kind = PIG_PATTERN, .pattern = k, .frequency = 1.0, .axis = {1, 0, 0}};
    p.wave = WAVE_RAMP;
    p.turb.octaves = 6;
    p.turb.omega = 0.5;
    p.turb.lambda = 2.0;
    p.agate_turb = 1.0;
    return p;
}

/* Compare got[i] with want[i] over the samples; report the worst. */
static void compare(const char *what, const double *got, const double *want, int n)
{
    double worst = 0.0;
    int at = 0;
    for (int i = 0; i < n; i++) {
        double d = fabs(got[i] - want[i]);
        if (!(d <= worst)) {
            worst = d;
            at = i;
        }
    }
    printf("  %-28s max |povtrace - POV-Ray| = %.3g (sample %d)\n", what, worst, at / (n / NOISE_SAMPLES));
    check(worst <= NOISE_TOL, what);
}

static Vec3 point(int i) { return v3(noise_points[i][0], noise_points[i][1], noise_points[i][2]); }

static void test_scalar(void)
{
    static double got[NOISE_SAMPLES];
    for (int i = 0; i < NOISE_SAMPLES; i++)
        got[i] = pattern_noise(point(i));
    compare("bozo", got, pov_bozo, NOISE_SAMPLES);

    Pigment g = pat(PAT_GRANITE);
    for (int i = 0; i < NOISE_SAMPLES; i++)
        got[i] = pattern_raw(&g, point(i));
    compare("granite", got, pov_granite, NOISE_SAMPLES);

    Pigment a = pat(PAT_AGATE);
    for (int i = 0; i < NOISE_SAMPLES; i++)
        got[i] = pattern_raw(&a, point(i));
    compare("agate", got, pov_agate, NOISE_SAMPLES);
    a.agate_turb = 0.3;
    for (int i = 0; i < NOISE_SAMPLES; i++)
        got[i] = pattern_raw(&a, point(i));
    compare("agate agate_turb 0.3", got, pov_agate_turb_03, NOISE_SAMPLES);

    /* gradient x at x = .5 with turbulence .1 octaves 3 omega .6 lambda 2.3 */
    Pigment t = pat(PAT_GRADIENT);
    t.turb = (Turbulence){{0.1, 0.1, 0.1}, 3, 0.6, 2.3};
    for (int i = 0; i < NOISE_SAMPLES; i++)
        got[i] = pattern_value(&t, v3(0.5, noise_points[i][1], noise_points[i][2]));
    compare("gradient x turbulence", got, pov_gradient_turb, NOISE_SAMPLES);
}

static void test_vector(void)
{
    static double got[NOISE_SAMPLES][3];
    const Turbulence cases[2] = {{{1, 1, 1}, 6, 0.5, 2.0}, {{1, 1, 1}, 4, 0.7, 2.1}};
    const double(*want[2])[3] = {pov_vturb_default, pov_vturb_odd};
    const char *what[2] = {"vturbulence(2, .5, 6)", "vturbulence(2.1, .7, 4)"};
    for (int c = 0; c < 2; c++) {
        for (int i = 0; i < NOISE_SAMPLES; i++) {
            Vec3 d = pattern_turbulence(&cases[c], point(i));
            got[i][0] = d.x;
            got[i][1] = d.y;
            got[i][2] = d.z;
        }
        compare(what[c], &got[0][0], &want[c][0][0], 3 * NOISE_SAMPLES);
    }
}

/* Properties that hold whatever the tables: the range, continuity across
 * a cell face, and the period of 4096 on each axis. */
static void test_structure(void)
{
    double lo = 1.0, hi = 0.0;
    for (int i = 0; i < NOISE_SAMPLES; i++) {
        double n = pattern_noise(point(i));
        lo = fmin(lo, n);
        hi = fmax(hi, n);
    }
    check(lo >= 0.0 && hi <= 1.0 && lo < 0.35 && hi > 0.65, "noise spreads inside [0, 1]");
    double below = pattern_noise(v3(3.0 - 1e-9, 0.4, 0.5)), above = pattern_noise(v3(3.0, 0.4, 0.5));
    check(fabs(below - above) < 1e-8, "noise is continuous across a cell face");
    Vec3 p = v3(0.375, -7.625, 11.25); /* exact in binary, also plus 4096 */
    double n = pattern_noise(p);
    check(pattern_noise(v3(p.x + 4096, p.y, p.z)) == n && pattern_noise(v3(p.x, p.y - 4096, p.z)) == n &&
              pattern_noise(v3(p.x, p.y, p.z + 8192)) == n,
          "noise has period 4096 on each axis");
    check(pattern_noise(v3(p.x + 1, p.y, p.z)) != n, "but not 1");
}

/* A seeded generator for test_paths (xorshift64*, Vigna 2016). */
static uint64_t rng_state = 0x9e3779b97f4a7c15u;
static double rng_unit(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 0x2545f4914f6cdd1du) >> 11) * 0x1p-53;
}

/* A coordinate of test case i: uniform in ever wider ranges (1 to 2^52,
 * so past the fast floor's 1e15), integers, halves and their neighbours
 * (cell faces), signed zeros and tiny values. */
static double path_coord(int i)
{
    double u = 2.0 * rng_unit() - 1.0;
    double scale = ldexp(1.0, i % 53);
    switch (i % 7) {
    case 0:
        return u * 4.0;
    case 1:
        return u * scale;
    case 2:
        return floor(u * scale);
    case 3:
        return nextafter(floor(u * scale), u > 0 ? INFINITY : -INFINITY);
    case 4:
        return floor(u * 64.0) + 0.5;
    case 5:
        return u < 0 ? -0.0 : ldexp(u, -1000);
    default:
        return nextafter(floor(u * 10000.0), -INFINITY);
    }
}

static bool same_bits(const void *a, const void *b, size_t n)
{
    return memcmp(a, b, n) == 0;
}

/* The SIMD path (where the processor has one) against the portable code:
 * every bit of the noise, the vector noise and the turbulence equal at
 * 30,000 seeded points and special values. */
static void test_paths(void)
{
    static const Turbulence turbs[4] = {{{1, 1, 1}, 6, 0.5, 2.0},
                                        {{0.65, 0.65, 0.65}, 6, 0.7, 2.0},
                                        {{0.6, 0.3, 0.9}, 5, 0.6, 2.2},
                                        {{1, 2, 3}, 1, 0.25, 3.0}};
    int bad_n = 0, bad_v = 0, bad_t = 0;
    for (int i = 0; i < 30000; i++) {
        Vec3 p = v3(path_coord(i), path_coord(i + 1), path_coord(i + 3));
        if (i % 1000 == 999) /* infinities and NaN go to libm's floor */
            p.y = i % 2000 == 999 ? INFINITY : NAN;
        double a = pattern_noise(p), b = pattern_noise_portable(p);
        bad_n += !same_bits(&a, &b, sizeof a);
        Vec3 va = pattern_noise_vector(p), vb = pattern_noise_vector_portable(p);
        bad_v += !same_bits(&va, &vb, sizeof va);
        const Turbulence *t = &turbs[i % 4];
        Vec3 ta = pattern_turbulence(t, p), tb = pattern_turbulence_portable(t, p);
        bad_t += !same_bits(&ta, &tb, sizeof ta);
    }
    printf("  SIMD path %s: %d noise, %d vector noise, %d turbulence values differ\n",
           pattern_noise_simd() ? "on" : "off (nothing to compare)", bad_n, bad_v, bad_t);
    check(bad_n == 0, "SIMD noise bit-identical to the portable code");
    check(bad_v == 0, "SIMD vector noise bit-identical to the portable code");
    check(bad_t == 0, "SIMD turbulence bit-identical to the portable code");
}

int main(void)
{
    test_scalar();
    test_vector();
    test_structure();
    test_paths();
    printf("test_noise: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
