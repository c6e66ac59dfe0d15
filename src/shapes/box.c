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

/* uv_mapping: the box unfolded as a cross (POV-Ray 3.7's manual, "UV
 * Mapping", figure): with X, Y, Z the point's position in [0, 1] from lo
 * to hi, the four side faces run along u in quarters, v in [1/3, 2/3] is
 * Y: -x (u = Z/4), +z (.25 + X/4), +x (.5 + (1 - Z)/4), -z (.75 + (1 -
 * X)/4); +y sits above +z (v = 2/3 + (1 - Z)/3), -y below it (v = Z/3).
 * Checked against POV-Ray renders of a rotated box (scenes/uv_shapes.pov). */
static void box_uv(const Object *o, Vec3 p, const Hit *h, double uv[2])
{
    const Box *b = (const Box *)o;
    Vec3 e = v3_sub(b->hi, b->lo);
    double x = e.x > 0.0 ? (p.x - b->lo.x) / e.x : 0.0;
    double y = e.y > 0.0 ? (p.y - b->lo.y) / e.y : 0.0;
    double z = e.z > 0.0 ? (p.z - b->lo.z) / e.z : 0.0;
    double third = 1.0 / 3.0;
    switch (h->face) {
    case 0: uv[0] = 0.25 * z; uv[1] = third * (1.0 + y); break;
    case 1: uv[0] = 0.5 + 0.25 * (1.0 - z); uv[1] = third * (1.0 + y); break;
    case 2: uv[0] = 0.25 + 0.25 * x; uv[1] = third * z; break;
    case 3: uv[0] = 0.25 + 0.25 * x; uv[1] = third * (3.0 - z); break;
    case 4: uv[0] = 0.75 + 0.25 * (1.0 - x); uv[1] = third * (1.0 + y); break;
    default: uv[0] = 0.25 + 0.25 * x; uv[1] = third * (1.0 + y); break;
    }
}

const ObjectClass box_class = {
    .name = "box",
    .csg = false,
    .intersect = box_intersect,
    .inside = box_inside,
    .normal = box_normal,
    .bounds = box_bounds,
    .size = sizeof(Box),
    .uv = box_uv,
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
