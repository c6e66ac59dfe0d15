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

/* pattern_noise_scaled (four octaves at a time with AVX2 where the
 * processor has it) must give pattern_noise's every bit: seeded random
 * points of every size (to past the fast floor's 1e15, where it goes one
 * at a time), the octave scales of granite and of turbulence, n from 1 to
 * 9.  Also both turbulences (the vector one four octaves at a time too)
 * against their definitions summed octave by octave. */
static void test_batches(void)
{
    unsigned long long x = 2024;
    int bad = 0, n = 0, tbad = 0;
    for (int i = 0; i < 20000; i++) {
        double c[3];
        for (int k = 0; k < 3; k++) {
            x = x * 6364136223846793005ull + 1442695040888963407ull;
            double u = (double)(x >> 11) / 9007199254740992.0 - 0.5;
            c[k] = u * ldexp(1.0, (int)(x >> 3 & 63) - 10); /* 2^-11 .. 2^52 */
        }
        Vec3 p = v3(c[0], c[1], c[2]);
        int octaves = 1 + i % 9;
        double f[9], got[9], s = i % 2 ? 2.0 : (double)(float)2.1;
        f[0] = i % 3 ? 1.0 : 4.0;
        for (int k = 1; k < octaves; k++)
            f[k] = f[k - 1] * s;
        pattern_noise_scaled(p, f, octaves, got);
        for (int k = 0; k < octaves; k++, n++)
            bad += got[k] != pattern_noise(v3_scale(p, f[k]));
        Turbulence t = {{1, 1, 1}, octaves, i % 2 ? 0.5 : 0.7, i % 2 ? 2.0 : 2.1};
        double want = pattern_noise(p), w = 1.0, wsum = 1.0, g = 1.0;
        double omega = (float)t.omega, lambda = (float)t.lambda;
        want = want < 0.25 ? 0.25 : want > 0.75 ? 0.75 : want;
        for (int k = 1; k < octaves; k++) {
            w *= omega;
            g *= lambda;
            want += w * pattern_noise(v3_scale(p, g));
            wsum += w;
        }
        tbad += pattern_turbulence_scalar(&t, p) != 2.0 * (want - 0.25 * wsum);
        /* The vector turbulence: the octaves' vector noise summed in order. */
        Vec3 vs = v3(0, 0, 0);
        w = 1.0;
        g = 1.0;
        for (int k = 0; k < octaves; k++) {
            vs = v3_madd(vs, pattern_noise_vector(v3_scale(p, g)), w);
            w *= omega;
            g *= lambda;
        }
        Vec3 vt = pattern_turbulence(&t, p);
        tbad += vt.x != vs.x || vt.y != vs.y || vt.z != vs.z;
    }
    if (bad || tbad)
        printf("  batches: %d of %d noise values, %d turbulences differ\n", bad, n, tbad);
    check(bad == 0, "pattern_noise_scaled gives pattern_noise's bits");
    check(tbad == 0, "the turbulences sum their octaves in order");
}

int main(void)
{
    test_scalar();
    test_vector();
    test_structure();
    test_batches();
    printf("test_noise: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
