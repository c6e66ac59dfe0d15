// exact_prims.cpp — tests stage (CGAL exact check): the cylinder, cone, disc,
// torus and quadric intersections of libpovtrace (object_intersect, object_normal)
// against the exact answer computed from the same double inputs.
//
// Exactness.  Every input (ray origin and direction, the primitive's stored
// fields) is a double, hence a rational.  The reference is computed from the
// primitive's definition, not from povtrace's internal frame:
//  - cylinder / cone: with a = cap - base and w = o + t d - base, the wall is
//    (a.a)[(a.a)|w|^2 - (w.a)^2] = ((a.a) r_base + (r_cap - r_base)(w.a))^2
//    (the cylinder is r_base = r_cap), a quadratic in t with exact rational
//    coefficients; its discriminant's sign is exact, its roots are
//    evaluated in MPFR (256 bits); a wall root counts if 0 <= w.a <= a.a.
//    The caps are the planes w.a = 0 and w.a = a.a: t is rational and the
//    radius test is an exact comparison;
//  - disc: t rational, the annulus test exact;
//  - quadric: Q(o + t d) = A t^2 + 2 B t + C exactly; roots in MPFR;
//  - torus: the quartic (|p|^2 + R^2 - r^2)^2 - 4 R^2 (px^2 + pz^2), p = o + t d,
//    has exact rational coefficients; its real roots are counted exactly by a
//    Sturm sequence over the rationals and located in MPFR (exact_roots.h),
//    so a root povtrace misses is caught.
//
// The epsilon band (no criterion applies inside it; counted in "band"):
//  - BAND_D: a quadric whose exact |D| <= BAND_D (B^2 + |A C|): hit or miss
//    within the rounding of the discriminant's terms (grazing a wall);
//  - rims: a wall root with w.a within BAND_S * Lc |a| of 0 or |a|^2, or a
//    cap/disc point whose squared distance to the axis is within
//    BAND_S * Lc * r of r^2 (Lc = the size of the coordinates involved): the
//    hit is on an edge, within the rounding of the hit point's coordinates
//    (~eps Lc), so which side of it counts is undecidable;
//  - torus pairs: two real roots closer than SEP = 2 sqrt(2 BAND_K eps Lc
//    (R + r)) / |d| (exact ones, or povtrace's where none are exact):
//    near a tangency a perpendicular shift delta of the ray separates the
//    pair by 2 sqrt(2 delta rho) (rho <= R + r the surface's radius of
//    curvature), and rounding the data shifts it by ~BAND_K eps Lc;
//  - parallel: a disc or cap plane with |n.d| <= BAND_D |n||d|;
//  - t near 0: roots with |t| <= BAND_T Lc / |d| (the ray starts on the
//    surface within rounding) are left out on both sides.
// The 1e-9 bound on |dt|/t and 1e-7 rad on normals apply to the ordinary
// families; grazing/tangent errors are reported only (a double root moves
// by O(sqrt(e)) under a perturbation e of the data).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "exact_roots.h"

extern "C" {
#include "scene/arena.h"
}
#include "scene/scene.h"
#include "shapes/shapes.h"

static const double EPS = 2.220446049250313e-16;
static const double BAND_D = 64 * EPS;
static const double BAND_S = 64 * EPS;
static const double BAND_T = 1024 * 16 * EPS;
static const double BAND_K = 1024;
static const double T_BOUND = 1e-9;
static const double NORMAL_BOUND = 1e-7;

struct Root {
    double hi, lo;
    Vec3 n;
    double t() const { return hi + lo; }
};
struct Ref {
    std::vector<Root> roots;
    bool band = false;
    double tband = 0;
    double sep = 0; // torus: pair separation band
};
struct Stats {
    std::string prim, fam;
    bool ordinary, needs_hits;
    long rays = 0, compared = 0, missed = 0, falsehits = 0, band = 0;
    double max_dt = 0, max_ang = 0;
};

static Q qv(double x) { return Q(x); }
static Q qdot(Vec3 a, Vec3 b) { return qv(a.x) * qv(b.x) + qv(a.y) * qv(b.y) + qv(a.z) * qv(b.z); }
static Vec3 vsub_exact_d(Vec3 a, Vec3 b) { return v3_sub(a, b); }
static double maxabs3(Vec3 a) { return std::max(std::fabs(a.x), std::max(std::fabs(a.y), std::fabs(a.z))); }
static double angle_between(Vec3 a, Vec3 b)
{
    a = v3_norm(a);
    b = v3_norm(b);
    return std::atan2(v3_len(v3_cross(a, b)), v3_dot(a, b));
}

// MPFR point o + t d (t as the mpfr value) rounded, minus c (in MPFR).
static Vec3 mpfr_point_minus(mpfr_t t, Vec3 o, Vec3 d, Vec3 c)
{
    mpfr_t x;
    mpfr_init2(x, EXACT_PREC);
    double r[3];
    const double oc[3] = {o.x, o.y, o.z}, dc[3] = {d.x, d.y, d.z}, cc[3] = {c.x, c.y, c.z};
    for (int i = 0; i < 3; i++) {
        mpfr_mul_d(x, t, dc[i], MPFR_RNDN);
        mpfr_add_d(x, x, oc[i], MPFR_RNDN);
        mpfr_sub_d(x, x, cc[i], MPFR_RNDN);
        r[i] = mpfr_get_d(x, MPFR_RNDN);
    }
    mpfr_clear(x);
    return v3(r[0], r[1], r[2]);
}

// ---- cylinder and cone (cylinder: rb == rc) ---------------------------------

static Ref conic_ref(Vec3 o, Vec3 d, Vec3 base, Vec3 cap, double rb, double rc, bool open)
{
    Ref R;
    double Lc = maxabs3(o) + maxabs3(base) + maxabs3(cap) + std::fabs(rb) + std::fabs(rc);
    R.tband = BAND_T * Lc / v3_len(d);
    Q ax = qv(cap.x) - qv(base.x), ay = qv(cap.y) - qv(base.y), az = qv(cap.z) - qv(base.z);
    Q aa = ax * ax + ay * ay + az * az;
    if (CGAL::sign(aa) == 0)
        return R;
    Q wx = qv(o.x) - qv(base.x), wy = qv(o.y) - qv(base.y), wz = qv(o.z) - qv(base.z);
    Q dx = qv(d.x), dy = qv(d.y), dz = qv(d.z);
    // w(t) = w0 + t d;  w.a = wa0 + t da;  |w|^2 = ww0 + 2 t wd + t^2 dd
    Q wa0 = wx * ax + wy * ay + wz * az, da = dx * ax + dy * ay + dz * az;
    Q ww0 = wx * wx + wy * wy + wz * wz, wd = wx * dx + wy * dy + wz * dz, dd = dx * dx + dy * dy + dz * dz;
    Q k = qv(rc) - qv(rb), rbq = qv(rb);
    // aa (aa |w|^2 - (w.a)^2) - (aa rb + k (w.a))^2 = A t^2 + 2B t + C
    Q A = aa * (aa * dd - da * da) - k * k * da * da;
    Q B = aa * (aa * wd - wa0 * da) - (aa * rbq + k * wa0) * k * da;
    Q C = aa * (aa * ww0 - wa0 * wa0) - (aa * rbq + k * wa0) * (aa * rbq + k * wa0);
    double la = std::sqrt(CGAL::to_double(aa));
    auto wall_normal = [&](Vec3 w) {
        // gradient/2 of the wall function at w (a as doubles)
        Vec3 a = v3_sub(cap, base);
        double s = v3_dot(w, a), AA = v3_dot(a, a);
        double rho = AA * rb + (rc - rb) * s;
        Vec3 g = v3_sub(v3_scale(w, AA * AA), v3_scale(a, AA * s));
        return v3_sub(g, v3_scale(a, rho * (rc - rb)));
    };
    // wall roots
    mpfr_t mA, mB, mC, D, sq, q, t, tmp;
    mpfr_inits2(EXACT_PREC, mA, mB, mC, D, sq, q, t, tmp, (mpfr_ptr)0);
    Q Dq = B * B - A * C;
    if (CGAL::abs(Dq) <= Q(BAND_D) * (B * B + CGAL::abs(A * C)))
        R.band = true;
    std::vector<mpfr_ptr> ts;
    mpfr_t t0, t1;
    mpfr_inits2(EXACT_PREC, t0, t1, (mpfr_ptr)0);
    if (CGAL::sign(A) == 0) {
        if (CGAL::sign(B) != 0) {
            mpfr_set_q(t0, (-C / (Q(2) * B)).mpq(), MPFR_RNDN);
            ts.push_back(t0);
        }
    } else if (CGAL::sign(Dq) >= 0) {
        mpfr_set_q(D, Dq.mpq(), MPFR_RNDN);
        mpfr_set_q(mA, A.mpq(), MPFR_RNDN);
        mpfr_set_q(mB, B.mpq(), MPFR_RNDN);
        mpfr_set_q(mC, C.mpq(), MPFR_RNDN);
        mpfr_sqrt(sq, D, MPFR_RNDN);
        if (mpfr_sgn(mB) >= 0)
            mpfr_add(q, mB, sq, MPFR_RNDN);
        else
            mpfr_sub(q, mB, sq, MPFR_RNDN);
        mpfr_neg(q, q, MPFR_RNDN);
        if (mpfr_zero_p(q)) {
            mpfr_set_zero(t0, 1);
            mpfr_set_zero(t1, 1);
        } else {
            mpfr_div(t0, q, mA, MPFR_RNDN);
            mpfr_div(t1, mC, q, MPFR_RNDN);
        }
        ts.push_back(t0);
        ts.push_back(t1);
    }
    for (mpfr_ptr tr : ts) {
        // s = w.a / a.a at the root
        mpfr_set_q(tmp, da.mpq(), MPFR_RNDN);
        mpfr_mul(tmp, tmp, tr, MPFR_RNDN);
        mpfr_set_q(q, wa0.mpq(), MPFR_RNDN);
        mpfr_add(tmp, tmp, q, MPFR_RNDN);
        mpfr_set_q(q, aa.mpq(), MPFR_RNDN);
        mpfr_div(tmp, tmp, q, MPFR_RNDN);
        double s = mpfr_get_d(tmp, MPFR_RNDN);
        double sb = BAND_S * Lc / la;
        if (std::fabs(s) <= sb || std::fabs(s - 1) <= sb)
            R.band = true;
        if (s < 0 || s > 1)
            continue;
        Root rt;
        rt.hi = mpfr_get_d(tr, MPFR_RNDN);
        mpfr_sub_d(tmp, tr, rt.hi, MPFR_RNDN);
        rt.lo = mpfr_get_d(tmp, MPFR_RNDN);
        rt.n = wall_normal(mpfr_point_minus(tr, o, d, base));
        R.roots.push_back(rt);
    }
    mpfr_clears(mA, mB, mC, D, sq, q, t, tmp, t0, t1, (mpfr_ptr)0);
    // caps
    if (!open && CGAL::sign(da) != 0) {
        Q dd2 = da * da;
        if (dd2 <= Q(BAND_D) * Q(BAND_D) * aa * dd)
            R.band = true;
        for (int e = 0; e < 2; e++) {
            double rad = e ? rc : rb;
            if (rad == 0)
                continue;
            Q tq = ((e ? aa : Q(0)) - wa0) / da;
            // squared distance from the axis at the cap point, exact
            Q px = wx + tq * dx, py = wy + tq * dy, pz = wz + tq * dz;
            Q pa = px * ax + py * ay + pz * az; // = e ? aa : 0
            Q dist2 = (px * px + py * py + pz * pz) - pa * pa / aa;
            Q r2 = qv(rad) * qv(rad);
            if (CGAL::abs(dist2 - r2) <= Q(2 * BAND_S * Lc * std::fabs(rad)))
                R.band = true;
            if (dist2 > r2)
                continue;
            Root rt;
            rt.hi = CGAL::to_double(tq);
            rt.lo = CGAL::to_double(tq - Q(rt.hi));
            Vec3 a = v3_sub(cap, base);
            rt.n = e ? a : v3_neg(a);
            R.roots.push_back(rt);
        }
    }
    std::sort(R.roots.begin(), R.roots.end(), [](const Root &x, const Root &y) { return x.t() < y.t(); });
    return R;
}

// ---- disc -------------------------------------------------------------------

static Ref disc_ref(Vec3 o, Vec3 d, Vec3 c, Vec3 n, double rad, double hole)
{
    Ref R;
    double Lc = maxabs3(o) + maxabs3(c) + rad;
    R.tband = BAND_T * Lc / v3_len(d);
    Q dn = qdot(n, d);
    if (CGAL::sign(dn) == 0 || dn * dn <= Q(BAND_D) * Q(BAND_D) * qdot(n, n) * qdot(d, d)) {
        R.band = CGAL::sign(dn) != 0;
        return R;
    }
    Vec3 l = vsub_exact_d(c, o); // only for the rounded normal; exact below
    (void)l;
    Q lx = qv(c.x) - qv(o.x), ly = qv(c.y) - qv(o.y), lz = qv(c.z) - qv(o.z);
    Q tq = (qv(n.x) * lx + qv(n.y) * ly + qv(n.z) * lz) / dn;
    Q px = qv(o.x) + tq * qv(d.x) - qv(c.x), py = qv(o.y) + tq * qv(d.y) - qv(c.y),
      pz = qv(o.z) + tq * qv(d.z) - qv(c.z);
    Q nn = qdot(n, n), pn = px * qv(n.x) + py * qv(n.y) + pz * qv(n.z); // pn = 0
    Q dist2 = px * px + py * py + pz * pz - pn * pn / nn;
    Q r2 = qv(rad) * qv(rad), h2 = qv(hole) * qv(hole);
    if (CGAL::abs(dist2 - r2) <= Q(2 * BAND_S * Lc * rad) ||
        (hole > 0 && CGAL::abs(dist2 - h2) <= Q(2 * BAND_S * Lc * hole)))
        R.band = true;
    if (dist2 > r2 || dist2 < h2)
        return R;
    Root rt;
    rt.hi = CGAL::to_double(tq);
    rt.lo = CGAL::to_double(tq - Q(rt.hi));
    rt.n = n;
    R.roots.push_back(rt);
    return R;
}

// ---- quadric ----------------------------------------------------------------
// Q(o + t d) = A t^2 + 2 B t + C with exact rational A, B, C from the stored
// coefficients; roots in MPFR as for the conic wall.  Band: the
// discriminant (BAND_D, as for the conics) and |A| <= BAND_D * (the sum of
// |A|'s terms): a ray within rounding of an asymptotic direction, whose
// far root is undecidable.

static Ref quadric_ref(Vec3 o, Vec3 d, const Quadric *y)
{
    Ref R;
    double Lc = maxabs3(o);
    R.tband = BAND_T * (Lc + 1) / v3_len(d);
    Q a = qv(y->a), b = qv(y->b), c = qv(y->c), e = qv(y->e), f = qv(y->f), dd = qv(y->d);
    Q dx = qv(d.x), dy = qv(d.y), dz = qv(d.z), ox = qv(o.x), oy = qv(o.y), oz = qv(o.z);
    Q A = a * dx * dx + b * dy * dy + c * dz * dz + dd * dx * dy + e * dx * dz + f * dy * dz;
    Q B = a * ox * dx + b * oy * dy + c * oz * dz +
          (dd * (ox * dy + oy * dx) + e * (ox * dz + oz * dx) + f * (oy * dz + oz * dy)) / Q(2) +
          (qv(y->g) * dx + qv(y->h) * dy + qv(y->i) * dz) / Q(2);
    Q C = a * ox * ox + b * oy * oy + c * oz * oz + dd * ox * oy + e * ox * oz + f * oy * oz +
          qv(y->g) * ox + qv(y->h) * oy + qv(y->i) * oz + qv(y->j);
    double Aabs = std::fabs(y->a) * d.x * d.x + std::fabs(y->b) * d.y * d.y +
                  std::fabs(y->c) * d.z * d.z + std::fabs(y->d * d.x * d.y) +
                  std::fabs(y->e * d.x * d.z) + std::fabs(y->f * d.y * d.z);
    if (CGAL::sign(A) != 0 && CGAL::abs(A) <= Q(BAND_D * Aabs))
        R.band = true;
    Q Dq = B * B - A * C;
    if (CGAL::abs(Dq) <= Q(BAND_D) * (B * B + CGAL::abs(A * C)))
        R.band = true;
    mpfr_t mA, mC, D, sq, q, t0, t1, tmp;
    mpfr_inits2(EXACT_PREC, mA, mC, D, sq, q, t0, t1, tmp, (mpfr_ptr)0);
    std::vector<mpfr_ptr> ts;
    if (CGAL::sign(A) == 0) {
        if (CGAL::sign(B) != 0) {
            mpfr_set_q(t0, (-C / (Q(2) * B)).mpq(), MPFR_RNDN);
            ts.push_back(t0);
        }
    } else if (CGAL::sign(Dq) >= 0) {
        mpfr_set_q(D, Dq.mpq(), MPFR_RNDN);
        mpfr_set_q(mA, A.mpq(), MPFR_RNDN);
        mpfr_set_q(mC, C.mpq(), MPFR_RNDN);
        mpfr_set_q(q, B.mpq(), MPFR_RNDN);
        mpfr_sqrt(sq, D, MPFR_RNDN);
        if (mpfr_sgn(q) >= 0)
            mpfr_add(q, q, sq, MPFR_RNDN);
        else
            mpfr_sub(q, q, sq, MPFR_RNDN);
        mpfr_neg(q, q, MPFR_RNDN);
        if (mpfr_zero_p(q)) {
            mpfr_set_zero(t0, 1);
            mpfr_set_zero(t1, 1);
        } else {
            mpfr_div(t0, q, mA, MPFR_RNDN);
            mpfr_div(t1, mC, q, MPFR_RNDN);
        }
        ts.push_back(t0);
        ts.push_back(t1);
    }
    for (mpfr_ptr tr : ts) {
        Root rt;
        rt.hi = mpfr_get_d(tr, MPFR_RNDN);
        mpfr_sub_d(tmp, tr, rt.hi, MPFR_RNDN);
        rt.lo = mpfr_get_d(tmp, MPFR_RNDN);
        Vec3 p = mpfr_point_minus(tr, o, d, v3(0, 0, 0));
        rt.n = v3(2 * y->a * p.x + y->d * p.y + y->e * p.z + y->g,
                  2 * y->b * p.y + y->d * p.x + y->f * p.z + y->h,
                  2 * y->c * p.z + y->e * p.x + y->f * p.y + y->i);
        R.roots.push_back(rt);
    }
    mpfr_clears(mA, mC, D, sq, q, t0, t1, tmp, (mpfr_ptr)0);
    std::sort(R.roots.begin(), R.roots.end(), [](const Root &x, const Root &y) { return x.t() < y.t(); });
    return R;
}

// ---- torus ------------------------------------------------------------------

static Ref torus_ref(Vec3 o, Vec3 d, double Rm, double rm)
{
    Ref R;
    double Lc = maxabs3(o) + Rm + rm;
    double dl = v3_len(d);
    R.tband = BAND_T * Lc / dl;
    R.sep = 2 * std::sqrt(2 * BAND_K * EPS * Lc * (Rm + rm)) / dl;
    // exact quartic coefficients
    Q dd = qdot(d, d), od = qdot(o, d), oo = qdot(o, o);
    Q R2 = qv(Rm) * qv(Rm), r2 = qv(rm) * qv(rm);
    Q al = dd, be = Q(2) * od, ga = oo + R2 - r2;
    Q a2 = qv(d.x) * qv(d.x) + qv(d.z) * qv(d.z);
    Q b2 = Q(2) * (qv(o.x) * qv(d.x) + qv(o.z) * qv(d.z));
    Q c2 = qv(o.x) * qv(o.x) + qv(o.z) * qv(o.z);
    Q F = Q(4) * R2;
    QPoly p = {al * al, Q(2) * al * be, be * be + Q(2) * al * ga - F * a2, Q(2) * be * ga - F * b2,
               ga * ga - F * c2};
    // every root has |o + t d| <= R + r: t within h of the nearest point tc
    double tc = -v3_dot(o, d) / (dl * dl), h = (Rm + rm) / dl;
    double lo = tc - h * 1.01 - 1e-6 * std::fabs(tc), hi = tc + h * 1.01 + 1e-6 * std::fabs(tc);
    std::vector<ExactRoot> ex;
    exact_real_roots(p, lo, hi, ex);
    mpfr_t t;
    mpfr_init2(t, EXACT_PREC);
    for (const ExactRoot &e : ex) {
        mpfr_set_d(t, e.hi, MPFR_RNDN);
        mpfr_add_d(t, t, e.lo, MPFR_RNDN);
        Vec3 pnt = mpfr_point_minus(t, o, d, v3(0, 0, 0));
        double s = std::hypot(pnt.x, pnt.z), kk = s > 0 ? (s - Rm) / s : 0;
        for (int m = 0; m < e.mult; m++) {
            Root rt;
            rt.hi = e.hi;
            rt.lo = e.lo;
            rt.n = v3(pnt.x * kk, pnt.y, pnt.z * kk);
            R.roots.push_back(rt);
        }
    }
    mpfr_clear(t);
    return R;
}

// ---- comparison -----------------------------------------------------------------

template <class T, class F> static bool drop_close_pairs(std::vector<T> &v, F tv, double sep)
{
    if (sep <= 0)
        return false;
    std::vector<bool> del(v.size(), false);
    bool any = false;
    for (size_t i = 0; i + 1 < v.size(); i++)
        if (tv(v[i + 1]) - tv(v[i]) <= sep) {
            del[i] = del[i + 1] = true;
            any = true;
        }
    std::vector<T> w;
    for (size_t i = 0; i < v.size(); i++)
        if (!del[i])
            w.push_back(v[i]);
    v.swap(w);
    return any;
}

// The one-hit queries (a torus lists only its nearest hit for
// HitList.nearest_only, and for stop_opaque when it is OBJ_OPAQUE; the
// other shapes list all): for each exact root k, the ray from between roots
// k-1 and k (from tband for k = 0) must get root k first, and the ray from
// past the last root nothing; with tmax between roots k and k+1, root k
// first again; and from root k-1's own listed t (tmin on a root: the
// solver may find that root again and must then look past it), root k, or
// root k-1 again if it now comes out a few ulps past tmin.
// Counts and |dt|/t go into the same statistics.
static void check_first(const Object *obj, Ray ray, const std::vector<Root> &want, const std::vector<Hit> &got,
                        double tband, Stats &st)
{
    Object *o = const_cast<Object *>(obj);
    unsigned flags = o->flags;
    for (int mode = 0; mode < 2; mode++) {
        if (mode == 1)
            o->flags |= OBJ_OPAQUE;
        for (size_t k = 0; k <= want.size(); k++) {
            double tmin = k == 0 ? tband : 0.5 * (want[k - 1].t() + (k < want.size() ? want[k].t() : want[k - 1].t()));
            if (k == want.size() && k > 0)
                tmin = want[k - 1].t() + std::fabs(want[k - 1].t()) * 1e-6 + 1e-300;
            double tmax = k + 1 < want.size() ? 0.5 * (want[k].t() + want[k + 1].t()) : INFINITY;
            for (int lim = 0; lim < 3; lim++) {
                if (lim == 2) {
                    if (k == 0 || k == want.size())
                        continue;
                    tmin = got[k - 1].t;
                }
                Hit buf[16];
                HitList hl;
                hitlist_init(&hl, buf, 16);
                if (mode == 0)
                    hl.nearest_only = true;
                else
                    hl.stop_opaque = true;
                object_intersect(obj, &ray, tmin, lim == 1 ? tmax : INFINITY, &hl);
                double best = INFINITY;
                for (int i = 0; i < hl.n; i++)
                    best = std::min(best, hl.hits[i].t);
                bool have = hl.n > 0;
                hitlist_free(&hl);
                if (k == want.size()) {
                    if (have) {
                        if (getenv("EXACT_DEBUG"))
                            fprintf(stderr, "%s/%s: first-hit query past the last root got t=%.17g\n", st.prim.c_str(),
                                    st.fam.c_str(), best);
                        st.falsehits++;
                    }
                    continue;
                }
                if (!have) {
                    if (getenv("EXACT_DEBUG"))
                        fprintf(stderr, "%s/%s: first-hit query from %.17g lost root %.17g\n", st.prim.c_str(),
                                st.fam.c_str(), tmin, want[k].t());
                    st.missed++;
                    continue;
                }
                if (lim == 2 && best < 0.5 * (want[k - 1].t() + want[k].t()))
                    continue; /* root k-1 again, rounded past tmin */
                double dt = std::fabs((best - want[k].hi) - want[k].lo) / std::fabs(want[k].t());
                if (getenv("EXACT_DEBUG") && dt > T_BOUND)
                    fprintf(stderr, "%s/%s: first-hit query t=%.17g exact=%.17g\n", st.prim.c_str(), st.fam.c_str(),
                            best, want[k].t());
                st.max_dt = std::max(st.max_dt, dt);
            }
        }
    }
    o->flags = flags;
}

static void check_ray(const Object *obj, Vec3 o, Vec3 d, Ref R, Stats &st)
{
    st.rays++;
    Hit buf[16];
    HitList hl;
    hitlist_init(&hl, buf, 16);
    Ray ray = {o, d};
    object_intersect(obj, &ray, -INFINITY, INFINITY, &hl);
    std::vector<Hit> hits(hl.hits, hl.hits + hl.n);
    hitlist_free(&hl);
    std::sort(hits.begin(), hits.end(), [](const Hit &x, const Hit &y) { return x.t < y.t; });
    // compare on t > -tband only (behind the origin is not a hit)
    std::vector<Root> want;
    for (const Root &r : R.roots)
        if (r.t() > R.tband)
            want.push_back(r);
    std::vector<Hit> got;
    for (const Hit &h : hits)
        if (h.t > R.tband)
            got.push_back(h);
    bool band = R.band;
    // pairs straddling tband are ambiguous too: drop near-zero ones first
    band |= drop_close_pairs(want, [](const Root &r) { return r.t(); }, R.sep);
    band |= drop_close_pairs(got, [](const Hit &h) { return h.t; }, R.sep);
    if (band) {
        st.band++;
        return;
    }
    if (got.size() != want.size()) {
        if (getenv("EXACT_DEBUG"))
            fprintf(stderr, "%s/%s: %zu hits, exact %zu: o=(%.17g,%.17g,%.17g) d=(%.17g,%.17g,%.17g)\n",
                    st.prim.c_str(), st.fam.c_str(), got.size(), want.size(), o.x, o.y, o.z, d.x, d.y, d.z);
        if (got.size() < want.size())
            st.missed += want.size() - got.size();
        else
            st.falsehits += got.size() - want.size();
        return;
    }
    for (size_t k = 0; k < got.size(); k++) {
        double te = want[k].t();
        double dt = std::fabs((got[k].t - want[k].hi) - want[k].lo) / std::fabs(te);
        Vec3 n = object_normal(&got[k], v3_madd(o, d, got[k].t));
        double ang = angle_between(n, want[k].n);
        if (getenv("EXACT_DEBUG") && (dt > T_BOUND || ang > NORMAL_BOUND))
            fprintf(stderr, "%s/%s: t=%.17g exact=%.17g ang=%.3g o=(%.17g,%.17g,%.17g) d=(%.17g,%.17g,%.17g)\n",
                    st.prim.c_str(), st.fam.c_str(), got[k].t, te, ang, o.x, o.y, o.z, d.x, d.y, d.z);
        st.compared++;
        st.max_dt = std::max(st.max_dt, dt);
        st.max_ang = std::max(st.max_ang, ang);
    }
    if (!strcmp(obj->cls->name, "torus")) /* the one shape with a one-hit mode */
        check_first(obj, ray, want, got, R.tband, st);
}

// ---- ray families -----------------------------------------------------------------

static std::mt19937_64 rng(20261213);
static double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
static Vec3 rand_unit()
{
    for (;;) {
        Vec3 v = v3(U(-1, 1), U(-1, 1), U(-1, 1));
        double l = v3_dot(v, v);
        if (l > 1e-4 && l <= 1)
            return v3_norm(v);
    }
}
static Vec3 rand_in(double a, double b) { return v3(U(a, b), U(a, b), U(a, b)); }
static Vec3 perp_unit(Vec3 u)
{
    Vec3 a = std::fabs(u.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0);
    return v3_norm(v3_cross(u, a));
}

// One case for any primitive.
struct Case {
    Vec3 p0, p1; // base, cap / disc centre, normal
    double r0, r1; // radii (cone: base, cap; torus: major, minor; disc: radius, hole)
    bool flag;     // open / sturm
    Vec3 o, d;
};

enum Kind { K_CYL, K_CONE, K_DISC, K_TORUS };

// A random primitive of kind k at scale s.
static Case rand_prim(Kind k, double s)
{
    Case c;
    c.flag = U(0, 1) < 0.3;
    switch (k) {
    case K_CYL:
    case K_CONE:
        c.p0 = v3_scale(rand_in(-2, 2), s);
        c.p1 = v3_madd(c.p0, rand_unit(), U(0.3, 4) * s);
        c.r0 = U(0.2, 2) * s;
        c.r1 = k == K_CYL ? c.r0 : (U(0, 1) < 0.2 ? 0.0 : U(0.0, 2) * s);
        if (k == K_CONE && U(0, 1) < 0.2)
            c.r0 = 0.0, c.r1 = U(0.2, 2) * s;
        break;
    case K_DISC:
        c.p0 = v3_scale(rand_in(-2, 2), s);
        c.p1 = rand_unit();
        c.r0 = U(0.3, 3) * s;
        c.r1 = U(0, 1) < 0.5 ? U(0, 0.8) * c.r0 : 0.0;
        break;
    case K_TORUS:
        c.p0 = c.p1 = v3(0, 0, 0);
        c.r0 = U(0.5, 3) * s;
        c.r1 = c.r0 * U(0.05, 0.9);
        break;
    }
    return c;
}
static Vec3 prim_centre(Kind k, const Case &c)
{
    return (k == K_CYL || k == K_CONE) ? v3_scale(v3_add(c.p0, c.p1), 0.5) : c.p0;
}
static double prim_size(Kind k, const Case &c)
{
    if (k == K_CYL || k == K_CONE)
        return v3_len(v3_sub(c.p1, c.p0)) + 2 * std::max(c.r0, c.r1);
    if (k == K_DISC)
        return 2 * c.r0;
    return 2 * (c.r0 + c.r1);
}

static Object *make(Arena *a, Kind k, const Case &c)
{
    switch (k) {
    case K_CYL: return cylinder_new(a, c.p0, c.p1, c.r0, c.flag);
    case K_CONE: return cone_new(a, c.p0, c.r0, c.p1, c.r1, c.flag);
    case K_DISC: return disc_new(a, c.p0, c.p1, c.r0, c.r1);
    default: return torus_new(a, c.r0, c.r1, c.flag);
    }
}
static Ref ref(Kind k, const Object *obj, const Case &c)
{
    switch (k) {
    case K_CYL: {
        const Cylinder *y = (const Cylinder *)obj;
        return conic_ref(c.o, c.d, y->base_pt, y->cap_pt, y->radius, y->radius, y->open);
    }
    case K_CONE: {
        const Cone *y = (const Cone *)obj;
        return conic_ref(c.o, c.d, y->base_pt, y->cap_pt, y->r_base, y->r_cap, y->open);
    }
    case K_DISC: {
        const Disc *y = (const Disc *)obj;
        return disc_ref(c.o, c.d, y->centre, y->normal, y->radius, y->hole);
    }
    default: {
        const Torus *y = (const Torus *)obj;
        return torus_ref(c.o, c.d, y->major, y->minor);
    }
    }
}

// A point on the surface of the primitive (rounded) and the outward normal.
static Vec3 surface_point(Kind k, const Case &c, Vec3 *nrm)
{
    if (k == K_TORUS) {
        double ph = U(0, 2 * M_PI), th = U(0, 2 * M_PI);
        Vec3 core = v3(c.r0 * std::cos(ph), 0, c.r0 * std::sin(ph));
        *nrm = v3_add(v3_scale(v3_norm(core), std::cos(th)), v3(0, std::sin(th), 0));
        return v3_madd(core, *nrm, c.r1);
    }
    if (k == K_DISC) {
        Vec3 e = perp_unit(c.p1);
        Vec3 f = v3_cross(c.p1, e);
        double ph = U(0, 2 * M_PI), rr = U(std::max(c.r1, 0.05 * c.r0), 0.95 * c.r0);
        *nrm = c.p1;
        return v3_add(c.p0, v3_add(v3_scale(e, rr * std::cos(ph)), v3_scale(f, rr * std::sin(ph))));
    }
    Vec3 a = v3_sub(c.p1, c.p0), u = v3_norm(a), e = perp_unit(u), f = v3_cross(u, e);
    double s = U(0.05, 0.95), ph = U(0, 2 * M_PI);
    double rho = c.r0 + (c.r1 - c.r0) * s;
    Vec3 radial = v3_add(v3_scale(e, std::cos(ph)), v3_scale(f, std::sin(ph)));
    double k2 = (c.r1 - c.r0) / v3_len(a);
    *nrm = v3_norm(v3_madd(radial, u, -k2));
    return v3_madd(v3_madd(c.p0, a, s), radial, rho);
}

typedef Case (*Gen)(Kind k, long i);

static Case f_random_s(Kind k, double s)
{
    Case c = rand_prim(k, s);
    Vec3 ce = prim_centre(k, c);
    double sz = prim_size(k, c);
    c.o = v3_madd(ce, rand_unit(), sz * U(1, 8));
    c.d = v3_norm(v3_sub(v3_madd(ce, rand_unit(), 0.6 * sz * std::cbrt(U(0, 1))), c.o));
    return c;
}
static Case f_random(Kind k, long) { return f_random_s(k, 1); }
static Case f_tiny(Kind k, long) { return f_random_s(k, 1e-4); }
static Case f_huge(Kind k, long) { return f_random_s(k, 1e4); }
static Case f_far(Kind k, long)
{
    Case c = rand_prim(k, 1);
    Vec3 ce = prim_centre(k, c);
    double sz = prim_size(k, c);
    c.o = v3_madd(ce, rand_unit(), 1e6);
    c.d = v3_norm(v3_sub(v3_madd(ce, rand_unit(), 0.6 * sz * std::cbrt(U(0, 1))), c.o));
    return c;
}
// From a surface point (rounded), inward or outward, |cos| >= 0.1.
static Case f_surface(Kind k, long i)
{
    Case c = rand_prim(k, 1);
    Vec3 n;
    c.o = surface_point(k, c, &n);
    Vec3 d;
    do
        d = rand_unit();
    while (std::fabs(v3_dot(d, n)) < 0.1);
    if ((i % 2 == 0) == (v3_dot(d, n) > 0))
        d = v3_neg(d);
    c.d = d;
    return c;
}
// Perpendicular to the normal at a surface point, offset by 1e-12..1e-9 of
// the size outward or inward: grazing the wall / tube / rim.
static Case f_grazing(Kind k, long)
{
    Case c = rand_prim(k, 1);
    Vec3 n;
    Vec3 p = surface_point(k, c, &n);
    double e = std::pow(10.0, U(-12, -9)) * (U(0, 1) < 0.5 ? -1 : 1) * prim_size(k, c);
    if (k == K_DISC) {
        // graze the rim: a ray in a plane crossing the disc plane at the rim
        Vec3 u = perp_unit(c.p1);
        p = v3_madd(c.p0, u, c.r0 + e);
        Vec3 t = v3_cross(c.p1, u);
        c.d = v3_norm(v3_madd(t, c.p1, U(-1, 1)));
        c.o = v3_madd(p, c.d, -U(2, 10) * c.r0);
        return c;
    }
    Vec3 t = v3_norm(v3_cross(n, rand_unit()));
    p = v3_madd(p, n, e);
    c.d = t;
    c.o = v3_madd(p, t, -U(2, 10) * prim_size(k, c));
    return c;
}
// Along the axis (cylinder, cone: u; disc: its normal; torus: y).
static Case f_axis(Kind k, long i)
{
    Case c = rand_prim(k, 1);
    Vec3 u = (k == K_CYL || k == K_CONE) ? v3_norm(v3_sub(c.p1, c.p0)) : k == K_DISC ? c.p1 : v3(0, 1, 0);
    if (i % 2)
        u = v3_neg(u);
    Vec3 ce = prim_centre(k, c);
    double sz = prim_size(k, c);
    Vec3 side = v3_scale(perp_unit(u), U(0, 0.7) * sz);
    if (i % 3 == 0)
        side = v3(0, 0, 0); // on the axis itself
    c.o = v3_madd(v3_add(ce, side), u, -sz * U(1, 5));
    c.d = u;
    return c;
}
// Exact tangency with dyadic data: y-axis cylinder/cone or torus, ray along
// x touching at z = radius exactly.
static Case f_tangent(Kind k, long i)
{
    Case c;
    c.flag = i % 2;
    double r = std::ldexp((double)(1 + i % 15), -3);
    if (k == K_TORUS) {
        c.r0 = 2 * r + 1;
        c.r1 = r;
        c.o = v3(-8, (i % 4 < 2 ? 1 : -1) * r, std::ldexp((double)(i % 7), -3));
        c.d = v3(1, 0, 0);
    } else if (k == K_DISC) {
        c.p0 = v3(0, 0, 0);
        c.p1 = v3(0, 1, 0);
        c.r0 = r;
        c.r1 = 0;
        c.o = v3(-8, 1, r);
        c.d = v3(8, -1, 0); // hits the plane at the rim point (0, 0, r)
    } else {
        c.p0 = v3(0, -1, 0);
        c.p1 = v3(0, 1, 0);
        c.r0 = c.r1 = r;
        c.o = v3(-8, std::ldexp((double)(i % 7) - 3, -3), (i % 2 ? 1 : -1) * r);
        c.d = v3(1, 0, 0);
    }
    return c;
}
// Thin tori: minor / major in [1e-6, 1e-3].
static Case f_thin(Kind k, long)
{
    Case c = rand_prim(k, 1);
    c.r1 = c.r0 * std::pow(10, U(-6, -3));
    double ph = U(0, 2 * M_PI);
    Vec3 core = v3(c.r0 * std::cos(ph), 0, c.r0 * std::sin(ph));
    c.o = v3_madd(core, rand_unit(), U(2, 10) * c.r0);
    c.d = v3_norm(v3_sub(v3_madd(core, rand_unit(), c.r1 * U(0, 1.2)), c.o));
    return c;
}

// ---- quadric ray families ---------------------------------------------------------
// A random quadric (p - c)^T M (p - c) + l.(p - c) + j, M = R diag(lam) R^T
// with R a random rotation: ellipsoids, hyperboloids of one and two
// sheets, elliptic and hyperbolic paraboloids, cylinders and cones, of size
// about s around c; expanded to the ten stored coefficients.
struct QCase {
    Quadric q;
    Vec3 c, o, d;
    double size;
};

static QCase rand_quadric(double s)
{
    QCase k;
    memset(&k.q, 0, sizeof k.q);
    Vec3 u = rand_unit(), v = perp_unit(u), w = v3_cross(u, v);
    Vec3 R[3] = {u, v, w};
    double lam[3], l[3] = {0, 0, 0}, j;
    int type = (int)U(0, 6);
    for (int i = 0; i < 3; i++)
        lam[i] = U(0.3, 2);
    switch (type) {
    case 0: j = -U(0.5, 2); break;                             // ellipsoid
    case 1: lam[2] = -lam[2]; j = -U(0.2, 1); break;           // one sheet
    case 2: lam[1] = -lam[1]; lam[2] = -lam[2]; j = -U(0.2, 1); break; // two sheets
    case 3: lam[2] = 0; l[2] = U(-2, 2); j = U(-1, 1); break;  // paraboloids
    case 4: lam[2] = 0; j = -U(0.3, 1.5); break;               // cylinder
    default: lam[2] = -lam[2]; j = U(0, 1) < 0.5 ? 0.0 : -U(0.01, 0.1); break; // cone
    }
    if (type == 3 && U(0, 1) < 0.5)
        lam[1] = -lam[1];
    // M = sum lam_i R_i R_i^T, scaled 1/s^2; linear part 1/s
    double M[3][3] = {{0}};
    for (int i = 0; i < 3; i++) {
        double r[3] = {R[i].x, R[i].y, R[i].z};
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                M[a][b] += lam[i] * r[a] * r[b] / (s * s);
    }
    Vec3 L = v3_scale(v3_add(v3_add(v3_scale(u, l[0]), v3_scale(v, l[1])), v3_scale(w, l[2])), 1 / s);
    Vec3 c = v3_scale(rand_in(-2, 2), s);
    // expand (p - c)^T M (p - c) + L.(p - c) + j
    double cc[3] = {c.x, c.y, c.z}, Lc[3] = {L.x, L.y, L.z}, lin[3];
    for (int a = 0; a < 3; a++) {
        lin[a] = Lc[a];
        for (int b = 0; b < 3; b++)
            lin[a] -= 2 * M[a][b] * cc[b];
    }
    double cMc = 0;
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            cMc += cc[a] * M[a][b] * cc[b];
    k.q.a = M[0][0], k.q.b = M[1][1], k.q.c = M[2][2];
    k.q.d = 2 * M[0][1], k.q.e = 2 * M[0][2], k.q.f = 2 * M[1][2];
    k.q.g = lin[0], k.q.h = lin[1], k.q.i = lin[2];
    k.q.j = cMc - v3_dot(L, c) + j;
    k.c = c;
    k.size = 2 * s;
    return k;
}

static QCase q_random_s(double s)
{
    QCase k = rand_quadric(s);
    k.o = v3_madd(k.c, rand_unit(), k.size * U(1, 8));
    k.d = v3_norm(v3_sub(v3_madd(k.c, rand_unit(), 0.6 * k.size * std::cbrt(U(0, 1))), k.o));
    return k;
}
static QCase q_random(long) { return q_random_s(1); }
static QCase q_tiny(long) { return q_random_s(1e-4); }
static QCase q_huge(long) { return q_random_s(1e4); }
static QCase q_far(long)
{
    QCase k = rand_quadric(1);
    k.o = v3_madd(k.c, rand_unit(), 1e6);
    k.d = v3_norm(v3_sub(v3_madd(k.c, rand_unit(), 0.6 * k.size * std::cbrt(U(0, 1))), k.o));
    return k;
}
static Vec3 q_grad(const Quadric *q, Vec3 p)
{
    return v3(2 * q->a * p.x + q->d * p.y + q->e * p.z + q->g,
              2 * q->b * p.y + q->d * p.x + q->f * p.z + q->h,
              2 * q->c * p.z + q->e * p.x + q->f * p.y + q->i);
}
// A point p near the centre made a surface point by choosing J (rounded).
static Vec3 q_on_surface(QCase &k)
{
    Vec3 p = v3_madd(k.c, rand_unit(), k.size * U(0.1, 0.5));
    k.q.j = 0;
    k.q.j = -quadric_eval(&k.q, p);
    return p;
}
// From a surface point, inward or outward, |cos| >= 0.1 with the gradient.
static QCase q_surface(long i)
{
    QCase k = rand_quadric(1);
    k.o = q_on_surface(k);
    Vec3 n = v3_norm(q_grad(&k.q, k.o)), d;
    do
        d = rand_unit();
    while (std::fabs(v3_dot(d, n)) < 0.1);
    if ((i % 2 == 0) == (v3_dot(d, n) > 0))
        d = v3_neg(d);
    k.d = d;
    return k;
}
// Perpendicular to the gradient at a surface point, offset by 1e-12..1e-9.
static QCase q_grazing(long)
{
    QCase k = rand_quadric(1);
    Vec3 p = q_on_surface(k);
    Vec3 n = v3_norm(q_grad(&k.q, p));
    double e = std::pow(10.0, U(-12, -9)) * (U(0, 1) < 0.5 ? -1 : 1) * k.size;
    Vec3 t = v3_norm(v3_cross(n, rand_unit()));
    k.d = t;
    k.o = v3_madd(v3_madd(p, n, e), t, -U(2, 10) * k.size);
    return k;
}
// Exact tangency, dyadic data: the sphere |p|^2 = r^2 and the ray along x
// through (., 0, r).
static QCase q_tangent(long i)
{
    QCase k;
    memset(&k.q, 0, sizeof k.q);
    double r = std::ldexp((double)(1 + i % 15), -3);
    k.q.a = k.q.b = k.q.c = 1;
    k.q.j = -r * r;
    k.c = v3(0, 0, 0);
    k.size = 2 * r;
    k.o = v3(-8, 0, (i % 2 ? 1 : -1) * r);
    k.d = v3(1, 0, 0);
    return k;
}
// Along an asymptotic direction (qa = 0 exactly): the hyperboloid
// x^2 + y^2 - z^2 = 1/4 and d = (1, 0, 1); one root, or none.
static QCase q_asymptote(long)
{
    QCase k;
    memset(&k.q, 0, sizeof k.q);
    k.q.a = k.q.b = 1;
    k.q.c = -1;
    k.q.j = -0.25;
    k.c = v3(0, 0, 0);
    k.size = 2;
    k.o = v3(std::ldexp(std::floor(U(-64, 64)), -4), std::ldexp(std::floor(U(-64, 64)), -4),
             std::ldexp(std::floor(U(-64, 64)), -4));
    k.d = v3(1, 0, 1);
    return k;
}

struct QFam {
    const char *name;
    bool ordinary, needs_hits;
    long n;
    QCase (*gen)(long i);
};

struct Fam {
    const char *name;
    bool ordinary, needs_hits;
    long n;
    Gen gen;
};

int main(int argc, char **argv)
{
#ifdef __SANITIZE_ADDRESS__
    double scale = 0.05; // the sanitizer pass (test.sh) runs ~30x slower
#else
    double scale = 1.0;
#endif
    if (argc > 1)
        scale = atof(argv[1]); // ray-count multiplier
    auto t_start = std::chrono::steady_clock::now();
    Arena arena;
    arena_init(&arena);
    std::vector<Stats> all;
    const Fam quadric_f[] = {
        {"random", true, true, 100000, f_random},   {"grazing", false, true, 10000, f_grazing},
        {"tangent", false, false, 2000, f_tangent}, {"surface", true, true, 10000, f_surface},
        {"far_1e6", true, true, 10000, f_far},      {"tiny_1e-4", true, true, 10000, f_tiny},
        {"huge_1e4", true, true, 10000, f_huge},    {"axis", true, true, 6000, f_axis},
    };
    const Fam torus_f[] = {
        {"random", true, true, 100000, f_random},   {"grazing", false, true, 5000, f_grazing},
        {"tangent", false, false, 1000, f_tangent}, {"surface", true, true, 5000, f_surface},
        {"far_1e6", true, true, 5000, f_far},       {"tiny_1e-4", true, true, 5000, f_tiny},
        {"huge_1e4", true, true, 5000, f_huge},     {"axis", true, true, 3000, f_axis},
        {"thin", true, true, 10000, f_thin},
    };
    const struct { Kind k; const char *name; const Fam *f; size_t nf; } prims[] = {
        {K_CYL, "cylinder", quadric_f, sizeof quadric_f / sizeof quadric_f[0]},
        {K_CONE, "cone", quadric_f, sizeof quadric_f / sizeof quadric_f[0]},
        {K_DISC, "disc", quadric_f, sizeof quadric_f / sizeof quadric_f[0]},
        {K_TORUS, "torus", torus_f, sizeof torus_f / sizeof torus_f[0]},
    };
    for (const auto &P : prims)
        for (size_t fi = 0; fi < P.nf; fi++) {
            const Fam &f = P.f[fi];
            // a ray from a point of a disc has no hit beyond t ~ 0
            bool needs = f.needs_hits && !(P.k == K_DISC && std::string(f.name) == "surface");
            Stats st{P.name, f.name, f.ordinary, needs};
            long n = std::max(1L, (long)(f.n * scale));
            for (long i = 0; i < n; i++) {
                Case c = f.gen(P.k, i);
                Object *obj = make(&arena, P.k, c);
                if (!obj) {
                    fprintf(stderr, "out of memory\n");
                    return 99;
                }
                check_ray(obj, c.o, c.d, ref(P.k, obj, c), st);
            }
            all.push_back(st);
            arena_free(&arena);
            arena_init(&arena);
        }
    const QFam qfams[] = {
        {"random", true, true, 100000, q_random},   {"grazing", false, true, 10000, q_grazing},
        {"tangent", false, false, 2000, q_tangent}, {"surface", true, true, 10000, q_surface},
        {"far_1e6", true, true, 10000, q_far},      {"tiny_1e-4", true, true, 10000, q_tiny},
        {"huge_1e4", true, true, 10000, q_huge},    {"asymptote", true, true, 6000, q_asymptote},
    };
    for (const QFam &f : qfams) {
        Stats st{"quadric", f.name, f.ordinary, f.needs_hits};
        long n = std::max(1L, (long)(f.n * scale));
        for (long i = 0; i < n; i++) {
            QCase k = f.gen(i);
            Object *obj = quadric_new(&arena, v3(k.q.a, k.q.b, k.q.c), v3(k.q.d, k.q.e, k.q.f),
                                      v3(k.q.g, k.q.h, k.q.i), k.q.j);
            if (!obj) {
                fprintf(stderr, "out of memory\n");
                return 99;
            }
            check_ray(obj, k.o, k.d, quadric_ref(k.o, k.d, (const Quadric *)obj), st);
        }
        all.push_back(st);
        arena_free(&arena);
        arena_init(&arena);
    }
    arena_free(&arena);
    printf("exact check: cylinder, cone, disc, torus, quadric vs exact arithmetic (CGAL::Gmpq, MPFR %d bits)\n",
           (int)EXACT_PREC);
    printf("pass: no missed/false hits outside the band; ordinary families |dt|/t <= %.0e, normal "
           "angle <= %.0e rad\n", T_BOUND, NORMAL_BOUND);
    printf("%-8s %-10s %7s %8s %11s %11s %6s %6s %6s  %s\n", "prim", "family", "rays", "hits",
           "max|dt|/t", "max_angle", "missed", "false", "band", "verdict");
    int failures = 0;
    long total = 0;
    for (const Stats &s : all) {
        bool ok = s.missed == 0 && s.falsehits == 0;
        if (s.ordinary)
            ok = ok && s.max_dt <= T_BOUND && s.max_ang <= NORMAL_BOUND;
        if (s.needs_hits && s.compared == 0)
            ok = false;
        failures += !ok;
        total += s.rays;
        printf("%-8s %-10s %7ld %8ld %11.3e %11.3e %6ld %6ld %6ld  %s%s\n", s.prim.c_str(), s.fam.c_str(),
               s.rays, s.compared, s.max_dt, s.max_ang, s.missed, s.falsehits, s.band,
               ok ? "PASS" : "FAIL", s.ordinary ? "" : " (t, angle reported only)");
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    printf("%ld rays in %.1f s; %d famil%s failed\n", total, secs, failures, failures == 1 ? "y" : "ies");
    return failures ? 1 : 0;
}
