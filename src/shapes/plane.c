/* plane.c — shapes stage: the infinite plane n.p = dist.  Its inside is the
 * half-space n.p < dist (opposite the normal), as POV-Ray defines it. */
#include "shapes/shapes.h"

#include "scene/arena.h"

static int plane_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           HitList *out)
{
    const Plane *pl = (const Plane *)o;
    double dn = v3_dot(pl->normal, r->d);
    if (dn == 0.0)
        return 0; /* parallel: no crossing (a ray inside the plane sees nothing) */
    double t = (pl->dist - v3_dot(pl->normal, r->o)) / dn;
    if (!(t > tmin && t < tmax))
        return 0;
    Hit h = {.t = t, .obj = o};
    return hitlist_push(out, h);
}

static bool plane_inside(const Object *o, Vec3 p)
{
    const Plane *pl = (const Plane *)o;
    return v3_dot(pl->normal, p) < pl->dist;
}

static Vec3 plane_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)p;
    (void)h;
    return ((const Plane *)o)->normal;
}

static BBox plane_bounds(const Object *o)
{
    (void)o;
    return bbox_infinite();
}

const ObjectClass plane_class = {
    .name = "plane",
    .csg = false,
    .intersect = plane_intersect,
    .inside = plane_inside,
    .normal = plane_normal,
    .bounds = plane_bounds,
    .size = sizeof(Plane),
};

/* The normal is stored unit length and dist scaled with it, so that
 * `plane { <0,2,0>, 1 }` is the plane y = 1 as in POV-Ray.  A zero normal
 * is kept as given (it never intersects). */
Object *plane_new(Arena *a, Vec3 normal, double dist)
{
    Plane *p = arena_alloc(a, sizeof *p);
    if (!p)
        return NULL;
    p->base.cls = &plane_class;
    p->normal = v3_norm(normal);
    p->dist = dist;
    return &p->base;
}
