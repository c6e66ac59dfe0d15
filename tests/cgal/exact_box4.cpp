// exact_box4.cpp — tests stage (CGAL exact check): the scene BVH's 4-wide
// float slab test (src/accel/box4.h) against the exact answer.  For a node
// of four float boxes and a ray (double origin and direction) with the
// segment [tmin, tmax], the exact test decides with GMP rationals whether
// the segment meets each box: per axis, a zero direction component keeps
// the segment iff lo <= o <= hi, any other gives the slab parameters
// (lo - o)/d and (hi - o)/d; the box is met iff the largest entry is at
// most the smallest exit.  box4_hit must report every box met (missed = 0)
// and never an unused slot (empty = 0); reporting a box the segment only
// passes near is allowed (false, reported with the share of rays).  The
// traversal's second filter, box4_beyond (a stacked box is dropped when
// its entry lies beyond the shortened segment's end), must never drop a
// box that meets the shorter segment (dropped = 0).  The double-precision
// variant used for small trees (box4d_hit, box4d_beyond) is checked on the
// same nodes, rays and segments, with the same conditions.
//
// Families: random boxes and rays; axis-parallel rays (signed zeros);
// rays lying in a face plane and along an edge of a box; rays aimed at a
// corner or an edge point (grazing); boxes of zero thickness (in one, two
// and three axes); origins 1e6 to 1e12 away; tiny (1e-20) and huge (1e20)
// scales; direction components of 1e-17 (a rotated camera), 1e-30 and
// 1e-40 (1/d overflows float); origins that are not floats, just off a face
// plane; segments that end at the exact entry or start at the exact exit.
#include <CGAL/Gmpq.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <random>

#include "accel/box4.h"

typedef CGAL::Gmpq Q;

static std::mt19937_64 rng(20261219); // fixed seed
static double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
static int I(int n) { return (int)(rng() % (unsigned long long)n); }

struct FBox {
    float lo[3], hi[3];
};

// Exact: does the segment [tmin, tmax] (tmax may be +inf) of o + t d meet
// box b?  Also gives the exact entry (largest of tmin and the entries).
static bool exact_meets(const FBox &b, const double o[3], const double d[3], double tmin,
                        double tmax, Q *entry)
{
    Q t0(tmin), t1(0);
    bool t1_inf = !(tmax < INFINITY);
    if (!t1_inf)
        t1 = Q(tmax);
    for (int a = 0; a < 3; a++) {
        Q lo(b.lo[a]), hi(b.hi[a]), oa(o[a]);
        if (d[a] == 0.0) {
            if (oa < lo || oa > hi)
                return false;
            continue;
        }
        Q da(d[a]);
        Q tn = (lo - oa) / da, tf = (hi - oa) / da;
        if (tn > tf)
            std::swap(tn, tf);
        if (tn > t0)
            t0 = tn;
        if (t1_inf || tf < t1) {
            t1 = tf;
            t1_inf = false;
        }
    }
    if (entry)
        *entry = t0;
    return t1_inf || t0 <= t1;
}

struct Stats {
    const char *name;
    long rays = 0, shifted = 0, met = 0, missed = 0, falsehit = 0, empty = 0, dropped = 0, beyond_checked = 0;
    // The double-precision test of small trees (box4d_hit, box4d_beyond).
    long d_missed = 0, d_falsehit = 0, d_empty = 0, d_dropped = 0;
};

static FBox rand_box(double c, double s)
{
    FBox b;
    for (int a = 0; a < 3; a++) {
        double m = U(-c, c), h = U(0, s);
        b.lo[a] = (float)(m - h);
        b.hi[a] = (float)(m + h);
        if (b.lo[a] > b.hi[a])
            std::swap(b.lo[a], b.hi[a]);
    }
    return b;
}

static void rand_dir(double d[3])
{
    for (;;) {
        double v[3] = {U(-1, 1), U(-1, 1), U(-1, 1)};
        double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (l > 0.1 && l <= 1) {
            for (int a = 0; a < 3; a++)
                d[a] = v[a] / l;
            return;
        }
    }
}

// Test one node (boxes bx[0..nb), nb <= 4) against one ray and segment.
static void check(Stats &st, const FBox *bx, int nb, const double o[3], const double d[3],
                  double tmin, double tmax, bool root = false)
{
    BvhNode n;
    std::memset(&n, 0, sizeof n);
    for (int k = 0; k < BVH_WIDTH; k++)
        for (int a = 0; a < 3; a++) {
            n.box[2 * a][k] = k < nb ? bx[k].lo[a] : INFINITY;
            n.box[2 * a + 1][k] = k < nb ? bx[k].hi[a] : -INFINITY;
        }
    n.n_child = (uint8_t)nb;
    Box4Ray r;
    // With `root`, the union of the boxes as the tree's root box, so a far
    // origin is moved near it (box4_ray); the exact answer is the same.
    double rlo[3] = {INFINITY, INFINITY, INFINITY}, rhi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < nb; k++)
        for (int a = 0; a < 3; a++) {
            rlo[a] = std::min(rlo[a], (double)bx[k].lo[a]);
            rhi[a] = std::max(rhi[a], (double)bx[k].hi[a]);
        }
    double flo[3], fhi[3]; // "far": beyond one root size (bvh.c uses more)
    for (int a = 0; a < 3; a++) {
        double ext = std::max({rhi[0] - rlo[0], rhi[1] - rlo[1], rhi[2] - rlo[2]});
        flo[a] = rlo[a] - ext;
        fhi[a] = rhi[a] + ext;
    }
    box4_ray(&r, v3(o[0], o[1], o[2]), v3(d[0], d[1], d[2]), rlo, rhi, root ? flo : nullptr,
             root ? fhi : nullptr);
    st.shifted += r.shift != 0.0;
    box4_segment(&r, tmin, tmax);
    alignas(16) float t0[BVH_WIDTH];
    unsigned mask = box4_hit(&n, &r, t0);
    Box4RayD rd;
    box4d_ray(&rd, v3(o[0], o[1], o[2]), v3(d[0], d[1], d[2]));
    double t0d[BVH_WIDTH];
    unsigned maskd = box4d_hit(&n, &rd, tmin, tmax, t0d);
    st.rays++;
    st.empty += (mask >> nb) != 0;
    st.d_empty += (maskd >> nb) != 0;
    for (int k = 0; k < nb; k++) {
        Q entry;
        bool ex = exact_meets(bx[k], o, d, tmin, tmax, &entry);
        bool got = (mask >> k) & 1;
        st.met += ex;
        st.missed += ex && !got;
        st.falsehit += got && !ex;
        bool gotd = (maskd >> k) & 1;
        st.d_missed += ex && !gotd;
        st.d_falsehit += gotd && !ex;
        if (ex && gotd) {
            // box4d_beyond must keep it for any shorter segment that meets it.
            double e = CGAL::to_double(entry);
            double cut = e + std::fabs(e) * U(0, 1e-9) * (I(2) ? 1 : 0);
            if (cut >= tmin && cut < tmax && exact_meets(bx[k], o, d, tmin, cut, nullptr))
                st.d_dropped += box4d_beyond(t0d[k], cut);
        }
        if (ex && got) {
            // A shorter segment that still meets the box: box4_beyond must
            // keep the entry computed for the longer one.
            double e = CGAL::to_double(entry);
            double cut = e + std::fabs(e) * U(0, 1e-6) * (I(2) ? 1 : 0);
            if (!(cut >= tmin) || !(cut < tmax))
                continue;
            if (!exact_meets(bx[k], o, d, tmin, cut, nullptr))
                continue;
            st.beyond_checked++;
            Box4Ray rc = r;
            box4_segment(&rc, tmin, cut);
            st.dropped += t0[k] > box4_beyond(rc.tmax);
        }
    }
}

static void report(const Stats &st, bool &ok)
{
    bool pass = st.missed == 0 && st.empty == 0 && st.dropped == 0 && st.met > 0 &&
                st.d_missed == 0 && st.d_empty == 0 && st.d_dropped == 0;
    std::printf("exact_box4 %-17s rays %6ld moved %6ld met %7ld missed %ld false %6ld (%.3f%%) empty %ld "
                "beyond %6ld dropped %ld %s\n",
                st.name, st.rays, st.shifted, st.met, st.missed, st.falsehit,
                st.rays ? 100.0 * st.falsehit / (4.0 * st.rays) : 0.0, st.empty,
                st.beyond_checked, st.dropped, pass ? "ok" : "FAIL");
    std::printf("exact_box4 %-17s double: missed %ld false %ld empty %ld dropped %ld\n", st.name,
                st.d_missed, st.d_falsehit, st.d_empty, st.d_dropped);
    ok &= pass;
}

// A segment for a ray meeting box b, ending at or starting from the exact
// entry/exit (rounded to double either way), or the whole ray.
static void pick_segment(const FBox &b, const double o[3], const double d[3], double *tmin,
                         double *tmax)
{
    *tmin = 0.0;
    *tmax = INFINITY;
    int m = I(4);
    if (m == 0)
        return;
    double te = -INFINITY, tx = INFINITY;
    for (int a = 0; a < 3; a++) {
        if (d[a] == 0.0)
            continue;
        double tn = (b.lo[a] - o[a]) / d[a], tf = (b.hi[a] - o[a]) / d[a];
        if (tn > tf)
            std::swap(tn, tf);
        te = std::max(te, tn);
        tx = std::min(tx, tf);
    }
    if (m == 1 && te > 0 && te < INFINITY)
        *tmax = I(2) ? te : std::nextafter(te, -INFINITY);
    else if (m == 2 && tx > 0 && tx < INFINITY)
        *tmin = I(2) ? tx : std::nextafter(tx, INFINITY);
    else if (m == 3)
        *tmin = 1e-9 * U(0, 1);
}

int main()
{
    bool ok = true;
    const int N = 20000;
    { // random boxes and rays
        Stats st{"random"};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            int nb = 1 + I(4);
            for (int k = 0; k < nb; k++)
                bx[k] = rand_box(10, 3);
            double o[3] = {U(-20, 20), U(-20, 20), U(-20, 20)}, d[3], t0, t1;
            rand_dir(d);
            if (I(2)) { // aim at a box
                const FBox &b = bx[I(nb)];
                double l = 0;
                for (int a = 0; a < 3; a++) {
                    d[a] = U(b.lo[a], b.hi[a]) - o[a];
                    l += d[a] * d[a];
                }
                for (int a = 0; a < 3; a++)
                    d[a] /= std::sqrt(l);
            }
            pick_segment(bx[0], o, d, &t0, &t1);
            check(st, bx, nb, o, d, t0, t1);
        }
        report(st, ok);
    }
    { // axis-parallel, signed zeros
        Stats st{"axis"};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++)
                bx[k] = rand_box(5, 3);
            double o[3] = {U(-10, 10), U(-10, 10), U(-10, 10)};
            double d[3] = {I(2) ? 0.0 : -0.0, I(2) ? 0.0 : -0.0, I(2) ? 0.0 : -0.0};
            int a = I(3);
            d[a] = I(2) ? 1.0 : -1.0;
            if (I(3) == 0) { // two components nonzero
                int c = (a + 1 + I(2)) % 3;
                d[c] = U(-1, 1);
            }
            double t0, t1;
            pick_segment(bx[I(4)], o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, I(2));
        }
        report(st, ok);
    }
    { // in a face plane, along an edge
        Stats st{"face+edge"};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++)
                bx[k] = rand_box(5, 3);
            const FBox &b = bx[I(4)];
            double o[3] = {U(-10, 10), U(-10, 10), U(-10, 10)}, d[3];
            rand_dir(d);
            int a = I(3);
            o[a] = I(2) ? b.lo[a] : b.hi[a];
            d[a] = I(2) ? 0.0 : -0.0;
            if (I(2)) { // along an edge: a second plane
                int c = (a + 1 + I(2)) % 3;
                o[c] = I(2) ? b.lo[c] : b.hi[c];
                d[c] = I(2) ? 0.0 : -0.0;
                int e = 3 - a - c;
                d[e] = I(2) ? 1.0 : -1.0;
            }
            double t0, t1;
            pick_segment(b, o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, I(2));
        }
        report(st, ok);
    }
    { // aimed at corners and edge points
        Stats st{"grazing"};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++)
                bx[k] = rand_box(5, 3);
            const FBox &b = bx[I(4)];
            double p[3];
            int free_axis = I(4); // 3: a corner
            for (int a = 0; a < 3; a++)
                p[a] = a == free_axis ? U(b.lo[a], b.hi[a]) : (I(2) ? b.lo[a] : b.hi[a]);
            double o[3] = {U(-20, 20), U(-20, 20), U(-20, 20)}, d[3];
            for (int a = 0; a < 3; a++)
                d[a] = p[a] - o[a];
            if (I(2)) {
                double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                for (int a = 0; a < 3; a++)
                    d[a] /= l;
            }
            double t0, t1;
            pick_segment(b, o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, I(2));
        }
        report(st, ok);
    }
    { // zero-thickness boxes
        Stats st{"flat boxes"};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++) {
                bx[k] = rand_box(5, 3);
                int flat = 1 + I(3);
                for (int a = 0; a < flat; a++) {
                    int ax = (k + a) % 3;
                    bx[k].hi[ax] = bx[k].lo[ax];
                }
            }
            const FBox &b = bx[I(4)];
            double o[3] = {U(-10, 10), U(-10, 10), U(-10, 10)}, d[3];
            for (int a = 0; a < 3; a++)
                d[a] = U(b.lo[a], b.hi[a]) - o[a];
            if (I(4) == 0)
                d[I(3)] = 0.0;
            double t0, t1;
            pick_segment(b, o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, I(2));
        }
        report(st, ok);
    }
    for (int moved = 0; moved < 2; moved++) { // far origins
        Stats st{moved ? "far, moved" : "far"};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++)
                bx[k] = rand_box(5, 2);
            const FBox &b = bx[I(4)];
            double far = std::pow(10.0, U(6, 12)), dd[3];
            rand_dir(dd);
            double o[3], d[3];
            for (int a = 0; a < 3; a++) {
                o[a] = dd[a] * far + U(-1, 1);
                d[a] = U(b.lo[a], b.hi[a]) - o[a];
            }
            double t0, t1;
            pick_segment(b, o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, moved);
        }
        report(st, ok);
    }
    for (int sc = 0; sc < 2; sc++) { // tiny and huge scales
        Stats st{sc ? "huge (1e20)" : "tiny (1e-20)"};
        double s = sc ? 1e20 : 1e-20;
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++)
                bx[k] = rand_box(5 * s, 2 * s);
            const FBox &b = bx[I(4)];
            double o[3] = {U(-10, 10) * s, U(-10, 10) * s, U(-10, 10) * s}, d[3];
            for (int a = 0; a < 3; a++)
                d[a] = (U(b.lo[a], b.hi[a]) - o[a]) / s;
            if (I(4) == 0)
                d[I(3)] = 0.0;
            double t0, t1;
            pick_segment(b, o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, I(2));
        }
        report(st, ok);
    }
    { // nearly parallel: tiny direction components, float overflow of 1/d
        Stats st{"tiny components"};
        const double tiny[4] = {6.123e-17, 1e-30, 1e-40, 3e-39};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++)
                bx[k] = rand_box(5, 3);
            const FBox &b = bx[I(4)];
            double o[3] = {U(-10, 10), U(-10, 10), U(-10, 10)}, d[3];
            rand_dir(d);
            int a = I(3);
            d[a] = tiny[I(4)] * (I(2) ? 1 : -1);
            if (I(2))
                o[a] = U(b.lo[a], b.hi[a]);
            else if (I(2))
                o[a] = I(2) ? b.lo[a] : b.hi[a];
            double t0, t1;
            pick_segment(b, o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, I(2));
        }
        report(st, ok);
    }
    { // origins that are not floats, just beside a face plane
        Stats st{"off-float origins"};
        for (int i = 0; i < N; i++) {
            FBox bx[4];
            for (int k = 0; k < 4; k++)
                bx[k] = rand_box(5, 3);
            const FBox &b = bx[I(4)];
            double o[3] = {U(-10, 10), U(-10, 10), U(-10, 10)}, d[3];
            rand_dir(d);
            int a = I(3);
            double face = I(2) ? b.lo[a] : b.hi[a];
            o[a] = face + face * U(-1e-7, 1e-7) + U(-1e-12, 1e-12);
            if (I(2))
                d[a] = I(2) ? 0.0 : U(-1e-9, 1e-9);
            else
                for (int c = 0; c < 3; c++)
                    if (c != a)
                        o[c] = U(b.lo[c], b.hi[c]) - 5 * d[c];
            double t0, t1;
            pick_segment(b, o, d, &t0, &t1);
            check(st, bx, 4, o, d, t0, t1, I(2));
        }
        report(st, ok);
    }
    return ok ? 0 : 1;
}
