/* noise.c — render stage: the solid noise behind bozo, granite and
 * turbulence.  A gradient noise of povtrace's own (not POV-Ray's): the
 * lattice hash is a fixed permutation made by a seeded xorshift shuffle,
 * each lattice point has one of 12 edge-midpoint gradients of the cube,
 * and the blend is the quintic fade 6t^5 - 15t^4 + 10t^3 (K. Perlin,
 * "Improving Noise", SIGGRAPH 2002).  Values are shifted into [0, 1]
 * around 0.5 like POV-Ray's noise, so the same colour maps fit; pixel
 * equality with POV-Ray is not possible (see scenes/pattern_noise.bound). */
#include <math.h>
#include <pthread.h>
#include <stdint.h>

#include "render/pattern.h"

/* Lattice size of the permutation (a power of two). */
#define NOISE_PERIOD 256

/* The raw gradient noise lies in about [-1, 1]; scaling by this keeps its
 * extremes just inside after the shift to [0, 1]. */
#define NOISE_SCALE 0.5

static uint8_t perm[2 * NOISE_PERIOD];
static pthread_once_t perm_once = PTHREAD_ONCE_INIT;

/* Fisher-Yates shuffle of 0..255 driven by xorshift32 with a fixed seed:
 * the same table on every run; built once (pthread_once), before the
 * first noise value any thread asks for. */
static void perm_build(void)
{
    uint8_t p[NOISE_PERIOD];
    for (int i = 0; i < NOISE_PERIOD; i++)
        p[i] = (uint8_t)i;
    uint32_t x = 0x9e3779b9u;
    for (int i = NOISE_PERIOD - 1; i > 0; i--) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        int j = (int)(x % (uint32_t)(i + 1));
        uint8_t t = p[i];
        p[i] = p[j];
        p[j] = t;
    }
    for (int i = 0; i < 2 * NOISE_PERIOD; i++)
        perm[i] = p[i & (NOISE_PERIOD - 1)];
}

static double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
static double lerp(double t, double a, double b) { return a + t * (b - a); }

/* Dot product of the hashed gradient with (x, y, z). */
static double grad(int h, double x, double y, double z)
{
    switch (h % 12) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
    }
}

/* Signed gradient noise, about [-1, 1], zero on the integer lattice.
 * `salt` offsets the hash so that independent channels can be drawn. */
static double noise_signed(Vec3 p, int salt)
{
    pthread_once(&perm_once, perm_build);
    double fx = floor(p.x), fy = floor(p.y), fz = floor(p.z);
    int X = ((int)fmod(fx, NOISE_PERIOD) + NOISE_PERIOD + salt) & (NOISE_PERIOD - 1);
    int Y = ((int)fmod(fy, NOISE_PERIOD) + NOISE_PERIOD) & (NOISE_PERIOD - 1);
    int Z = ((int)fmod(fz, NOISE_PERIOD) + NOISE_PERIOD) & (NOISE_PERIOD - 1);
    double x = p.x - fx, y = p.y - fy, z = p.z - fz;
    double u = fade(x), v = fade(y), w = fade(z);
    int A = perm[X] + Y, AA = perm[A] + Z, AB = perm[A + 1] + Z;
    int B = perm[X + 1] + Y, BA = perm[B] + Z, BB = perm[B + 1] + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(perm[AA], x, y, z), grad(perm[BA], x - 1, y, z)),
                     lerp(u, grad(perm[AB], x, y - 1, z), grad(perm[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(perm[AA + 1], x, y, z - 1), grad(perm[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(perm[AB + 1], x, y - 1, z - 1),
                          grad(perm[BB + 1], x - 1, y - 1, z - 1))));
}

/* The value distribution is matched to POV-Ray's bozo (its default
 * noise_generator 2): the 1/32 quantiles of 90,000 values of bozo with a
 * grey map (a 300x300 render over 60x60 units of the plane z = .37), and
 * the same quantiles of 0.5 + 0.5 n of this noise, rendered the same way;
 * values are mapped piecewise linearly from the second list to the first
 * (0 and 1 map to themselves).  Without it the clouds of Open Babel's sky
 * covered visibly more of it than POV-Ray's: this noise's inter-quartile
 * range was .40-.60, POV-Ray's is .43-.59. */
#define NOISE_QUANTILES 35
static const double raw_q[NOISE_QUANTILES] = {
    0.0, 0.0410, 0.2382, 0.2808, 0.3090, 0.3315, 0.3512, 0.3692, 0.3866, 0.4013, 0.4134, 0.4268,
    0.4386, 0.4528, 0.4669, 0.4773, 0.4899, 0.5000, 0.5099, 0.5234, 0.5350, 0.5493, 0.5635, 0.5743,
    0.5892, 0.6004, 0.6144, 0.6304, 0.6476, 0.6666, 0.6885, 0.7131, 0.7518, 0.9419, 1.0};
static const double pov_q[NOISE_QUANTILES] = {
    0.0, 0.1162, 0.2900, 0.3268, 0.3513, 0.3706, 0.3868, 0.4012, 0.4146, 0.4264, 0.4379, 0.4487,
    0.4589, 0.4692, 0.4789, 0.4885, 0.4981, 0.5079, 0.5172, 0.5265, 0.5362, 0.5458, 0.5557, 0.5660,
    0.5763, 0.5875, 0.5994, 0.6118, 0.6260, 0.6421, 0.6617, 0.6865, 0.7231, 0.9550, 1.0};

static double match_povray(double v)
{
    int lo = 0, hi = NOISE_QUANTILES - 1;
    while (hi - lo > 1) { /* raw_q[lo] <= v < raw_q[hi] */
        int mid = (lo + hi) / 2;
        if (v < raw_q[mid])
            hi = mid;
        else
            lo = mid;
    }
    double f = (v - raw_q[lo]) / (raw_q[hi] - raw_q[lo]);
    return pov_q[lo] + f * (pov_q[hi] - pov_q[lo]);
}

double pattern_noise(Vec3 p)
{
    double n = 0.5 + NOISE_SCALE * noise_signed(p, 0);
    n = n < 0.0 ? 0.0 : n > 1.0 ? 1.0 : n;
    return match_povray(n);
}

Vec3 pattern_noise_vector(Vec3 p)
{
    return v3(noise_signed(p, 0), noise_signed(p, 101), noise_signed(p, 197));
}

Vec3 pattern_turbulence(const Turbulence *t, Vec3 p)
{
    Vec3 sum = v3(0, 0, 0);
    double w = 1.0, f = 1.0;
    for (int i = 0; i < t->octaves; i++) {
        sum = v3_madd(sum, pattern_noise_vector(v3_scale(p, f)), w);
        w *= t->omega;
        f *= t->lambda;
    }
    return v3(sum.x * t->amount.x, sum.y * t->amount.y, sum.z * t->amount.z);
}

/* agate's turbulence, measured through agate_turb .01 and .02 (small
 * enough to stay on one side of a band; z recovered by inverting the band
 * function of pattern.c over 40,000 points of the plane z = 0; linear in
 * agate_turb): values in [0, 2.3], mean 1.234, quartiles 1.005 and 1.478.
 * Modelled as an affine map of a 1/f sum S of this noise over
 * AGATE_OCTAVES octaves (mean 1.012 there, quartiles 0.927 and 1.096), fitted
 * to that mean and inter-quartile range; POV-Ray's own sum is not
 * reproduced (see scenes/pattern_agate.bound). */
#define AGATE_OCTAVES 6
#define AGATE_MEAN 1.234   /* POV-Ray's mean */
#define AGATE_S_MEAN 1.012 /* mean of S over the same points */
#define AGATE_SPREAD 2.78  /* POV-Ray's quartile range over S's */

double pattern_agate_turbulence(Vec3 p)
{
    double sum = 0.0, w = 1.0;
    for (int i = 0; i < AGATE_OCTAVES; i++) {
        sum += w * pattern_noise(p);
        p = v3_scale(p, 2.0);
        w *= 0.5;
    }
    return AGATE_MEAN + AGATE_SPREAD * (sum - AGATE_S_MEAN);
}
