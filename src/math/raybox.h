/* raybox.h — math stage: the ray-box slab test, all inline.  One routine
 * for the box tests of the tracer: the scene BVH's flat list (double
 * boxes), CSG children, mesh BVH nodes and bicubic patch blocks (the scene
 * BVH's 4-wide nodes have their own float SIMD test, accel/box4.h).
 *
 * The test is conservative: it may report a box the ray only grazes within
 * the slack, never miss a box the segment meets.  Every caller uses it only
 * to skip work (what lies in the box is intersected exactly afterwards), so
 * a looser test costs time, never a different picture. */
#ifndef PT_RAYBOX_H
#define PT_RAYBOX_H

#include <math.h>
#include <stdbool.h>

#include "math/vec.h"

/* Slack on the slab interval, relative to |t|.  The slab distances are
 * computed in double from boxes that may be float (rounded outward); a
 * surface lying on its own box (a box, a disc in a coordinate plane) yields
 * a hit t and a slab t that may differ in the last bits.  Widening the
 * interval by 1e-9 |t| (far above the 1e-16 relative rounding, far below
 * any object size that matters) makes the test conservative, as Ize
 * ("Robust BVH ray traversal", JCGT 2013) does with his 1 + 2 gamma
 * factor. */
#define RAYBOX_SLACK 1e-9

/* Ray data the test needs, computed once per ray.  inv = 1/d keeps the
 * sign of a zero component (1/-0 = -inf), so the sign picks the near plane
 * as in Williams et al., "An efficient and robust ray-box intersection
 * algorithm", JGT 2005.  A box is read as six numbers lo x y z, hi x y z;
 * near[a] and far[a] are the positions of axis a's near and far planes in
 * it (a, 3 + a or the other way round). */
typedef struct RayBox {
    double o[3], inv[3];
    int near[3], far[3];
} RayBox;

static inline RayBox raybox_pre(Vec3 o, Vec3 d)
{
    RayBox p = {{o.x, o.y, o.z}, {1.0 / d.x, 1.0 / d.y, 1.0 / d.z}, {0, 1, 2}, {3, 4, 5}};
    for (int a = 0; a < 3; a++) {
        int neg = signbit(p.inv[a]) != 0; /* no branch: signs vary ray to ray */
        p.near[a] = a + 3 * neg;
        p.far[a] = a + 3 - 3 * neg;
    }
    return p;
}

/* The end of the test: does [t0, t1] hold a point, up to the slack?  An
 * infinite t0 (or -infinite t1) comes from a box beside a ray that runs
 * parallel to one of its slabs (a zero direction component: orthographic
 * cameras, lights straight above) and is a miss; without this check the
 * slack term became infinite and every such box was "met" (an orthographic
 * view of a 108,000-atom crystal visited the whole tree for every ray). */
static inline bool raybox_meet(double t0, double t1)
{
    if (!(t0 < INFINITY) || !(t1 > -INFINITY))
        return false;
    /* The common case first: the slack is only needed for a near miss. */
    return t0 <= t1 || t0 <= t1 + RAYBOX_SLACK * (fabs(t0) + fabs(t1));
}

/* Contract: does the segment (t0, t1) of the ray meet the box whose near
 * planes are n0 n1 n2 and far planes f0 f1 f2 (as near/far chose them)?
 * A product 0 * inf (origin on a slab plane of a ray parallel to it) is
 * NaN; the comparisons are false for NaN, so such a slab does not narrow
 * the interval: the test errs on the side of a hit.  The infinite box of
 * unbounded objects (+-DBL_MAX or +-inf) never narrows a finite interval.
 * Written out per axis: it is the innermost operation of every traversal. */
static inline bool raybox_span(const RayBox *p, double n0, double n1, double n2, double f0,
                               double f1, double f2, double t0, double t1)
{
    double a = (n0 - p->o[0]) * p->inv[0];
    double b = (f0 - p->o[0]) * p->inv[0];
    t0 = a > t0 ? a : t0;
    t1 = b < t1 ? b : t1;
    a = (n1 - p->o[1]) * p->inv[1];
    b = (f1 - p->o[1]) * p->inv[1];
    t0 = a > t0 ? a : t0;
    t1 = b < t1 ? b : t1;
    a = (n2 - p->o[2]) * p->inv[2];
    b = (f2 - p->o[2]) * p->inv[2];
    t0 = a > t0 ? a : t0;
    t1 = b < t1 ? b : t1;
    return raybox_meet(t0, t1);
}

/* The test on a float box b = {lo x, y, z, hi x, y, z} (BVH nodes). */
static inline bool raybox_hit_f(const RayBox *p, const float b[6], double t0, double t1)
{
    return raybox_span(p, b[p->near[0]], b[p->near[1]], b[p->near[2]], b[p->far[0]],
                       b[p->far[1]], b[p->far[2]], t0, t1);
}

/* The test on a double box b = {lo x, y, z, hi x, y, z}, read in place
 * (a BBox's six numbers, as the flat list and CSG store them): no copy of
 * the box to the stack first, which raybox_hit_d's by-value corners cost
 * (about 9 instructions a test, and the registers the indices then need). */
static inline bool raybox_hit_6(const RayBox *p, const double b[6], double t0, double t1)
{
    return raybox_span(p, b[p->near[0]], b[p->near[1]], b[p->near[2]], b[p->far[0]],
                       b[p->far[1]], b[p->far[2]], t0, t1);
}

/* The test on a double box from lo to hi (object world boxes). */
static inline bool raybox_hit_d(const RayBox *p, Vec3 lo, Vec3 hi, double t0, double t1)
{
    const double b[6] = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
    return raybox_span(p, b[p->near[0]], b[p->near[1]], b[p->near[2]], b[p->far[0]],
                       b[p->far[1]], b[p->far[2]], t0, t1);
}

#endif /* PT_RAYBOX_H */
