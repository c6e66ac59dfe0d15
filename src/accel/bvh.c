/* bvh.c — render stage (acceleration): BVH queries.  Nearest hit and
 * any-hit segment traversal (shadow feelers) of the 4-wide tree, whose
 * node's four child boxes are tested at once (accel/box4.h: SSE2, or the
 * same float operations in C) and whose children are taken in the binary
 * tree's order (at each split the side the ray comes from first, by the
 * sign of its direction along the split axis: bvh.h's BvhNode.order); the
 * plain list used for small scenes; shaft lists.  The tree is built in
 * bvh_build.c. */
#include "accel/bvh.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#include "accel/box4.h"
#include "math/raybox.h"
#include "shapes/shapes.h"
#include "util/alloc.h"

/* Deepest traversal stack.  The binary tree the nodes collapse is at most
 * 96 + 32 levels deep (bvh_build.c: median splits from depth 96 on halve
 * the count), so a path has at most 128 nodes, and traversal down it holds
 * at most 3 entries a node (the children met but one) and the root. */
#define BVH_STACK (3 * 128 + 1)

/* One stack entry: a child reference (bvh.h: node index or leaf) and
 * where the ray enters its box. */
typedef struct StackEntry {
    uint32_t ref;
    float t0;
} StackEntry;

/* The index of the one bit set in a mask of BVH_WIDTH bits. */
static inline unsigned ctz4(unsigned m)
{
    return m & 1u ? 0u : m & 2u ? 1u : m & 4u ? 2u : 3u;
}

/* Push node n's children of `mask` (box4_hit's) so that they pop in the
 * visiting order of the ray's octant (bvh.h: BvhNode.order). */
static inline int push_children(StackEntry *stack, int sp, const BvhNode *n, unsigned oct,
                                unsigned mask, const float t0[BVH_WIDTH])
{
    unsigned perm = (unsigned)(n->order >> (8 * oct)) & 0xffu;
    for (int i = BVH_WIDTH - 1; i >= 0; i--) {
        unsigned k = (perm >> (2 * i)) & 3u;
        if (mask & (1u << k)) {
            stack[sp].ref = n->child[k];
            stack[sp++].t0 = t0[k];
        }
    }
    return sp;
}

/* One stack entry of the double-precision traversal (small trees). */
typedef struct StackEntryD {
    uint32_t ref;
    double t0;
} StackEntryD;

/* push_children for the double-precision traversal. */
static inline int push_children_d(StackEntryD *stack, int sp, const BvhNode *n, unsigned oct,
                                  unsigned mask, const double t0[BVH_WIDTH])
{
    unsigned perm = (unsigned)(n->order >> (8 * oct)) & 0xffu;
    for (int i = BVH_WIDTH - 1; i >= 0; i--) {
        unsigned k = (perm >> (2 * i)) & 3u;
        if (mask & (1u << k)) {
            stack[sp].ref = n->child[k];
            stack[sp++].t0 = t0[k];
        }
    }
    return sp;
}

/* Trees of at most this many nodes are traversed with the double test
 * (accel/box4.h: box4d_hit) instead of the float one: its setup is some
 * 20 instructions against box4_ray's 150, its node test some 45 more than
 * box4_hit's, and a query of such a tree tests few nodes.  Measured
 * (callgrind): see the commit introducing it. */
#define BVH_DOUBLE_NODES 8

/* A BBox's six numbers in the order math/raybox.h reads a box (lo x y z,
 * hi x y z), in place. */
_Static_assert(sizeof(BBox) == 6 * sizeof(double) && offsetof(BBox, hi) == 3 * sizeof(double),
               "BBox is six doubles, lo then hi");
static inline const double *box6(const BBox *b)
{
    return (const double *)(const void *)b;
}

/* Does a list's object of world box b need its box tested before its own
 * intersection?  A list has no boxes of its own; every bounded object's
 * box is tested, spheres too: the box test (about 30 instructions) rejects
 * a sphere the ray misses for less than the call of its intersection
 * (about 90 with the hit list's bookkeeping; measured: scenes/ambient.pov,
 * four spheres and a box, 103.0M -> 86.7M instructions).  Unbounded
 * objects skip it: their infinite box (bbox_infinite()) meets every ray. */
static inline bool own_box_wanted(const BBox *b)
{
    return !(b->lo.x <= -DBL_MAX);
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

void bvh_kinds_assign(BvhCounts *c, Object *const *objs, int n)
{
    for (int i = 0; i < n; i++) {
        const ObjectClass *cls = objs[i]->cls;
        int k = 0;
        while (k < c->n_kinds && c->cls[k] != cls)
            k++;
        if (k == c->n_kinds) {
            if (k < BVH_KINDS)
                c->cls[c->n_kinds++] = cls;
            else
                k = BVH_KINDS - 1;
        }
        objs[i]->stat_kind = (unsigned short)k;
    }
}

unsigned long long bvh_count_tests(const BvhCounts *c)
{
    unsigned long long t = 0;
    for (int k = 0; k < BVH_KINDS; k++)
        t += c->kind_tests[k];
    return t;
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

/* The tree part of bvh_nearest for a small tree (BVH_DOUBLE_NODES): the
 * float traversal's order and structure, with the double test. */
static void near_tree_d(const Bvh *b, Nearest *s, double tmin)
{
    Box4RayD r4;
    box4d_ray(&r4, s->r->o, s->r->d);
    StackEntryD stack[BVH_STACK];
    int sp = 0;
    uint32_t ref = 0; /* the root */
    for (;;) {
        if (ref & BVH_LEAF) {
            uint32_t first = ref & BVH_LEAF_FIRST, end = bvh_leaf_end(ref);
            for (uint32_t i = first; i < end; i++)
                near_try(s, b->objs[b->order[i]], b->order[i]);
        } else {
            const BvhNode *n = &b->nodes[ref];
            double t0[BVH_WIDTH];
            s->counts->box_tests += n->n_child;
            unsigned mask = box4d_hit(n, &r4, tmin, s->best, t0);
            if (mask) {
                if (!(mask & (mask - 1))) { /* one child met: go down */
                    ref = n->child[ctz4(mask)];
                    continue;
                }
                sp = push_children_d(stack, sp, n, r4.oct, mask, t0);
                ref = stack[--sp].ref;
                continue;
            }
        }
        while (sp > 0 && box4d_beyond(stack[sp - 1].t0, s->best))
            sp--;
        if (sp == 0)
            break;
        ref = stack[--sp].ref;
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
    if (b->flat) {
        /* The ray's slab data only once a box is tested (a list of
         * spheres and planes needs none). */
        RayBox p;
        bool have_p = false;
        for (int i = 0; i < b->n_prims; i++) {
            const Object *o = b->objs[i];
            if (o->flags & skip_flags)
                continue;
            if (own_box_wanted(&b->boxes[i])) {
                if (!have_p) {
                    p = raybox_pre(r->o, r->d);
                    have_p = true;
                }
                if (!raybox_hit_6(&p, box6(&b->boxes[i]), tmin, s.best))
                    continue;
            }
            near_try(&s, o, (uint32_t)i);
        }
    } else if (b->n_nodes > 0 && b->n_nodes <= BVH_DOUBLE_NODES) {
        near_tree_d(b, &s, tmin);
    } else if (b->n_nodes > 0) {
        Box4Ray r4;
        box4_ray(&r4, r->o, r->d, b->root_lo, b->root_hi, b->far_lo, b->far_hi);
        box4_segment(&r4, tmin, s.best);
        float cull = box4_beyond(r4.tmax);
        StackEntry stack[BVH_STACK];
        int sp = 0;
        uint32_t ref = 0; /* the root */
        for (;;) {
            if (ref & BVH_LEAF) {
                uint32_t first = ref & BVH_LEAF_FIRST, end = bvh_leaf_end(ref);
                double before = s.best;
                for (uint32_t i = first; i < end; i++)
                    near_try(&s, b->objs[b->order[i]], b->order[i]);
                if (s.best != before) {
                    box4_segment(&r4, tmin, s.best);
                    cull = box4_beyond(r4.tmax);
                }
            } else {
                const BvhNode *n = &b->nodes[ref];
                float t0[BVH_WIDTH];
                counts->box_tests += n->n_child;
                unsigned mask = box4_hit(n, &r4, t0);
                if (mask) {
                    if (!(mask & (mask - 1))) { /* one child met: go down */
                        ref = n->child[ctz4(mask)];
                        continue;
                    }
                    /* The nearest goes down, the others wait on the stack. */
                    sp = push_children(stack, sp, n, r4.oct, mask, t0);
                    ref = stack[--sp].ref;
                    continue;
                }
            }
            /* Every entry met the ray when pushed; it is dropped now if it
             * starts beyond the (maybe shorter) best t. */
            while (sp > 0 && stack[sp - 1].t0 > cull)
                sp--;
            if (sp == 0)
                break;
            ref = stack[--sp].ref;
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
    RayBox p;
    if (b->flat) {
        /* The ray's slab data only once a box is tested: spheres and the
         * infinite boxes of unbounded objects (bbox_infinite()'s, which
         * meet every ray) need none (a shaft list may hold nothing else). */
        bool have_p = false;
        for (int i = 0; i < b->n_prims; i++) {
            const Object *o = b->objs[i];
            if (o->flags & skip_flags)
                continue;
            if (own_box_wanted(&b->boxes[i])) {
                if (!have_p) {
                    p = raybox_pre(r->o, r->d);
                    have_p = true;
                }
                if (!raybox_hit_6(&p, box6(&b->boxes[i]), tmin, tmax))
                    continue;
            }
            if (visit(ctx, o))
                return true;
        }
        return false;
    }
    if (b->n_nodes == 0)
        return false;
    if (b->n_nodes <= BVH_DOUBLE_NODES) {
        Box4RayD rd;
        box4d_ray(&rd, r->o, r->d);
        StackEntryD stack[BVH_STACK];
        int sp = 0;
        stack[sp++] = (StackEntryD){0, tmin};
        while (sp > 0) {
            uint32_t ref = stack[--sp].ref;
            if (ref & BVH_LEAF) {
                uint32_t first = ref & BVH_LEAF_FIRST, end = bvh_leaf_end(ref);
                for (uint32_t i = first; i < end; i++) {
                    const Object *o = b->objs[b->order[i]];
                    if (!(o->flags & skip_flags) && visit(ctx, o))
                        return true;
                }
                continue;
            }
            const BvhNode *n = &b->nodes[ref];
            double t0[BVH_WIDTH];
            counts->box_tests += n->n_child;
            unsigned mask = box4d_hit(n, &rd, tmin, tmax, t0);
            if (mask)
                sp = push_children_d(stack, sp, n, rd.oct, mask, t0);
        }
        return false;
    }
    Box4Ray r4;
    box4_ray(&r4, r->o, r->d, b->root_lo, b->root_hi, b->far_lo, b->far_hi);
    box4_segment(&r4, tmin, tmax);
    StackEntry stack[BVH_STACK];
    int sp = 0;
    stack[sp++] = (StackEntry){0, r4.tmin};
    while (sp > 0) {
        uint32_t ref = stack[--sp].ref;
        if (ref & BVH_LEAF) {
            uint32_t first = ref & BVH_LEAF_FIRST, end = bvh_leaf_end(ref);
            for (uint32_t i = first; i < end; i++) {
                const Object *o = b->objs[b->order[i]];
                if (!(o->flags & skip_flags) && visit(ctx, o))
                    return true;
            }
            continue;
        }
        const BvhNode *n = &b->nodes[ref];
        float t0[BVH_WIDTH];
        counts->box_tests += n->n_child;
        unsigned mask = box4_hit(n, &r4, t0);
        if (mask)
            sp = push_children(stack, sp, n, r4.oct, mask, t0);
    }
    return false;
}

/* Padding of shafts and of the boxes tested against them, relative to
 * the largest |coordinate| involved.  It must exceed everything by which a
 * crossing bvh_segment would report can lie outside the box tested: the
 * slab test's slack (RAYBOX_SLACK, 1e-9 of t), the rounding of the feeler's
 * end point and of the side tests below (some 1e-16), and a shape's own
 * error in placing its hit (1e-6 is far above all of them, and far below
 * any gap between objects that culling could use). */
#define BVH_SHAFT_PAD 1e-6
/* Floor of the scale, for a shaft and boxes all at the origin. */
#define BVH_SHAFT_TINY 1e-300

static double shaft_absmax(const double v[3], double m)
{
    for (int a = 0; a < 3; a++)
        m = fabs(v[a]) > m ? fabs(v[a]) : m;
    return m;
}

void bvh_shaft_init(BvhShaft *s, Vec3 p, Vec3 lo, Vec3 hi, double tmin)
{
    s->tmin = tmin;
    const double pp[3] = {p.x, p.y, p.z}, l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    double m = shaft_absmax(pp, shaft_absmax(l, shaft_absmax(h, BVH_SHAFT_TINY)));
    double pad = BVH_SHAFT_PAD * m;
    s->scale = m;
    for (int a = 0; a < 3; a++) {
        s->p[a] = pp[a];
        s->lo[a] = l[a] - pad;
        s->hi[a] = h[a] + pad;
        s->hlo[a] = pp[a] < s->lo[a] ? pp[a] : s->lo[a];
        s->hhi[a] = pp[a] > s->hi[a] ? pp[a] : s->hi[a];
    }
    /* The L1 norm is separable: its largest value over the corners takes
     * the larger magnitude on each axis. */
    s->dmax = 0.0;
    for (int a = 0; a < 3; a++) {
        s->rlo[a] = s->lo[a] - s->p[a];
        s->rhi[a] = s->hi[a] - s->p[a];
        s->dmax += fabs(s->rlo[a]) > fabs(s->rhi[a]) ? fabs(s->rlo[a]) : fabs(s->rhi[a]);
    }
    /* The separating lines worth trying: through p and a corner c of the
     * box's projection, with the whole projection on one side.  The
     * projection lies in c + {a e1 + b e2 : a, b >= 0}, e1 and e2 its
     * edges from c (sx, 0) and (0, sy), so it is on one side exactly when
     * both edges are: side(x, y) = cx y - cy x is linear. */
    s->n_lines = 0;
    for (int k = 0; k < 3; k++) {
        static const int next[3][2] = {{1, 2}, {2, 0}, {0, 1}};
        int i = next[k][0], j = next[k][1];
        const double lx[2] = {s->rlo[i], s->rhi[i]}, ly[2] = {s->rlo[j], s->rhi[j]};
        for (int c = 0; c < 4; c++) {
            double cx = lx[c & 1], cy = ly[c >> 1];
            if (cx == 0.0 && cy == 0.0)
                continue;
            /* side(e1) = -cy sx, side(e2) = cx sy, sx = +-1 (lo: +1). */
            bool xlo = !(c & 1), ylo = !(c >> 1);
            bool e1_le = xlo ? cy >= 0.0 : cy <= 0.0, e1_ge = xlo ? cy <= 0.0 : cy >= 0.0;
            bool e2_le = ylo ? cx <= 0.0 : cx >= 0.0, e2_ge = ylo ? cx >= 0.0 : cx <= 0.0;
            bool neg = e1_le && e2_le, pos = e1_ge && e2_ge;
            if (!neg && !pos)
                continue;
            s->line[s->n_lines].i = i;
            s->line[s->n_lines].j = j;
            s->line[s->n_lines].cx = cx;
            s->line[s->n_lines].cy = cy;
            s->line[s->n_lines].neg = neg;
            s->line[s->n_lines].pos = pos;
            s->n_lines++;
        }
    }
}

/* May box [lo, hi] (world, finite or not) meet shaft s?  False only when
 * a plane separates them.  The hull of a point and a box and a box are
 * convex polytopes whose faces and edges are either parallel to an axis or
 * run from p to a corner of s's box; so every candidate separating axis of
 * the separating axis theorem is perpendicular to a coordinate axis, and
 * the test is exact (before padding) when done on the three projections
 * along the axes: in each, the hull's box, and the lines from p through
 * each corner of the light box that have the whole light box on one side
 * (s->line).  Against a line, the box's least and largest side values are
 * at the corners the signs of the line's direction pick (rounding is
 * monotonic, so the computed values keep that order). */
static bool shaft_box(const BvhShaft *s, const double lo[3], const double hi[3])
{
    double m = s->scale;
    for (int a = 0; a < 3; a++) {
        if (!(fabs(lo[a]) < DBL_MAX / 4) || !(fabs(hi[a]) < DBL_MAX / 4))
            return true; /* unbounded (or NaN): no test */
        m = fabs(lo[a]) > m ? fabs(lo[a]) : m;
        m = fabs(hi[a]) > m ? fabs(hi[a]) : m;
    }
    double pad = BVH_SHAFT_PAD * m, blo[3], bhi[3];
    for (int a = 0; a < 3; a++) {
        blo[a] = lo[a] - pad - s->p[a];
        bhi[a] = hi[a] + pad - s->p[a];
        if (bhi[a] < s->hlo[a] - s->p[a] || blo[a] > s->hhi[a] - s->p[a])
            return false;
    }
    for (int k = 0; k < s->n_lines; k++) {
        int i = s->line[k].i, j = s->line[k].j;
        double cx = s->line[k].cx, cy = s->line[k].cy;
        /* side(x, y) = cx y - cy x over the box (relative to p). */
        double bmin = cx * (cx > 0.0 ? blo[j] : bhi[j]) - cy * (cy > 0.0 ? bhi[i] : blo[i]);
        double bmax = cx * (cx > 0.0 ? bhi[j] : blo[j]) - cy * (cy > 0.0 ? blo[i] : bhi[i]);
        if ((s->line[k].neg && bmin > 0.0) || (s->line[k].pos && bmax < 0.0))
            return false;
    }
    return true;
}

/* Bound on the relative rounding of the plane's dist - n.p as
 * plane_intersect computes it (three roundings, 3.3e-16 of the sum of the
 * magnitudes at most; 30 times that). */
#define BVH_SHAFT_PLANE_ERR 1e-14
/* Least n.(q - p) / |q - p| over the shaft, relative, for the plane's
 * crossing to be bounded by it (below: the plane is kept). */
#define BVH_SHAFT_PLANE_SLOPE 1e-9

/* Can a feeler of shaft s (from p, unit direction towards a point q of
 * the box) cross plane pl (untransformed) with t > tmin?  plane_intersect
 * gives t = (dist - n.p) / n.d.  When the whole box lies on one side of p
 * along n, n.d has that side's sign for every feeler, of size at least
 * hmin / Dmax (hmin the least |n.(c - p)| over the box's corners c, Dmax
 * the largest |c - p|); t is then at most |dist - n.p| Dmax / hmin, or
 * negative when dist - n.p has the other sign.  A point lit on the plane
 * itself has dist - n.p at rounding level, far below tmin. */
static bool shaft_plane(const BvhShaft *s, const Plane *pl)
{
    const double n[3] = {pl->normal.x, pl->normal.y, pl->normal.z};
    if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)
        return false; /* never crossed */
    double g = pl->dist - (n[0] * s->p[0] + n[1] * s->p[1] + n[2] * s->p[2]);
    double gerr = BVH_SHAFT_PLANE_ERR * (fabs(pl->dist) + fabs(n[0] * s->p[0]) +
                                         fabs(n[1] * s->p[1]) + fabs(n[2] * s->p[2]));
    /* n.(c - p) over the corners: each axis's term is least (largest) at
     * lo or hi independently. */
    double hmin = 0.0, hmax = 0.0;
    for (int a = 0; a < 3; a++) {
        double u = n[a] * s->rlo[a], w = n[a] * s->rhi[a];
        hmin += u < w ? u : w;
        hmax += u > w ? u : w;
    }
    double dmax = s->dmax, slope = BVH_SHAFT_PLANE_SLOPE * dmax;
    if (hmin > slope) { /* n.d > 0 for every feeler */
        double gh = g + gerr;
        return gh > 0.0 && !(gh * dmax / hmin * (1.0 + BVH_SHAFT_PAD) < s->tmin);
    }
    if (hmax < -slope) { /* n.d < 0 */
        double gl = g - gerr;
        return gl < 0.0 && !(-gl * dmax / -hmax * (1.0 + BVH_SHAFT_PAD) < s->tmin);
    }
    return true;
}

/* Can object o of list or tree entry box [lo, hi] meet shaft s? */
static bool shaft_object(const BvhShaft *s, const Object *o, const double lo[3], const double hi[3])
{
    if (o->cls == &plane_class && !o->trans)
        return shaft_plane(s, (const Plane *)o);
    return shaft_box(s, lo, hi);
}

/* The slots of mask in the order a ray of octant oct visits node nd's
 * children, packed 3 bits each (first in the low bits, 4 ends the list). */
static unsigned kept_order(const BvhNode *nd, unsigned oct, unsigned mask)
{
    unsigned perm = (unsigned)(nd->order >> (8 * oct)) & 0xffu, seq = 0, sh = 0;
    for (int i = 0; i < BVH_WIDTH; i++) {
        unsigned k = (perm >> (2 * i)) & 3u;
        if (mask & (1u << k)) {
            seq |= k << sh;
            sh += 3;
        }
    }
    return seq | 4u << sh;
}

/* Can object o's crossings change a feeler's light other than by stopping
 * it (so the order among several such objects matters)? */
static bool shaft_filters(const Object *o)
{
    return !(o->flags & OBJ_OPAQUE); /* never set on CSG nodes */
}

bool bvh_shaft_list(const Bvh *b, const BvhShaft *s, unsigned skip_flags, BvhShaftList *out)
{
    Bvh *sub = &out->sub;
    *sub = (Bvh){.objs = out->objs,
                 .boxes = out->boxes,
                 .unbounded = out->unb,
                 .unb_order = out->unb_order,
                 .flat = true};
    int n = 0;
    if (b->flat) {
        /* The list's order is the scene's, whatever the ray. */
        for (int i = 0; i < b->n_prims; i++) {
            const BBox *w = &b->boxes[i];
            const double lo[3] = {w->lo.x, w->lo.y, w->lo.z}, hi[3] = {w->hi.x, w->hi.y, w->hi.z};
            if ((b->objs[i]->flags & skip_flags) || !shaft_object(s, b->objs[i], lo, hi))
                continue;
            if (n == BVH_SHAFT_MAX)
                return false;
            out->objs[n] = b->objs[i];
            out->boxes[n++] = *w;
        }
        sub->n_prims = n;
        return true;
    }
    int nf = 0; /* objects of the list that filter light */
    for (int i = 0; i < b->n_unbounded; i++) {
        const Object *o = b->unbounded[i];
        const double inf[3] = {INFINITY, INFINITY, INFINITY};
        if ((o->flags & skip_flags) || !shaft_object(s, o, inf, inf))
            continue;
        if (sub->n_unbounded == BVH_SHAFT_MAX)
            return false;
        nf += shaft_filters(o);
        out->unb[sub->n_unbounded] = o;
        out->unb_order[sub->n_unbounded++] = b->unb_order[i];
    }
    /* The sign of every feeler's direction along each axis: 1 positive
     * (a zero component counts as +0, as q - p gives it), -1 negative, 0
     * either. */
    int sign[3];
    for (int a = 0; a < 3; a++)
        sign[a] = s->lo[a] >= s->p[a] ? 1 : s->hi[a] < s->p[a] ? -1 : 0;
    /* The octants of the feelers: oct0 with any of the bits of `either`. */
    unsigned oct0 = 0, either = 0;
    for (int a = 0; a < 3; a++) {
        oct0 |= (unsigned)(sign[a] < 0) << a;
        either |= (unsigned)(sign[a] == 0) << a;
    }
    bool mixed = false;
    if (b->n_nodes > 0) {
        /* Entries: (node, slot) of a leaf child met, or (node, -1): an
         * inner node whose children are still to be tested.  Children are
         * pushed in reverse order, so the leaves are listed in
         * bvh_segment's order. */
        struct {
            uint32_t node;
            int slot;
        } stack[BVH_STACK];
        int sp = 0;
        stack[sp].node = 0;
        stack[sp++].slot = -1;
        while (sp > 0) {
            sp--;
            const BvhNode *nd = &b->nodes[stack[sp].node];
            int slot = stack[sp].slot;
            if (slot >= 0) {
                uint32_t ref = nd->child[slot];
                uint32_t first = ref & BVH_LEAF_FIRST, end = bvh_leaf_end(ref);
                BBox w = {v3(nd->box[0][slot], nd->box[2][slot], nd->box[4][slot]),
                          v3(nd->box[1][slot], nd->box[3][slot], nd->box[5][slot])};
                for (uint32_t i = first; i < end; i++) {
                    Object *o = b->objs[b->order[i]];
                    if (o->flags & skip_flags)
                        continue;
                    if (n == BVH_SHAFT_MAX)
                        return false;
                    nf += shaft_filters(o);
                    out->objs[n] = o;
                    out->boxes[n++] = w;
                }
                continue;
            }
            unsigned mask = 0;
            for (int k = 0; k < nd->n_child; k++) {
                const double lo[3] = {nd->box[0][k], nd->box[2][k], nd->box[4][k]};
                const double hi[3] = {nd->box[1][k], nd->box[3][k], nd->box[5][k]};
                if (shaft_box(s, lo, hi))
                    mask |= 1u << k;
            }
            if (!mask)
                continue;
            /* bvh_segment's order is the octant's.  Feelers that run both
             * ways along an axis of the node's splits may take its children
             * in another order: `mixed` when they do for the children met. */
            unsigned seq0 = kept_order(nd, oct0, mask);
            for (unsigned o = either; o; o = (o - 1) & either)
                mixed |= kept_order(nd, oct0 ^ o, mask) != seq0;
            unsigned perm = (unsigned)(nd->order >> (8 * oct0)) & 0xffu;
            uint32_t self = (uint32_t)(nd - b->nodes);
            for (int i = BVH_WIDTH - 1; i >= 0; i--) {
                unsigned k = (perm >> (2 * i)) & 3u;
                if (!(mask & (1u << k)))
                    continue;
                if (nd->child[k] & BVH_LEAF) {
                    stack[sp].node = self;
                    stack[sp++].slot = (int)k;
                } else {
                    stack[sp].node = nd->child[k];
                    stack[sp++].slot = -1;
                }
            }
        }
    }
    if (mixed && nf > 1)
        return false;
    sub->n_prims = n;
    return true;
}

size_t bvh_bytes(const Bvh *b)
{
    return (size_t)b->n_nodes * sizeof(BvhNode) + (b->nodes_mem ? 64 : 0) +
           (size_t)(b->flat ? 0 : b->n_prims) * sizeof(uint32_t) +
           (size_t)b->n_unbounded * (sizeof(Object *) + sizeof(uint32_t)) +
           (size_t)(b->boxes ? b->n_prims : 0) * sizeof(BBox);
}

void bvh_free(Bvh *b)
{
    pt_free(b->nodes_mem);
    pt_big_free(b->order);
    pt_free(b->boxes);
    pt_free(b->unbounded);
    pt_free(b->unb_order);
    *b = (Bvh){0};
}
