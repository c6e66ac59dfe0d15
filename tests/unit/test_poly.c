/* test_poly.c — tests stage: the polynomial root solvers of src/math/poly.c.
 *
 * Expected roots are known by construction: polynomials are built as
 * products of (x - r_i).  With dyadic roots of few bits the coefficients are
 * exact in double, so the expected roots are exact too; with random roots
 * the tolerance is the root's condition number times a few ulps
 * (|dr| <= K eps sum|c_i||r|^i / |p'(r)|, Wilkinson's bound for the root of
 * a polynomial whose coefficients are perturbed by eps relative). */
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

#include "math/poly.h"

static int failures, checks;

#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        checks++;                                                                                  \
        if (!(cond)) {                                                                             \
            failures++;                                                                            \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                                            \
            printf(__VA_ARGS__);                                                                   \
            printf("\n");                                                                          \
        }                                                                                          \
    } while (0)

/* Coefficients (highest first) of prod (x - r_i), i < n; leading coef lead. */
static void from_roots(const double *r, int n, double lead, double *c)
{
    c[0] = lead;
    for (int i = 1; i <= n; i++)
        c[i] = 0.0;
    for (int k = 0; k < n; k++)
        for (int i = k + 1; i >= 1; i--)
            c[i] -= r[k] * c[i - 1];
}

/* Wilkinson's condition bound for root x of c (degree n). */
static double root_tol(const double *c, int n, double x, double k)
{
    double s = 0.0, ax = fabs(x), d;
    for (int i = 0; i <= n; i++)
        s = s * ax + fabs(c[i]);
    poly_eval(c, n, x, &d);
    return k * DBL_EPSILON * s / fmax(fabs(d), DBL_MIN);
}

typedef int (*QuarticFn)(const double c[5], double lo, double hi, double roots[4]);

static const struct {
    const char *name;
    QuarticFn fn;
} methods[] = {{"closed", poly_quartic_closed}, {"sturm", poly_quartic_sturm}};

static unsigned long long rng = 88172645463325252ull;
static double urand(double a, double b)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return a + (b - a) * (double)(rng >> 11) / 9007199254740992.0;
}

static void test_quadratic(void)
{
    double r[2];
    int n = poly_solve_quadratic(1, -3, 2, r);
    CHECK(n == 2 && r[0] == 1 && r[1] == 2, "x^2-3x+2: n=%d %g %g", n, r[0], r[1]);
    /* Cancellation: roots 1e-8 and 1e8 (product 1, sum 1e8 + 1e-8). */
    n = poly_solve_quadratic(1, -(1e8 + 1e-8), 1, r);
    CHECK(n == 2 && fabs(r[0] - 1e-8) <= 4 * DBL_EPSILON * 1e-8 && fabs(r[1] - 1e8) <= 4 * DBL_EPSILON * 1e8,
          "cancelling quadratic: %.17g %.17g", r[0], r[1]);
    n = poly_solve_quadratic(1, 2, 1, r);
    CHECK(n == 2 && r[0] == -1 && r[1] == -1, "double root: n=%d %g %g", n, r[0], r[1]);
    n = poly_solve_quadratic(1, 0, 1, r);
    CHECK(n == 0, "x^2+1 has no real roots (n=%d)", n);
    n = poly_solve_quadratic(0, 2, -1, r);
    CHECK(n == 1 && r[0] == 0.5, "linear: n=%d %g", n, r[0]);
    CHECK(poly_solve_quadratic(0, 0, 1, r) == 0, "constant: no roots");
    /* b^2 ~ 4ac: (x - (1+2^-26))(x - (1-2^-26)) = x^2 - 2x + (1 - 2^-52),
     * exact coefficients, a discriminant of 2^-50 next to terms of 4. */
    double e = ldexp(1, -26);
    n = poly_solve_quadratic(1, -2, 1 - e * e, r);
    CHECK(n == 2 && fabs(r[0] - (1 - e)) <= 2 * DBL_EPSILON && fabs(r[1] - (1 + e)) <= 2 * DBL_EPSILON,
          "near-double quadratic: n=%d %.17g %.17g", n, r[0], r[1]);
}

static void test_cubic(void)
{
    double r[3], c[4];
    const double three[3] = {-2, 0.5, 3};
    from_roots(three, 3, 1, c);
    int n = poly_solve_cubic(c, r);
    CHECK(n == 3 && fabs(r[0] + 2) < 1e-14 && fabs(r[1] - 0.5) < 1e-14 && fabs(r[2] - 3) < 1e-14,
          "cubic three roots: n=%d %.17g %.17g %.17g", n, r[0], r[1], r[2]);
    double c1[4] = {2, 0, 2, -4}; /* 2(x - 1)(x^2 + x + 2) */
    n = poly_solve_cubic(c1, r);
    CHECK(n == 1 && fabs(r[0] - 1) < 1e-15, "cubic one root: n=%d %.17g", n, r[0]);
    double c2[4] = {0, 1, -3, 2};
    n = poly_solve_cubic(c2, r);
    CHECK(n == 2 && r[0] == 1 && r[1] == 2, "degenerate cubic: n=%d", n);
    /* scaled 1e9: roots -2e9, 1e9, 4e9 */
    const double big[3] = {-2e9, 1e9, 4e9};
    from_roots(big, 3, 1, c);
    n = poly_solve_cubic(c, r);
    CHECK(n == 3 && fabs(r[0] / -2e9 - 1) < 1e-14 && fabs(r[1] / 1e9 - 1) < 1e-14 && fabs(r[2] / 4e9 - 1) < 1e-14,
          "cubic 1e9: n=%d %.17g %.17g %.17g", n, r[0], r[1], r[2]);
}

/* Exact dyadic roots; both methods, several scales (powers of two keep the
 * coefficients exact). */
static void test_quartic_exact(void)
{
    const double sets[][4] = {{-3, -1, 0.5, 2}, {-0.25, 0.125, 1.5, 7}, {1, 2, 3, 4},
                              {-8, -4, 4, 8},   {0, 0.5, 0.75, 1},     {-1.5, -1.25, 3, 5}};
    const int scales[] = {0, -30, 30, -10, 10};
    for (size_t m = 0; m < 2; m++)
        for (size_t s = 0; s < sizeof sets / sizeof sets[0]; s++)
            for (size_t k = 0; k < sizeof scales / sizeof scales[0]; k++) {
                double want[4], c[5], r[4];
                for (int i = 0; i < 4; i++)
                    want[i] = ldexp(sets[s][i], scales[k]);
                from_roots(want, 4, 1, c);
                int n = methods[m].fn(c, -INFINITY, INFINITY, r);
                int ok = n == 4;
                double worst = 0;
                for (int i = 0; ok && i < 4; i++) {
                    double err = fabs(r[i] - want[i]);
                    double tol = 1e-12 * ldexp(8, scales[k]);
                    worst = fmax(worst, err / ldexp(1, scales[k]));
                    ok = err <= tol;
                }
                CHECK(ok, "%s quartic set %zu scale 2^%d: n=%d worst %.3g", methods[m].name, s,
                      scales[k], n, worst);
            }
}

/* Random simple roots: within the Wilkinson tolerance; no root missed. */
static void test_quartic_random(void)
{
    for (size_t m = 0; m < 2; m++) {
        int bad = 0, total = 0;
        double worst = 0;
        for (int it = 0; it < 20000; it++) {
            double want[4], c[5], r[4];
            double sc = pow(10, urand(-6, 6));
            for (int i = 0; i < 4; i++)
                want[i] = urand(-10, 10) * sc;
            /* sort */
            for (int i = 1; i < 4; i++)
                for (int j = i; j > 0 && want[j] < want[j - 1]; j--) {
                    double t = want[j];
                    want[j] = want[j - 1];
                    want[j - 1] = t;
                }
            /* skip clusters closer than 1e-3 of the scale (tested below) */
            int close = 0;
            for (int i = 1; i < 4; i++)
                close |= want[i] - want[i - 1] < 1e-3 * sc;
            if (close)
                continue;
            from_roots(want, 4, urand(0.5, 2), c);
            int n = methods[m].fn(c, -INFINITY, INFINITY, r);
            total++;
            if (n != 4) {
                bad++;
                continue;
            }
            for (int i = 0; i < 4; i++) {
                /* coefficient rounding (from_roots) + the solver: 256 ulps */
                double tol = root_tol(c, 4, want[i], 256);
                double e = fabs(r[i] - want[i]) / tol;
                worst = fmax(worst, e);
                if (e > 1)
                    bad++;
            }
        }
        CHECK(bad == 0, "%s: random quartics: %d bad of %d (worst err/tol %.3g)", methods[m].name, bad,
              total, worst);
        printf("  %s: %d random quartics, worst error / Wilkinson tolerance %.3g\n", methods[m].name,
               total, worst);
    }
}

/* Double and clustered roots, no real roots, interval restriction. */
static void test_quartic_hard(void)
{
    for (size_t m = 0; m < 2; m++) {
        const char *nm = methods[m].name;
        double c[5], r[4];
        /* (x-1)^2 (x-2)(x+3): the double root is found (within sqrt(eps)),
         * the simple ones to full precision, nothing else. */
        const double dbl[4] = {1, 1, 2, -3};
        from_roots(dbl, 4, 1, c);
        int n = methods[m].fn(c, -INFINITY, INFINITY, r);
        int near1 = 0, other = 0, has2 = 0, has3 = 0;
        for (int i = 0; i < n; i++) {
            if (fabs(r[i] - 1) < 1e-6)
                near1++;
            else if (fabs(r[i] - 2) < 1e-14)
                has2++;
            else if (fabs(r[i] + 3) < 1e-14)
                has3++;
            else
                other++;
        }
        CHECK(near1 >= 1 && has2 == 1 && has3 == 1 && other == 0,
              "%s double root: n=%d near1=%d has2=%d has3=%d other=%d", nm, n, near1, has2, has3, other);
        /* Clustered: 1 and 1 + 2^-20 separated. */
        const double cl[4] = {1, 1 + ldexp(1, -20), 2, 3};
        from_roots(cl, 4, 1, c);
        n = methods[m].fn(c, -INFINITY, INFINITY, r);
        CHECK(n == 4 && fabs(r[0] - 1) <= root_tol(c, 4, 1, 256) &&
                  fabs(r[1] - cl[1]) <= root_tol(c, 4, cl[1], 256),
              "%s cluster 2^-20: n=%d %.17g %.17g", nm, n, r[0], r[1]);
        /* No real roots: (x^2 + 1)(x^2 + 4). */
        double none[5] = {1, 0, 5, 0, 4};
        n = methods[m].fn(none, -INFINITY, INFINITY, r);
        CHECK(n == 0, "%s (x^2+1)(x^2+4): n=%d", nm, n);
        /* Two real, two complex: (x^2 + 1)(x - 1)(x - 3) = x^4 -4x^3 +4x^2 -4x +3. */
        double two[5] = {1, -4, 4, -4, 3};
        n = methods[m].fn(two, -INFINITY, INFINITY, r);
        CHECK(n == 2 && fabs(r[0] - 1) < 1e-14 && fabs(r[1] - 3) < 1e-14, "%s two real: n=%d", nm, n);
        /* Interval [0, 2.5] of roots -3, -1, 0.5, 2: two roots. */
        const double iv[4] = {-3, -1, 0.5, 2};
        from_roots(iv, 4, 1, c);
        n = methods[m].fn(c, 0, 2.5, r);
        CHECK(n == 2 && r[0] == 0.5 && r[1] == 2, "%s interval: n=%d", nm, n);
        /* Biquadratic (x^2-1)(x^2-4): odd coefficients zero. */
        double bq[5] = {1, 0, -5, 0, 4};
        n = methods[m].fn(bq, -INFINITY, INFINITY, r);
        CHECK(n == 4 && r[0] == -2 && r[1] == -1 && r[2] == 1 && r[3] == 2, "%s biquadratic: n=%d", nm, n);
        /* Huge coefficient range: roots 1e-7, 1, 1e3, 1e7. */
        const double rg[4] = {1e-7, 1, 1e3, 1e7};
        from_roots(rg, 4, 1, c);
        n = methods[m].fn(c, -INFINITY, INFINITY, r);
        int ok = n == 4;
        for (int i = 0; ok && i < 4; i++)
            ok = fabs(r[i] - rg[i]) <= root_tol(c, 4, rg[i], 256);
        CHECK(ok, "%s wide range 1e-7..1e7: n=%d %.17g %.17g %.17g %.17g", nm, n, r[0], r[1], r[2], r[3]);
        /* Leading coefficient zero: a cubic. */
        double cu[5] = {0, 1, -6, 11, -6};
        n = methods[m].fn(cu, -INFINITY, INFINITY, r);
        CHECK(n == 3 && fabs(r[0] - 1) < 1e-14 && fabs(r[1] - 2) < 1e-14 && fabs(r[2] - 3) < 1e-14,
              "%s degenerate quartic (cubic): n=%d", nm, n);
    }
    /* Sturm of higher degree: roots 1..6. */
    const double six[6] = {1, 2, 3, 4, 5, 6};
    double c6[7], r6[6];
    c6[0] = 1;
    for (int i = 1; i <= 6; i++)
        c6[i] = 0;
    for (int k = 0; k < 6; k++)
        for (int i = k + 1; i >= 1; i--)
            c6[i] -= six[k] * c6[i - 1];
    int n = poly_sturm_roots(c6, 6, -INFINITY, INFINITY, r6);
    int ok = n == 6;
    for (int i = 0; ok && i < 6; i++)
        ok = fabs(r6[i] - six[i]) < 1e-11;
    CHECK(ok, "sturm degree 6: n=%d", n);
}

/* poly_quartic_first: the max least roots of poly_quartic_sturm's list over
 * the same interval, the same values (the pieces are the same; the search
 * only stops early), on quartics with dyadic roots (simple, a double root,
 * two pairs) and random intervals, some starting or ending on a root; and
 * nothing for max < 1 or an empty interval. */
static void test_quartic_first(void)
{
    static const double sets[][4] = {
        {-1.5, -0.25, 0.5, 2.0}, {0.75, 0.75, -2.0, 3.0}, {-1.0, -1.0, 1.0, 1.0}, {0.125, 0.25, 0.375, 0.5}};
    int bad = 0, tried = 0;
    for (int si = 0; si < 4; si++) {
        double c[5];
        from_roots(sets[si], 4, 1.0, c);
        for (int k = 0; k < 400; k++) {
            double lo = urand(-3.0, 3.0), hi = lo + urand(0.0, 6.0);
            if (k % 4 == 1)
                lo = sets[si][k / 4 % 4]; /* an end on a root */
            if (k % 4 == 2)
                hi = sets[si][k / 4 % 4];
            double all[4], first[4];
            int na = poly_quartic_sturm(c, lo, hi, all);
            for (int max = 1; max <= 4; max++) {
                int nf = poly_quartic_first(c, lo, hi, max, first);
                bool ok = nf == (na < max ? na : max);
                for (int i = 0; ok && i < nf; i++)
                    ok = first[i] == all[i];
                tried++;
                if (!ok) {
                    bad++;
                    if (bad <= 3)
                        printf("  first: set %d [%.17g, %.17g] max %d: %d of %d roots\n", si, lo, hi, max, nf, na);
                }
            }
        }
    }
    CHECK(bad == 0, "poly_quartic_first differs from poly_quartic_sturm in %d of %d queries", bad, tried);
    double c[5], r[4];
    from_roots(sets[0], 4, 1.0, c);
    CHECK(poly_quartic_first(c, -3, 3, 0, r) == 0, "max 0 gives no root");
    CHECK(poly_quartic_first(c, 1, -1, 2, r) == 0, "an empty interval gives no root");
    int n = poly_quartic_first(c, -3, 3, 1, r);
    CHECK(n == 1 && r[0] == -1.5, "least root of (x+1.5)(x+.25)(x-.5)(x-2): n=%d %.17g", n, r[0]);
    n = poly_quartic_first(c, -1.0, 3, 2, r);
    CHECK(n == 2 && r[0] == -0.25 && r[1] == 0.5, "two least from -1: n=%d %.17g %.17g", n, r[0], r[1]);
    from_roots(sets[1], 4, 1.0, c);
    n = poly_quartic_first(c, 0, 3, 1, r);
    CHECK(n == 1 && fabs(r[0] - 0.75) < 1e-7, "a double root is the least: n=%d %.17g", n, r[0]);
}

int main(void)
{
    test_quadratic();
    test_cubic();
    test_quartic_exact();
    test_quartic_random();
    test_quartic_hard();
    test_quartic_first();
    printf("test_poly: %d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
