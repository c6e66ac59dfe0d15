/* box4.h — render stage (acceleration): the ray-box slab test of a scene
 * BVH node's four children at once (bvh.h's BvhNode), in single precision:
 * SSE2 on x86-64 (its baseline), the same float operations in plain C
 * elsewhere (the same bits either way).  All inline; bvh.c's traversals
 * and the exact check tests/cgal/exact_box4.cpp use it.
 *
 * The test is conservative, like math/raybox.h's: it may report a box the
 * segment only passes near, never miss a box the segment meets, which
 * needs care in float because the ray's origin and inverse direction are
 * doubles rounded to float:
 *  - the origin's rounding o - fl(o) shifts every slab distance of axis a
 *    by at most |o - fl(o)| / |d_a|; each ray carries twice that bound per
 *    axis (e[a]) and widens each slab interval by it (near - e, far + e);
 *  - the rest (the subtraction, the rounded 1/d, the product, the
 *    widening) is relative: at most 4 roundings of 2^-24 of each distance
 *    (Ize, "Robust BVH ray traversal", JCGT 2013, makes the same count for
 *    float rays), which BOX4_SLACK covers with room to spare;
 *  - a zero direction component (1/d = +-inf in float, or a |d| below
 *    2^-126 whose inverse overflows) gets no widening: then only the sign
 *    of plane - fl(o) matters, and rounding keeps that sign or makes it 0
 *    (plane - o and plane - fl(o) cannot have opposite signs, rounding
 *    being monotonic); 0 * inf = NaN leaves the interval as it is (the
 *    max/min below keep their accumulator for a NaN), so a ray running
 *    inside a slab, or on one of its planes, is never cut by it.
 * Distances beyond FLT_MAX (3.4e38) are not resolved: they are infinite
 * here, and the float boxes end there too.
 *
 * The proof that it never misses is checked exactly (GMP rationals) in
 * tests/cgal/exact_box4.cpp: random, axis-parallel, grazing, edge and
 * corner rays, zero-thickness boxes, far origins, tiny and huge scales. */
#ifndef PT_BOX4_H
#define PT_BOX4_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "accel/bvh.h"
#include "math/raybox.h"
#include "math/vec.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#define BOX4_SSE 1
#else
#define BOX4_SSE 0
#endif

/* Slack of the interval test, relative to |t0| + |t1|: 16 roundings of
 * 2^-24 (9.5e-7), four times the ~4 the slab distances can carry (see the
 * file comment), so rounding in the test itself is covered too.  A box
 * the ray passes at a relative distance of 1e-6 is reported met: the
 * objects in it are then tested exactly, which costs time, never a hit. */
#define BOX4_SLACK (1.0f / 1048576.0f)

/* Factor by which the origin's rounding bound is widened (twice the bound,
 * and 2^-20 more for the double arithmetic computing it). */
#define BOX4_ORIGIN_WIDEN (2.0 * (1.0 + 1.0 / 1048576.0))

/* Added to each widening before its rounding to float: the conversion
 * rounds to nearest, at most 2^-24 below for a normal float (inside
 * BOX4_ORIGIN_WIDEN's margin), at most half the least subnormal (this
 * floor's size) below one that is not. */
#define BOX4_E_FLOOR 1.5e-45

/* A ray prepared for box4_hit, once per query. */
typedef struct Box4Ray {
#if BOX4_SSE
    __m128 o4[3], inv4[3], e4[3];
    __m128 tmin4, tmax4;
#endif
    float o[3], inv[3], e[3];
    float tmin, tmax; /* the segment (box4_segment), shifted */
    double shift;     /* t of the origin used (box4_ray) */
    int near[3], far[3]; /* rows of BvhNode.box holding axis a's near and far planes */
    unsigned oct;        /* bit a: the direction's sign bit on axis a */
} Box4Ray;

/* The float next to f (finite or infinite, not NaN) toward -infinity
 * (dir < 0) or +infinity, as nextafterf gives it, by a step of the bit
 * pattern (the libm call was 3.5 % of the showcase's instructions). */
static inline float box4_step(float f, int dir)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    if (f == 0.0f)
        u = dir < 0 ? 0x80000001u : 0x00000001u; /* the least subnormal */
    else if ((f > 0.0f) == (dir > 0))
        u++; /* away from zero (+-inf is never stepped away from zero) */
    else
        u--; /* toward zero */
    memcpy(&f, &u, sizeof f);
    return f;
}

/* v rounded to float toward -infinity (toward +infinity): the float
 * nearest v, stepped once if it lies on the wrong side. */
static inline float box4_down(double v)
{
    float f = (float)v;
    return (double)f > v ? box4_step(f, -1) : f;
}

static inline float box4_up(double v)
{
    float f = (float)v;
    return (double)f < v ? box4_step(f, 1) : f;
}

/* Contract: set r's segment to [tmin, tmax] (ray parameters of the ray
 * given to box4_ray; tmax may be +inf), rounded outward to float in r's
 * own parametrisation (shifted by r->shift: see box4_ray). */
static inline void box4_segment(Box4Ray *r, double tmin, double tmax)
{
    if (r->shift != 0.0) {
        /* The differences round by at most half an ulp; one more ulp
         * outward (2^-51 relative) keeps the rounded ends outside. */
        tmin -= r->shift;
        tmax -= r->shift;
        tmin -= fabs(tmin) * 0x1p-51;
        tmax += fabs(tmax) * 0x1p-51;
    }
    r->tmin = box4_down(tmin);
    r->tmax = box4_up(tmax);
#if BOX4_SSE
    r->tmin4 = _mm_set1_ps(r->tmin);
    r->tmax4 = _mm_set1_ps(r->tmax);
#endif
}

/* Contract: fill r for the ray o + t d (any doubles; zero and signed-zero
 * components, huge and tiny values included), segment [0, inf].  With a
 * box [lo, hi] (the tree's root box) and an origin outside the larger box
 * [far_lo, far_hi] (NULL: never; bvh.c: BVH_FAR times the root box's
 * largest extent around it), the
 * origin is moved along the ray to where the ray enters the box's slabs,
 * r->shift = that t (else 0): rounded to float, an origin 10^6 box sizes
 * away would put the rounding of every slab distance above the boxes'
 * sizes, so every box would be met.  The move's own double rounding (2^-52
 * of |o| + |t d| + |o + t d| per axis) goes into the widening e[a]. */
static inline void box4_ray(Box4Ray *r, Vec3 o, Vec3 d, const double *lo, const double *hi,
                            const double *far_lo, const double *far_hi)
{
    const double od[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
    double org[3] = {od[0], od[1], od[2]}, moved[3] = {0, 0, 0};
    r->shift = 0.0;
    if (far_lo) {
        bool far = false;
        for (int a = 0; a < 3; a++)
            far |= od[a] < far_lo[a] || od[a] > far_hi[a];
        if (far) {
            double ts = 0.0;
            for (int a = 0; a < 3; a++) {
                if (dd[a] == 0.0)
                    continue;
                double t = ((dd[a] > 0.0 ? lo[a] : hi[a]) - od[a]) / dd[a];
                ts = t > ts ? t : ts;
            }
            if (ts > 0.0 && ts < DBL_MAX) {
                r->shift = ts;
                for (int a = 0; a < 3; a++) {
                    double step = ts * dd[a];
                    org[a] = od[a] + step;
                    moved[a] = (fabs(od[a]) + fabs(step) + fabs(org[a])) * 0x1p-52;
                }
            }
        }
    }
    r->oct = 0;
    for (int a = 0; a < 3; a++) {
        double inv = 1.0 / dd[a];
        float fi = (float)inv, fo = (float)org[a];
        float e = 0.0f;
        /* An infinite 1/d (a zero or subnormal-tiny component) needs no
         * widening (file comment); the move left such an axis's origin as
         * it was, or changed it by far less than a float's rounding. */
        if (!isinf(fi)) /* NaN stays NaN: no narrowing, see raybox.h */
            e = (float)((fabs(org[a] - (double)fo) + moved[a]) * fabs(inv) * BOX4_ORIGIN_WIDEN +
                        BOX4_E_FLOOR);
        int neg = signbit(inv) != 0;
        r->o[a] = fo;
        r->inv[a] = fi;
        r->e[a] = e;
        r->near[a] = 2 * a + neg;
        r->far[a] = 2 * a + 1 - neg;
        r->oct |= (unsigned)neg << a;
#if BOX4_SSE
        r->o4[a] = _mm_set1_ps(fo);
        r->inv4[a] = _mm_set1_ps(fi);
        r->e4[a] = _mm_set1_ps(e);
#endif
    }
    box4_segment(r, 0.0, INFINITY);
}

/* Contract: which of node n's child boxes does ray r's segment meet, up
 * to the slack?  Bit k of the result is child k; t0[k] gets where the ray
 * enters child k's box (at least tmin; only meaningful for a met child).
 * Unused slots (empty boxes) are never met. */
static inline unsigned box4_hit(const BvhNode *n, const Box4Ray *r, float t0[BVH_WIDTH])
{
#if BOX4_SSE
    __m128 lo = r->tmin4, hi = r->tmax4;
    for (int a = 0; a < 3; a++) {
        __m128 pn = _mm_load_ps(n->box[r->near[a]]), pf = _mm_load_ps(n->box[r->far[a]]);
        __m128 tn = _mm_sub_ps(_mm_mul_ps(_mm_sub_ps(pn, r->o4[a]), r->inv4[a]), r->e4[a]);
        __m128 tf = _mm_add_ps(_mm_mul_ps(_mm_sub_ps(pf, r->o4[a]), r->inv4[a]), r->e4[a]);
        lo = _mm_max_ps(tn, lo); /* a NaN tn keeps lo */
        hi = _mm_min_ps(tf, hi);
    }
    const __m128 absmask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    __m128 mag = _mm_add_ps(_mm_and_ps(lo, absmask), _mm_and_ps(hi, absmask));
    __m128 ok = _mm_cmple_ps(lo, _mm_add_ps(hi, _mm_mul_ps(mag, _mm_set1_ps(BOX4_SLACK))));
    /* lo = +inf (hi = -inf): a box beside a ray parallel to one of its
     * slabs, and the empty box: a miss whatever the slack says. */
    ok = _mm_and_ps(ok, _mm_cmplt_ps(lo, _mm_set1_ps(INFINITY)));
    ok = _mm_and_ps(ok, _mm_cmpgt_ps(hi, _mm_set1_ps(-INFINITY)));
    _mm_storeu_ps(t0, lo);
    return (unsigned)_mm_movemask_ps(ok);
#else
    unsigned mask = 0;
    for (int k = 0; k < BVH_WIDTH; k++) {
        float lo = r->tmin, hi = r->tmax;
        for (int a = 0; a < 3; a++) {
            float tn = (n->box[r->near[a]][k] - r->o[a]) * r->inv[a] - r->e[a];
            float tf = (n->box[r->far[a]][k] - r->o[a]) * r->inv[a] + r->e[a];
            lo = tn > lo ? tn : lo; /* a NaN tn keeps lo */
            hi = tf < hi ? tf : hi;
        }
        float slack = (fabsf(lo) + fabsf(hi)) * BOX4_SLACK;
        if (lo <= hi + slack && lo < INFINITY && hi > -INFINITY)
            mask |= 1u << k;
        t0[k] = lo;
    }
    return mask;
#endif
}

/* Contract: a bound past which a box's entry t0 (box4_hit's, for any
 * longer segment) shows the box cannot meet the segment ending at thi:
 * box4_hit with that segment reports the box only if
 * t0 <= thi + BOX4_SLACK (|t0| + |thi|), which fails whenever t0 exceeds
 * thi + 4 BOX4_SLACK |thi| (for t0 >= 0, t0 (1 - S) > thi (1 + 3S - 4S^2);
 * for t0 < 0, |t0| < |thi| and thi + 2S |thi| < t0), the rounding of this
 * sum included.  Traversal drops stacked entries beyond it when a nearer
 * hit has shortened the segment. */
static inline float box4_beyond(float thi)
{
    return thi + 4.0f * BOX4_SLACK * fabsf(thi);
}

/* The double-precision variant, for small trees (bvh.c: BVH_DOUBLE_NODES),
 * whose few node tests per query do not amortise box4_ray's setup (about
 * 150 instructions: the float origin's rounding bounds, the far-origin
 * move, the outward rounding of the segment): the four children's float
 * planes are widened to double (exactly) and tested as math/raybox.h's
 * raybox_span does, in the same operations and order (the slab distances
 * (plane - o) * (1/d), the NaN-keeping max/min, raybox_meet's slack
 * RAYBOX_SLACK), two children per SSE2 register.  The origin is used as it
 * is, so nothing but 1/d needs preparing.  Checked exactly in
 * tests/cgal/exact_box4.cpp alongside box4_hit. */
typedef struct Box4RayD {
#if BOX4_SSE
    __m128d o2[3], inv2[3];
#else
    double o[3], inv[3];
#endif
    int near[3], far[3]; /* rows of BvhNode.box holding axis a's near and far planes */
    unsigned oct;        /* bit a: the direction's sign bit on axis a */
} Box4RayD;

/* Contract: fill r for the ray o + t d (any doubles), as raybox_pre does
 * (1/d keeps the sign of a zero component). */
static inline void box4d_ray(Box4RayD *r, Vec3 o, Vec3 d)
{
    const double od[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
    r->oct = 0;
    for (int a = 0; a < 3; a++) {
        double inv = 1.0 / dd[a];
        int neg = signbit(inv) != 0;
        r->near[a] = 2 * a + neg;
        r->far[a] = 2 * a + 1 - neg;
        r->oct |= (unsigned)neg << a;
#if BOX4_SSE
        r->o2[a] = _mm_set1_pd(od[a]);
        r->inv2[a] = _mm_set1_pd(inv);
#else
        r->o[a] = od[a];
        r->inv[a] = inv;
#endif
    }
}

/* Contract: which of node n's child boxes does the segment [tmin, tmax]
 * of ray r meet (raybox_span's answer for each)?  Bit k is child k; t0[k]
 * gets where the ray enters child k's box (at least tmin; only meaningful
 * for a met child).  Unused slots (empty boxes: every slab distance +inf
 * or NaN, the near one +inf) are never met. */
static inline unsigned box4d_hit(const BvhNode *n, const Box4RayD *r, double tmin, double tmax,
                                 double t0[BVH_WIDTH])
{
#if BOX4_SSE
    __m128d lo0 = _mm_set1_pd(tmin), lo1 = lo0, hi0 = _mm_set1_pd(tmax), hi1 = hi0;
    for (int a = 0; a < 3; a++) {
        __m128 pn = _mm_load_ps(n->box[r->near[a]]), pf = _mm_load_ps(n->box[r->far[a]]);
        __m128d n0 = _mm_cvtps_pd(pn), n1 = _mm_cvtps_pd(_mm_movehl_ps(pn, pn));
        __m128d f0 = _mm_cvtps_pd(pf), f1 = _mm_cvtps_pd(_mm_movehl_ps(pf, pf));
        lo0 = _mm_max_pd(_mm_mul_pd(_mm_sub_pd(n0, r->o2[a]), r->inv2[a]), lo0); /* NaN keeps lo */
        lo1 = _mm_max_pd(_mm_mul_pd(_mm_sub_pd(n1, r->o2[a]), r->inv2[a]), lo1);
        hi0 = _mm_min_pd(_mm_mul_pd(_mm_sub_pd(f0, r->o2[a]), r->inv2[a]), hi0);
        hi1 = _mm_min_pd(_mm_mul_pd(_mm_sub_pd(f1, r->o2[a]), r->inv2[a]), hi1);
    }
    /* raybox_meet: t0 <= t1 + S (|t0| + |t1|) (which t0 <= t1 implies,
     * rounding being monotonic), and neither end infinite the wrong way. */
    const __m128d absmask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
    const __m128d slack = _mm_set1_pd(RAYBOX_SLACK), inf = _mm_set1_pd(INFINITY),
                  ninf = _mm_set1_pd(-INFINITY);
    __m128d m0 = _mm_add_pd(_mm_and_pd(lo0, absmask), _mm_and_pd(hi0, absmask));
    __m128d m1 = _mm_add_pd(_mm_and_pd(lo1, absmask), _mm_and_pd(hi1, absmask));
    __m128d ok0 = _mm_cmple_pd(lo0, _mm_add_pd(hi0, _mm_mul_pd(m0, slack)));
    __m128d ok1 = _mm_cmple_pd(lo1, _mm_add_pd(hi1, _mm_mul_pd(m1, slack)));
    ok0 = _mm_and_pd(_mm_and_pd(ok0, _mm_cmplt_pd(lo0, inf)), _mm_cmpgt_pd(hi0, ninf));
    ok1 = _mm_and_pd(_mm_and_pd(ok1, _mm_cmplt_pd(lo1, inf)), _mm_cmpgt_pd(hi1, ninf));
    _mm_storeu_pd(t0, lo0);
    _mm_storeu_pd(t0 + 2, lo1);
    return (unsigned)_mm_movemask_pd(ok0) | (unsigned)_mm_movemask_pd(ok1) << 2;
#else
    unsigned mask = 0;
    for (int k = 0; k < BVH_WIDTH; k++) {
        double lo = tmin, hi = tmax;
        for (int a = 0; a < 3; a++) {
            double tn = ((double)n->box[r->near[a]][k] - r->o[a]) * r->inv[a];
            double tf = ((double)n->box[r->far[a]][k] - r->o[a]) * r->inv[a];
            lo = tn > lo ? tn : lo; /* a NaN tn keeps lo */
            hi = tf < hi ? tf : hi;
        }
        if (raybox_meet(lo, hi))
            mask |= 1u << k;
        t0[k] = lo;
    }
    return mask;
#endif
}

/* Contract: true only if a box whose entry (box4d_hit's t0, for any
 * longer segment) is t0 cannot meet the segment ending at thi: box4d_hit
 * with that segment reports it only if t0 <= t1 + S (|t0| + |t1|) for its
 * exit t1 <= thi, and t1 + S |t1| grows with t1, so only if
 * t0 <= thi + S (|t0| + |thi|); twice the slack covers this sum's own
 * rounding (some 2^-52 relative).  Traversal drops stacked entries so. */
static inline bool box4d_beyond(double t0, double thi)
{
    return t0 > thi + 2.0 * RAYBOX_SLACK * (fabs(t0) + fabs(thi));
}

#endif /* PT_BOX4_H */
