/* disc.c — shapes stage: the flat disc (an annulus with a hole radius > 0)
 * in the plane through `centre` perpendicular to `normal`.  Its inside, for
 * CSG, is the plane's: the half-space behind the normal, not limited by the
 * radius (POV-Ray 3.7 documents and renders it so). */
#include "shapes/shapes.h"

#include "scene/arena.h"

/* One crossing: t = n.(c - o) / n.d; the hit point's offset from the centre
 * is formed as (o - c) + t d, so no large coordinate is subtracted from the
 * centre after the multiplication.  A ray parallel to the plane (n.d = 0)
 * never hits, even if it lies in it (the disc has no thickness). */
static int disc_intersect(const Object *o, const Ray *r, double tmin, double tmax, HitList *out)
{
    const Disc *dc = (const Disc *)o;
    double dn = v3_dot(dc->normal, r->d);
    if (dn == 0.0)
        return 0;
    Vec3 l = v3_sub(r->o, dc->centre);
    double t = -v3_dot(dc->normal, l) / dn;
    if (!(t > tmin && t < tmax))
        return 0;
    Vec3 p = v3_madd(l, r->d, t);
    /* Remove the normal component left by rounding before measuring. */
    p = v3_madd(p, dc->normal, -v3_dot(p, dc->normal));
    double rr = v3_dot(p, p);
    if (rr > dc->radius * dc->radius || rr < dc->hole * dc->hole)
        return 0;
    Hit h = {.t = t, .obj = o};
    return hitlist_push(out, h);
}

static bool disc_inside(const Object *o, Vec3 p)
{
    const Disc *dc = (const Disc *)o;
    return v3_dot(dc->normal, v3_sub(p, dc->centre)) < 0.0;
}

static Vec3 disc_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)p;
    (void)h;
    return ((const Disc *)o)->normal;
}

static BBox disc_bounds(const Object *o)
{
    const Disc *dc = (const Disc *)o;
    return shape_disc_bounds(dc->centre, dc->normal, dc->radius);
}

const ObjectClass disc_class = {
    .name = "disc",
    .csg = false,
    .intersect = disc_intersect,
    .inside = disc_inside,
    .normal = disc_normal,
    .bounds = disc_bounds,
    .size = sizeof(Disc),
};

/* Radii are used by magnitude; a zero normal gives a disc that is never
 * hit (dn is always 0). */
Object *disc_new(Arena *a, Vec3 centre, Vec3 normal, double radius, double hole)
{
    Disc *dc = arena_alloc(a, sizeof *dc);
    if (!dc)
        return NULL;
    dc->base.cls = &disc_class;
    dc->centre = centre;
    dc->normal = v3_norm(normal);
    dc->radius = fabs(radius);
    dc->hole = fabs(hole);
    return &dc->base;
}
