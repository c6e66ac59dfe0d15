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

/* Functions compiled for AVX2 and for the baseline, the one to run chosen
 * when the program loads (GCC's target_clones, on x86-64 with ifunc
 * support); elsewhere compiled once. */
#if defined(__GNUC__) && defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones) && defined(__gnu_linux__)
#define NOISE_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#endif
#endif
#ifndef NOISE_SIMD_CLONES
#define NOISE_SIMD_CLONES
#endif

/* noise_points_avx2, for the octaves of the scalar turbulence: with GCC
 * or Clang on x86-64 (AVX2 intrinsics, target attribute, and the run-time
 * test __builtin_cpu_supports). */
#if defined(__GNUC__) && defined(__x86_64__)
#define NOISE_AVX2 1
#include <immintrin.h>
#else
#define NOISE_AVX2 0
#endif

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

static inline __attribute__((always_inline)) void cell_find(Vec3 p, Cell *c)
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
static inline __attribute__((always_inline)) void cell_blend_lanes(const Cell *c,
                                                                   double out[NOISE_LANES])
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

#if NOISE_AVX2
/* The corner sums at the four points f[l] p in lanes first .. first +
 * ncomp - 1 of the rows (acc[k] lane l: lane first + k at point l),
 * unless a coordinate is not below NOISE_FAST_FLOOR_MAX in magnitude
 * (false: nothing written).  Lane l's arithmetic is cell_find's and
 * cell_blend_scalar's (or cell_blend_lanes') at that point, in the same
 * order, so every bit is the same: floor exact (vroundpd), t = v -
 * floor(v), the cell index (floor + NOISE_OFFSET) mod NOISE_SIZE from the
 * exact remainder of floor by NOISE_SIZE, and the tables read by gathers
 * of the aligned 32-bit words holding each entry (never past a table's
 * end). */
__attribute__((target("avx2"))) static inline __attribute__((always_inline)) bool
noise_batch_avx2(Vec3 p, const double *f, int first, int ncomp, __m256d acc[3])
{
    const __m256d fv = _mm256_loadu_pd(f);
    const __m256d coord[3] = {_mm256_mul_pd(_mm256_set1_pd(p.x), fv),
                              _mm256_mul_pd(_mm256_set1_pd(p.y), fv),
                              _mm256_mul_pd(_mm256_set1_pd(p.z), fv)};
    const __m256d sign = _mm256_set1_pd(-0.0), big = _mm256_set1_pd(NOISE_FAST_FLOOR_MAX);
    __m256d ok = _mm256_set1_pd(0.0);
    ok = _mm256_cmp_pd(ok, ok, _CMP_EQ_OQ); /* all ones */
    for (int a = 0; a < 3; a++)
        ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_andnot_pd(sign, coord[a]), big, _CMP_LT_OQ));
    if (_mm256_movemask_pd(ok) != 0xf)
        return false;
    const __m256d size = _mm256_set1_pd(NOISE_SIZE), inv_size = _mm256_set1_pd(1.0 / NOISE_SIZE);
    const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0), three = _mm256_set1_pd(3.0);
    const __m128i offset = _mm_set1_epi32(NOISE_OFFSET), mask = _mm_set1_epi32(NOISE_MASK),
                  m16 = _mm_set1_epi32(0xffff), m8 = _mm_set1_epi32(0xff), ione = _mm_set1_epi32(1);
    __m256d t[3], w0[3], w1[3];
    __m128i c[3];
    for (int a = 0; a < 3; a++) {
        __m256d v = coord[a];
        __m256d f = _mm256_floor_pd(v);
        t[a] = _mm256_sub_pd(v, f);
        __m256d q = _mm256_floor_pd(_mm256_mul_pd(f, inv_size));
        __m128i r = _mm256_cvttpd_epi32(_mm256_sub_pd(f, _mm256_mul_pd(q, size)));
        c[a] = _mm_and_si128(_mm_add_epi32(r, offset), mask);
        __m256d s = _mm256_mul_pd(_mm256_mul_pd(t[a], t[a]),
                                  _mm256_sub_pd(three, _mm256_mul_pd(two, t[a])));
        w0[a] = _mm256_sub_pd(one, s);
        w1[a] = s;
    }
    for (int k = 0; k < ncomp; k++)
        acc[k] = _mm256_setzero_pd();
    for (int di = 0; di < 2; di++) {
        __m128i ix = _mm_and_si128(_mm_add_epi32(c[0], _mm_set1_epi32(di)), mask);
        /* noise_perm1[ix]: the word ix / 2, its upper half for odd ix. */
        __m128i word = _mm_i32gather_epi32((const int *)noise_perm1, _mm_srli_epi32(ix, 1), 4);
        __m128i X =
            _mm_and_si128(_mm_srlv_epi32(word, _mm_slli_epi32(_mm_and_si128(ix, ione), 4)), m16);
        __m256d wx = di ? w1[0] : w0[0];
        __m256d dx = di ? _mm256_sub_pd(t[0], one) : t[0];
        for (int dj = 0; dj < 2; dj++) {
            __m128i iy =
                _mm_xor_si128(X, _mm_and_si128(_mm_add_epi32(c[1], _mm_set1_epi32(dj)), mask));
            word = _mm_i32gather_epi32((const int *)noise_perm2, _mm_srli_epi32(iy, 1), 4);
            __m128i XY = _mm_and_si128(
                _mm_srlv_epi32(word, _mm_slli_epi32(_mm_and_si128(iy, ione), 4)), m16);
            __m256d wxy = _mm256_mul_pd(wx, dj ? w1[1] : w0[1]);
            __m256d dy = dj ? _mm256_sub_pd(t[1], one) : t[1];
            for (int dk = 0; dk < 2; dk++) {
                __m128i iz =
                    _mm_xor_si128(XY, _mm_and_si128(_mm_add_epi32(c[2], _mm_set1_epi32(dk)), mask));
                /* noise_label[iz]: byte iz % 4 of the word iz / 4. */
                word = _mm_i32gather_epi32((const int *)noise_label, _mm_srli_epi32(iz, 2), 4);
                __m128i L = _mm_and_si128(
                    _mm_srlv_epi32(word, _mm_slli_epi32(_mm_and_si128(iz, _mm_set1_epi32(3)), 3)),
                    m8);
                __m128i row = _mm_slli_epi32(L, 4); /* 16 doubles a row */
                __m256d w = _mm256_mul_pd(wxy, dk ? w1[2] : w0[2]);
                __m256d dz = dk ? _mm256_sub_pd(t[2], one) : t[2];
                for (int k = 0; k < ncomp; k++) {
                    const double *data = &noise_data[0][first + k];
                    __m256d e0 = _mm256_i32gather_pd(data, row, 8);
                    __m256d e1 = _mm256_i32gather_pd(data + NOISE_LANES, row, 8);
                    __m256d e2 = _mm256_i32gather_pd(data + 2 * NOISE_LANES, row, 8);
                    __m256d e3 = _mm256_i32gather_pd(data + 3 * NOISE_LANES, row, 8);
                    __m256d e = _mm256_add_pd(e0, _mm256_mul_pd(e1, dx));
                    e = _mm256_add_pd(e, _mm256_mul_pd(e2, dy));
                    e = _mm256_add_pd(e, _mm256_mul_pd(e3, dz));
                    acc[k] = _mm256_add_pd(acc[k], _mm256_mul_pd(w, e));
                }
            }
        }
    }
    return true;
}

/* pattern_noise at the four points f[l] p (out[l]), or false. */
__attribute__((target("avx2"))) static bool noise_points_avx2(Vec3 p, const double *f, double *out)
{
    __m256d acc[3];
    if (!noise_batch_avx2(p, f, NOISE_LANE_SCALAR, 1, acc))
        return false;
    /* n < 0 ? 0 : n > 1 ? 1 : n, signed zeros and NaN kept. */
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    __m256d n = _mm256_blendv_pd(acc[0], zero, _mm256_cmp_pd(acc[0], zero, _CMP_LT_OQ));
    n = _mm256_blendv_pd(n, one, _mm256_cmp_pd(n, one, _CMP_GT_OQ));
    _mm256_storeu_pd(out, n);
    return true;
}

/* pattern_noise_vector at the four points f[l] p (component k of point l
 * in out[k][l]), or false. */
__attribute__((target("avx2"))) static bool noise_vector_points_avx2(Vec3 p, const double *f,
                                                                     double out[3][4])
{
    __m256d acc[3];
    if (!noise_batch_avx2(p, f, 0, 3, acc))
        return false;
    for (int k = 0; k < 3; k++)
        _mm256_storeu_pd(out[k], acc[k]);
    return true;
}
#endif

static double noise_clamp(double n)
{
    return n < 0.0 ? 0.0 : n > 1.0 ? 1.0 : n;
}

void pattern_noise_scaled(Vec3 p, const double *f, int n, double *out)
{
    int i = 0;
#if NOISE_AVX2
    /* Two or more left: four at a time on a processor with AVX2 (spare
     * lanes repeat the first); one left, or a coordinate too large for the
     * fast floor: one at a time. */
    if (n >= 2 && __builtin_cpu_supports("avx2")) {
        for (; n - i >= 2; i += 4) {
            double fl[4], v[4];
            int k = n - i < 4 ? n - i : 4;
            for (int l = 0; l < 4; l++)
                fl[l] = f[i + (l < k ? l : 0)];
            if (!noise_points_avx2(p, fl, v))
                break;
            for (int l = 0; l < k; l++)
                out[i + l] = v[l];
        }
    }
#endif
    for (; i < n; i++)
        out[i] = pattern_noise(v3_scale(p, f[i]));
}

/* out[i] = pattern_noise_vector(f[i] p) for i < n, as pattern_noise_scaled. */
static void noise_vector_scaled(Vec3 p, const double *f, int n, Vec3 *out)
{
    int i = 0;
#if NOISE_AVX2
    if (n >= 2 && __builtin_cpu_supports("avx2")) {
        for (; n - i >= 2; i += 4) {
            double fl[4], v[3][4];
            int k = n - i < 4 ? n - i : 4;
            for (int l = 0; l < 4; l++)
                fl[l] = f[i + (l < k ? l : 0)];
            if (!noise_vector_points_avx2(p, fl, v))
                break;
            for (int l = 0; l < k; l++)
                out[i + l] = v3(v[0][l], v[1][l], v[2][l]);
        }
    }
#endif
    for (; i < n; i++)
        out[i] = pattern_noise_vector(v3_scale(p, f[i]));
}

double pattern_noise(Vec3 p)
{
    Cell c;
    cell_find(p, &c);
    return noise_clamp(cell_blend_scalar(&c));
}

NOISE_SIMD_CLONES Vec3 pattern_noise_vector(Vec3 p)
{
    Cell c;
    double v[NOISE_LANES];
    cell_find(p, &c);
    cell_blend_lanes(&c, v);
    return v3(v[0], v[1], v[2]);
}

/* Most octaves a turbulence works out at once; more are taken in turns of
 * this many. */
#define TURB_BATCH 8

/* The sum over t->octaves of omega^i noise_vector(lambda^i p), times
 * t->amount.  Measured against vturbulence and a gradient pattern with
 * turbulence: omega and lambda are used at single precision (lambda 2.1
 * in double is off by 5e-6 after 4 octaves, omega .7 by 2e-8; as floats
 * both agree to 1e-15); the amount is a double (as a float: off 1e-9). */
Vec3 pattern_turbulence(const Turbulence *t, Vec3 p)
{
    Vec3 sum = v3(0, 0, 0);
    double w = 1.0, f = 1.0;
    double omega = (float)t->omega, lambda = (float)t->lambda;
    for (int i = 0; i < t->octaves; i += TURB_BATCH) {
        int k = t->octaves - i < TURB_BATCH ? t->octaves - i : TURB_BATCH;
        double fs[TURB_BATCH];
        Vec3 n[TURB_BATCH];
        for (int l = 0; l < k; l++) {
            fs[l] = f;
            f *= lambda;
        }
        noise_vector_scaled(p, fs, k, n);
        for (int l = 0; l < k; l++) {
            sum = v3_madd(sum, n[l], w);
            w *= omega;
        }
    }
    return v3(sum.x * t->amount.x, sum.y * t->amount.y, sum.z * t->amount.z);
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
    double sum = 0.0, w = 1.0, f = 1.0, wsum = 1.0;
    double omega = (float)t->omega, lambda = (float)t->lambda;
    int octaves = t->octaves > 1 ? t->octaves : 1;
    for (int i = 0; i < octaves; i += TURB_BATCH) {
        int k = octaves - i < TURB_BATCH ? octaves - i : TURB_BATCH;
        double fs[TURB_BATCH], n[TURB_BATCH];
        for (int l = 0; l < k; l++) {
            if (i + l > 0)
                f *= lambda;
            fs[l] = f;
        }
        pattern_noise_scaled(p, fs, k, n);
        int l = 0;
        if (i == 0) {
            sum = n[0] < TURB_CLAMP_LO   ? TURB_CLAMP_LO
                  : n[0] > TURB_CLAMP_HI ? TURB_CLAMP_HI
                                         : n[0];
            l = 1;
        }
        for (; l < k; l++) {
            w *= omega;
            sum += w * n[l];
            wsum += w;
        }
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
