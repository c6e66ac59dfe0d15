/* test_raybox.c — unit tests of the math stage's ray-box slab test
 * (src/math/raybox.h), float and double boxes.  Each expected answer is
 * worked out by hand in the comment beside it. */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "math/raybox.h"

#include "check.h"

/* The three variants on the box lo..hi; they must agree, and give `want`. */
static void both(Vec3 o, Vec3 d, Vec3 lo, Vec3 hi, double t0, double t1, int want,
                 const char *what)
{
    RayBox p = raybox_pre(o, d);
    float b[6] = {(float)lo.x, (float)lo.y, (float)lo.z, (float)hi.x, (float)hi.y, (float)hi.z};
    char msg[160];
    snprintf(msg, sizeof msg, "%s (double box)", what);
    check(raybox_hit_d(&p, lo, hi, t0, t1) == want, msg);
    snprintf(msg, sizeof msg, "%s (float box)", what);
    check(raybox_hit_f(&p, b, t0, t1) == want, msg);
    const double b6[6] = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
    snprintf(msg, sizeof msg, "%s (double box in place)", what);
    check(raybox_hit_6(&p, b6, t0, t1) == want, msg);
}

int main(void)
{
    Vec3 lo = v3(-1, -1, -1), hi = v3(1, 1, 1);
    /* From z = -5 along +z: enters at t = 4, leaves at t = 6. */
    both(v3(0, 0, -5), v3(0, 0, 1), lo, hi, 0, INFINITY, 1, "straight through the unit box");
    both(v3(0, 0, -5), v3(0, 0, 1), lo, hi, 0, 3.9, 0, "segment ends at 3.9, before t = 4");
    both(v3(0, 0, -5), v3(0, 0, 1), lo, hi, 6.1, INFINITY, 0, "segment starts at 6.1, after t = 6");
    both(v3(0, 0, -5), v3(0, 0, 1), lo, hi, 4.5, 5.5, 1, "segment wholly inside the box");
    /* Same ray reversed: the box is behind it (t = -6 .. -4). */
    both(v3(0, 0, -5), v3(0, 0, -1), lo, hi, 0, INFINITY, 0, "box behind the ray");
    /* Negative direction from z = +5: enters at 4 (the hi plane is near). */
    both(v3(0, 0, 5), v3(0, 0, -1), lo, hi, 0, 3.9, 0, "negative direction, ends before the box");
    both(v3(0, 0, 5), v3(0, 0, -1), lo, hi, 0, 4.1, 1, "negative direction, reaches the box");
    /* Parallel to z at x = 2: outside the x slab for every t. */
    both(v3(2, 0, -5), v3(0, 0, 1), lo, hi, 0, INFINITY, 0, "parallel, beside the box");
    /* Parallel to z at x = 0.5 (inside the x and y slabs). */
    both(v3(0.5, 0.5, -5), v3(0, 0, 1), lo, hi, 0, INFINITY, 1, "parallel, inside the side slabs");
    /* Origin exactly on the x = 1 face, direction 0 along x: 0 * inf = NaN,
     * which must not narrow (the face is inside). */
    both(v3(1, 0, -5), v3(0, 0, 1), lo, hi, 0, INFINITY, 1, "origin on a face, parallel to it");
    both(v3(1, 0, -5), v3(0, 0, -1), lo, hi, 0, INFINITY, 0, "on a face, parallel, moving away");
    /* -0 direction component: 1/-0 = -inf, the same answers as +0. */
    both(v3(0.5, 0.5, -5), v3(-0.0, 0, 1), lo, hi, 0, INFINITY, 1, "-0 component inside slabs");
    both(v3(2, 0.5, -5), v3(-0.0, 0, 1), lo, hi, 0, INFINITY, 0, "-0 component beside the box");
    /* Diagonal (1,1,0) from (-3,-2.5,0): x slab t in [2,4], y slab t in
     * [1.5,3.5]: they overlap on [2,3.5]. */
    both(v3(-3, -2.5, 0), v3(1, 1, 0), lo, hi, 0, INFINITY, 1, "diagonal, slabs overlap");
    /* From (-3,-0.5,0): x [2,4], y [-0.5,1.5]: no overlap (1.5 < 2). */
    both(v3(-3, -0.5, 0), v3(1, 1, 0), lo, hi, 0, INFINITY, 0, "diagonal, slabs disjoint");
    /* Grazing: the segment ends 1e-12 before the box at t = 4, well within
     * the slack 1e-9 * (4 + 4); 1e-6 before it is a miss. */
    both(v3(0, 0, -5), v3(0, 0, 1), lo, hi, 0, 4.0 - 1e-12, 1, "within the slack counts as met");
    both(v3(0, 0, -5), v3(0, 0, 1), lo, hi, 0, 4.0 - 1e-6, 0, "beyond the slack is a miss");
    /* The infinite box of unbounded objects meets every ray. */
    RayBox p = raybox_pre(v3(3, -7, 1), v3(0.2, -0.3, 0.9));
    check(raybox_hit_d(&p, v3(-DBL_MAX, -DBL_MAX, -DBL_MAX), v3(DBL_MAX, DBL_MAX, DBL_MAX), 0,
                       INFINITY),
          "DBL_MAX box meets every ray");
    check(raybox_hit_d(&p, v3(-INFINITY, -INFINITY, -INFINITY), v3(INFINITY, INFINITY, INFINITY),
                       0, INFINITY),
          "infinite box meets every ray");
    /* Near/far selection: a negative component puts the hi plane first. */
    check(p.near[0] == 0 && p.far[0] == 3 && p.near[1] == 4 && p.far[1] == 1, "near/far planes");
    /* raybox_meet: an infinite t0 (box beside a parallel ray) is a miss
     * even with t1 infinite too. */
    check(!raybox_meet(INFINITY, INFINITY), "t0 = inf is a miss");
    check(!raybox_meet(-INFINITY, -INFINITY), "t1 = -inf is a miss");
    check(raybox_meet(2.0, 2.0), "a single point is met");
    printf("test_raybox: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
