/* csg.c — shapes stage: constructive solid geometry (union, intersection,
 * difference, merge) and the two modifier nodes clipped_by and bounded_by,
 * as one ObjectClass with csg = true, plus the generic deep copy.
 *
 * A Csg node never has a transform of its own: the parser pushes every
 * transform into the children (object_transform), so the ray handed to
 * csg_intersect is in world space and each child applies its own.  The hits
 * a node reports are its leaves' hits, so the normal and texture of a hit
 * come from the primitive.
 *
 * The rules, as POV-Ray 3.7 defines them (a point on a child's surface is
 * tested against the other children with their inside tests, so open
 * shapes and planes behave as POV-Ray's do):
 *   union         every child's hits;
 *   intersection  a hit of child i if it is inside every other child;
 *   difference    = intersection of child 0 with the other children
 *                   inverted (a hit of child 0 outside all others; a hit of
 *                   child i > 0 inside child 0 and outside the rest);
 *   merge         a hit of child i if it is inside no other child;
 *   clip          a hit of children[0] if inside every clipping object;
 *   bound         children[0]'s hits, but only if the ray meets (or starts
 *                 inside) every bounding object.
 * Inside: union/merge any child, intersection all, difference child 0 and
 * no other, clip children[0] and every clipping object, bound children[0].
 * A node's own `inverse` is applied by object_inside(). */
#include "shapes/csg.h"

#include <stddef.h>
#include <string.h>

#include "math/raybox.h"
#include "scene/arena.h"

/* The region a child occupies, for bounding: an inverted child fills
 * everything outside its surface, so it bounds nothing. */
static BBox region_box(const Csg *c, int i)
{
    if (c->children[i]->flags & OBJ_INVERSE)
        return bbox_infinite();
    return c->boxes[i];
}

static BBox box_meet(BBox a, BBox b)
{
    BBox r = {v3_max(a.lo, b.lo), v3_min(a.hi, b.hi)};
    return r;
}

static BBox box_join(BBox a, BBox b)
{
    BBox r = {v3_min(a.lo, b.lo), v3_max(a.hi, b.hi)};
    return r;
}

/* Does the ray meet child box b within (tmin, tmax)?  The slab test is
 * math/raybox.h's (the ray's part computed once per node, not once per
 * child and axis). */
_Static_assert(sizeof(BBox) == 6 * sizeof(double) && offsetof(BBox, hi) == 3 * sizeof(double),
               "BBox is six doubles, lo then hi");
static bool ray_meets_box(const BBox *b, const RayBox *r, double tmin, double tmax)
{
    /* Read in place: a BBox is raybox.h's six numbers. */
    return raybox_hit_6(r, (const double *)(const void *)b, tmin, tmax);
}

/* Margin of the quick inside test below, relative to |p| + 1: far larger
 * than the rounding of a transformed box corner or of a hit point, and
 * than the CSG nudge (CSG_COINCIDENT_REL), so a point this far outside a
 * primitive's world box is outside the primitive for every test here. */
#define CSG_BOX_MARGIN_REL 1e-9

/* Is p clearly outside child c's world box?  Only ever true for
 * primitives: their inside region lies within their bounds (or they are
 * unbounded, with an infinite box), while a CSG node's box can be smaller
 * than its inside region (a union of inverted children). */
static bool far_outside_box(const Object *c, const BBox *b, Vec3 p)
{
    if (c->cls->csg)
        return false;
    double m = CSG_BOX_MARGIN_REL * (1.0 + fabs(p.x) + fabs(p.y) + fabs(p.z));
    return p.x < b->lo.x - m || p.x > b->hi.x + m || p.y < b->lo.y - m || p.y > b->hi.y + m ||
           p.z < b->lo.z - m || p.z > b->hi.z + m;
}

/* object_inside() for child j of node n, skipping the class test when p is
 * clearly outside the child's world box. */
static bool child_inside(const Csg *n, int j, Vec3 p)
{
    const Object *c = n->children[j];
    if (far_outside_box(c, &n->boxes[j], p))
        return (c->flags & OBJ_INVERSE) != 0;
    return object_inside(c, p);
}

/* Relative size of the nudge that decides coincident surfaces: a hit
 * point carries the rounding of o + t d (a few ulps of |o| + t|d|), so the
 * inside test of another child whose surface passes through the same
 * point is noise.  The point also counts as inside child c when it is
 * inside after moving it by +-delta along its own surface normal, delta =
 * CSG_COINCIDENT_REL (|p| + t|d|) (about 450 ulps): a boundary point is
 * inside, as in exact arithmetic with closed solids (and as POV-Ray's
 * flush-cut box differences render).  Surfaces 1e-12 apart at unit scale
 * are still resolved (POV-Ray resolves them too, measured). */
#define CSG_COINCIDENT_REL 1e-13

/* One hit being tested, with what the tolerant test needs. */
typedef struct Probe {
    Vec3 p;
    const Hit *h;
    double scale; /* |p| + t|d| */
    bool have_n;
    Vec3 n;
} Probe;

static double inf_norm(Vec3 v)
{
    double a = fabs(v.x), b = fabs(v.y), c = fabs(v.z);
    double m = a > b ? a : b;
    return m > c ? m : c;
}

/* Is the probe point inside child c (boundary included, see above)? */
static bool in_child(const Csg *n, int j, Probe *q)
{
    const Object *c = n->children[j];
    if (far_outside_box(c, &n->boxes[j], q->p)) /* so are the nudged points (delta << margin) */
        return (c->flags & OBJ_INVERSE) != 0;
    if (object_inside(c, q->p))
        return true;
    if (!q->have_n) {
        q->n = object_normal(q->h, q->p);
        q->have_n = true;
    }
    double delta = CSG_COINCIDENT_REL * q->scale;
    return object_inside(c, v3_madd(q->p, q->n, delta)) ||
           object_inside(c, v3_madd(q->p, q->n, -delta));
}

/* Keep-rule for a hit of child `i` (see the top of the file); a merge's
 * children with a flag in `hide` are not there for this ray. */
static bool csg_keep(const Csg *c, int i, Probe *q, unsigned hide)
{
    switch (c->kind) {
    case CSG_UNION:
    case CSG_BOUND:
        return true;
    case CSG_INTERSECTION:
        for (int j = 0; j < c->n; j++)
            if (j != i && !in_child(c, j, q))
                return false;
        return true;
    case CSG_DIFFERENCE:
        if (i != 0 && !in_child(c, 0, q))
            return false;
        for (int j = 1; j < c->n; j++)
            if (j != i && in_child(c, j, q))
                return false;
        return true;
    case CSG_MERGE:
        for (int j = 0; j < c->n; j++)
            if (j != i && !(c->children[j]->flags & hide) && in_child(c, j, q))
                return false;
        return true;
    case CSG_CLIP:
        for (int j = 1; j < c->n; j++)
            if (!in_child(c, j, q))
                return false;
        return true;
    }
    return true;
}

/* POV-Ray's bounded_by test: the ray must meet every bounding object in
 * (tmin, tmax) or start inside it. */
static bool ray_in_bounds(const Csg *c, const Ray *r, double tmin, double tmax)
{
    Hit buf[8];
    HitList hl;
    for (int j = 1; j < c->n; j++) {
        const Object *b = c->children[j];
        if (object_inside(b, r->o))
            continue;
        RayBox sr = raybox_pre(r->o, r->d);
        if (!ray_meets_box(&c->boxes[j], &sr, tmin, tmax))
            return false;
        hitlist_init(&hl, buf, 8);
        int k = object_intersect(b, r, tmin, tmax, &hl);
        hitlist_free(&hl);
        if (k == 0)
            return false;
    }
    return true;
}

/* Contract: appends to `out` the hits in (tmin, tmax) of the node's
 * surface (see the rules at the top), each with obj = the leaf primitive;
 * returns how many.  Children whose world box the ray misses are skipped. */
static int csg_intersect(const Object *o, const Ray *r, double tmin, double tmax, HitList *out)
{
    const Csg *c = (const Csg *)o;
    int n0 = out->n;
    /* Only children[0] carries surface in the modifier nodes. */
    int last = (c->kind == CSG_CLIP || c->kind == CSG_BOUND) ? 1 : c->n;
    if (c->kind == CSG_BOUND && !c->bound_dropped && !ray_in_bounds(c, r, tmin, tmax))
        return 0;
    RayBox sr = raybox_pre(r->o, r->d);
    /* A union or merge leaves out the children hidden from this kind of
     * ray, as if they were not there (measured on POV-Ray 3.7: a union or
     * merge of two spheres, one no_image, shows only the other whole to the
     * camera; one no_shadow casts no shadow).  Intersection and difference
     * ignore their children's flags (measured: identical pictures with and
     * without no_image/no_shadow on a child); only the node's own count.
     * Not matched: a merge child with no_shadow (1.3 % of pixels off in
     * scenes/csg_child_flags' variant; leaving the child in the inside
     * test, or testing the leaf of each crossing, is no closer). */
    unsigned hide = (c->kind == CSG_UNION || c->kind == CSG_MERGE) ? out->skip : 0;
    /* A caller that stops at the first opaque hit (a shadow feeler) gets
     * the list up to the first kept one; the children still list all their
     * hits, since this node may reject the one a child would stop at. */
    bool stop = out->stop_opaque;
    out->stop_opaque = false;
    /* A caller that wants only the nearest hit (bvh_nearest) gets the
     * kept hits that were the nearest so far when found: once a hit is
     * kept, the later children are asked only up to it, and hits of a
     * child beyond it are not tested.  The children themselves list all
     * their hits in that interval (the node decides which it keeps). */
    bool nearest = out->nearest_only;
    out->nearest_only = false;
    double tcut = tmax;
    for (int i = 0; i < last; i++) {
        const Object *ch = c->children[i];
        if (ch->flags & hide)
            continue;
        if (!ray_meets_box(&c->boxes[i], &sr, tmin, tcut))
            continue;
        int start = out->n;
        object_intersect(ch, r, tmin, tcut, out);
        int w = start;
        for (int k = start; k < out->n; k++) {
            Hit h = out->hits[k];
            if (nearest && !(h.t < tcut))
                continue; /* not nearer than a kept hit: the caller ignores it */
            Probe q = {.p = v3_madd(r->o, r->d, h.t), .h = &h};
            q.scale = inf_norm(q.p) + fabs(h.t) * inf_norm(r->d);
            if (csg_keep(c, i, &q, hide)) {
                out->hits[w++] = h;
                if (nearest)
                    tcut = h.t;
                if (stop && (h.obj->flags & OBJ_OPAQUE))
                    break;
            }
        }
        out->n = w;
        if (stop && w > start && (out->hits[w - 1].obj->flags & OBJ_OPAQUE))
            break;
    }
    out->stop_opaque = stop;
    out->nearest_only = nearest;
    return out->n - n0;
}

static bool csg_inside(const Object *o, Vec3 p)
{
    const Csg *c = (const Csg *)o;
    switch (c->kind) {
    case CSG_UNION:
    case CSG_MERGE:
        for (int j = 0; j < c->n; j++)
            if (child_inside(c, j, p))
                return true;
        return false;
    case CSG_INTERSECTION:
    case CSG_CLIP:
        for (int j = 0; j < c->n; j++)
            if (!child_inside(c, j, p))
                return false;
        return c->n > 0;
    case CSG_DIFFERENCE:
        if (c->n == 0 || !child_inside(c, 0, p))
            return false;
        for (int j = 1; j < c->n; j++)
            if (child_inside(c, j, p))
                return false;
        return true;
    case CSG_BOUND:
        return c->n > 0 && child_inside(c, 0, p);
    }
    return false;
}

static Vec3 csg_normal(const Object *o, Vec3 p, const Hit *h)
{
    /* Never called: hits carry their leaf.  Answer something sane. */
    (void)o;
    (void)h;
    return v3_norm(p);
}

/* Contract: POV-Ray's post-processing of compound objects, run once per
 * render by object_prepare() on the root, top-down:
 *  - a child without a texture (or interior) takes the node's (the
 *    visibility flags are not inherited: csg_intersect hides flagged
 *    children of a union or merge, and the BVH the flagged root).
 *    POV-Ray does this when the finished top-level object enters the
 *    scene, not when a CSG is declared, so `object { Declared pigment
 *    { ... } }` still reaches the untextured children (measured); doing it
 *    here has the same effect;
 *  - every child is prepared and its world box recorded in c->boxes, so
 *    csg_intersect can cull by box; the node's own box, joined or met from
 *    those and narrowed by csg_region_box(), goes into c->bound. */
static BBox csg_children_box(const Csg *c);

/* Volume of box b (infinite if unbounded; 0 if empty). */
static double box_volume(const BBox *b)
{
    if (bbox_is_infinite(b))
        return INFINITY;
    Vec3 d = v3_sub(b->hi, b->lo);
    if (d.x < 0.0 || d.y < 0.0 || d.z < 0.0)
        return 0.0;
    return d.x * d.y * d.z;
}

/* CSG_BOUND_VOLUME: do the bounds help, their boxes' overlap holding less
 * volume than the object's box (POV-Ray 3.7 measured: a cylinder of radius
 * 0.8 from -y to y, box volume 5.12, loses a box of volume 6 as bound, one
 * of radius 0.9, 6.48, keeps it)?  c->boxes must be filled. */
static bool bounds_help(const Csg *c)
{
    if (c->n < 2)
        return false;
    BBox b = c->boxes[1];
    for (int i = 2; i < c->n; i++)
        b = box_meet(b, c->boxes[i]);
    return box_volume(&b) < box_volume(&c->boxes[0]);
}

static void csg_prepare(Object *o)
{
    Csg *c = (Csg *)o;
    for (int i = 0; i < c->n; i++) {
        Object *ch = c->children[i];
        if (!ch->texture)
            ch->texture = o->texture;
        if (!ch->interior)
            ch->interior = o->interior;
        object_prepare(ch);
        c->boxes[i] = object_world_box(ch);
    }
    if (c->kind == CSG_BOUND)
        c->bound_dropped = c->bound_rule == CSG_BOUND_DROP ||
                           ((c->bound_rule == CSG_BOUND_VOLUME ||
                             c->bound_rule == CSG_BOUND_VOLUME_SIMPLE) &&
                            !bounds_help(c));
    c->bound = csg_region_box(c, csg_children_box(c));
}

/* Contract: the node's world box, as csg_prepare() left it (bbox_infinite()
 * before that). */
static BBox csg_bounds(const Object *o)
{
    return ((const Csg *)o)->bound;
}

/* Contract: the node's world box (its transform is always NULL) from the
 * children's boxes csg_prepare() recorded. */
static BBox csg_children_box(const Csg *c)
{
    if (c->n == 0) {
        BBox e = {v3(0, 0, 0), v3(0, 0, 0)};
        return e;
    }
    BBox b = c->boxes[0];
    switch (c->kind) {
    case CSG_UNION:
    case CSG_MERGE:
        for (int i = 1; i < c->n; i++)
            b = box_join(b, c->boxes[i]);
        break;
    case CSG_INTERSECTION:
        /* The surface lies on some child and inside every other child. */
        b = region_box(c, 0);
        for (int i = 1; i < c->n; i++)
            b = box_meet(b, region_box(c, i));
        if (bbox_is_infinite(&b)) {
            b = c->boxes[0];
            for (int i = 1; i < c->n; i++)
                b = box_join(b, c->boxes[i]);
        }
        break;
    case CSG_DIFFERENCE:
        b = region_box(c, 0);
        if (bbox_is_infinite(&b)) {
            for (int i = 1; i < c->n; i++)
                b = box_join(b, c->boxes[i]);
        }
        break;
    case CSG_CLIP:
        for (int i = 1; i < c->n; i++)
            b = box_meet(b, region_box(c, i));
        break;
    case CSG_BOUND:
        /* Every hit lies on children[0], in its box, wherever the ray met
         * the bounds: its box is the node's when finite (a smaller one
         * would lose hits POV-Ray shows).  An infinite object (a quadric)
         * is boxed by its bounds instead, which the ray must meet. */
        if (bbox_is_infinite(&b) && !c->bound_dropped)
            for (int i = 1; i < c->n; i++)
                b = box_meet(b, region_box(c, i));
        break;
    }
    /* An empty meet stays a valid (degenerate) box that no ray meets. */
    if (b.lo.x > b.hi.x || b.lo.y > b.hi.y || b.lo.z > b.hi.z) {
        BBox e = {v3(1, 1, 1), v3(-1, -1, -1)};
        return e;
    }
    return b;
}

const ObjectClass csg_class = {
    .name = "csg",
    .csg = true,
    .intersect = csg_intersect,
    .inside = csg_inside,
    .normal = csg_normal,
    .bounds = csg_bounds,
    .prepare = csg_prepare,
    .size = sizeof(Csg),
};

Object *csg_new(Arena *a, CsgKind kind, Object *const *children, int n)
{
    Csg *c = arena_alloc(a, sizeof *c);
    if (!c)
        return NULL;
    c->base.cls = &csg_class;
    c->kind = kind;
    c->bound = bbox_infinite();
    if (n > 0) {
        c->children = arena_dup(a, children, (size_t)n * sizeof *children);
        c->boxes = arena_alloc(a, (size_t)n * sizeof *c->boxes);
        if (!c->children || !c->boxes)
            return NULL;
    }
    c->n = n;
    return &c->base;
}

Object *object_copy(Arena *a, const Object *o)
{
    if (!o || o->cls->size < sizeof(Object))
        return NULL;
    Object *n = arena_dup(a, o, o->cls->size);
    if (!n || !o->cls->csg)
        return n;
    Csg *c = (Csg *)n;
    if (c->n == 0)
        return n;
    Object **kids = arena_alloc(a, (size_t)c->n * sizeof *kids);
    c->boxes = arena_dup(a, c->boxes, (size_t)c->n * sizeof *c->boxes);
    if (!kids || !c->boxes)
        return NULL;
    for (int i = 0; i < c->n; i++) {
        kids[i] = object_copy(a, c->children[i]);
        if (!kids[i])
            return NULL;
    }
    c->children = kids;
    return n;
}
