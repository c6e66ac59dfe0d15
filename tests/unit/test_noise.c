/* test_noise.c — tests of the render stage's noise (src/render/noise.c)
 * and what is built on it in pattern.c (bozo, granite, agate and its
 * turbulence, pattern turbulence): povtrace's values against values
 * POV-Ray 3.7 printed at 200 random points (tests/unit/noise_povray.inc,
 * written by scripts/measure-noise.py --samples; the points reach
 * +-20000, past the noise's hash offset of 10000).  The tolerance is
 * NOISE_TOL: the model reproduced POV-Ray to 1e-14 when it was measured,
 * and a wrong table entry, hash or blend is off by 1e-3 or more. */
#include <math.h>
#include <stdio.h>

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

int main(void)
{
    test_scalar();
    test_vector();
    test_structure();
    printf("test_noise: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
