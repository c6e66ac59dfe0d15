/* cylinder.c — shapes stage: the finite cylinder (side wall and two cap
 * discs, or the wall alone when open), and the axis-frame helpers shared
 * with cone.c.
 *
 * The ray is moved into the cylinder's own orthonormal frame (a rotation
 * and a translation only, so t is unchanged and the direction keeps its
 * length), with z along the axis from the base (0) to the cap (length).
 * Before that its origin is moved to the point of the ray nearest the
 * cylinder's centre, so that a ray from far away (1e6) does not carry huge
 * coordinates into the products below; the parameter of that point is added
 * back at the end (one rounding of the final t).
 *
 * The wall x^2 + y^2 = r^2 is solved as in sphere.c: the discriminant from
 * the perpendicular foot of the axis on the ray's projection,
 * a (r^2 - |f|^2), not from b^2 - a c (Haines et al., "Precision
 * Improvements for Ray/Sphere Intersection", Ray Tracing Gems, 2019), and
 * the roots as q/a and c/q (Numerical Recipes, 3rd ed., §5.6). */
#include "shapes/shapes.h"

#include <float.h>

#include "scene/arena.h"

ShapeAxis shape_axis_make(Vec3 p0, Vec3 p1)
{
    ShapeAxis ax;
    Vec3 d = v3_sub(p1, p0);
    ax.from = p0;
    ax.length = v3_len(d);
    ax.u = ax.length > 0.0 ? v3_scale(d, 1.0 / ax.length) : v3(0, 1, 0);
    /* e1: the cross product with the world axis least aligned with u. */
    Vec3 w = fabs(ax.u.x) <= fabs(ax.u.y) && fabs(ax.u.x) <= fabs(ax.u.z) ? v3(1, 0, 0)
             : fabs(ax.u.y) <= fabs(ax.u.z)                               ? v3(0, 1, 0)
                                                                         : v3(0, 0, 1);
    ax.e1 = v3_norm(v3_cross(ax.u, w));
    ax.e2 = v3_cross(ax.u, ax.e1);
    return ax;
}

Vec3 shape_axis_point(const ShapeAxis *ax, Vec3 p)
{
    Vec3 l = v3_sub(p, ax->from);
    return v3(v3_dot(l, ax->e1), v3_dot(l, ax->e2), v3_dot(l, ax->u));
}

Vec3 shape_axis_dir(const ShapeAxis *ax, Vec3 d)
{
    return v3(v3_dot(d, ax->e1), v3_dot(d, ax->e2), v3_dot(d, ax->u));
}

BBox shape_disc_bounds(Vec3 c, Vec3 u, double r)
{
    r = fabs(r);
    /* The circle's extent along world axis i is r sqrt(1 - u_i^2). */
    Vec3 e = v3(r * sqrt(fmax(0.0, 1.0 - u.x * u.x)), r * sqrt(fmax(0.0, 1.0 - u.y * u.y)),
                r * sqrt(fmax(0.0, 1.0 - u.z * u.z)));
    BBox b = {v3_sub(c, e), v3_add(c, e)};
    return b;
}

BBox shape_frustum_bounds(Vec3 c0, double r0, Vec3 c1, double r1, Vec3 u)
{
    BBox b0 = shape_disc_bounds(c0, u, r0);
    BBox b1 = shape_disc_bounds(c1, u, r1);
    BBox b = {v3_min(b0.lo, b1.lo), v3_max(b0.hi, b1.hi)};
    return b;
}

double shape_ray_nearest(Vec3 o, Vec3 d, Vec3 c)
{
    return v3_dot(v3_sub(c, o), d) / v3_dot(d, d);
}

/* Push t0 + t if it lies in (tmin, tmax). */
static int push_hit(HitList *out, const Object *o, double t, double tmin, double tmax, int face)
{
    if (!(t > tmin && t < tmax))
        return 0;
    Hit h = {.t = t, .obj = o, .face = face};
    return hitlist_push(out, h);
}

static int cylinder_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                              HitList *out)
{
    const Cylinder *c = (const Cylinder *)o;
    const ShapeAxis *ax = &c->ax;
    if (!(ax->length > 0.0) || !(v3_dot(r->d, r->d) > 0.0))
        return 0;
    Vec3 mid = v3_scale(v3_add(c->base_pt, c->cap_pt), 0.5);
    double t0 = shape_ray_nearest(r->o, r->d, mid);
    Vec3 lo = shape_axis_point(ax, v3_madd(r->o, r->d, t0));
    Vec3 ld = shape_axis_dir(ax, r->d);
    double rad = fabs(c->radius), rr = rad * rad, L = ax->length;
    int n = 0;
    /* Wall. */
    double a = ld.x * ld.x + ld.y * ld.y;
    if (a > 0.0) {
        double b = lo.x * ld.x + lo.y * ld.y; /* half the linear coefficient */
        double fx = lo.x - ld.x * (b / a), fy = lo.y - ld.y * (b / a);
        double disc = a * (rr - (fx * fx + fy * fy));
        if (disc >= 0.0) {
            double cc = lo.x * lo.x + lo.y * lo.y - rr;
            double q = -(b + copysign(sqrt(disc), b));
            double ts[2];
            if (q == 0.0)
                ts[0] = ts[1] = 0.0;
            else {
                ts[0] = q / a;
                ts[1] = cc / q;
            }
            for (int k = 0; k < 2; k++) {
                double z = lo.z + ts[k] * ld.z;
                if (z >= 0.0 && z <= L)
                    n += push_hit(out, o, t0 + ts[k], tmin, tmax, CYL_FACE_WALL);
            }
        }
    }
    /* Caps: the planes z = 0 and z = L within the radius. */
    if (!c->open && ld.z != 0.0) {
        for (int k = 0; k < 2; k++) {
            double t = ((k ? L : 0.0) - lo.z) / ld.z;
            double x = lo.x + t * ld.x, y = lo.y + t * ld.y;
            if (x * x + y * y <= rr)
                n += push_hit(out, o, t0 + t, tmin, tmax, k ? CYL_FACE_CAP : CYL_FACE_BASE);
        }
    }
    return n;
}

static bool cylinder_inside(const Object *o, Vec3 p)
{
    const Cylinder *c = (const Cylinder *)o;
    Vec3 l = shape_axis_point(&c->ax, p);
    return l.z > 0.0 && l.z < c->ax.length && l.x * l.x + l.y * l.y < c->radius * c->radius;
}

static Vec3 cylinder_normal(const Object *o, Vec3 p, const Hit *h)
{
    const Cylinder *c = (const Cylinder *)o;
    if (h->face == CYL_FACE_BASE)
        return v3_neg(c->ax.u);
    if (h->face == CYL_FACE_CAP)
        return c->ax.u;
    Vec3 l = v3_sub(p, c->ax.from);
    return v3_madd(l, c->ax.u, -v3_dot(l, c->ax.u));
}

static BBox cylinder_bounds(const Object *o)
{
    const Cylinder *c = (const Cylinder *)o;
    return shape_frustum_bounds(c->base_pt, c->radius, c->cap_pt, c->radius, c->ax.u);
}

const ObjectClass cylinder_class = {
    .name = "cylinder",
    .csg = false,
    .intersect = cylinder_intersect,
    .inside = cylinder_inside,
    .normal = cylinder_normal,
    .bounds = cylinder_bounds,
    .size = sizeof(Cylinder),
};

Object *cylinder_new(Arena *a, Vec3 base_pt, Vec3 cap_pt, double radius, bool open)
{
    Cylinder *c = arena_alloc(a, sizeof *c);
    if (!c)
        return NULL;
    c->base.cls = &cylinder_class;
    c->base_pt = base_pt;
    c->cap_pt = cap_pt;
    c->radius = radius;
    c->open = open;
    c->ax = shape_axis_make(base_pt, cap_pt);
    return &c->base;
}
