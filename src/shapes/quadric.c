/* quadric.c — shapes stage: the quadric primitive, the surface
 * Q(p) = A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0,
 * inside where Q < 0 (POV-Ray 3.7's coefficient order and sign, checked
 * against its renders).  Bounded when it is an ellipsoid (quadric_bounds);
 * otherwise only bounded_by or clipped_by limit it.
 *
 * Along a ray o + t d, Q is the quadratic qa t^2 + qb t + qc with
 * qa = Q2(d), qb = 2 B(o, d) + L.d, qc = Q(o) (Q2 the quadratic form, B its
 * symmetric bilinear form, L = (G, H, I)).  The roots come from
 * q = -(qb + sign(qb) sqrt(disc)) / 2 as q/qa and qc/q, so neither is the
 * difference of nearly equal numbers (Press et al., Numerical Recipes,
 * 3rd ed., §5.6) and qa -> 0 (a ray along an asymptotic direction, or a
 * plane-like quadric) degrades to the linear root qc/q; each root is then
 * refined about its own hit point (quadric_refine). */
#include "shapes/shapes.h"

#include "scene/arena.h"

/* Q2(u, v): the symmetric bilinear form of the quadratic part. */
static double quadric_bilinear(const Quadric *q, Vec3 u, Vec3 v)
{
    return q->a * u.x * v.x + q->b * u.y * v.y + q->c * u.z * v.z +
           0.5 * (q->d * (u.x * v.y + u.y * v.x) + q->e * (u.x * v.z + u.z * v.x) +
                  q->f * (u.y * v.z + u.z * v.y));
}

double quadric_eval(const Quadric *q, Vec3 p)
{
    return quadric_bilinear(q, p, p) + q->g * p.x + q->h * p.y + q->i * p.z + q->j;
}

static int quadric_push(const Object *o, double t, int face, double tmin, double tmax,
                        HitList *out)
{
    if (!(t > tmin && t < tmax))
        return 0;
    Hit h = {.t = t, .obj = o, .face = face};
    return hitlist_push(out, h) ? 1 : 0;
}

/* Root t of the ray's quadratic, refined: Q re-expanded about the point
 * o + t d (where Q's terms are the size of the object, not of the ray
 * origin's distance) gives the correction s as its root nearest 0.  From
 * an origin 1e6 away the unrefined roots were off by 3e-9 relative (the
 * hit point 1e-3 off the surface, normals 0.06 rad off); see
 * tests/cgal/exact_prims.cpp. */
static double quadric_refine(const Quadric *q, const Ray *r, double qa, double t)
{
    Vec3 p = v3_madd(r->o, r->d, t);
    double pb = 2.0 * quadric_bilinear(q, p, r->d) + q->g * r->d.x + q->h * r->d.y +
                q->i * r->d.z;
    double pc = quadric_eval(q, p);
    if (pc == 0.0)
        return t;
    if (qa == 0.0)
        return pb != 0.0 ? t - pc / pb : t;
    double disc = pb * pb - 4.0 * qa * pc;
    if (disc < 0.0)
        return t; /* grazing: keep the first estimate */
    double s = -0.5 * (pb + copysign(sqrt(disc), pb));
    return s != 0.0 ? t + pc / s : t;
}

static int quadric_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                             HitList *out)
{
    const Quadric *q = (const Quadric *)o;
    double qa = quadric_bilinear(q, r->d, r->d);
    double qb = 2.0 * quadric_bilinear(q, r->o, r->d) + q->g * r->d.x + q->h * r->d.y +
                q->i * r->d.z;
    double qc = quadric_eval(q, r->o);
    if (qa == 0.0) {
        /* Linear along this ray: one crossing, or none (qb == 0). */
        if (qb == 0.0)
            return 0;
        return quadric_push(o, quadric_refine(q, r, qa, -qc / qb), 0, tmin, tmax, out);
    }
    double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0)
        return 0;
    double s = -0.5 * (qb + copysign(sqrt(disc), qb));
    if (s == 0.0) /* qb == 0 and disc == 0: qc == 0, a double root at 0 */
        return quadric_push(o, 0.0, 0, tmin, tmax, out);
    double t0 = quadric_refine(q, r, qa, s / qa), t1 = quadric_refine(q, r, qa, qc / s);
    if (t0 > t1) {
        double t = t0;
        t0 = t1;
        t1 = t;
    }
    int n = quadric_push(o, t0, 0, tmin, tmax, out);
    return n + quadric_push(o, t1, 1, tmin, tmax, out);
}

static bool quadric_inside(const Object *o, Vec3 p)
{
    return quadric_eval((const Quadric *)o, p) < 0.0;
}

/* The gradient of Q: outward (towards Q > 0). */
static Vec3 quadric_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)h;
    const Quadric *q = (const Quadric *)o;
    return v3(2.0 * q->a * p.x + q->d * p.y + q->e * p.z + q->g,
              2.0 * q->b * p.y + q->d * p.x + q->f * p.z + q->h,
              2.0 * q->c * p.z + q->e * p.x + q->f * p.y + q->i);
}

/* Relative widening of an ellipsoid quadric's box, so that the rounding of
 * its computation never cuts off a hit at the surface's extreme points. */
#define QUADRIC_BOX_PAD 1e-9

/* Q = p.A p + 2 l.p + J with A positive definite (its leading minors
 * positive) is an ellipsoid: Q = (p - c).A (p - c) - k with c = -A^-1 l and
 * k = l.A^-1 l - J, so its inside reaches c_i +- sqrt(k (A^-1)_ii) along
 * axis i (the support function of an ellipsoid).  POV-Ray 3.7 bounds such a
 * quadric too (measured with min_extent: quadric { <1,4,9>, 0, 0, -1 }
 * gives -1, -1/2, -1/3 .. 1, 1/2, 1/3); every other quadric (cylinders,
 * cones, paraboloids, hyperboloids) is unbounded. */
static BBox quadric_bounds(const Object *o)
{
    const Quadric *q = (const Quadric *)o;
    double a00 = q->a, a11 = q->b, a22 = q->c;
    double a01 = 0.5 * q->d, a02 = 0.5 * q->e, a12 = 0.5 * q->f;
    /* cofactors of the symmetric matrix */
    double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
    double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    double det = a00 * c00 + a01 * c01 + a02 * c02;
    if (!(a00 > 0.0 && c22 > 0.0 && det > 0.0))
        return bbox_infinite();
    Vec3 l = v3(0.5 * q->g, 0.5 * q->h, 0.5 * q->i);
    /* A^-1 = cofactors / det (symmetric) */
    Vec3 c = v3(-(c00 * l.x + c01 * l.y + c02 * l.z) / det,
                -(c01 * l.x + c11 * l.y + c12 * l.z) / det,
                -(c02 * l.x + c12 * l.y + c22 * l.z) / det);
    double k = -(l.x * c.x + l.y * c.y + l.z * c.z) - q->j;
    if (!(k > 0.0))
        k = 0.0; /* empty, or the single point c */
    double h[3] = {sqrt(k * c00 / det), sqrt(k * c11 / det), sqrt(k * c22 / det)};
    double cc[3] = {c.x, c.y, c.z};
    BBox b;
    double lo[3], hi[3];
    for (int i = 0; i < 3; i++) {
        double pad = QUADRIC_BOX_PAD * (h[i] + fabs(cc[i]));
        lo[i] = cc[i] - h[i] - pad;
        hi[i] = cc[i] + h[i] + pad;
    }
    b.lo = v3(lo[0], lo[1], lo[2]);
    b.hi = v3(hi[0], hi[1], hi[2]);
    return b;
}

const ObjectClass quadric_class = {
    .name = "quadric",
    .csg = false,
    .intersect = quadric_intersect,
    .inside = quadric_inside,
    .normal = quadric_normal,
    .bounds = quadric_bounds,
    .size = sizeof(Quadric),
};

Object *quadric_new(Arena *a, Vec3 abc, Vec3 def, Vec3 ghi, double j)
{
    Quadric *q = arena_alloc(a, sizeof *q);
    if (!q)
        return NULL;
    q->base.cls = &quadric_class;
    q->a = abc.x;
    q->b = abc.y;
    q->c = abc.z;
    q->d = def.x;
    q->e = def.y;
    q->f = def.z;
    q->g = ghi.x;
    q->h = ghi.y;
    q->i = ghi.z;
    q->j = j;
    return &q->base;
}
