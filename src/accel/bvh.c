/* bvh.c — render stage (acceleration): BVH queries.  Nearest hit with
 * ordered traversal (the child on the side the ray comes from first, by
 * the sign of the ray direction along the node's split axis), any-hit
 * segment traversal for shadow feelers, and the plain list used for small
 * scenes.  The tree is built in bvh_build.c. */
#include "accel/bvh.h"

#include <float.h>
#include <math.h>

#include "math/raybox.h"
#include "shapes/shapes.h"
#include "util/alloc.h"

/* Deepest traversal stack.  The tree is at most 96 + 32 levels deep
 * (bvh_build.c: median splits from depth 96 on halve the count), and
 * traversal down a depth-d path holds at most d + 1 entries. */
#define BVH_STACK 160

/* Does the segment (t0, t1) of the ray meet the node's box?  (The test is
 * math/raybox.h's, shared with CSG, meshes and patches.) */
static inline bool slab_hit(const BvhNode *n, const RayBox *p, double t0, double t1,
                            BvhCounts *c)
{
    c->box_tests++;
    return raybox_hit_f(p, n->b6, t0, t1);
}

/* Does the segment (t0, t1) meet box b (an object's own world box, in a
 * list)?  A list has no boxes of its own and a cone, a torus or a CSG node
 * costs many box tests; a sphere's test is about as cheap as a box test,
 * so spheres skip it (bench/bvh_cross's list/tree crossover was measured
 * on spheres).  Infinite boxes meet every ray (no special case needed). */
static inline bool own_box_hit(const Object *o, const BBox *b, const RayBox *p, double t0,
                               double t1)
{
    if (o->cls == &sphere_class)
        return true;
    return raybox_hit_d(p, b->lo, b->hi, t0, t1);
}

/* Nearest-hit state shared by the list and tree loops. */
typedef struct Nearest {
    const Ray *r;
    double tmin, best;
    uint32_t best_order;
    unsigned skip;
    bool found;
    const Object *best_obj; /* the scene object of the best hit */
    double best_entry;      /* where the ray enters its world box; NAN: not known yet */
    Hit *out;
    HitList hl;
    BvhCounts *counts;
} Nearest;

void bvh_count_slow(BvhCounts *c, const Object *o, int hits)
{
    int k = 0;
    while (k < c->n_kinds && c->cls[k] != o->cls)
        k++;
    if (k == c->n_kinds) {
        if (k < BVH_KINDS) {
            c->cls[k] = o->cls;
            c->n_kinds++;
        } else {
            k = BVH_KINDS - 1;
        }
    }
    if (c->cls[k] == o->cls) {
        /* the class's own entry, else the next one; a taken pair is left
         * to its first two classes (overwriting would make two classes
         * that hash alike evict each other on every call) */
        unsigned h = bvh_class_hash(o->cls), h2 = (h + 1) & (BVH_CLASS_HASH - 1);
        if (!c->slot[h])
            c->slot[h] = (unsigned char)(k + 1);
        else if (!c->slot[h2])
            c->slot[h2] = (unsigned char)(k + 1);
    }
    c->tests++;
    c->kind_tests[k]++;
    c->kind_hits[k] += hits > 0;
}

/* Two hits closer than this, relative to their distance, are one surface
 * met twice: coincident faces of touching objects (a brick standing on
 * another), which exporters write through different matrices, so their
 * distances differ by rounding (~1e-15 relative).  1e-10 is far above that
 * rounding and far below any gap a scene means (LeoCAD's bricks lifted by
 * 0.001 in 1 look different in POV-Ray). */
#define BVH_TIE_REL 1e-10

/* Where the ray enters object o's world box (-infinity for an unbounded
 * object: it is "entered" before anything else).  Only asked at near ties,
 * so boxes are not stored for this. */
static double box_entry(const Ray *r, const Object *o)
{
    BBox b = object_world_box(o);
    if (bbox_is_infinite(&b))
        return -INFINITY;
    const double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
    const double org[3] = {r->o.x, r->o.y, r->o.z}, d[3] = {r->d.x, r->d.y, r->d.z};
    double t0 = -INFINITY;
    for (int a = 0; a < 3; a++) {
        if (d[a] == 0.0)
            continue;
        double tn = ((d[a] > 0.0 ? lo[a] : hi[a]) - org[a]) / d[a];
        if (tn > t0)
            t0 = tn;
    }
    return t0;
}

/* Make hit h (of scene object o) the best one. */
static void near_take(Nearest *s, const Hit *h, const Object *o, uint32_t order, double entry)
{
    s->best = h->t;
    s->best_order = order;
    s->best_obj = o;
    s->best_entry = entry;
    *s->out = *h;
    s->found = true;
}

/* Intersect one object, keeping its hits that beat the current best.  At
 * a near tie (BVH_TIE_REL) the object whose bounding box the ray entered
 * first wins, as in POV-Ray: a filtering box standing on an opaque one
 * shows what lies beyond their common face whichever is declared first,
 * for boxes and meshes alike (scenes/coincident_faces.pov).  Then the
 * nearer hit, then the lower scene index (POV-Ray's own choice between two
 * faces entered together is rounding noise: speckle). */
static void near_try(Nearest *s, const Object *o, uint32_t order)
{
    if (o->flags & s->skip)
        return;
    s->hl.n = 0;
    /* Just above `best` by the tie tolerance, so near ties are reported:
     * best > 0 is normal (tmin > 0). */
    double lim = s->best < DBL_MAX ? s->best * (1.0 + 2.0 * BVH_TIE_REL) : INFINITY;
    int nh = object_intersect(o, s->r, s->tmin, lim, &s->hl);
    bvh_count(s->counts, o, nh);
    if (nh == 0)
        return;
    double entry = NAN;
    for (int k = 0; k < s->hl.n; k++) {
        const Hit *h = &s->hl.hits[k];
        double t = h->t;
        if (s->found && s->best_obj != o && fabs(t - s->best) <= BVH_TIE_REL * s->best) {
            if (isnan(s->best_entry))
                s->best_entry = box_entry(s->r, s->best_obj);
            if (isnan(entry))
                entry = box_entry(s->r, o);
            if (entry < s->best_entry ||
                (entry == s->best_entry &&
                 (t < s->best || (t == s->best && order < s->best_order))))
                near_take(s, h, o, order, entry);
        } else if (t < s->best) {
            near_take(s, h, o, order, entry);
        }
    }
}

bool bvh_nearest(const Bvh *b, const Ray *r, double tmin, double tmax, unsigned skip_flags,
                 Hit *out, BvhCounts *counts)
{
    Hit buf[16];
    Nearest s = {.r = r, .tmin = tmin, .best = tmax, .skip = skip_flags, .out = out,
                 .counts = counts, .best_entry = NAN};
    hitlist_init(&s.hl, buf, 16);
    s.hl.skip = skip_flags;
    s.hl.nearest_only = true; /* near_try's choice depends on o's nearest hit alone */
    for (int i = 0; i < b->n_unbounded; i++)
        near_try(&s, b->unbounded[i], b->unb_order[i]);
    RayBox p = raybox_pre(r->o, r->d);
    if (b->flat) {
        for (int i = 0; i < b->n_prims; i++)
            if (own_box_hit(b->objs[i], &b->boxes[i], &p, tmin, s.best))
                near_try(&s, b->objs[i], (uint32_t)i);
    } else if (b->n_nodes > 0) {
        uint32_t stack[BVH_STACK];
        int sp = 0;
        if (slab_hit(&b->nodes[0], &p, tmin, s.best, counts))
            stack[sp++] = 0;
        /* Every node on the stack met the ray when pushed; it is tested
         * again when popped only against the (maybe shorter) best t. */
        while (sp > 0) {
            const BvhNode *n = &b->nodes[stack[--sp]];
            for (;;) {
                if (n->count) {
                    for (uint32_t i = n->first; i < n->first + n->count; i++)
                        near_try(&s, b->objs[b->order[i]], b->order[i]);
                    break;
                }
                /* Children tested here; the near one (by the direction's
                 * sign on the split axis) is visited next, the far one
                 * pushed. */
                int nf = p.near[n->axis] > 2; /* 1: direction negative on the axis */
                const BvhNode *cn = &b->nodes[n->first + (uint32_t)nf];
                const BvhNode *cf = &b->nodes[n->first + (uint32_t)(1 - nf)];
                bool hn = slab_hit(cn, &p, tmin, s.best, counts),
                     hf = slab_hit(cf, &p, tmin, s.best, counts);
                if (hn && hf)
                    stack[sp++] = n->first + (uint32_t)(1 - nf);
                if (hn)
                    n = cn;
                else if (hf)
                    n = cf;
                else
                    break;
            }
            while (sp > 0 && !slab_hit(&b->nodes[stack[sp - 1]], &p, tmin, s.best, counts))
                sp--;
        }
    }
    hitlist_free(&s.hl);
    return s.found;
}

bool bvh_segment(const Bvh *b, const Ray *r, double tmin, double tmax, unsigned skip_flags,
                 BvhVisit visit, void *ctx, BvhCounts *counts)
{
    for (int i = 0; i < b->n_unbounded; i++)
        if (!(b->unbounded[i]->flags & skip_flags) && visit(ctx, b->unbounded[i]))
            return true;
    RayBox p = raybox_pre(r->o, r->d);
    if (b->flat) {
        for (int i = 0; i < b->n_prims; i++)
            if (!(b->objs[i]->flags & skip_flags) &&
                own_box_hit(b->objs[i], &b->boxes[i], &p, tmin, tmax) && visit(ctx, b->objs[i]))
                return true;
        return false;
    }
    if (b->n_nodes == 0)
        return false;
    uint32_t stack[BVH_STACK];
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const BvhNode *n = &b->nodes[stack[--sp]];
        if (!slab_hit(n, &p, tmin, tmax, counts))
            continue;
        if (n->count) {
            for (uint32_t i = n->first; i < n->first + n->count; i++) {
                const Object *o = b->objs[b->order[i]];
                if (!(o->flags & skip_flags) && visit(ctx, o))
                    return true;
            }
        } else {
            int nf = p.near[n->axis] > 2; /* 1: direction negative on the axis */
            stack[sp++] = n->first + (uint32_t)(1 - nf);
            stack[sp++] = n->first + (uint32_t)nf;
        }
    }
    return false;
}

size_t bvh_bytes(const Bvh *b)
{
    return (size_t)b->n_nodes * sizeof(BvhNode) +
           (size_t)(b->flat ? 0 : b->n_prims) * sizeof(uint32_t) +
           (size_t)b->n_unbounded * (sizeof(Object *) + sizeof(uint32_t)) +
           (size_t)(b->boxes ? b->n_prims : 0) * sizeof(BBox);
}

void bvh_free(Bvh *b)
{
    pt_free(b->nodes);
    pt_big_free(b->order);
    pt_free(b->boxes);
    pt_free(b->unbounded);
    pt_free(b->unb_order);
    *b = (Bvh){0};
}
