// exact_ref.cpp — tests stage (CGAL exact check): the exact intersections of
// a ray (in rationals, CGAL::Gmpq) with the sphere, plane and box, as
// described in exact.h.
#include "exact.h"

#include <algorithm>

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
QRay qray_make(Vec3 o, Vec3 d, const Transform *T)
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
Ref sphere_ref(const QRay &qr, Vec3 c, double r)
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

Ref plane_ref(const QRay &qr, Vec3 n, double dist)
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

const Vec3 BOX_N[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

// Exact closed-box slab intersection; faces numbered 2*axis + (hi side).
Ref box_ref(const QRay &qr, Vec3 lo, Vec3 hi)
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
