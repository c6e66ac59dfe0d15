/* torus.c — shapes stage: the torus (sqrt(x^2 + z^2) - R)^2 + y^2 = r^2
 * around the y axis, intersected by a quartic in the ray parameter, solved
 * in closed form (Ferrari) or, with `sturm`, by Sturm sequences (poly.c).
 *
 * Conditioning the quartic before solving it:
 *  - the ray origin is moved to the point P of the ray nearest the centre
 *    and the direction made unit, then everything is divided by R: the
 *    unknown u (distance along the ray from P, in units of R) satisfies
 *    |u| <= 1 + r/R, the coefficients are O(1), and a ray from 1e6 away or a
 *    torus of size 1e-4 or 1e4 gives the same well-scaled quartic.  A line
 *    with |P| > R + r misses (the bounding sphere test, exact here);
 *  - with X = P/R, D the unit direction, rho = r/R, e = |X|^2 + 1 - rho^2:
 *      u^4 + 4(X.D) u^3 + (4(X.D)^2 + 2e - 4(Dx^2 + Dz^2)) u^2
 *        + (4(X.D) e - 8(Xx Dx + Xz Dz)) u + e^2 - 4(Xx^2 + Xz^2) = 0.
 *    The constant term is formed as g (g + 4 s), s = sqrt(Xx^2 + Xz^2),
 *    g = (s - 1)^2 + Xy^2 - rho^2, instead of e^2 - 4 s^2: for a thin
 *    torus (rho <= 1e-3) the two terms of the latter agree to 1/rho^2 and
 *    cancel up to six digits;
 *  - each root is then polished by Newton steps on the signed distance to
 *    the tube, h(u) = |(s(u) - 1, y(u))| - rho, evaluated from the point
 *    itself rather than from the rounded coefficients (h has slope ~1 for a
 *    crossing ray, so the step is well conditioned where the polynomial's
 *    is not: a thin torus has pairs of roots 2 rho apart).  A step is kept
 *    only if it reduces |h| (near a grazing double root Newton diverges).
 * The closed form's own guards (range, near-double roots) are in poly.c. */
#include "shapes/shapes.h"

#include <float.h>

#include "math/poly.h"
#include "scene/arena.h"

/* Newton steps on the tube distance per root (from a closed-form or Sturm
 * root good to ~1e-10 two steps reach full precision). */
#define TORUS_POLISH_STEPS 3
/* Relative slack on the bounding sphere |P| <= R + r: the rounding of P
 * must not lose a hit at the outer equator. */
#define TORUS_BOUND_EPS (16 * DBL_EPSILON)
/* The solvers search |u| <= (1 + rho) * TORUS_ROOT_SLACK: a root at the
 * bound itself (a ray through the centre meets the outer equator at
 * u = +-(1 + rho)) comes out of the solver before the polish with the
 * quartic's conditioning error (1e-13 for a thin torus), which may put it
 * just past the bound.  The wider search costs one bisection at most. */
#define TORUS_ROOT_SLACK 1.5
/* The most a root can move in the polish, relative to the root bound
 * 1 + rho: the solvers' raw roots are good to 1e-13 for a crossing and to
 * about sqrt(eps) ~ 1e-8 at a grazing double root (bench/solvers.sh).
 * The ray's interval is widened by this much before roots are sought in
 * it, so that none is lost whose polished t falls inside. */
#define TORUS_RAW_ERR 1e-6

/* sqrt(a^2 + b^2) for the normalised coordinates of the intersection code
 * (|X| <= (1 + rho) R scale, so no overflow or underflow that matters):
 * within an ulp of hypot(), which costs a libm call with scaling and was
 * 4% of a torus render. */
static inline double len2(double a, double b) { return sqrt(a * a + b * b); }

/* Signed distance (units of R) from X + u D to the tube, and its slope. */
static double tube_dist(Vec3 X, Vec3 D, double rho, double u, double *slope)
{
    Vec3 p = v3_madd(X, D, u);
    double s = len2(p.x, p.z);
    double a = s - 1.0;
    double q = len2(a, p.y);
    if (slope) {
        if (q > 0.0 && s > 0.0)
            *slope = (a / q) * (p.x * D.x + p.z * D.z) / s + (p.y / q) * D.y;
        else
            *slope = 0.0;
    }
    return q - rho;
}

static double torus_polish(Vec3 X, Vec3 D, double rho, double u)
{
    double g, h = tube_dist(X, D, rho, u, &g);
    for (int i = 0; i < TORUS_POLISH_STEPS && h != 0.0 && g != 0.0; i++) {
        double un = u - h / g, gn;
        double hn = tube_dist(X, D, rho, un, &gn);
        if (!(fabs(hn) < fabs(h)))
            break;
        u = un;
        h = hn;
        g = gn;
    }
    return u;
}

/* List the roots u[0..nu-1] (ascending) that polish to a t in (tmin,
 * tmax); with `first`, only the first such (the caller needs no other).
 * Returns the count listed; *below is set when the last root tried (the
 * first one, with `first`) polished to t <= tmin. */
static int torus_list(const Object *o, const double *u, int nu, Vec3 X, Vec3 D, double rho,
                      double t0, double scale, double tmin, double tmax, bool first, bool *below,
                      HitList *out)
{
    int n = 0;
    *below = false;
    for (int i = 0; i < nu; i++) {
        double t = t0 + torus_polish(X, D, rho, u[i]) * scale;
        *below = !(t > tmin);
        if (!(t > tmin && t < tmax)) {
            if (first && !*below)
                break; /* past tmax: so is every later root */
            continue;
        }
        Hit h = {.t = t, .obj = o, .face = i};
        n += hitlist_push(out, h);
        if (first)
            break;
    }
    return n;
}

static int torus_intersect(const Object *o, const Ray *r, double tmin, double tmax, HitList *out)
{
    const Torus *tor = (const Torus *)o;
    double R = fabs(tor->major), rm = fabs(tor->minor);
    double dd = v3_len(r->d);
    if (!(dd > 0.0) || !(R > 0.0))
        return 0;
    Vec3 D = v3_scale(r->d, 1.0 / dd);
    double t0 = -v3_dot(r->o, r->d) / (dd * dd);
    Vec3 X = v3_scale(v3_madd(r->o, r->d, t0), 1.0 / R);
    double rho = rm / R, umax = (1.0 + rho) * (1.0 + TORUS_BOUND_EPS);
    double XX = v3_dot(X, X);
    if (XX > umax * umax)
        return 0;
    /* The part of the ray inside the bounding sphere is |u| <= uh (u the
     * distance along D from X, the ray's point nearest the centre, in units
     * of R); the ray's own interval maps to [ulo, uhi]. */
    double uh = sqrt(umax * umax - XX), scale = R / dd; /* u -> t */
    double pad = TORUS_RAW_ERR * umax;
    double ulo = (tmin - t0) / scale, uhi = (tmax - t0) / scale;
    if (uhi < -uh - pad || ulo > uh + pad)
        return 0;
    /* The tube lies in the slab |y| <= rho: a ray whose part inside the
     * bounding sphere stays out of it misses. */
    double ylim = rho * (1.0 + TORUS_BOUND_EPS);
    double ya = X.y - uh * D.y, yb = X.y + uh * D.y;
    if ((ya > ylim && yb > ylim) || (ya < -ylim && yb < -ylim))
        return 0;
    double f = v3_dot(X, D);
    double e = XX + 1.0 - rho * rho;
    double s = len2(X.x, X.z);
    double g = (s - 1.0) * (s - 1.0) + X.y * X.y - rho * rho;
    double c[5] = {1.0, 4.0 * f, 4.0 * f * f + 2.0 * e - 4.0 * (D.x * D.x + D.z * D.z),
                   4.0 * f * e - 8.0 * (X.x * D.x + X.z * D.z), g * (g + 4.0 * s)};
    double u[4];
    double ub = umax * TORUS_ROOT_SLACK;
    /* A caller that uses only the nearest hit, or a shadow feeler that
     * stops at this (opaque) object's first one, gets that one alone. */
    bool first = out->nearest_only || (out->stop_opaque && (o->flags & OBJ_OPAQUE));
    bool below;
    if (!tor->sturm) {
        int nu = poly_quartic_closed(c, -ub, ub, u);
        return torus_list(o, u, nu, X, D, rho, t0, scale, tmin, tmax, first, &below, out);
    }
    /* The sturm solver's work grows with the roots in its interval: it is
     * given the ray's own, widened by the raw roots' error.  The least
     * root is searched from ulo itself (a feeler leaving this torus then
     * does not locate the root it starts on); should it still polish to t
     * <= tmin, every root of the widened interval is taken. */
    double lo = pt_fmax(-ub, ulo - pad), hi = pt_fmin(ub, uhi + pad);
    if (first) {
        int nu = poly_quartic_first(c, pt_fmax(-ub, ulo), hi, 1, u);
        int n = torus_list(o, u, nu, X, D, rho, t0, scale, tmin, tmax, true, &below, out);
        if (n > 0 || !below)
            return n;
    }
    int nu = poly_quartic_sturm(c, lo, hi, u);
    return torus_list(o, u, nu, X, D, rho, t0, scale, tmin, tmax, first, &below, out);
}

static bool torus_inside(const Object *o, Vec3 p)
{
    const Torus *tor = (const Torus *)o;
    double a = hypot(p.x, p.z) - fabs(tor->major);
    return a * a + p.y * p.y < tor->minor * tor->minor;
}

/* Gradient of the tube distance: from the nearest point of the core circle
 * to p.  On the y axis (only a spindle torus, r > R, reaches it) the radial
 * part is undefined and the y direction is returned. */
static Vec3 torus_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)h;
    const Torus *tor = (const Torus *)o;
    double s = hypot(p.x, p.z);
    if (!(s > 0.0))
        return v3(0, p.y >= 0.0 ? 1.0 : -1.0, 0);
    double k = (s - fabs(tor->major)) / s;
    return v3(p.x * k, p.y, p.z * k);
}

/* uv_mapping: u around the y axis, .5 at +x and falling towards +z (0 at
 * -x, .75 at -z); v around the tube: .5 + (the point's angle about the
 * tube's centre circle, from the outward direction towards +y) / 2 pi, so
 * .5 on the outer equator, .75 on the top, 1 (= 0) on the inner equator.  Fitted on a POV-Ray 3.7 render (torus 2, .8 seen along
 * its axis: 8 points agree to 3e-4). */
static void torus_uv(const Object *o, Vec3 p, const Hit *h, double uv[2])
{
    (void)h;
    const Torus *tor = (const Torus *)o;
    double rho = hypot(p.x, p.z);
    double u = 0.5 - atan2(p.z, p.x) / (2.0 * M_PI);
    double v = 0.5 + atan2(p.y, rho - fabs(tor->major)) / (2.0 * M_PI);
    uv[0] = u - floor(u);
    uv[1] = v;
}

static BBox torus_bounds(const Object *o)
{
    const Torus *tor = (const Torus *)o;
    double r = fabs(tor->minor), w = fabs(tor->major) + r;
    BBox b = {v3(-w, -r, -w), v3(w, r, w)};
    return b;
}

const ObjectClass torus_class = {
    .name = "torus",
    .csg = false,
    .intersect = torus_intersect,
    .inside = torus_inside,
    .normal = torus_normal,
    .bounds = torus_bounds,
    .size = sizeof(Torus),
    .uv = torus_uv,
};

Object *torus_new(Arena *a, double major, double minor, bool sturm)
{
    Torus *t = arena_alloc(a, sizeof *t);
    if (!t)
        return NULL;
    t->base.cls = &torus_class;
    t->major = major;
    t->minor = minor;
    t->sturm = sturm;
    return &t->base;
}
