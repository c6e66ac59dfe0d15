/* box.c — shapes stage: the axis-aligned box primitive (lo..hi in object
 * space), intersected by the slab method (Kay & Kajiya, "Ray Tracing Complex
 * Scenes", SIGGRAPH 1986), with the cases the textbook form gets wrong made
 * explicit: a zero direction component (the slab is then all or nothing,
 * decided by the origin, never by 0*inf = NaN) and rays lying in a face's
 * plane (the closed slab admits them). */
#include "shapes/shapes.h"

#include <float.h>

#include "scene/arena.h"

static int box_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                         HitList *out)
{
    const Box *b = (const Box *)o;
    double o3[3] = {r->o.x, r->o.y, r->o.z};
    double d3[3] = {r->d.x, r->d.y, r->d.z};
    double lo3[3] = {b->lo.x, b->lo.y, b->lo.z};
    double hi3[3] = {b->hi.x, b->hi.y, b->hi.z};
    double tn = -DBL_MAX, tf = DBL_MAX;
    int fn = -1, ff = -1;
    for (int i = 0; i < 3; i++) {
        if (d3[i] == 0.0) {
            if (o3[i] < lo3[i] || o3[i] > hi3[i])
                return 0;
            continue;
        }
        double inv = 1.0 / d3[i];
        double t0 = (lo3[i] - o3[i]) * inv, t1 = (hi3[i] - o3[i]) * inv;
        int f0 = 2 * i, f1 = 2 * i + 1;
        if (t0 > t1) {
            double t = t0;
            t0 = t1;
            t1 = t;
            f0 = 2 * i + 1;
            f1 = 2 * i;
        }
        if (t0 > tn) {
            tn = t0;
            fn = f0;
        }
        if (t1 < tf) {
            tf = t1;
            ff = f1;
        }
        if (tn > tf)
            return 0;
    }
    if (fn < 0)
        return 0; /* zero direction: no surface crossing */
    int n = 0;
    Hit h = {.obj = o};
    if (tn > tmin && tn < tmax) {
        h.t = tn;
        h.face = fn;
        n += hitlist_push(out, h);
    }
    if (tf > tmin && tf < tmax) {
        h.t = tf;
        h.face = ff;
        n += hitlist_push(out, h);
    }
    return n;
}

static bool box_inside(const Object *o, Vec3 p)
{
    const Box *b = (const Box *)o;
    return p.x >= b->lo.x && p.x <= b->hi.x && p.y >= b->lo.y && p.y <= b->hi.y &&
           p.z >= b->lo.z && p.z <= b->hi.z;
}

static Vec3 box_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)o;
    (void)p;
    static const Vec3 N[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0},
                              {0, 1, 0},  {0, 0, -1}, {0, 0, 1}};
    return (h->face >= 0 && h->face < 6) ? N[h->face] : v3(0, 1, 0);
}

static BBox box_bounds(const Object *o)
{
    const Box *b = (const Box *)o;
    BBox bb = {b->lo, b->hi};
    return bb;
}

const ObjectClass box_class = {
    .name = "box",
    .csg = false,
    .intersect = box_intersect,
    .inside = box_inside,
    .normal = box_normal,
    .bounds = box_bounds,
    .size = sizeof(Box),
};

/* Any two opposite corners, in any order (POV-Ray sorts them too). */
Object *box_new(Arena *a, Vec3 c1, Vec3 c2)
{
    Box *b = arena_alloc(a, sizeof *b);
    if (!b)
        return NULL;
    b->base.cls = &box_class;
    b->lo = v3_min(c1, c2);
    b->hi = v3_max(c1, c2);
    return &b->base;
}
