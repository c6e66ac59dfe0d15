/* noise.c — render stage: POV-Ray 3.7's solid noise (bozo, spotted,
 * granite, agate) and the vector noise of turbulence, reproduced from
 * values POV-Ray prints (scripts/measure-noise.py; nothing here comes from
 * POV-Ray's source).  What was measured:
 *
 *   noise(p) = sum over the 8 corners c of p's unit cell of
 *       w(px - cx) w(py - cy) w(pz - cz) (V[c] + G[c] . (p - c)),
 *   w(t) = 1 - 3t^2 + 2|t|^3: a value and a gradient at each lattice point,
 *   blended by the cubic s-curve (along any line inside a cell POV-Ray's
 *   values are a degree-4 polynomial to 1e-15);
 *
 *   the corners take 256 distinct (V, G); corner (i, j, k) gets entry
 *   label[perm2[perm1[X] ^ Y] ^ Z] with X = (i + 10000) mod 4096 (so Y, Z):
 *   period 4096 on every axis, rows along an axis XOR-shifted copies of
 *   each other once the cell coordinate is offset by 10000.
 *
 *   the vector noise (vturbulence with one octave) uses the same hash with
 *   its own 256 entries of (V, G) per component.
 *
 * The tables (noise_table.inc) are the script's measurements; its check:
 * the model and POV-Ray differ by at most 1e-15 over 3000 random points.
 * tests/unit/test_noise.c compares against a separate table of values
 * POV-Ray printed (tests/unit/noise_povray.inc). */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "render/pattern.h"

#include "render/noise_table.inc"

/* Lattice period of the hash on each axis (measured). */
#define NOISE_SIZE 4096
#define NOISE_MASK (NOISE_SIZE - 1)
/* Offset added to the cell coordinates before hashing (measured: the
 * hash's XOR structure appears for k + 10000). */
#define NOISE_OFFSET 10000

/* A row of noise_data holds four groups of NOISE_LANES numbers: the
 * values V, then the gradients' Gx, Gy and Gz; lanes 0-2 of each group
 * are the vector noise's components, lane NOISE_LANE_SCALAR the noise's.
 * The vector noise works a corner's lanes side by side (one SIMD
 * operation for two or four of them, each lane's arithmetic unchanged). */
#define NOISE_LANES 4
#define NOISE_LANE_SCALAR 3

/* The cell of p and the s-curve weights of its corners: cell indices
 * hashed-ready (offset, masked), fractions t in [0, 1). */
typedef struct Cell {
    int x, y, z;
    double t[3];
    double w0[3], w1[3]; /* weight of the lower and the upper corner per axis */
} Cell;

/* Largest noise coordinate (in magnitude) taken through the integer floor
 * below; beyond it libm's floor (a long long holds it exactly). */
#define NOISE_FAST_FLOOR_MAX 1e15

/* The cell index (offset, masked) of coordinate v, and v's fraction in it
 * (measured: t = v - floor(v); the fraction of v + 10000 differs by 1e-12). */
static int cell_axis(double v, double *t)
{
    long long i;
    if (fabs(v) < NOISE_FAST_FLOOR_MAX) {
        i = (long long)v; /* truncates: one less for negative non-integers */
        if ((double)i > v)
            i--;
    } else {
        i = (long long)floor(v);
    }
    *t = v - (double)i;
    return (int)((i + NOISE_OFFSET) & NOISE_MASK);
}

static void cell_find(Vec3 p, Cell *c)
{
    c->x = cell_axis(p.x, &c->t[0]);
    c->y = cell_axis(p.y, &c->t[1]);
    c->z = cell_axis(p.z, &c->t[2]);
    for (int a = 0; a < 3; a++) {
        double t = c->t[a];
        double s = t * t * (3.0 - 2.0 * t);
        c->w0[a] = 1.0 - s;
        c->w1[a] = s;
    }
}

/* Sum over the corners of cell c of weight times (V + G . d) in lane
 * NOISE_LANE_SCALAR: the noise, unclamped. */
static double cell_blend_scalar(const Cell *c)
{
    double out = 0.0;
    for (int di = 0; di < 2; di++) {
        int X = noise_perm1[(c->x + di) & NOISE_MASK];
        double wx = di ? c->w1[0] : c->w0[0], dx = c->t[0] - di;
        for (int dj = 0; dj < 2; dj++) {
            int XY = noise_perm2[X ^ ((c->y + dj) & NOISE_MASK)];
            double wxy = wx * (dj ? c->w1[1] : c->w0[1]), dy = c->t[1] - dj;
            for (int dk = 0; dk < 2; dk++) {
                const double *e =
                    noise_data[noise_label[XY ^ ((c->z + dk) & NOISE_MASK)]] + NOISE_LANE_SCALAR;
                double w = wxy * (dk ? c->w1[2] : c->w0[2]), dz = c->t[2] - dk;
                out += w * (e[0] + e[NOISE_LANES] * dx + e[2 * NOISE_LANES] * dy +
                            e[3 * NOISE_LANES] * dz);
            }
        }
    }
    return out;
}

/* The same sum in every lane: out[0..2] the vector noise (out[3] the
 * noise, computed alongside as it costs nothing more in SIMD). */
static void cell_blend_lanes(const Cell *c, double out[NOISE_LANES])
{
    double acc[NOISE_LANES] = {0.0, 0.0, 0.0, 0.0};
    for (int di = 0; di < 2; di++) {
        int X = noise_perm1[(c->x + di) & NOISE_MASK];
        double wx = di ? c->w1[0] : c->w0[0], dx = c->t[0] - di;
        for (int dj = 0; dj < 2; dj++) {
            int XY = noise_perm2[X ^ ((c->y + dj) & NOISE_MASK)];
            double wxy = wx * (dj ? c->w1[1] : c->w0[1]), dy = c->t[1] - dj;
            for (int dk = 0; dk < 2; dk++) {
                const double *e = noise_data[noise_label[XY ^ ((c->z + dk) & NOISE_MASK)]];
                double w = wxy * (dk ? c->w1[2] : c->w0[2]), dz = c->t[2] - dk;
                for (int k = 0; k < NOISE_LANES; k++)
                    acc[k] += w * (e[k] + e[NOISE_LANES + k] * dx + e[2 * NOISE_LANES + k] * dy +
                                   e[3 * NOISE_LANES + k] * dz);
            }
        }
    }
    for (int k = 0; k < NOISE_LANES; k++)
        out[k] = acc[k];
}

/* The AVX2 path (x86-64 with GCC or Clang; chosen at run time, as the
 * baseline build targets SSE2 only).  Every lane does the portable code's
 * operations in its order, so every bit is the same (tests/unit/test_noise
 * compares the two paths): the floor is vroundpd's, exact, as the integer
 * floor above; the cell index is the floor's remainder by 4096 worked out
 * exactly in doubles; the corner sum keeps (((V + Gx dx) + Gy dy) + Gz dz)
 * times the weight, added corner after corner.  No gathers: the machine
 * this was measured on (AMD EPYC) runs vgatherdpd slower than the scalar
 * loads (c4bdaeb).  FMA is not enabled (it would round differently). */
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define NOISE_HAVE_AVX2 1
#include <immintrin.h>

#define NOISE_AVX2 __attribute__((target("avx2")))

/* The Cell of p as cell_find makes it, three axes at once; false (c
 * untouched) when a coordinate is NaN or past NOISE_FAST_FLOOR_MAX, where
 * the caller takes the portable code. */
NOISE_AVX2 static bool cell_find_avx2(Vec3 p, Cell *c)
{
    __m256d v = _mm256_set_pd(0.0, p.z, p.y, p.x);
    __m256d a = _mm256_andnot_pd(_mm256_set1_pd(-0.0), v);
    if (_mm256_movemask_pd(_mm256_cmp_pd(a, _mm256_set1_pd(NOISE_FAST_FLOOR_MAX), _CMP_LT_OQ)) !=
        0xF)
        return false;
    /* + 0.0: floor(-0.0) is -0.0, the integer floor's 0 converts to +0.0
     * (so t = -0.0 there, as in cell_axis). */
    __m256d fl = _mm256_add_pd(_mm256_floor_pd(v), _mm256_setzero_pd());
    __m256d t = _mm256_sub_pd(v, fl);
    /* fl mod 4096 in [0, 4096): fl / 4096 and its floor times 4096 are
     * exact (a power of two, |fl| < 2^50), so is the difference. */
    __m256d q = _mm256_floor_pd(_mm256_mul_pd(fl, _mm256_set1_pd(1.0 / NOISE_SIZE)));
    __m256d m = _mm256_sub_pd(fl, _mm256_mul_pd(q, _mm256_set1_pd(NOISE_SIZE)));
    int idx[4];
    _mm_storeu_si128((__m128i *)idx, _mm256_cvttpd_epi32(m));
    __m256d s =
        _mm256_mul_pd(_mm256_mul_pd(t, t),
                      _mm256_sub_pd(_mm256_set1_pd(3.0), _mm256_mul_pd(_mm256_set1_pd(2.0), t)));
    double tt[4], w0[4], w1[4];
    _mm256_storeu_pd(tt, t);
    _mm256_storeu_pd(w0, _mm256_sub_pd(_mm256_set1_pd(1.0), s));
    _mm256_storeu_pd(w1, s);
    /* (i + offset) mod 4096 = (m + offset) mod 4096, i = m mod 4096 */
    c->x = (idx[0] + NOISE_OFFSET) & NOISE_MASK;
    c->y = (idx[1] + NOISE_OFFSET) & NOISE_MASK;
    c->z = (idx[2] + NOISE_OFFSET) & NOISE_MASK;
    for (int k = 0; k < 3; k++) {
        c->t[k] = tt[k];
        c->w0[k] = w0[k];
        c->w1[k] = w1[k];
    }
    return true;
}

/* cell_blend_lanes in one 256-bit operation per step: the vector noise in
 * lanes 0-2, the noise in lane NOISE_LANE_SCALAR. */
NOISE_AVX2 static __m256d cell_blend_avx2(const Cell *c)
{
    __m256d acc = _mm256_setzero_pd();
    for (int di = 0; di < 2; di++) {
        int X = noise_perm1[(c->x + di) & NOISE_MASK];
        double wx = di ? c->w1[0] : c->w0[0];
        __m256d dx = _mm256_set1_pd(c->t[0] - di);
        for (int dj = 0; dj < 2; dj++) {
            int XY = noise_perm2[X ^ ((c->y + dj) & NOISE_MASK)];
            double wxy = wx * (dj ? c->w1[1] : c->w0[1]);
            __m256d dy = _mm256_set1_pd(c->t[1] - dj);
            for (int dk = 0; dk < 2; dk++) {
                const double *e = noise_data[noise_label[XY ^ ((c->z + dk) & NOISE_MASK)]];
                __m256d w = _mm256_set1_pd(wxy * (dk ? c->w1[2] : c->w0[2]));
                __m256d dz = _mm256_set1_pd(c->t[2] - dk);
                __m256d s = _mm256_add_pd(_mm256_loadu_pd(e),
                                          _mm256_mul_pd(_mm256_loadu_pd(e + NOISE_LANES), dx));
                s = _mm256_add_pd(s, _mm256_mul_pd(_mm256_loadu_pd(e + 2 * NOISE_LANES), dy));
                s = _mm256_add_pd(s, _mm256_mul_pd(_mm256_loadu_pd(e + 3 * NOISE_LANES), dz));
                acc = _mm256_add_pd(acc, _mm256_mul_pd(w, s));
            }
        }
    }
    return acc;
}

/* The vector noise at p in lanes 0-2 (lane 3: the noise, unclamped, or 0
 * where the portable code was taken). */
NOISE_AVX2 static __m256d noise_lanes_avx2(Vec3 p)
{
    Cell c;
    if (!cell_find_avx2(p, &c)) {
        Vec3 v = pattern_noise_vector_portable(p); /* NaN, or huge */
        return _mm256_set_pd(0.0, v.z, v.y, v.x);
    }
    return cell_blend_avx2(&c);
}

NOISE_AVX2 static Vec3 noise_vector_avx2(Vec3 p)
{
    double v[NOISE_LANES];
    _mm256_storeu_pd(v, noise_lanes_avx2(p));
    return v3(v[0], v[1], v[2]);
}

/* pattern_turbulence's loop with the sum in one register (each lane's
 * operations those of v3_madd and v3_scale, in the same order). */
NOISE_AVX2 static Vec3 noise_turbulence_avx2(const Turbulence *t, Vec3 p)
{
    __m256d sum = _mm256_setzero_pd();
    double w = 1.0, f = 1.0;
    double omega = (float)t->omega, lambda = (float)t->lambda;
    for (int i = 0; i < t->octaves; i++) {
        __m256d n = noise_lanes_avx2(v3(p.x * f, p.y * f, p.z * f));
        sum = _mm256_add_pd(sum, _mm256_mul_pd(n, _mm256_set1_pd(w)));
        w *= omega;
        f *= lambda;
    }
    double v[NOISE_LANES];
    _mm256_storeu_pd(v, sum);
    return v3(v[0] * t->amount.x, v[1] * t->amount.y, v[2] * t->amount.z);
}

/* Whether the AVX2 path runs: the CPU has it (one load and test). */
static bool noise_use_avx2(void)
{
    return __builtin_cpu_supports("avx2");
}
#endif

double pattern_noise_portable(Vec3 p)
{
    Cell c;
    cell_find(p, &c);
    double n = cell_blend_scalar(&c);
    return n < 0.0 ? 0.0 : n > 1.0 ? 1.0 : n;
}

Vec3 pattern_noise_vector_portable(Vec3 p)
{
    Cell c;
    double v[NOISE_LANES];
    cell_find(p, &c);
    cell_blend_lanes(&c, v);
    return v3(v[0], v[1], v[2]);
}

/* The noise alone takes the portable code on every processor: for one
 * lane the AVX2 cell costs more instructions than it saves (measured on
 * fog_turbulence, all scalar noise: 292 against 266 Ir a call). */
double pattern_noise(Vec3 p)
{
    return pattern_noise_portable(p);
}

Vec3 pattern_noise_vector(Vec3 p)
{
#ifdef NOISE_HAVE_AVX2
    if (noise_use_avx2())
        return noise_vector_avx2(p);
#endif
    return pattern_noise_vector_portable(p);
}

/* The sum over t->octaves of omega^i noise_vector(lambda^i p), times
 * t->amount.  Measured against vturbulence and a gradient pattern with
 * turbulence: omega and lambda are used at single precision (lambda 2.1
 * in double is off by 5e-6 after 4 octaves, omega .7 by 2e-8; as floats
 * both agree to 1e-15); the amount is a double (as a float: off 1e-9). */
Vec3 pattern_turbulence_portable(const Turbulence *t, Vec3 p)
{
    Vec3 sum = v3(0, 0, 0);
    double w = 1.0, f = 1.0;
    double omega = (float)t->omega, lambda = (float)t->lambda;
    for (int i = 0; i < t->octaves; i++) {
        sum = v3_madd(sum, pattern_noise_vector_portable(v3_scale(p, f)), w);
        w *= omega;
        f *= lambda;
    }
    return v3(sum.x * t->amount.x, sum.y * t->amount.y, sum.z * t->amount.z);
}

Vec3 pattern_turbulence(const Turbulence *t, Vec3 p)
{
#ifdef NOISE_HAVE_AVX2
    if (noise_use_avx2())
        return noise_turbulence_avx2(t, p);
#endif
    return pattern_turbulence_portable(t, p);
}

bool pattern_noise_simd(void)
{
#ifdef NOISE_HAVE_AVX2
    return noise_use_avx2();
#else
    return false;
#endif
}

/* The scalar turbulence of marble, wood and spiral1 (they add it to their
 * value; the other patterns are warped by pattern_turbulence: measured,
 * each pattern with turbulence .01 against itself at the warped point), and
 * agate's own with the default octaves.  Measured through marble ramp_wave
 * turbulence .01 at x = .5 (2000 points, octaves 1, 3, 6 and 8, omega .5
 * and .7, lambda 2 and 2.5): along lines exactly a sum of noise octaves at
 * lambda^i p (degree-4 pieces between multiples of lambda^-5), and over
 * random points 2 sum omega^i (m_i - 1/4) to 4e-14, m_i the noise there,
 * except that the first octave's is clamped to [1/4, 3/4] (unclamped, 5 %
 * of the points are off, all with that noise outside).  omega and lambda
 * at single precision, as in pattern_turbulence. */
#define TURB_CLAMP_LO 0.25
#define TURB_CLAMP_HI 0.75

double pattern_turbulence_scalar(const Turbulence *t, Vec3 p)
{
    double n = pattern_noise(p);
    double sum = n < TURB_CLAMP_LO ? TURB_CLAMP_LO : n > TURB_CLAMP_HI ? TURB_CLAMP_HI : n;
    double w = 1.0, f = 1.0, wsum = 1.0;
    double omega = (float)t->omega, lambda = (float)t->lambda;
    for (int i = 1; i < t->octaves; i++) {
        w *= omega;
        f *= lambda;
        sum += w * pattern_noise(v3_scale(p, f));
        wsum += w;
    }
    return 2.0 * (sum - TURB_CLAMP_LO * wsum);
}

/* agate's turbulence is the scalar one with 6 octaves, omega .5, lambda 2,
 * halved (measured through agate_turb .001 and .002, the band function
 * inverted at 2000 points, then checked on agate's values directly). */
double pattern_agate_turbulence(Vec3 p)
{
    static const Turbulence agate = {{1, 1, 1}, 6, 0.5, 2.0};
    return 0.5 * pattern_turbulence_scalar(&agate, p);
}
