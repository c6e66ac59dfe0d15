// exact_quartic.cpp — tests stage (CGAL exact check): poly_quartic_closed
// and poly_quartic_sturm (src/math/poly.c) against the exact real roots of
// the same double-coefficient quartic (exact_roots.h: Sturm over rationals,
// MPFR refinement).  A missed root is caught because the exact count is
// exact.
//
// Families: random simple roots (separated), random roots at scales 1e-6..1e6,
// wide root ranges (1e-6..1e6 in one polynomial), near-double roots (pairs
// 1e-3..1e-9 apart), near-real complex pairs (the quadratic factor's
// discriminant -1e-3..-1e-12), torus ray quartics as torus.c conditions
// them (ordinary, grazing, thin torus r/R <= 1e-3).
//
// The epsilon band.  Two real roots closer than SEP(r) = 2 sqrt(BAND_K eps
// M(r) / |p''(r)/2|) (M(r) = sum |c_i||r|^i, the rounding scale of p near
// r) cannot be told from a complex pair by any method working on the double
// coefficients: a relative perturbation BAND_K eps of them moves p by
// ~BAND_K eps M, which opens or closes such a pair.  Exact pairs that close
// and solver pairs that close (where the exact polynomial has none) are left
// out on both sides and the quartic counted in "band".  Outside the band,
// missed and false roots must be 0.  The error bound |dr|/|r| <= 1e-9
// applies to the families marked ordinary.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "exact_roots.h"

extern "C" {
#include "math/poly.h"
}
#include "math/vec.h"

static const double EPS = 2.220446049250313e-16;
static const double BAND_K = 1024;
static const double R_BOUND = 1e-9;

struct Stats {
    std::string fam, method;
    bool ordinary;
    long polys = 0, compared = 0, missed = 0, falsep = 0, band = 0;
    double max_err = 0;
};

static std::mt19937_64 rng(20261213);
static double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

static void from_roots(const double *r, int n, double lead, double *c)
{
    c[0] = lead;
    for (int i = 1; i <= n; i++)
        c[i] = 0;
    for (int k = 0; k < n; k++)
        for (int i = k + 1; i >= 1; i--)
            c[i] -= r[k] * c[i - 1];
}

// Close-pair separation threshold near x for quartic c.
static double sep_band(const double c[5], double x)
{
    double M = 0, ax = std::fabs(x);
    for (int i = 0; i <= 4; i++)
        M = M * ax + std::fabs(c[i]);
    // p''(x)/2 = 6 c0 x^2 + 3 c1 x + c2
    double h = std::fabs(6 * c[0] * x * x + 3 * c[1] * x + c[2]);
    return 2 * std::sqrt(BAND_K * EPS * M / std::max(h, 1e-300));
}

// Remove close pairs (in place); true if any were removed.
template <class T, class F> static bool drop_pairs(std::vector<T> &v, F tval, const double c[5])
{
    bool any = false;
    std::vector<bool> del(v.size(), false);
    for (size_t i = 0; i + 1 < v.size(); i++) {
        double a = tval(v[i]), b = tval(v[i + 1]);
        if (b - a <= sep_band(c, 0.5 * (a + b))) {
            del[i] = del[i + 1] = true;
            any = true;
        }
    }
    std::vector<T> w;
    for (size_t i = 0; i < v.size(); i++)
        if (!del[i])
            w.push_back(v[i]);
    v.swap(w);
    return any;
}

// The exact real roots (with multiplicity) of the double quartic c.
static std::vector<double> exact_quartic_roots(const double c[5])
{
    // Fujiwara bound, widened.
    double b = 0;
    for (int i = 1; i <= 4; i++)
        b = std::max(b, std::pow(std::fabs(c[i] / c[0]), 1.0 / i));
    b = 2.5 * b + 1e-300;
    QPoly qp;
    for (int i = 0; i <= 4; i++)
        qp.push_back(Q(c[i]));
    std::vector<ExactRoot> ex;
    exact_real_roots(qp, -b, b, ex);
    std::vector<double> want;
    for (const ExactRoot &r : ex)
        for (int m = 0; m < r.mult; m++)
            want.push_back(r.t());
    return want;
}

static void check(const double c[5], std::vector<double> want, Stats &st, bool sturm)
{
    st.polys++;
    double got[4];
    int n = sturm ? poly_quartic_sturm(c, -INFINITY, INFINITY, got)
                  : poly_quartic_closed(c, -INFINITY, INFINITY, got);
    std::vector<double> g(got, got + n);
    auto id = [](double x) { return x; };
    bool band = drop_pairs(want, id, c);
    band |= drop_pairs(g, id, c);
    if (band) {
        st.band++;
        // roots far from any dropped pair are still compared below when the
        // counts agree; otherwise nothing is concluded
        if (g.size() != want.size())
            return;
    }
    if (g.size() != want.size()) {
        if (getenv("EXACT_DEBUG"))
            fprintf(stderr, "%s/%s: %zu roots, exact %zu; c = %.17g %.17g %.17g %.17g %.17g\n",
                    st.fam.c_str(), st.method.c_str(), g.size(), want.size(), c[0], c[1], c[2], c[3], c[4]);
        if (g.size() < want.size())
            st.missed += want.size() - g.size();
        else
            st.falsep += g.size() - want.size();
        return;
    }
    for (size_t i = 0; i < g.size(); i++) {
        double e = std::fabs(g[i] - want[i]) / std::max(std::fabs(want[i]), 1e-300);
        if (getenv("EXACT_DEBUG") && e > R_BOUND)
            fprintf(stderr, "%s/%s: root %zu: %.17g exact %.17g\n", st.fam.c_str(), st.method.c_str(), i, g[i], want[i]);
        st.max_err = std::max(st.max_err, e);
        st.compared++;
    }
}

typedef void (*Gen)(double c[5]);

static void sort4(double *r) { std::sort(r, r + 4); }

static void g_random(double c[5])
{
    double r[4];
    for (;;) {
        for (int i = 0; i < 4; i++)
            r[i] = U(-10, 10);
        sort4(r);
        if (r[1] - r[0] > 0.1 && r[2] - r[1] > 0.1 && r[3] - r[2] > 0.1)
            break;
    }
    from_roots(r, 4, U(0.5, 2), c);
}
static void g_scaled(double c[5])
{
    g_random(c);
    double s = std::pow(10, U(-6, 6)), p = 1;
    for (int i = 1; i <= 4; i++) {
        p *= s;
        c[i] *= p;
    }
}
static void g_wide(double c[5])
{
    double r[4];
    for (int i = 0; i < 4; i++)
        r[i] = std::pow(10, U(-6, 6)) * (U(0, 1) < 0.5 ? -1 : 1);
    from_roots(r, 4, 1, c);
}
static void g_near_double(double c[5])
{
    double r[4];
    r[0] = U(-3, 3);
    r[1] = r[0] + std::pow(10, U(-9, -3));
    r[2] = U(-3, 3);
    r[3] = U(-3, 3);
    from_roots(r, 4, 1, c);
}
static void g_near_complex(double c[5])
{
    // (x^2 - 2 m x + m^2 + e)(x - a)(x - b), e small > 0: no real root near m
    double m = U(-3, 3), e = std::pow(10, U(-12, -3));
    double q[3] = {1, -2 * m, m * m + e};
    double a = U(-3, 3), b = U(-3, 3);
    double l[3] = {1, -(a + b), a * b};
    c[0] = 1;
    c[1] = q[1] + l[1];
    c[2] = q[2] + q[1] * l[1] + l[2];
    c[3] = q[2] * l[1] + q[1] * l[2];
    c[4] = q[2] * l[2];
}

// The quartic torus.c builds for a ray (o, d) and torus R, r.
static void torus_quartic(Vec3 o, Vec3 d, double R, double rm, double c[5])
{
    double dd = v3_len(d);
    Vec3 D = v3_scale(d, 1 / dd);
    double t0 = -v3_dot(o, d) / (dd * dd);
    Vec3 X = v3_scale(v3_madd(o, d, t0), 1 / R);
    double rho = rm / R, f = v3_dot(X, D), e = v3_dot(X, X) + 1 - rho * rho;
    double s = std::hypot(X.x, X.z), g = (s - 1) * (s - 1) + X.y * X.y - rho * rho;
    c[0] = 1;
    c[1] = 4 * f;
    c[2] = 4 * f * f + 2 * e - 4 * (D.x * D.x + D.z * D.z);
    c[3] = 4 * f * e - 8 * (X.x * D.x + X.z * D.z);
    c[4] = g * (g + 4 * s);
}
static Vec3 rand_unit()
{
    for (;;) {
        Vec3 v = v3(U(-1, 1), U(-1, 1), U(-1, 1));
        double l = v3_dot(v, v);
        if (l > 1e-4 && l <= 1)
            return v3_norm(v);
    }
}
static void torus_ray(double c[5], double rho_lo, double rho_hi, bool graze)
{
    double R = 1, rm = std::pow(10, U(std::log10(rho_lo), std::log10(rho_hi)));
    Vec3 o = v3_scale(rand_unit(), U(3, 10));
    Vec3 target;
    if (graze) {
        // a point at distance rm (1 +- 1e-9..1e-12) from the core circle,
        // the ray perpendicular to the tube's normal there
        double ph = U(0, 2 * M_PI), th = U(0, 2 * M_PI);
        Vec3 core = v3(std::cos(ph), 0, std::sin(ph));
        Vec3 nrm = v3_add(v3_scale(core, std::cos(th)), v3(0, std::sin(th), 0));
        double e = std::pow(10, U(-12, -9)) * (U(0, 1) < 0.5 ? -1 : 1);
        target = v3_madd(core, nrm, rm * (1 + e));
        Vec3 t1 = v3_norm(v3_cross(nrm, rand_unit()));
        o = v3_madd(target, t1, -U(3, 10));
    } else {
        double ph = U(0, 2 * M_PI);
        target = v3_madd(v3(std::cos(ph), 0, std::sin(ph)), rand_unit(), rm * U(0, 1.2));
    }
    torus_quartic(o, v3_norm(v3_sub(target, o)), R, rm, c);
}
static void g_torus(double c[5]) { torus_ray(c, 0.05, 0.9, false); }
static void g_torus_graze(double c[5]) { torus_ray(c, 0.05, 0.9, true); }
static void g_torus_thin(double c[5]) { torus_ray(c, 1e-6, 1e-3, false); }

int main(int argc, char **argv)
{
#ifdef __SANITIZE_ADDRESS__
    double scale = 0.05; // the sanitizer pass (test.sh) runs ~30x slower
#else
    double scale = 1.0;
#endif
    if (argc > 1)
        scale = atof(argv[1]); // polynomial-count multiplier
    auto t_start = std::chrono::steady_clock::now();
    struct Fam { const char *name; bool ordinary; long n; Gen gen; };
    const Fam fams[] = {
        {"random", true, 20000, g_random},         {"scaled", true, 10000, g_scaled},
        {"wide", false, 5000, g_wide},             {"near_double", false, 5000, g_near_double},
        {"near_complex", false, 5000, g_near_complex}, {"torus", true, 20000, g_torus},
        {"torus_graze", false, 5000, g_torus_graze}, {"torus_thin", true, 10000, g_torus_thin},
    };
    std::vector<Stats> all;
    for (const Fam &f : fams) {
        Stats sc{f.name, "closed", f.ordinary}, ss{f.name, "sturm", f.ordinary};
        long n = std::max(1L, (long)(f.n * scale));
        for (long i = 0; i < n; i++) {
            double c[5];
            f.gen(c);
            std::vector<double> want = exact_quartic_roots(c);
            check(c, want, sc, false);
            check(c, want, ss, true);
        }
        all.push_back(sc);
        all.push_back(ss);
    }
    printf("exact quartic check: poly_quartic_closed / poly_quartic_sturm vs exact roots "
           "(Sturm over Gmpq, MPFR %d bits)\n", (int)EXACT_PREC);
    printf("pass: no missed/false roots outside the band; ordinary families |dr|/|r| <= %.0e\n", R_BOUND);
    printf("%-13s %-7s %7s %8s %11s %6s %6s %6s  %s\n", "family", "method", "polys", "roots",
           "max|dr|/|r|", "missed", "false", "band", "verdict");
    int failures = 0;
    for (const Stats &s : all) {
        bool ok = s.missed == 0 && s.falsep == 0 && s.compared > 0;
        if (s.ordinary)
            ok = ok && s.max_err <= R_BOUND;
        failures += !ok;
        printf("%-13s %-7s %7ld %8ld %11.3e %6ld %6ld %6ld  %s%s\n", s.fam.c_str(), s.method.c_str(),
               s.polys, s.compared, s.max_err, s.missed, s.falsep, s.band, ok ? "PASS" : "FAIL",
               s.ordinary ? "" : " (error reported only)");
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    printf("%.1f s; %d failed\n", secs, failures);
    return failures ? 1 : 0;
}
