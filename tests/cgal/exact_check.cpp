// exact_check.cpp — tests stage (CGAL exact check): the sphere, plane and box
// intersections of libpovtrace (object_intersect / object_normal from
// scene.h) against the exact answer computed from the same double inputs.
//
// Exactness.  Every input (ray origin and direction, the primitive's stored
// fields read back from the object) is a double, hence a rational number.
// With CGAL::Gmpq (GMP rationals, CGAL's exact number type) we compute:
//  - plane and box: the intersection parameters themselves, exactly
//    (t = (dist - n.o)/(n.d), slab parameters (lo_i - o_i)/d_i and their
//    exact max/min);
//  - sphere: the exact coefficients of a t^2 + 2 b t + c = 0 and the exact
//    sign of the discriminant D = b^2 - a c (so "does the ray hit" is decided
//    exactly); the irrational roots (-b +- sqrt(D))/a are then evaluated with
//    MPFR at 256 bits from the exact D, whose error (~2^-250 relative) is far
//    below anything measured here.
// Exact parameters are kept as double-double (hi + lo) so that
// |t_povtrace - t_exact| is formed without a rounding of the size measured.
//
// The epsilon band.  Some configurations cannot be decided from double
// inputs by any double-precision method, so a disagreement there is not
// counted as a missed or a false hit (it is counted in the "band" column):
//  - BAND_D: a sphere ray whose exact |D| <= BAND_D * (b^2 + |a c|).  The
//    renderer forms D from rounded products; each carries an error of a few
//    ulps of the larger term, so the sign of a smaller D is noise.
//    64 ulps covers the ~6 roundings of either the textbook b^2 - a c or the
//    perpendicular-foot form.  A ray at relative distance e from tangency
//    has |D|/(b^2+|ac|) ~ 2e r^2/|o-c|^2: the "grazing" family (e from 1e-12
//    to 1e-9, |o-c| up to 20 r) is mostly outside the band, so checked.
//  - BAND_T: an exact root with |t| <= BAND_T * L / |d| * k (L = the size of
//    the coordinates involved, k >= 1 the conditioning of a root near 0:
//    L|d|/|b| for the sphere, |d|/|n.d| for the plane, |d|/min|d_i| for the
//    box, capped at TBAND_CAP) lies within ~1000 of its own rounding errors
//    of the ray origin; it may land on either side of tmin = 0 (a ray
//    starting on the surface).  Such roots are left out on both sides.
//  - BAND_PAR: a plane ray with 0 < |n.d| <= BAND_PAR |n||d|: the sign of
//    n.d, hence hit or miss, is within the rounding of the dot product (an
//    exactly parallel ray must miss; one lying in the plane is in the band).
//  - BAND_BOX: a box ray whose exact entry and exit differ by at most
//    BAND_BOX (|tn|+|tf|): it only grazes an edge or a corner; each slab
//    parameter is computed with ~2 ulps relative error.
// Outside the band, missed and false hits must be 0.  Rays in the band are
// counted ("band"), with how many of them povtrace still got the exact
// number of hits for ("b_agr"), and no criterion applies to them.
//
// The 1e-9 bound on |dt|/t applies to the ordinary families.  It is not
// applied to "grazing" and "tangent": near a double root a perturbation e of
// the data moves the root by O(sqrt(e)), so no method working from double
// inputs can promise it there (their errors are reported all the same).
#include <CGAL/Gmpq.h>
#include <mpfr.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

// arena.h and matrix.h have no extern "C" of their own; include them as C
// first (their guards then make scene.h's includes of them no-ops).
extern "C" {
#include "math/matrix.h"
#include "scene/arena.h"
}
#include "scene/scene.h"

typedef CGAL::Gmpq Q;

static const double EPS = 2.220446049250313e-16; // 2^-52
static const double BAND_D = 64 * EPS;            // see the file comment
static const double BAND_T = 1024 * EPS;
static const double BAND_PAR = 64 * EPS;
static const double BAND_BOX = 64 * EPS;
// Cap on the conditioning factor that widens BAND_T for a root near t = 0
// on a ray almost parallel to the surface there (tband <= 1e6 BAND_T L/|d|).
static const double TBAND_CAP = 1e6;
static const double T_BOUND = 1e-9;      // |dt|/t on ordinary rays
static const double NORMAL_BOUND = 1e-7; // radians, ordinary rays
static const mpfr_prec_t PREC = 256;

// One exact root: parameter as double-double, the exact outward normal
// (rounded), and for a box the faces that attain it (ties at edges).
struct Root {
    double hi, lo;
    Vec3 n;
    unsigned faces; // box: bit per face; 0 = use n
};

// The exact answer for one ray.
struct Ref {
    std::vector<Root> roots; // t > 0 side or near 0, in increasing order
    bool band = false;       // hit/miss undecidable from doubles (see above)
    double tband = 0;        // roots with |t| <= tband are ambiguous
};

struct Stats {
    std::string prim, fam;
    bool ordinary;
    bool needs_hits; // a family with no compared hit proves nothing
    long rays = 0, compared = 0, missed = 0, falsehits = 0, band = 0, band_agree = 0;
    double max_dt = 0, max_ang = 0;
};

static Q qv(double x) { return Q(x); }
static Q qdot(const Vec3 &a, const Vec3 &b)
{
    return qv(a.x) * qv(b.x) + qv(a.y) * qv(b.y) + qv(a.z) * qv(b.z);
}

static void dd_from_q(const Q &t, double *hi, double *lo)
{
    *hi = CGAL::to_double(t);
    *lo = CGAL::to_double(t - Q(*hi));
}
static void dd_from_mpfr(mpfr_t t, double *hi, double *lo)
{
    mpfr_t r;
    mpfr_init2(r, PREC);
    *hi = mpfr_get_d(t, MPFR_RNDN);
    mpfr_sub_d(r, t, *hi, MPFR_RNDN);
    *lo = mpfr_get_d(r, MPFR_RNDN);
    mpfr_clear(r);
}
static void mpfr_from_q(mpfr_t r, const Q &q) { mpfr_set_q(r, q.mpq(), MPFR_RNDN); }

static double maxabs3(Vec3 a) { return std::max(std::fabs(a.x), std::max(std::fabs(a.y), std::fabs(a.z))); }

// Keep the roots with t > -tband (t <= tband are "ambiguous", kept for
// matching; clearly negative roots are behind the origin).
static void ref_add_root(Ref &R, const Root &rt)
{
    if (rt.hi + rt.lo > -R.tband)
        R.roots.push_back(rt);
}

// The ray in object space, exactly: for a transformed object, the world ray
// mapped by the object's stored inverse matrix in rational arithmetic (the
// object povtrace intersects is exactly that matrix applied to the
// primitive).  od, dd: the same rounded, for scale estimates only.
struct QRay {
    Q o[3], d[3];
    Vec3 od, dd;
};

static QRay qray_make(Vec3 o, Vec3 d, const Transform *T)
{
    QRay q;
    const double ow[3] = {o.x, o.y, o.z}, dw[3] = {d.x, d.y, d.z};
    for (int i = 0; i < 3; i++) {
        if (!T) {
            q.o[i] = qv(ow[i]);
            q.d[i] = qv(dw[i]);
            continue;
        }
        q.o[i] = qv(T->inv.m[i][3]);
        q.d[i] = Q(0);
        for (int j = 0; j < 3; j++) {
            q.o[i] += qv(T->inv.m[i][j]) * qv(ow[j]);
            q.d[i] += qv(T->inv.m[i][j]) * qv(dw[j]);
        }
    }
    q.od = v3(CGAL::to_double(q.o[0]), CGAL::to_double(q.o[1]), CGAL::to_double(q.o[2]));
    q.dd = v3(CGAL::to_double(q.d[0]), CGAL::to_double(q.d[1]), CGAL::to_double(q.d[2]));
    return q;
}

// ---- sphere -----------------------------------------------------------------

// Exact roots of |o + t d - c|^2 = r^2.
static Ref sphere_ref(const QRay &qr, Vec3 c, double r)
{
    Ref R;
    Vec3 o = qr.od, d = qr.dd;
    // A root near t = 0 is ~ -c/(2b): c carries an error of a few ulps of L^2,
    // so its position is uncertain by ~eps L^2 / |b| (capped, see TBAND_CAP).
    Vec3 l = v3_sub(o, c);
    double L = maxabs3(o) + maxabs3(c) + std::fabs(r);
    double bd = std::fabs(v3_dot(l, d));
    R.tband = BAND_T * L / v3_len(d) * std::min(TBAND_CAP, L * v3_len(d) / std::max(bd, 1e-300));
    Q lx = qr.o[0] - qv(c.x), ly = qr.o[1] - qv(c.y), lz = qr.o[2] - qv(c.z);
    Q a = qr.d[0] * qr.d[0] + qr.d[1] * qr.d[1] + qr.d[2] * qr.d[2];
    Q b = qr.d[0] * lx + qr.d[1] * ly + qr.d[2] * lz;
    Q cc = lx * lx + ly * ly + lz * lz - qv(r) * qv(r);
    Q D = b * b - a * cc;
    Q mag = b * b + CGAL::abs(a * cc);
    if (CGAL::abs(D) <= Q(BAND_D) * mag)
        R.band = true;
    if (CGAL::sign(D) < 0)
        return R;
    mpfr_t mD, ma, mb, mc, s, q, t0, t1, tmp;
    mpfr_inits2(PREC, mD, ma, mb, mc, s, q, t0, t1, tmp, (mpfr_ptr)0);
    mpfr_from_q(mD, D);
    mpfr_from_q(ma, a);
    mpfr_from_q(mb, b);
    mpfr_from_q(mc, cc);
    mpfr_sqrt(s, mD, MPFR_RNDN);
    // q = -(b + sign(b) sqrt(D)); roots q/a and c/q (no cancellation).
    if (mpfr_sgn(mb) >= 0)
        mpfr_add(q, mb, s, MPFR_RNDN);
    else
        mpfr_sub(q, mb, s, MPFR_RNDN);
    mpfr_neg(q, q, MPFR_RNDN);
    if (mpfr_zero_p(q)) {
        mpfr_set_zero(t0, 1);
        mpfr_set_zero(t1, 1);
    } else {
        mpfr_div(t0, q, ma, MPFR_RNDN);
        mpfr_div(t1, mc, q, MPFR_RNDN);
    }
    if (mpfr_cmp(t0, t1) > 0)
        mpfr_swap(t0, t1);
    mpfr_ptr ts[2] = {t0, t1};
    for (int k = 0; k < 2; k++) {
        Root rt;
        dd_from_mpfr(ts[k], &rt.hi, &rt.lo);
        // exact normal direction (o + t d - c), rounded
        double nn[3];
        const double cc3[3] = {c.x, c.y, c.z};
        for (int i = 0; i < 3; i++) {
            mpfr_from_q(mb, qr.d[i]); // mb, mc are free by now
            mpfr_from_q(mc, qr.o[i]);
            mpfr_mul(tmp, ts[k], mb, MPFR_RNDN);
            mpfr_add(tmp, tmp, mc, MPFR_RNDN);
            mpfr_sub_d(tmp, tmp, cc3[i], MPFR_RNDN);
            nn[i] = mpfr_get_d(tmp, MPFR_RNDN);
        }
        rt.n = v3_norm(v3(nn[0], nn[1], nn[2]));
        if (r < 0)
            rt.n = v3_neg(rt.n);
        rt.faces = 0;
        ref_add_root(R, rt);
    }
    mpfr_clears(mD, ma, mb, mc, s, q, t0, t1, tmp, (mpfr_ptr)0);
    return R;
}

// ---- plane ------------------------------------------------------------------

static Ref plane_ref(const QRay &qr, Vec3 n, double dist)
{
    Ref R;
    Vec3 o = qr.od, d = qr.dd;
    const double n3[3] = {n.x, n.y, n.z};
    Q dn(0), no(0), dd(0);
    for (int i = 0; i < 3; i++) {
        dn += qv(n3[i]) * qr.d[i];
        no += qv(n3[i]) * qr.o[i];
        dd += qr.d[i] * qr.d[i];
    }
    // t = (dist - n.o)/(n.d): the numerator is known to ~eps L, so a root
    // near 0 is uncertain by ~eps L / |n.d|.
    double L = maxabs3(o) + std::fabs(dist);
    double dnd = std::fabs(v3_dot(n, d));
    R.tband = BAND_T * L / v3_len(d) * std::min(TBAND_CAP, v3_len(d) / std::max(dnd, 1e-300));
    Q bb = Q(BAND_PAR) * Q(BAND_PAR) * qdot(n, n) * dd;
    // An exactly parallel ray (n.d == 0) is decidable: no crossing, unless
    // the ray lies in the plane.
    if (CGAL::sign(dn) != 0 ? dn * dn <= bb : no == qv(dist))
        R.band = true;
    if (CGAL::sign(dn) == 0)
        return R; // parallel (or in the plane): no crossing
    Q t = (qv(dist) - no) / dn;
    Root rt;
    dd_from_q(t, &rt.hi, &rt.lo);
    rt.n = v3_norm(n);
    rt.faces = 0;
    ref_add_root(R, rt);
    return R;
}

// ---- box --------------------------------------------------------------------

static const Vec3 BOX_N[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

// Exact closed-box slab intersection; faces numbered 2*axis + (hi side).
static Ref box_ref(const QRay &qr, Vec3 lo, Vec3 hi)
{
    Ref R;
    Vec3 o = qr.od, d = qr.dd;
    double d3[3] = {d.x, d.y, d.z};
    // A slab parameter (lo_i - o_i)/d_i is uncertain by ~eps L / |d_i|.
    double L = maxabs3(o) + maxabs3(lo) + maxabs3(hi), dmin = 0;
    for (int i = 0; i < 3; i++)
        if (d3[i] != 0 && (dmin == 0 || std::fabs(d3[i]) < dmin))
            dmin = std::fabs(d3[i]);
    R.tband = BAND_T * L / v3_len(d) * std::min(TBAND_CAP, dmin > 0 ? v3_len(d) / dmin : 1.0);
    double lo3[3] = {lo.x, lo.y, lo.z}, hi3[3] = {hi.x, hi.y, hi.z};
    bool have = false;
    Q tn, tf;
    Q ts[3][2];
    bool used[3] = {false, false, false};
    unsigned fn = 0, ff = 0;
    for (int i = 0; i < 3; i++) {
        if (CGAL::sign(qr.d[i]) == 0) {
            if (qr.o[i] < qv(lo3[i]) || qr.o[i] > qv(hi3[i]))
                return R;
            continue;
        }
        Q t0 = (qv(lo3[i]) - qr.o[i]) / qr.d[i];
        Q t1 = (qv(hi3[i]) - qr.o[i]) / qr.d[i];
        unsigned f0 = 1u << (2 * i), f1 = 1u << (2 * i + 1);
        if (t0 > t1) {
            std::swap(t0, t1);
            std::swap(f0, f1);
        }
        ts[i][0] = t0;
        ts[i][1] = t1;
        used[i] = true;
        if (!have || t0 > tn) {
            tn = t0;
            fn = f0;
        } else if (t0 == tn) {
            fn |= f0;
        }
        if (!have || t1 < tf) {
            tf = t1;
            ff = f1;
        } else if (t1 == tf) {
            ff |= f1;
        }
        have = true;
    }
    if (!have)
        return R;
    if (CGAL::abs(tf - tn) <= Q(BAND_BOX) * (CGAL::abs(tn) + CGAL::abs(tf)))
        R.band = true;
    if (tn > tf)
        return R;
    // At an edge or a corner the face that wins is decided by slab
    // parameters equal within their rounding: accept every face whose slab
    // parameter is within BAND_BOX (relative, plus the absolute uncertainty
    // eps L/|d_i|) of the exact entry or exit.
    for (int i = 0; i < 3; i++) {
        if (!used[i])
            continue;
        double tol = BAND_BOX * (L / std::fabs(d3[i]));
        bool neg = CGAL::sign(qr.d[i]) < 0;
        unsigned fa = 1u << (2 * i + (neg ? 1 : 0)), fb = 1u << (2 * i + (neg ? 0 : 1));
        if (CGAL::to_double(CGAL::abs(ts[i][0] - tn)) <= tol + BAND_BOX * std::fabs(CGAL::to_double(tn)))
            fn |= fa;
        if (CGAL::to_double(CGAL::abs(ts[i][1] - tf)) <= tol + BAND_BOX * std::fabs(CGAL::to_double(tf)))
            ff |= fb;
    }
    Root a, b;
    dd_from_q(tn, &a.hi, &a.lo);
    dd_from_q(tf, &b.hi, &b.lo);
    a.faces = fn;
    b.faces = ff;
    a.n = b.n = v3(0, 0, 0);
    ref_add_root(R, a);
    ref_add_root(R, b);
    return R;
}

// ---- comparison ---------------------------------------------------------------

static double angle_between(Vec3 a, Vec3 b)
{
    a = v3_norm(a);
    b = v3_norm(b);
    return std::atan2(v3_len(v3_cross(a, b)), v3_dot(a, b));
}

// Intersect with povtrace and compare with the exact answer; update st.
static Vec3 world_normal(const Transform *T, Vec3 n)
{
    return T ? v3_norm(matrix_normal(&T->inv, n)) : n;
}

static void check_ray(const Object *obj, Vec3 o, Vec3 d, const Ref &R, Stats &st)
{
    st.rays++;
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    Ray ray = {o, d};
    object_intersect(obj, &ray, 0.0, INFINITY, &hl);
    std::vector<Hit> hits(hl.hits, hl.hits + hl.n);
    hitlist_free(&hl);
    std::sort(hits.begin(), hits.end(), [](const Hit &x, const Hit &y) { return x.t < y.t; });
    // Drop ambiguous roots (|t| <= tband) on both sides.
    std::vector<Root> want;
    for (const Root &r : R.roots)
        if (std::fabs(r.hi + r.lo) > R.tband)
            want.push_back(r);
    std::vector<Hit> got;
    for (const Hit &h : hits)
        if (std::fabs(h.t) > R.tband)
            got.push_back(h);
    if (R.band) {
        st.band++; // undecidable from double data: no criterion applies
        st.band_agree += got.size() == want.size();
        return;
    }
    if (got.size() != want.size()) {
        if (got.size() < want.size())
            st.missed += want.size() - got.size();
        else
            st.falsehits += got.size() - want.size();
        return;
    }
    for (size_t k = 0; k < got.size(); k++) {
        const Root &r = want[k];
        double texact = r.hi + r.lo;
        double dt = std::fabs((got[k].t - r.hi) - r.lo) / std::fabs(texact);
        Vec3 p = v3_madd(o, d, got[k].t);
        Vec3 n = object_normal(&got[k], p);
        double ang;
        if (r.faces) {
            ang = M_PI;
            for (int f = 0; f < 6; f++)
                if (r.faces & (1u << f))
                    ang = std::min(ang, angle_between(n, world_normal(obj->trans, BOX_N[f])));
        } else {
            ang = angle_between(n, world_normal(obj->trans, r.n));
        }
        if (getenv("EXACT_DEBUG") && dt > 1e-9)
            fprintf(stderr, "%s/%s o=(%.17g,%.17g,%.17g) d=(%.17g,%.17g,%.17g) k=%zu t=%.17g exact=%.17g tband=%g nroots=%zu\n",
                    st.prim.c_str(), st.fam.c_str(), o.x, o.y, o.z, d.x, d.y, d.z, k, got[k].t, texact, R.tband, R.roots.size());
        st.compared++;
        st.max_dt = std::max(st.max_dt, dt);
        st.max_ang = std::max(st.max_ang, ang);
    }
}

// ---- ray families ---------------------------------------------------------------

static std::mt19937_64 rng(20260613); // fixed seed: the same rays every run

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
static Vec3 rand_in(Vec3 lo, Vec3 hi) { return v3(U(lo.x, hi.x), U(lo.y, hi.y), U(lo.z, hi.z)); }
static Vec3 perp_unit(Vec3 u)
{
    Vec3 a = std::fabs(u.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0);
    return v3_norm(v3_cross(u, a));
}
static Vec3 axis_dir(int k) // 0..5 -> +-x, +-y, +-z
{
    Vec3 v = v3(0, 0, 0);
    double s = (k & 1) ? -1 : 1;
    if (k / 2 == 0) v.x = s;
    else if (k / 2 == 1) v.y = s;
    else v.z = s;
    return v;
}

struct SphereCase { Vec3 c; double r; Vec3 o, d; };

// A sphere family: returns a case for index i.
typedef SphereCase (*SphereGen)(long i);

static SphereCase sph_random_scaled(double s)
{
    SphereCase k;
    k.c = v3_scale(rand_in(v3(-2, -2, -2), v3(2, 2, 2)), s);
    k.r = U(0.3, 3) * s;
    k.o = v3_madd(k.c, rand_unit(), k.r * U(1.2, 20));
    Vec3 target = v3_madd(k.c, rand_unit(), k.r * 1.5 * std::cbrt(U(0, 1)));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
static SphereCase sph_random(long) { return sph_random_scaled(1); }
static SphereCase sph_tiny(long) { return sph_random_scaled(1e-4); }
static SphereCase sph_huge(long) { return sph_random_scaled(1e4); }
static SphereCase sph_grazing(long)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.3, 3);
    Vec3 u = rand_unit(), w = perp_unit(u);
    double e = std::pow(10.0, U(-12, -9)) * (U(0, 1) < 0.5 ? -1 : 1);
    Vec3 foot = v3_madd(k.c, w, k.r * (1 + e));
    k.o = v3_madd(foot, u, -k.r * U(2, 20));
    k.d = u;
    return k;
}
static SphereCase sph_tangent(long i)
{
    // Dyadic data: centre, radius, origin and axis direction exact, so the
    // ray touches the sphere exactly (D = 0).
    SphereCase k;
    k.c = v3(std::ldexp((double)(i % 17) - 8, -2), std::ldexp((double)(i % 13) - 6, -3), 1.5);
    k.r = std::ldexp((double)(1 + i % 31), -3);
    int ax = i % 3, off = (ax + 1 + (i / 3) % 2) % 3;
    k.d = axis_dir((2 * ax) + (i / 6) % 2);
    double oc[3] = {k.c.x, k.c.y, k.c.z};
    double dd[3] = {k.d.x, k.d.y, k.d.z};
    for (int j = 0; j < 3; j++)
        oc[j] -= 8 * dd[j];
    oc[off] += ((i / 12) % 2 ? -1 : 1) * k.r;
    k.o = v3(oc[0], oc[1], oc[2]);
    return k;
}
static SphereCase sph_surface(long i)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.3, 3);
    Vec3 u = rand_unit();
    k.o = v3_madd(k.c, u, k.r);
    Vec3 d;
    do // |cos| >= 0.1: shallower starts are the ill-conditioned grazing case
        d = rand_unit();
    while (std::fabs(v3_dot(d, u)) < 0.1);
    if ((i % 2 == 0) == (v3_dot(d, u) > 0))
        d = v3_neg(d); // even: inward, odd: outward
    k.d = d;
    return k;
}
static SphereCase sph_far(long i)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.5, 2);
    k.o = v3_madd(k.c, rand_unit(), 1e6);
    double rr = (i % 4 == 3) ? U(1.05, 1.5) : U(0, 0.95);
    Vec3 target = v3_madd(k.c, rand_unit(), k.r * rr);
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
static SphereCase sph_axis(long i)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.3, 3);
    k.d = axis_dir(i % 6);
    Vec3 side = v3_scale(rand_in(v3(-1, -1, -1), v3(1, 1, 1)), 1.3 * k.r);
    k.o = v3_madd(v3_add(k.c, side), k.d, -k.r * U(2, 10));
    return k;
}

struct PlaneCase { Vec3 n; double dist; Vec3 o, d; };
typedef PlaneCase (*PlaneGen)(long i);

static PlaneCase pl_random_scaled(double s)
{
    PlaneCase k;
    k.n = rand_unit();
    k.dist = U(-5, 5) * s;
    k.o = v3_scale(rand_in(v3(-10, -10, -10), v3(10, 10, 10)), s);
    k.d = rand_unit();
    return k;
}
static PlaneCase pl_random(long) { return pl_random_scaled(1); }
static PlaneCase pl_tiny(long) { return pl_random_scaled(1e-4); }
static PlaneCase pl_huge(long) { return pl_random_scaled(1e4); }
static PlaneCase pl_grazing(long)
{
    PlaneCase k = pl_random_scaled(1);
    Vec3 in = perp_unit(k.n);
    double e = std::pow(10.0, U(-12, -6)) * (U(0, 1) < 0.5 ? -1 : 1);
    k.d = v3_norm(v3_madd(in, k.n, e));
    return k;
}
static PlaneCase pl_parallel(long i)
{
    PlaneCase k = pl_random_scaled(1);
    if (i % 2 == 0) {
        // axis normal, direction exactly in the plane's directions
        int ax = (i / 2) % 3;
        k.n = axis_dir(2 * ax + (i / 6) % 2);
        Vec3 d = rand_unit();
        if (ax == 0) d.x = 0;
        else if (ax == 1) d.y = 0;
        else d.z = 0;
        k.d = v3_norm(d);
    } else {
        k.d = perp_unit(k.n); // n.d ~ 1e-17: in the band
    }
    return k;
}
static PlaneCase pl_surface(long)
{
    PlaneCase k = pl_random_scaled(1);
    Vec3 p = rand_in(v3(-10, -10, -10), v3(10, 10, 10));
    k.o = v3_madd(p, k.n, k.dist - v3_dot(k.n, p)); // on the plane, rounded
    return k;
}
static PlaneCase pl_far(long)
{
    PlaneCase k = pl_random_scaled(1);
    k.o = v3_madd(v3_scale(k.n, k.dist), rand_unit(), 1e6);
    Vec3 target = v3_madd(v3_scale(k.n, k.dist), perp_unit(k.n), U(-10, 10));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
static PlaneCase pl_axis(long i)
{
    PlaneCase k = pl_random_scaled(1);
    k.n = axis_dir(i % 6);
    k.d = axis_dir((i / 6) % 6);
    return k;
}

struct BoxCase { Vec3 lo, hi, o, d; };
typedef BoxCase (*BoxGen)(long i);

static void box_rand(BoxCase &k, double s)
{
    Vec3 a = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    Vec3 e = rand_in(v3(0.1, 0.1, 0.1), v3(3, 3, 3));
    k.lo = v3_scale(a, s);
    k.hi = v3_scale(v3_add(a, e), s);
}
static Vec3 box_centre(const BoxCase &k) { return v3_scale(v3_add(k.lo, k.hi), 0.5); }
static double box_size(const BoxCase &k) { return v3_len(v3_sub(k.hi, k.lo)); }

static BoxCase bx_random_scaled(double s)
{
    BoxCase k;
    box_rand(k, s);
    Vec3 c = box_centre(k), h = v3_scale(v3_sub(k.hi, k.lo), 0.75);
    k.o = v3_madd(c, rand_unit(), box_size(k) * U(1, 10));
    Vec3 target = rand_in(v3_sub(c, h), v3_add(c, h));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
static BoxCase bx_random(long) { return bx_random_scaled(1); }
static BoxCase bx_tiny(long) { return bx_random_scaled(1e-4); }
static BoxCase bx_huge(long) { return bx_random_scaled(1e4); }
static BoxCase bx_far(long)
{
    BoxCase k;
    box_rand(k, 1);
    Vec3 c = box_centre(k), h = v3_scale(v3_sub(k.hi, k.lo), 0.75);
    k.o = v3_madd(c, rand_unit(), 1e6);
    k.d = v3_norm(v3_sub(rand_in(v3_sub(c, h), v3_add(c, h)), k.o));
    return k;
}
static BoxCase bx_axis(long i)
{
    BoxCase k;
    box_rand(k, 1);
    k.d = axis_dir(i % 6);
    Vec3 c = box_centre(k), h = v3_scale(v3_sub(k.hi, k.lo), 0.7);
    k.o = v3_madd(rand_in(v3_sub(c, h), v3_add(c, h)), k.d, -box_size(k) * U(1, 5));
    return k;
}
// Parallel to faces: one or two direction components exactly zero; the
// origin's coordinate on such an axis inside, outside or exactly on a face.
static BoxCase bx_parallel(long i)
{
    BoxCase k = bx_random_scaled(1);
    double d3[3] = {k.d.x, k.d.y, k.d.z}, o3[3] = {k.o.x, k.o.y, k.o.z};
    double lo3[3] = {k.lo.x, k.lo.y, k.lo.z}, hi3[3] = {k.hi.x, k.hi.y, k.hi.z};
    int nz = 1 + i % 2;
    for (int j = 0; j < nz; j++) {
        int ax = (i / 2 + j) % 3;
        d3[ax] = 0;
        switch ((i / 6) % 4) {
        case 0: o3[ax] = U(lo3[ax], hi3[ax]); break;
        case 1: o3[ax] = lo3[ax]; break;
        case 2: o3[ax] = hi3[ax]; break;
        default: o3[ax] = hi3[ax] + U(0.001, 1); break;
        }
    }
    k.o = v3(o3[0], o3[1], o3[2]);
    k.d = v3_norm(v3(d3[0], d3[1], d3[2]));
    if (v3_len(k.d) == 0)
        k.d = axis_dir(0);
    return k;
}
// Aimed at a point of an edge (rounded: hits, misses and grazes).
static BoxCase bx_edge(long i)
{
    BoxCase k;
    box_rand(k, 1);
    double lo3[3] = {k.lo.x, k.lo.y, k.lo.z}, hi3[3] = {k.hi.x, k.hi.y, k.hi.z}, p[3];
    int free_ax = i % 3;
    for (int j = 0; j < 3; j++)
        p[j] = (j == free_ax) ? U(lo3[j], hi3[j]) : (((i / 3 + j) % 2) ? hi3[j] : lo3[j]);
    Vec3 target = v3(p[0], p[1], p[2]);
    k.o = v3_madd(target, rand_unit(), box_size(k) * U(1, 10));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
// Through a corner: odd i exactly (dyadic box, origin and direction),
// even i aimed at a corner with rounding.
static BoxCase bx_corner(long i)
{
    BoxCase k;
    if (i % 2) {
        double s = std::ldexp(1.0, -(int)(i % 7));
        k.lo = v3(-1 * s, -0.5 * s, -2 * s);
        k.hi = v3(1.5 * s, 0.75 * s, 0.25 * s);
        Vec3 corner = v3(((i / 2) & 1) ? k.hi.x : k.lo.x, ((i / 4) & 1) ? k.hi.y : k.lo.y,
                         ((i / 8) & 1) ? k.hi.z : k.lo.z);
        Vec3 d = v3((double)(1 + i % 5), (double)(1 + i % 3), (double)(2 + i % 4));
        d = v3_mul(d, v3(corner.x > 0 ? -1 : 1, corner.y > 0 ? -1 : 1, corner.z > 0 ? -1 : 1));
        if ((i / 16) % 2)
            d = v3_neg(d); // leaving through the corner instead
        k.d = d;           // not unit length: exact data matters more here
        k.o = v3_madd(corner, d, -4 * s);
    } else {
        box_rand(k, 1);
        Vec3 corner = v3(((i / 2) & 1) ? k.hi.x : k.lo.x, ((i / 4) & 1) ? k.hi.y : k.lo.y,
                         ((i / 8) & 1) ? k.hi.z : k.lo.z);
        k.o = v3_madd(corner, rand_unit(), box_size(k) * U(1, 10));
        k.d = v3_norm(v3_sub(corner, k.o));
    }
    return k;
}
static BoxCase bx_surface(long i)
{
    BoxCase k;
    box_rand(k, 1);
    double lo3[3] = {k.lo.x, k.lo.y, k.lo.z}, hi3[3] = {k.hi.x, k.hi.y, k.hi.z}, p[3];
    int ax = i % 3;
    for (int j = 0; j < 3; j++)
        p[j] = (j == ax) ? (((i / 3) % 2) ? hi3[j] : lo3[j]) : U(lo3[j], hi3[j]);
    k.o = v3(p[0], p[1], p[2]);
    k.d = rand_unit();
    return k;
}

// ---- transformed objects ----------------------------------------------------------

// A random affine transform as a scene writes it: scale (non-uniform, s times
// 0.2..5 per axis), then rotate (any angles), then translate (s times -3..3).
static Transform rand_xform(double s)
{
    Transform a, b, c;
    transform_scale(&a, v3(s * U(0.2, 5), s * U(0.2, 5), s * U(0.2, 5)));
    transform_rotate(&b, v3(U(-180, 180), U(-180, 180), U(-180, 180)));
    transform_compose(&a, &b);
    transform_translate(&c, v3_scale(rand_in(v3(-3, -3, -3), v3(3, 3, 3)), s));
    transform_compose(&a, &c);
    return a;
}

// The object-space ray (o, d) carried to world space through obj's forward
// matrix (rounded, as a scene's camera ray would be), direction unit length.
static void world_ray(const Object *obj, Vec3 *o, Vec3 *d)
{
    *o = matrix_point(&obj->trans->fwd, *o);
    *d = v3_norm(matrix_dir(&obj->trans->fwd, *d));
}

// ---- driver -------------------------------------------------------------------

template <class G> struct Family { const char *name; bool ordinary, needs_hits; long n; G gen; };

int main()
{
    auto t_start = std::chrono::steady_clock::now();
    Arena arena;
    arena_init(&arena);
    std::vector<Stats> all;

    const Family<SphereGen> sph_f[] = {
        {"random", true, true, 100000, sph_random}, {"grazing", false, true, 20000, sph_grazing},
        {"tangent", false, false, 4000, sph_tangent}, {"surface", true, true, 20000, sph_surface},
        {"far_1e6", true, true, 20000, sph_far},     {"tiny_1e-4", true, true, 20000, sph_tiny},
        {"huge_1e4", true, true, 20000, sph_huge},   {"axis", true, true, 12000, sph_axis},
    };
    for (const auto &f : sph_f) {
        Stats st{"sphere", f.name, f.ordinary, f.needs_hits};
        for (long i = 0; i < f.n; i++) {
            SphereCase k = f.gen(i);
            Object *obj = sphere_new(&arena, k.c, k.r);
            if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
            const Sphere *s = (const Sphere *)obj; // exact data as stored
            check_ray(obj, k.o, k.d, sphere_ref(qray_make(k.o, k.d, NULL), s->centre, s->radius), st);
        }
        all.push_back(st);
        arena_free(&arena);
        arena_init(&arena);
    }
    const Family<PlaneGen> pl_f[] = {
        {"random", true, true, 100000, pl_random}, {"grazing", false, true, 20000, pl_grazing},
        {"parallel", true, false, 12000, pl_parallel}, {"surface", true, false, 20000, pl_surface},
        {"far_1e6", true, true, 20000, pl_far},     {"tiny_1e-4", true, true, 20000, pl_tiny},
        {"huge_1e4", true, true, 20000, pl_huge},   {"axis", true, true, 3600, pl_axis},
    };
    for (const auto &f : pl_f) {
        Stats st{"plane", f.name, f.ordinary, f.needs_hits};
        for (long i = 0; i < f.n; i++) {
            PlaneCase k = f.gen(i);
            Object *obj = plane_new(&arena, k.n, k.dist);
            if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
            const Plane *p = (const Plane *)obj;
            check_ray(obj, k.o, k.d, plane_ref(qray_make(k.o, k.d, NULL), p->normal, p->dist), st);
        }
        all.push_back(st);
        arena_free(&arena);
        arena_init(&arena);
    }
    const Family<BoxGen> bx_f[] = {
        {"random", true, true, 100000, bx_random}, {"parallel", true, true, 24000, bx_parallel},
        {"edges", true, true, 24000, bx_edge},     {"corners", true, true, 24000, bx_corner},
        {"surface", true, true, 20000, bx_surface}, {"far_1e6", true, true, 20000, bx_far},
        {"tiny_1e-4", true, true, 20000, bx_tiny}, {"huge_1e4", true, true, 20000, bx_huge},
        {"axis", true, true, 12000, bx_axis},
    };
    for (const auto &f : bx_f) {
        Stats st{"box", f.name, f.ordinary, f.needs_hits};
        for (long i = 0; i < f.n; i++) {
            BoxCase k = f.gen(i);
            Object *obj = box_new(&arena, k.lo, k.hi);
            if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
            const Box *b = (const Box *)obj;
            check_ray(obj, k.o, k.d, box_ref(qray_make(k.o, k.d, NULL), b->lo, b->hi), st);
        }
        all.push_back(st);
        arena_free(&arena);
        arena_init(&arena);
    }
    // Transformed primitives: object_intersect maps the world ray by the
    // stored inverse; the exact reference maps it by the same matrix exactly.
    const double xs[3] = {1, 1e-4, 1e4};
    const char *xname[3] = {"xform", "xform_1e-4", "xform_1e4"};
    for (int prim = 0; prim < 3; prim++) {
        for (int si = 0; si < 3; si++) {
            Stats st{prim == 0 ? "sphere" : prim == 1 ? "plane" : "box", xname[si], true, true};
            for (long i = 0; i < 20000; i++) {
                Transform T = rand_xform(xs[si]);
                Object *obj;
                Vec3 o, d;
                if (prim == 0) {
                    SphereCase k = sph_random(i);
                    obj = sphere_new(&arena, k.c, k.r);
                    o = k.o, d = k.d;
                } else if (prim == 1) {
                    PlaneCase k = pl_random(i);
                    obj = plane_new(&arena, k.n, k.dist);
                    o = k.o, d = k.d;
                } else {
                    BoxCase k = bx_random(i);
                    obj = box_new(&arena, k.lo, k.hi);
                    o = k.o, d = k.d;
                }
                if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
                object_transform(&arena, obj, &T);
                if (!obj->trans) { fprintf(stderr, "object_transform set no transform\n"); return 99; }
                world_ray(obj, &o, &d);
                QRay q = qray_make(o, d, obj->trans);
                Ref R = prim == 0   ? sphere_ref(q, ((const Sphere *)obj)->centre, ((const Sphere *)obj)->radius)
                        : prim == 1 ? plane_ref(q, ((const Plane *)obj)->normal, ((const Plane *)obj)->dist)
                                    : box_ref(q, ((const Box *)obj)->lo, ((const Box *)obj)->hi);
                check_ray(obj, o, d, R, st);
            }
            all.push_back(st);
            arena_free(&arena);
            arena_init(&arena);
        }
    }
    arena_free(&arena);

    printf("exact check: povtrace intersections vs exact arithmetic (CGAL::Gmpq, MPFR %d bits)\n",
           (int)PREC);
    printf("pass: no missed/false hits outside the band; on ordinary families |dt|/t <= %.0e "
           "and normal angle <= %.0e rad\n", T_BOUND, NORMAL_BOUND);
    printf("%-7s %-10s %7s %8s %11s %11s %6s %6s %6s %6s  %s\n", "prim", "family", "rays", "hits",
           "max|dt|/t", "max_angle", "missed", "false", "band", "b_agr", "verdict");
    int failures = 0;
    long total = 0;
    for (const Stats &s : all) {
        bool ok = s.missed == 0 && s.falsehits == 0;
        if (s.ordinary)
            ok = ok && s.max_dt <= T_BOUND && s.max_ang <= NORMAL_BOUND;
        if (s.compared == 0 && s.needs_hits)
            ok = false; // a family that compared nothing proves nothing
        failures += !ok;
        total += s.rays;
        printf("%-7s %-10s %7ld %8ld %11.3e %11.3e %6ld %6ld %6ld %6ld  %s%s\n", s.prim.c_str(),
               s.fam.c_str(), s.rays, s.compared, s.max_dt, s.max_ang, s.missed, s.falsehits,
               s.band, s.band_agree, ok ? "PASS" : "FAIL", s.ordinary ? "" : " (t, angle reported only)");
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    printf("%ld rays in %.1f s; %d famil%s failed\n", total, secs, failures,
           failures == 1 ? "y" : "ies");
    return failures ? 1 : 0;
}
