/* cone.c — shapes stage: the truncated cone (either radius may be 0) with
 * its two cap discs, or the wall alone when open.
 *
 * As in cylinder.c the ray is moved into the cone's frame (z along the axis,
 * 0 at the base, `length` at the cap) after its origin is moved to the point
 * nearest the cone's centre.  The wall is x^2 + y^2 = (r_base + k z)^2,
 * k = (r_cap - r_base) / length: a quadratic
 *   A t^2 + 2B t + C = 0,  A = dx^2 + dy^2 - k^2 dz^2,
 *   B = ox dx + oy dy - k rho(oz) dz,  C = ox^2 + oy^2 - rho(oz)^2,
 * solved by poly_solve_quadratic (fma discriminant, non-cancelling roots).
 * The other nappe of the double cone lies outside 0 <= z <= length when
 * both radii are >= 0, so the z test alone keeps the right sheet.  A ray
 * parallel to a generator (A = 0) has one wall root, which the quadratic
 * solver returns as the linear case. */
#include "shapes/shapes.h"

#include "math/poly.h"
#include "scene/arena.h"

static int push_hit(HitList *out, const Object *o, double t, double tmin, double tmax, int face)
{
    if (!(t > tmin && t < tmax))
        return 0;
    Hit h = {.t = t, .obj = o, .face = face};
    return hitlist_push(out, h);
}

static int cone_intersect(const Object *o, const Ray *r, double tmin, double tmax, HitList *out)
{
    const Cone *c = (const Cone *)o;
    const ShapeAxis *ax = &c->ax;
    if (!(ax->length > 0.0) || !(v3_dot(r->d, r->d) > 0.0))
        return 0;
    Vec3 mid = v3_scale(v3_add(c->base_pt, c->cap_pt), 0.5);
    double t0 = shape_ray_nearest(r->o, r->d, mid);
    Vec3 lo = shape_axis_point(ax, v3_madd(r->o, r->d, t0));
    Vec3 ld = shape_axis_dir(ax, r->d);
    double L = ax->length, k = (c->r_cap - c->r_base) / L;
    double rho = c->r_base + k * lo.z; /* radius at the origin's height */
    double A = ld.x * ld.x + ld.y * ld.y - k * k * ld.z * ld.z;
    double B = lo.x * ld.x + lo.y * ld.y - k * rho * ld.z;
    double C = lo.x * lo.x + lo.y * lo.y - rho * rho;
    double ts[2];
    int nt = poly_solve_quadratic(A, 2.0 * B, C, ts);
    int n = 0;
    for (int i = 0; i < nt; i++) {
        double z = lo.z + ts[i] * ld.z;
        if (z >= 0.0 && z <= L)
            n += push_hit(out, o, t0 + ts[i], tmin, tmax, CYL_FACE_WALL);
    }
    if (!c->open && ld.z != 0.0) {
        for (int e = 0; e < 2; e++) {
            double rad = e ? c->r_cap : c->r_base;
            if (rad == 0.0)
                continue; /* a point: the wall's apex, not a cap */
            double t = ((e ? L : 0.0) - lo.z) / ld.z;
            double x = lo.x + t * ld.x, y = lo.y + t * ld.y;
            if (x * x + y * y <= rad * rad)
                n += push_hit(out, o, t0 + t, tmin, tmax, e ? CYL_FACE_CAP : CYL_FACE_BASE);
        }
    }
    return n;
}

static bool cone_inside(const Object *o, Vec3 p)
{
    const Cone *c = (const Cone *)o;
    Vec3 l = shape_axis_point(&c->ax, p);
    if (!(l.z > 0.0 && l.z < c->ax.length))
        return false;
    double rho = c->r_base + (c->r_cap - c->r_base) * (l.z / c->ax.length);
    return l.x * l.x + l.y * l.y < rho * rho;
}

/* Wall normal: the gradient of x^2 + y^2 - rho(z)^2 divided by 2 rho,
 * (x, y)/|(x, y)| - k u, which does not depend on how far the rounded hit
 * point is off the surface.  At the apex (x = y = 0) the axis direction
 * away from the cone is returned. */
static Vec3 cone_normal(const Object *o, Vec3 p, const Hit *h)
{
    const Cone *c = (const Cone *)o;
    const ShapeAxis *ax = &c->ax;
    if (h->face == CYL_FACE_BASE)
        return v3_neg(ax->u);
    if (h->face == CYL_FACE_CAP)
        return ax->u;
    double k = (c->r_cap - c->r_base) / ax->length;
    Vec3 l = v3_sub(p, ax->from);
    Vec3 radial = v3_madd(l, ax->u, -v3_dot(l, ax->u));
    double rl = v3_len(radial);
    if (!(rl > 0.0))
        return v3_scale(ax->u, k > 0.0 ? -1.0 : 1.0);
    return v3_madd(v3_scale(radial, 1.0 / rl), ax->u, -k);
}

static BBox cone_bounds(const Object *o)
{
    const Cone *c = (const Cone *)o;
    return shape_frustum_bounds(c->base_pt, c->r_base, c->cap_pt, c->r_cap, c->ax.u);
}

const ObjectClass cone_class = {
    .name = "cone",
    .csg = false,
    .intersect = cone_intersect,
    .inside = cone_inside,
    .normal = cone_normal,
    .bounds = cone_bounds,
    .size = sizeof(Cone),
};

Object *cone_new(Arena *a, Vec3 base_pt, double r_base, Vec3 cap_pt, double r_cap, bool open)
{
    Cone *c = arena_alloc(a, sizeof *c);
    if (!c)
        return NULL;
    c->base.cls = &cone_class;
    c->base_pt = base_pt;
    c->cap_pt = cap_pt;
    c->r_base = r_base;
    c->r_cap = r_cap;
    c->open = open;
    c->ax = shape_axis_make(base_pt, cap_pt);
    return &c->base;
}
