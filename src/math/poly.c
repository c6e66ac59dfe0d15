/* poly.c — math stage: real polynomial roots (quadratic, cubic, quartic in
 * closed form, the quartic by derivative isolation, Sturm sequences for any
 * degree up to POLY_MAX_DEGREE).
 *
 * Methods and their sources:
 *  - quadratic: q = -(b + sign(b) sqrt(D))/2, roots q/a and c/q, so neither
 *    root is a difference of nearly equal numbers (Press et al., Numerical
 *    Recipes, 3rd ed., §5.6); D = b^2 - 4ac is formed with fused
 *    multiply-adds so that it is exact to a few ulps even when b^2 ~ 4ac
 *    (W. Kahan, "On the Cost of Floating-Point Computation Without
 *    Extra-Precise Arithmetic", 2004);
 *  - cubic: the trigonometric form for three real roots, Cardano's formula
 *    with the sign chosen against cancellation otherwise (Numerical Recipes,
 *    §5.6), then Newton polish;
 *  - quartic, closed form: Ferrari's method — depress the quartic
 *    (x = y - a/4), take the largest root m of the resolvent cubic
 *    m^3 + p m^2 + (p^2/4 - r) m - q^2/8 = 0, and split into two quadratics
 *    y^2 -+ sqrt(2m) y + (p/2 + m +- q/(2 sqrt(2m))) (Abramowitz & Stegun,
 *    Handbook of Mathematical Functions, 3.8.3);
 *  - quartic, `sturm`: derivative isolation (G. E. Collins and R. Loos,
 *    "Polynomial real root isolation by differentiation", SYMSAC 1976):
 *    p'' is a quadratic, solved in closed form; p' is monotone between its
 *    roots, so each piece with a sign change holds one root of p'; p is
 *    monotone between those, so each piece with a sign change holds one
 *    root of p.  Each root is then located by Newton steps safeguarded by
 *    bisection (Numerical Recipes §9.4, "rtsafe").  This decides the roots
 *    exactly as far as the signs of p at the piece ends are right, which is
 *    where a floating-point Sturm count goes wrong first (see below);
 *  - Sturm (any degree): Sturm's theorem (the number of distinct real roots
 *    in (a, b] is V(a) - V(b), V the sign changes of the sequence p, p',
 *    -rem, ...), bisection until each interval isolates one root, then
 *    rtsafe.
 *
 * Guards (each where the plain method fails):
 *  - every polynomial is first made monic and rescaled, x = s y with s a
 *    power of two at or above Fujiwara's root bound max |c_i/c_0|^(1/i)
 *    (M. Fujiwara, Tohoku Math. J. 10, 1916), so that the coefficients are
 *    O(1) and the scaling is exact: without it a huge coefficient range
 *    (far-away rays, thin tori) overflows a^4 or underflows d;
 *  - every closed-form root is polished by Newton steps on the original
 *    polynomial, accepted only while |p| decreases: Ferrari's formulas lose
 *    up to half the digits near a double root and when the resolvent root
 *    is ill-conditioned, and the polish restores simple roots to full
 *    precision;
 *  - when the roots span more than QUARTIC_RANGE_GUARD in magnitude, the
 *    small roots are taken from the reciprocal quartic (roots 1/x), where
 *    they are the large, well-computed ones: Ferrari alone loses them;
 *    roots of a middle scale, lost by both, are recovered by deflating the
 *    quartic by the roots found, and every candidate must be a root of the
 *    original to within rounding (QUARTIC_RESID_EPS);
 *  - a pair of close roots across which p does not change sign, with p
 *    above its rounding between them, is a complex pair that rounding made
 *    real: dropped (drop_false_pairs);
 *  - a split quadratic with a discriminant negative by no more than its own
 *    rounding (QUARTIC_DISC_EPS) is treated as a double root: a grazing ray
 *    is then reported as touching rather than lost (callers at a tangency
 *    see two equal roots);
 *  - the Sturm remainders drop leading coefficients within STURM_ZERO_EPS
 *    of the rounding of the terms that formed them (they are noise: keeping
 *    them makes the sequence's degree, hence the root count, wrong); the
 *    test is relative per coefficient, so a legitimately small coefficient
 *    (clustered roots, a wide root range) is kept;
 *  - an isolated root without a sign change (even multiplicity, or a pair
 *    closer than the rounding) is located by bisection on the Sturm count
 *    itself, which needs no sign change, and kept only if p is zero there to
 *    within rounding (QUARTIC_RESID_EPS): near a double root the floating
 *    sequence can miscount, and the count alone would report a root that
 *    is not there;
 *  - the floating-point Sturm count is wrong when roots cluster more
 *    tightly than about sqrt(eps) (the sequence's last members are then of
 *    the size of their own rounding: a thin torus has root pairs 1e-6
 *    apart), which is why the quartic is isolated by its monotone pieces
 *    instead: a critical point where p is zero within rounding is a double
 *    root (quartic_isolate), and a root of p'' where p' is zero within
 *    rounding is kept as a critical point (cubic_isolate).  (Before, the
 *    quartic's Sturm roots were checked against those pieces, which then
 *    decided every root anyway: the Sturm sequence was 60 % of the work.) */
#include "math/poly.h"
#include "math/vec.h"

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* Newton polish steps after a closed-form root (each halves the number of
 * wrong digits of a simple root; 4 take a 1e-4 start to full precision). */
#define POLY_POLISH_STEPS 4

/* Quadratic discriminant: the plain b^2 - 4ac is used when it is at least
 * 1/8 of b^2 + |4ac| (relative error then <= 8 ulps' worth, ~1e-15);
 * closer cancellation takes the fma path. */
#define QUAD_CANCEL 8.0
/* A split quadratic's discriminant within this relative distance of zero is
 * rounding noise of Ferrari's coefficients: treat it as a double root. */
#define QUARTIC_DISC_EPS (64 * DBL_EPSILON)
/* A cubic with |R^2 - Q^3| below this fraction of R^2 + |Q^3| has a double
 * root (the Cardano branch then also returns it). */
#define CUBIC_DOUBLE_EPS (16 * DBL_EPSILON)
/* Root-magnitude ratio above which the closed-form quartic also solves the
 * reciprocal quartic for its small roots (Ferrari loses about
 * log10(ratio) digits of the smallest root: at 1e3 that is still 1e-13). */
#define QUARTIC_RANGE_GUARD 1e3
/* A polished root's residual |p(x)| may be this multiple of the rounding
 * bound eps sum |c_i| |x|^i (a root of a multiple pair stalls above 1). */
#define QUARTIC_RESID_EPS (64 * DBL_EPSILON)
/* Consecutive closed-form roots closer than this (relative to the scale of
 * the roots) are checked for a sign change of p between them. */
#define QUARTIC_PAIR_CHECK 1e-3
/* Two candidate roots this close (relative) are the same root. */
#define QUARTIC_SAME_ROOT 1e-6
/* A Sturm remainder coefficient below this multiple of the rounding of the
 * terms summed into it is noise (see the file comment). */
#define STURM_ZERO_EPS (4 * DBL_EPSILON)
/* Bisection stops when an interval is this narrow relative to its ends: it
 * then holds a cluster no double can separate. */
#define STURM_WIDTH_EPS (4 * DBL_EPSILON)
/* Iteration caps (bisection halves the width: 2100 steps cover the whole
 * double range; Newton-bisection converges long before its cap). */
#define STURM_MAX_DEPTH 2100
#define RTSAFE_MAX_ITER 200

double poly_eval(const double *c, int n, double x, double *deriv)
{
    double p = c[0], dp = 0.0;
    for (int i = 1; i <= n; i++) {
        dp = dp * x + p;
        p = p * x + c[i];
    }
    if (deriv)
        *deriv = dp;
    return p;
}

static void sort_roots(double *r, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && r[j] < r[j - 1]; j--) {
            double t = r[j];
            r[j] = r[j - 1];
            r[j - 1] = t;
        }
}

/* Newton steps on c (degree n) from x, each kept only if it lowers |p|. */
static double polish_root(const double *c, int n, double x)
{
    double d, f = poly_eval(c, n, x, &d);
    for (int i = 0; i < POLY_POLISH_STEPS && f != 0.0 && d != 0.0; i++) {
        double xn = x - f / d, dn;
        double fn = poly_eval(c, n, xn, &dn);
        if (!(fabs(fn) < fabs(f)))
            break;
        x = xn;
        f = fn;
        d = dn;
    }
    return x;
}

/* floor(a / b) for b > 0 (C's division truncates toward zero). */
static inline int floor_div(int a, int b)
{
    int q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

/* Binary exponent E of a finite v > 0 (v = m 2^E, 1 <= m < 2), read from
 * its bits; subnormals through ilogb(). */
static inline int binary_exponent(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    int field = (int)((u >> 52) & 0x7ff);
    return field ? field - 1023 : ilogb(v);
}

/* The scale of poly_normalise for c (degree n, c[0] != 0): 2^(E + 1) for E
 * the binary exponent of the Fujiwara-like bound max |c_i / c_0|^(1/i).
 * That exponent is max floor(E_i / i), E_i the exponent of |c_i / c_0| (v =
 * m 2^E with 1 <= m < 2 gives v^(1/i) = m^(1/i) 2^(E/i) and 1 <=
 * m^(1/i) 2^(E/i - floor(E/i)) < 2), so no root is taken: cbrt, frexp and
 * ldexp were a fifth of a torus render.  1 when every c_i (i > 0) is zero
 * or one ratio is not finite.  Inline, so that with a constant n the loop
 * unrolls and the divisions by i become shifts and multiplications (the
 * generic loop was 10 % of a torus render). */
static inline double normalise_scale(const double *c, int n)
{
    bool any = false;
    int eb = 0;
#pragma GCC unroll 8
    for (int i = 1; i <= n; i++) {
        double v = fabs(c[i] / c[0]);
        if (!(v > 0.0))
            continue;
        if (!isfinite(v))
            return 1.0;
        int e = floor_div(binary_exponent(v), i);
        if (!any || e > eb)
            eb = e;
        any = true;
    }
    if (!any)
        return 1.0;
    int e = eb + 1;
    if (e >= -1022 && e <= 1023) {
        uint64_t u = (uint64_t)(e + 1023) << 52;
        double s;
        memcpy(&s, &u, sizeof s);
        return s;
    }
    return ldexp(1.0, e);
}

/* m (monic, degree n) describing q(y) = p(s y) / (c0 s^n), for c[0] != 0
 * and s = normalise_scale(c, n). */
static inline void normalise_fill(const double *c, int n, double s, double *m)
{
    double sp = 1.0;
    m[0] = 1.0;
    for (int i = 1; i <= n; i++) {
        sp *= s;
        m[i] = (c[i] / c[0]) / sp;
    }
}

/* Lower the degree past zero leading coefficients; copy into m (monic) and
 * rescale: m describes q(y) = p(s y) / (c0 s^n), with s a power of two
 * (normalise_scale).  Returns the degree (-1: the zero polynomial), *s the
 * scale.  The usual case, c[0] != 0, is inlined with the constant degree. */
static int normalise_lowered(const double *c, int n, double *m, double *s)
{
    int k = 0;
    while (k <= n && c[k] == 0.0)
        k++;
    int deg = n - k;
    *s = 1.0;
    if (deg < 0)
        return -1;
    *s = normalise_scale(c + k, deg);
    normalise_fill(c + k, deg, *s, m);
    return deg;
}

static inline int poly_normalise(const double *c, int n, double *m, double *s)
{
    if (c[0] == 0.0)
        return normalise_lowered(c, n, m, s);
    *s = normalise_scale(c, n);
    normalise_fill(c, n, *s, m);
    return n;
}

int poly_solve_quadratic(double a, double b, double c, double roots[2])
{
    if (a == 0.0) {
        if (b == 0.0)
            return 0;
        roots[0] = -c / b;
        return 1;
    }
    /* D = b^2 - 4ac.  Rounded plainly, D carries an error of a few ulps of
     * b^2 + |4ac|; that is a relative error below 1e-15 unless the two
     * terms nearly cancel (|D| < (b^2 + |4ac|) / QUAD_CANCEL), and only
     * then are the product errors recovered by fma (a libm call on
     * x86-64 without -mfma, so not paid on every ray). */
    double w = 4.0 * a * c, bb = b * b;
    double D = bb - w;
    if (fabs(D) * QUAD_CANCEL < bb + fabs(w)) {
        double e = fma(-4.0 * a, c, w);
        D = fma(b, b, -w) + e;
    }
    if (D < 0.0)
        return 0;
    double q = -0.5 * (b + copysign(sqrt(D), b));
    if (q == 0.0) { /* b = 0 and D = 0: c = 0 as well */
        roots[0] = roots[1] = 0.0;
        return 2;
    }
    double r0 = q / a, r1 = c / q;
    roots[0] = pt_fmin(r0, r1);
    roots[1] = pt_fmax(r0, r1);
    return 2;
}

/* Monic cubic y^3 + a y^2 + b y + c, coefficients O(1). */
static int cubic_monic(double a, double b, double c, double r[3])
{
    double Q = (a * a - 3.0 * b) / 9.0;
    double R = (2.0 * a * a * a - 9.0 * a * b + 27.0 * c) / 54.0;
    double R2 = R * R, Q3 = Q * Q * Q;
    double a3 = a / 3.0;
    if (R2 < Q3) {
        double th = acos(R / sqrt(Q3));
        double sq = -2.0 * sqrt(Q);
        r[0] = sq * cos(th / 3.0) - a3;
        r[1] = sq * cos((th + 2.0 * M_PI) / 3.0) - a3;
        r[2] = sq * cos((th - 2.0 * M_PI) / 3.0) - a3;
        return 3;
    }
    double A = -copysign(cbrt(fabs(R) + sqrt(R2 - Q3)), R);
    double B = A != 0.0 ? Q / A : 0.0;
    r[0] = A + B - a3;
    if (R2 - Q3 <= CUBIC_DOUBLE_EPS * (R2 + fabs(Q3))) {
        r[1] = -0.5 * (A + B) - a3;
        return 2;
    }
    return 1;
}

int poly_solve_cubic(const double c[4], double roots[3])
{
    double m[4], s;
    int deg = poly_normalise(c, 3, m, &s);
    int n;
    if (deg < 3) {
        if (deg == 2)
            n = poly_solve_quadratic(1.0, m[1], m[2], roots);
        else if (deg == 1)
            n = (roots[0] = -m[1], 1);
        else
            n = 0;
    } else {
        n = cubic_monic(m[1], m[2], m[3], roots);
    }
    for (int i = 0; i < n; i++)
        roots[i] = polish_root(c, 3, roots[i] * s);
    sort_roots(roots, n);
    return n;
}

/* The largest real root of the monic cubic x^3 + c[1] x^2 + c[2] x + c[3]
 * (Ferrari's resolvent: it has one when q != 0), 0 when rounding left none:
 * the same value as the last of poly_solve_cubic's sorted roots, without
 * the work on roots that cannot be the largest.  Of the trigonometric
 * form's three roots sq cos((th + 2 k pi) / 3) - a/3 (sq < 0, th in
 * [0, pi]) the one with k = 0 is the least (cos >= 1/2), and it meets the
 * k = -1 root only at th = pi, where the k = 1 root is 3 sqrt(Q) above
 * both: the largest polished root is that of k = 1 or k = -1, and both are
 * polished and compared as before.  Cardano's branch has one root, or two
 * at a double root. */
static double resolvent_largest(const double c[4])
{
    double m[4], s;
    poly_normalise(c, 3, m, &s);
    double a = m[1], b = m[2], cc = m[3], r[2];
    int n;
    double Q = (a * a - 3.0 * b) / 9.0;
    double R = (2.0 * a * a * a - 9.0 * a * b + 27.0 * cc) / 54.0;
    double R2 = R * R, Q3 = Q * Q * Q;
    double a3 = a / 3.0;
    if (R2 < Q3) {
        double th = acos(R / sqrt(Q3));
        double sq = -2.0 * sqrt(Q);
        r[0] = sq * cos((th + 2.0 * M_PI) / 3.0) - a3;
        r[1] = sq * cos((th - 2.0 * M_PI) / 3.0) - a3;
        n = 2;
    } else {
        double A = -copysign(cbrt(fabs(R) + sqrt(R2 - Q3)), R);
        double B = A != 0.0 ? Q / A : 0.0;
        r[0] = A + B - a3;
        n = 1;
        if (R2 - Q3 <= CUBIC_DOUBLE_EPS * (R2 + fabs(Q3))) {
            r[1] = -0.5 * (A + B) - a3;
            n = 2;
        }
    }
    double top = polish_root(c, 3, r[0] * s);
    if (n == 2)
        top = pt_fmax(top, polish_root(c, 3, r[1] * s));
    return top;
}

/* Roots of y^2 + b y + c with the near-double-root guard of the file
 * comment (mag: the size of the terms that produced b and c). */
static int split_quadratic(double b, double c, double mag, double r[2])
{
    int n = poly_solve_quadratic(1.0, b, c, r);
    if (n == 0 && b * b - 4.0 * c >= -QUARTIC_DISC_EPS * (b * b + 4.0 * fabs(c) + mag)) {
        r[0] = r[1] = -0.5 * b;
        n = 2;
    }
    return n;
}

/* Roots of the monic scaled quartic y^4 + a y^3 + b y^2 + c y + d. */
static int quartic_monic(double a, double b, double c, double d, double r[4])
{
    double a2 = a * a;
    double p = b - 0.375 * a2;
    double q = c - 0.5 * a * b + 0.125 * a2 * a;
    double rr = d - 0.25 * a * c + 0.0625 * a2 * b - 0.01171875 * a2 * a2;
    double shift = -0.25 * a;
    double mag = fabs(b) + fabs(c) + fabs(d) + a2 * (1.0 + fabs(b)) + a2 * a2;
    int n = 0;
    if (fabs(q) <= DBL_EPSILON * mag) {
        /* Biquadratic: y^2 = w, w^2 + p w + r = 0. */
        double w[2];
        int nw = split_quadratic(p, rr, mag, w);
        for (int i = 0; i < nw; i++) {
            if (w[i] >= 0.0) {
                double z = sqrt(w[i]);
                r[n++] = z + shift;
                r[n++] = -z + shift;
            }
        }
        return n;
    }
    double rc[4] = {1.0, p, 0.25 * p * p - rr, -0.125 * q * q};
    double mm = resolvent_largest(rc);
    if (!(mm > 0.0))
        mm = DBL_MIN; /* q != 0 guarantees a positive root; rounding lost it */
    double s2 = sqrt(2.0 * mm);
    double h = 0.5 * p + mm, g = q / (2.0 * s2);
    double z[2];
    int nz = split_quadratic(-s2, h + g, mag, z);
    for (int i = 0; i < nz; i++)
        r[n++] = z[i] + shift;
    nz = split_quadratic(s2, h - g, mag, z);
    for (int i = 0; i < nz; i++)
        r[n++] = z[i] + shift;
    return n;
}

/* Is x a root of c (degree n) to within the rounding of evaluating c? */
static bool is_root(const double *c, int n, double x)
{
    double mag = 0.0, ax = fabs(x);
    for (int i = 0; i <= n; i++)
        mag = mag * ax + fabs(c[i]);
    return fabs(poly_eval(c, n, x, NULL)) <= QUARTIC_RESID_EPS * mag;
}

/* Roots of a middle scale can be lost by both solves: divide out the k
 * roots found (smallest first: forward deflation is stable in that order,
 * Numerical Recipes §9.5) and solve what is left; keep what is a root of c.
 * Returns the new count. */
static int deflate_rest(const double c[5], double r[4], int k)
{
    if (k == 0 || k == 4)
        return k;
    double q[5], found[4];
    for (int i = 0; i < k; i++)
        found[i] = r[i];
    for (int i = 1; i < k; i++) /* by increasing magnitude */
        for (int j = i; j > 0 && fabs(found[j]) < fabs(found[j - 1]); j--) {
            double t = found[j];
            found[j] = found[j - 1];
            found[j - 1] = t;
        }
    for (int i = 0; i <= 4; i++)
        q[i] = c[i];
    int deg = 4;
    for (int i = 0; i < k; i++) { /* q /= (x - found[i]), remainder dropped */
        for (int j = 1; j < deg; j++)
            q[j] += found[i] * q[j - 1];
        deg--;
    }
    double x[2];
    int nx = 0;
    if (deg == 1 && q[0] != 0.0)
        x[nx++] = -q[1] / q[0];
    else if (deg == 2)
        nx = poly_solve_quadratic(q[0], q[1], q[2], x);
    for (int i = 0; i < nx && k < 4; i++) {
        double y = polish_root(c, 4, x[i]);
        if (is_root(c, 4, y))
            r[k++] = y;
    }
    return k;
}

/* Near-double guard of the closed form: two close roots r1 < r2 of a real
 * pair have p(mid) of the opposite sign to p just outside them.  When
 * Ferrari's rounded split quadratic reports a pair where p keeps its sign
 * (a complex pair close to the axis: a ray just missing a torus), and
 * |p(mid)| is above the rounding, the pair is dropped.  r is sorted here;
 * returns the new count. */
static int drop_false_pairs(const double c[5], double *r, int n, double scale)
{
    sort_roots(r, n);
    for (int i = 0; i + 1 < n; i++) {
        double g = r[i + 1] - r[i];
        if (!(g <= QUARTIC_PAIR_CHECK * pt_fmax(scale, fabs(r[i]))))
            continue;
        double mid = 0.5 * (r[i] + r[i + 1]);
        double fm = poly_eval(c, 4, mid, NULL);
        double fo0 = poly_eval(c, 4, r[i] - g, NULL), fo1 = poly_eval(c, 4, r[i + 1] + g, NULL);
        bool same = (fm < 0.0) == (fo0 < 0.0) && (fm < 0.0) == (fo1 < 0.0);
        if (same && g > 0.0 && !is_root(c, 4, mid)) {
            for (int j = i; j + 2 < n; j++)
                r[j] = r[j + 2];
            n -= 2;
            i--;
        }
    }
    return n;
}

/* Ferrari on c (degree 4, c[0] != 0, c[4] != 0) given m and scale from
 * poly_normalise(c): roots polished on c. */
static int quartic_ferrari(const double c[5], const double m[5], double scale, double r[4])
{
    int n = quartic_monic(m[1], m[2], m[3], m[4], r);
    for (int i = 0; i < n; i++)
        r[i] = polish_root(c, 4, r[i] * scale);
    return n;
}

int poly_quartic_closed(const double c[5], double lo, double hi, double roots[4])
{
    double m[5], s, r[4];
    int deg = poly_normalise(c, 4, m, &s);
    int n = 0;
    if (deg == 4 && c[4] != 0.0) {
        n = quartic_ferrari(c, m, s, r);
        /* Range guard: the reciprocal quartic's scale sr bounds 1/|x|, so
         * s * sr ~ the ratio of the largest to the smallest root.  Ferrari's
         * small roots come from differences of large terms when that ratio is
         * big; the reciprocal (roots 1/x) gets them as its large roots. */
        const double rc[5] = {c[4], c[3], c[2], c[1], c[0]};
        double sr = normalise_scale(rc, 4); /* rc[0] = c[4] != 0 */
        if (s * sr > QUARTIC_RANGE_GUARD) {
            double rm[5], rr[4];
            normalise_fill(rc, 4, sr, rm);
            int nr = quartic_ferrari(rc, rm, sr, rr);
            /* Keep the candidates of either solve that are roots to within
             * rounding; a reciprocal root already found directly is dropped. */
            int k = 0;
            for (int i = 0; i < n; i++)
                if (is_root(c, 4, r[i]))
                    r[k++] = r[i];
            int na = k;
            for (int i = 0; i < nr && k < 4; i++) {
                if (rr[i] == 0.0)
                    continue;
                double x = polish_root(c, 4, 1.0 / rr[i]);
                bool dup = false;
                for (int j = 0; j < na; j++)
                    dup |= fabs(x - r[j]) <= QUARTIC_SAME_ROOT * fabs(x);
                if (!dup && is_root(c, 4, x))
                    r[k++] = x;
            }
            n = deflate_rest(c, r, k);
        }
    } else if (deg == 4) {
        /* x = 0 is a root: x (c0 x^3 + c1 x^2 + c2 x + c3). */
        n = poly_solve_cubic(c, r);
        r[n++] = 0.0;
    } else if (deg >= 1) {
        /* Leading zeros: a cubic or lower in c[4 - deg ..]. */
        double cc[4] = {0, 0, 0, 0};
        for (int i = 0; i <= deg; i++)
            cc[3 - deg + i] = c[4 - deg + i];
        n = poly_solve_cubic(cc, r);
    }
    n = drop_false_pairs(c, r, n, s);
    int k = 0;
    for (int i = 0; i < n; i++)
        if (r[i] >= lo && r[i] <= hi)
            roots[k++] = r[i];
    sort_roots(roots, k);
    return k;
}

/* ---- Sturm sequences ------------------------------------------------------ */

typedef struct SturmPoly {
    double c[POLY_MAX_DEGREE + 1]; /* highest first */
    int n;                          /* degree */
} SturmPoly;

/* Remainder of u / v into r (degree < v's).  Each coefficient's rounding
 * is bounded by tracking the size of the terms summed into it; leading
 * coefficients within STURM_ZERO_EPS of that size are noise and dropped. */
static void poly_remainder(const SturmPoly *u, const SturmPoly *v, SturmPoly *r)
{
    double w[POLY_MAX_DEGREE + 1], mag[POLY_MAX_DEGREE + 1];
    for (int i = 0; i <= u->n; i++) {
        w[i] = u->c[i];
        mag[i] = fabs(w[i]);
    }
    for (int k = 0; k + v->n <= u->n; k++) {
        double f = w[k] / v->c[0];
        /* f inherits w[k]'s relative uncertainty mag[k] / |w[k]|. */
        double grow = w[k] != 0.0 ? pt_fmax(1.0, mag[k] / fabs(w[k])) : 1.0;
        w[k] = 0.0;
        for (int j = 1; j <= v->n; j++) {
            w[k + j] -= f * v->c[j];
            mag[k + j] += fabs(f * v->c[j]) * grow;
        }
    }
    /* The remainder occupies w[u->n - v->n + 1 .. u->n]. */
    int start = u->n - v->n + 1;
    while (start <= u->n && fabs(w[start]) <= STURM_ZERO_EPS * mag[start])
        start++;
    r->n = u->n - start;
    for (int i = 0; i <= r->n; i++)
        r->c[i] = w[start + i];
}

/* Build p, p', -rem, ... ; each member scaled to |leading| = 1 (a positive
 * factor does not change signs).  Returns the number of members. */
static int sturm_build(const double *m, int n, SturmPoly *seq)
{
    seq[0].n = n;
    for (int i = 0; i <= n; i++)
        seq[0].c[i] = m[i];
    seq[1].n = n - 1;
    for (int i = 0; i < n; i++)
        seq[1].c[i] = m[i] * (n - i) / n;
    int k = 2;
    while (seq[k - 1].n > 0 && k <= n) {
        SturmPoly r;
        poly_remainder(&seq[k - 2], &seq[k - 1], &r);
        if (r.n < 0)
            break; /* exact divisor: p has multiple roots; the sequence ends */
        double l = fabs(r.c[0]);
        for (int i = 0; i <= r.n; i++)
            seq[k].c[i] = -r.c[i] / l;
        seq[k].n = r.n;
        k++;
    }
    return k;
}

static int sturm_changes(const SturmPoly *seq, int ns, double x)
{
    int changes = 0;
    double last = 0.0;
    for (int i = 0; i < ns; i++) {
        double v = poly_eval(seq[i].c, seq[i].n, x, NULL);
        if (v == 0.0)
            continue;
        if (last != 0.0 && (v < 0.0) != (last < 0.0))
            changes++;
        last = v;
    }
    return changes;
}

/* Safeguarded Newton-bisection for the root of c (degree n) in [a, b],
 * fa = p(a), p(a) p(b) < 0. */
static double rtsafe(const double *c, int n, double a, double b, double fa)
{
    double lo = a, hi = b; /* p(lo) has fa's sign */
    double x = 0.5 * (a + b), dx_old = b - a, dx = dx_old;
    double d, f = poly_eval(c, n, x, &d);
    for (int it = 0; it < RTSAFE_MAX_ITER && f != 0.0; it++) {
        if ((f < 0.0) == (fa < 0.0))
            lo = x;
        else
            hi = x;
        double xn = d != 0.0 ? x - f / d : x;
        bool bisect = d == 0.0 || !(xn > pt_fmin(lo, hi) && xn < pt_fmax(lo, hi)) ||
                      fabs(2.0 * f) > fabs(dx_old * d);
        dx_old = dx;
        if (bisect) {
            xn = 0.5 * (lo + hi);
            dx = 0.5 * (hi - lo);
        } else {
            dx = f / d;
        }
        if (xn == x || fabs(hi - lo) <= STURM_WIDTH_EPS * pt_fmax(fabs(lo), fabs(hi)))
            return xn;
        x = xn;
        f = poly_eval(c, n, x, &d);
    }
    return x;
}

typedef struct SturmCtx {
    const SturmPoly *seq;
    int ns;
    double *roots;
    int nr, cap;
} SturmCtx;

static bool too_narrow(double a, double b)
{
    return b - a <= STURM_WIDTH_EPS * pt_fmax(fabs(a), fabs(b)) || b - a < DBL_MIN;
}

/* One root in (a, b] (va - vb == 1): locate it.  *ok is false when p does
 * not change sign there and is not zero to within rounding at the point the
 * count leads to: a miscount of the floating-point sequence, not a root. */
static double sturm_refine(const SturmCtx *S, double a, double b, int va, bool *ok)
{
    *ok = true;
    const SturmPoly *p = &S->seq[0];
    double fa = poly_eval(p->c, p->n, a, NULL), fb = poly_eval(p->c, p->n, b, NULL);
    if (fb == 0.0)
        return b;
    if ((fa < 0.0) != (fb < 0.0) && fa != 0.0)
        return rtsafe(p->c, p->n, a, b, fa);
    /* No sign change: bisect on the count. */
    for (int i = 0; i < STURM_MAX_DEPTH && !too_narrow(a, b); i++) {
        double mid = 0.5 * (a + b);
        if (va - sturm_changes(S->seq, S->ns, mid) >= 1)
            b = mid;
        else {
            a = mid;
            va = sturm_changes(S->seq, S->ns, a);
        }
    }
    double x = 0.5 * (a + b);
    *ok = is_root(p->c, p->n, x);
    return x;
}

static void sturm_isolate(SturmCtx *S, double a, double b, int va, int vb, int depth)
{
    int count = va - vb;
    if (count <= 0)
        return;
    if (count == 1) {
        bool ok;
        double x = sturm_refine(S, a, b, va, &ok);
        if (ok && S->nr < S->cap)
            S->roots[S->nr++] = x;
        return;
    }
    if (depth >= STURM_MAX_DEPTH || too_narrow(a, b)) {
        for (int i = 0; i < count && S->nr < S->cap; i++)
            S->roots[S->nr++] = 0.5 * (a + b); /* an inseparable cluster */
        return;
    }
    double mid = 0.5 * (a + b);
    int vm = sturm_changes(S->seq, S->ns, mid);
    sturm_isolate(S, a, mid, va, vm, depth + 1);
    sturm_isolate(S, mid, b, vm, vb, depth + 1);
}

int poly_sturm_roots(const double *c, int n, double lo, double hi, double *roots)
{
    if (n > POLY_MAX_DEGREE || !(lo <= hi))
        return 0;
    double m[POLY_MAX_DEGREE + 1], s;
    int deg = poly_normalise(c, n, m, &s);
    if (deg < 1)
        return 0;
    /* Work in y = x / s; every root satisfies |y| <= 2 (Fujiwara's bound,
     * with s >= the largest |m_i|^(1/i)). */
    double ylo = pt_fmax(lo / s, -2.5), yhi = pt_fmin(hi / s, 2.5);
    if (!(ylo <= yhi))
        return 0;
    SturmPoly seq[POLY_MAX_DEGREE + 1];
    int ns = sturm_build(m, deg, seq);
    SturmCtx S = {seq, ns, roots, 0, deg};
    if (poly_eval(m, deg, ylo, NULL) == 0.0)
        roots[S.nr++] = ylo;
    sturm_isolate(&S, ylo, yhi, sturm_changes(seq, ns, ylo), sturm_changes(seq, ns, yhi), 0);
    int k = 0;
    for (int i = 0; i < S.nr; i++) {
        double x = S.roots[i] * s;
        if (x >= lo && x <= hi)
            roots[k++] = x;
    }
    sort_roots(roots, k);
    return k;
}

/* Roots of the cubic d (c[0] != 0) in (a, b), by derivative isolation: d
 * is monotone between the roots of d'' (a quadratic, in closed form with
 * the fma discriminant), so a piece whose ends differ in sign holds exactly
 * one root (rtsafe).  A root w of d'' where d is zero to within rounding is
 * a double root of d or a pair of roots closer than the rounding can
 * separate; it is returned itself (the caller splits there, which is
 * harmless if the pair is not real).  Returns the count; sorted. */
static int cubic_isolate(const double d[4], double a, double b, double *out)
{
    double w[2], x[4];
    int nw = poly_solve_quadratic(3.0 * d[0], 2.0 * d[1], d[2], w);
    int nx = 0, k = 0;
    x[nx++] = a;
    for (int i = 0; i < nw; i++)
        if (w[i] > x[nx - 1] && w[i] < b)
            x[nx++] = w[i];
    x[nx++] = b;
    double fa = poly_eval(d, 3, a, NULL);
    for (int i = 0; i + 1 < nx; i++) {
        double fb = poly_eval(d, 3, x[i + 1], NULL);
        if (i > 0 && is_root(d, 3, x[i]))
            out[k++] = x[i];
        else if (fa != 0.0 && fb != 0.0 && (fa < 0.0) != (fb < 0.0))
            out[k++] = rtsafe(d, 3, x[i], x[i + 1], fa);
        fa = fb;
    }
    return k;
}

/* The roots of the quartic c (c[0] != 0) in [a, b], a < b, the `max` least
 * of them (1 <= max <= 4), sorted; returns the count.  Derivative isolation
 * (G. E. Collins and R. Loos, "Polynomial real root isolation by
 * differentiation", SYMSAC 1976): between consecutive critical points (the
 * roots of p', cubic_isolate) p is monotone, so a piece whose ends differ in
 * sign holds exactly one root, found by rtsafe, and a piece whose ends agree
 * holds none.  A critical point where p vanishes to within rounding is a
 * double root (a tangency), reported twice as the closed form does: with no
 * root found next to it, itself twice; with one (the rounded sign of p there
 * made one side look like a crossing), that one again.  "Next to" is within
 * the distance a perturbation of p by its rounding moves a double root:
 * 2 sqrt(QUARTIC_RESID_EPS M / |p''/2|).  The pieces are taken from a
 * upwards, so asking for the least root costs one rtsafe when a piece near
 * a holds it. */
static int quartic_isolate(const double c[5], double a, double b, int max, double *out)
{
    double dc[4] = {4.0 * c[0], 3.0 * c[1], 2.0 * c[2], c[3]}, crit[3];
    int nc = cubic_isolate(dc, a, b, crit);
    double x[5];
    int nx = 0;
    x[nx++] = a;
    for (int i = 0; i < nc; i++)
        if (crit[i] > x[nx - 1] && crit[i] < b)
            x[nx++] = crit[i];
    x[nx++] = b;
    int k = 0;
    double prev = NAN; /* the root of the piece before, if it had one */
    double fa = poly_eval(c, 4, a, NULL);
    for (int i = 0; i + 1 < nx && k < max; i++) {
        double fb = poly_eval(c, 4, x[i + 1], NULL), r = NAN;
        if (fa != 0.0 && fb != 0.0 && (fa < 0.0) != (fb < 0.0))
            r = rtsafe(c, 4, x[i], x[i + 1], fa);
        if (i > 0 && is_root(c, 4, x[i])) {
            double M = 0.0, ax = fabs(x[i]);
            for (int j = 0; j <= 4; j++)
                M = M * ax + fabs(c[j]);
            double h = fabs(6.0 * c[0] * x[i] * x[i] + 3.0 * c[1] * x[i] + c[2]);
            double near = 2.0 * sqrt(QUARTIC_RESID_EPS * M / pt_fmax(h, DBL_MIN));
            bool np = fabs(prev - x[i]) <= near, nr = fabs(r - x[i]) <= near;
            if (!np && !nr && k + 2 <= 4) {
                out[k++] = x[i];
                out[k++] = x[i];
            } else if (np != nr && k < 4) {
                out[k++] = np ? prev : r;
            }
        }
        if (!isnan(r) && k < 4)
            out[k++] = r;
        prev = r;
        fa = fb;
    }
    sort_roots(out, k);
    return k < max ? k : max;
}

int poly_quartic_first(const double c[5], double lo, double hi, int max, double *roots)
{
    double m[5], s;
    if (max < 1 || !(lo <= hi))
        return 0;
    if (poly_normalise(c, 4, m, &s) < 4) {
        double r[4];
        int n = poly_sturm_roots(c, 4, lo, hi, r);
        n = n < max ? n : max;
        for (int i = 0; i < n; i++)
            roots[i] = r[i];
        return n;
    }
    /* Every root lies within 2 s (Fujiwara's bound with s >= the bound). */
    double a = pt_fmax(lo, -2.5 * s), b = pt_fmin(hi, 2.5 * s);
    if (!(a < b))
        return 0;
    double r[4];
    int n = quartic_isolate(c, a, b, max, r);
    for (int i = 0; i < n; i++)
        roots[i] = r[i];
    return n;
}

int poly_quartic_sturm(const double c[5], double lo, double hi, double roots[4])
{
    return poly_quartic_first(c, lo, hi, 4, roots);
}
