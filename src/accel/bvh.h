/* bvh.h — render stage (acceleration): a bounding volume hierarchy over
 * the scene's objects, built once before a render and read-only during it.
 * Works for any ObjectClass through object_world_box() (the tree keeps its
 * own float copy of the boxes; objects carry none); objects without a
 * finite box (planes, inverses, infinite CSG) are kept in a separate list
 * that every query visits. */
#ifndef PT_BVH_H
#define PT_BVH_H

#include <stdbool.h>
#include <stdint.h>

#include "scene/scene.h"

/* Below this many bounded objects the BVH is a plain list (no boxes, no
 * nodes).  bench/bvh_cross measured the crossover (shared, noisy machine,
 * two runs): the tree beats the list from 7-14 spheres and from 3-4 boxes
 * on; 6 is between the cheapest kind and the others (tori, CSG, meshes
 * cost more per test than boxes and gain more from the tree). */
#define BVH_MIN_OBJECTS 6

/* Most objects in one leaf; the SAH may make smaller leaves. */
#define BVH_MAX_LEAF 4

/* Children of one node of the tree. */
#define BVH_WIDTH 4

/* One node of the flattened 4-wide tree, 128 bytes (two cache lines;
 * nodes start on a 64-byte boundary).  box[2a][k] and box[2a + 1][k] are
 * child k's lo and hi on axis a, float, rounded outward, so one SIMD test
 * reads the four children's planes of an axis at once (accel/box4.h).  An
 * unused slot has the empty box (lo +inf, hi -inf), which no ray meets.
 * child[k] is an inner node's index, or (BVH_LEAF set) a leaf: prims
 * order[first, first + count) with first = child & BVH_LEAF_FIRST and
 * count = 1 + (child >> BVH_LEAF_COUNT_SHIFT & 7) (bvh_leaf_ref,
 * bvh_leaf_end).
 *
 * The node is the collapse of up to three splits of the binary SAH tree
 * (bvh_build.c), and its children are visited in that tree's order: at
 * each split the child on the side the ray comes from first, by the sign
 * of the direction along the split's axis.  Byte `oct` of `order` lists
 * the four slots in that order (two bits each, first in the low bits) for
 * a ray of octant oct (bit a set: the direction's sign bit on axis a). */
typedef struct BvhNode {
    float box[6][BVH_WIDTH];
    uint32_t child[BVH_WIDTH];
    uint64_t order;
    uint8_t n_child; /* used slots (the first n_child) */
    uint8_t pad_[7];
} BvhNode;

#define BVH_LEAF 0x80000000u
#define BVH_LEAF_FIRST 0x0fffffffu
/* Most bounded objects a tree can index (28 bits of a leaf's first prim;
 * 2^28 objects would take some 40 GB of scene). */
#define BVH_MAX_PRIMS ((int)BVH_LEAF_FIRST)
/* A leaf reference's count - 1 sits in the 3 bits above its first prim. */
#define BVH_LEAF_COUNT_SHIFT 28

/* The leaf reference of prims order[first, first + count), 1 <= count <= 8. */
static inline uint32_t bvh_leaf_ref(uint32_t first, uint32_t count)
{
    return BVH_LEAF | (count - 1) << BVH_LEAF_COUNT_SHIFT | first;
}
/* One past the last prim of leaf reference ref (its first: ref & BVH_LEAF_FIRST). */
static inline uint32_t bvh_leaf_end(uint32_t ref)
{
    return (ref & BVH_LEAF_FIRST) + 1 + (ref >> BVH_LEAF_COUNT_SHIFT & 7u);
}

/* Leaves hold no object pointers: a leaf's prims are order[first ..
 * first + count), scene indices into objs (4 bytes a primitive instead of
 * 12; the index is also what breaks ties). */
typedef struct Bvh {
    BvhNode *nodes; /* 64-byte aligned, inside nodes_mem */
    void *nodes_mem;
    int n_nodes;
    Object *const *objs;  /* the scene's objects (not owned) */
    uint32_t *order;      /* bounded objects' scene indices in leaf order (NULL when flat) */
    int n_prims;          /* bounded objects (all objects, when flat) */
    const Object **unbounded; /* visited by every query, scene order */
    uint32_t *unb_order;
    int n_unbounded;
    bool flat; /* no tree: objs[0 .. n_prims) is tested in order */
    BBox *boxes; /* flat only: world box of each prim (infinite if unbounded) */
    double root_lo[3], root_hi[3]; /* tree only: the box of all its nodes */
    /* Tree only: origins outside this box are moved to the root box
     * before the float box tests (accel/box4.h: box4_ray). */
    double far_lo[3], far_hi[3];
} Bvh;

/* BVH_AUTO: a tree from BVH_MIN_OBJECTS bounded objects on, else a list;
 * the others force one or the other (tests, benchmarks). */
typedef enum BvhMode { BVH_AUTO, BVH_FORCE_LIST, BVH_FORCE_TREE } BvhMode;

/* Build over objs[0..n) (each already object_prepare()d), using up to `threads`
 * threads (<= 0: one).  Binned SAH (Wald, "On fast construction of
 * SAH-based bounding volume hierarchies", IEEE RT 2007).  The object array
 * must outlive b (the tree and the list refer to it).  Returns false if memory ran out
 * (b is then empty and may be freed). */
bool bvh_build(Bvh *b, Object *const *objs, int n, int threads, BvhMode mode);
void bvh_free(Bvh *b);

/* Most object kinds counted separately (more share the last slot). */
#define BVH_KINDS 24

/* Query counters, one set per thread: object intersection calls by kind
 * (with how many found a hit), and node box tests.  The kinds are slots:
 * cls[k] is the class of the objects whose stat_kind is k (the renderer
 * fills cls and n_kinds and numbers its objects before tracing, the same
 * for every thread: bvh_kinds_assign).  All zero is the empty state (every
 * object then counts in slot 0). */
typedef struct BvhCounts {
    unsigned long long box_tests;
    const ObjectClass *cls[BVH_KINDS];
    unsigned long long kind_tests[BVH_KINDS], kind_hits[BVH_KINDS];
    int n_kinds;
} BvhCounts;

/* Number the kinds of objs[0..n) into c->cls (in order of first
 * appearance; beyond BVH_KINDS kinds the last slot is shared) and set each
 * object's stat_kind to its slot.  Once per render, before tracing. */
void bvh_kinds_assign(BvhCounts *c, Object *const *objs, int n);

/* Count one intersection call of o that found `hits` hits.  Inline, and
 * an index held by the object: it is called once per object test (a
 * search of the class's slot by hashing its address was 4 % of a small
 * scene's instructions). */
static inline void bvh_count(BvhCounts *c, const Object *o, int hits)
{
    unsigned k = o->stat_kind;
    c->kind_tests[k]++;
    c->kind_hits[k] += hits > 0;
}

/* Intersection calls counted in all (the sum over the kinds). */
unsigned long long bvh_count_tests(const BvhCounts *c);

/* Nearest hit with t in (tmin, tmax) among objects with none of skip_flags;
 * ties in t go to the object earliest in the scene, as the plain list
 * gives them. */
bool bvh_nearest(const Bvh *b, const Ray *r, double tmin, double tmax, unsigned skip_flags,
                 Hit *out, BvhCounts *counts);

/* Any-hit traversal: calls visit(ctx, o) for every object with none of
 * skip_flags whose box the segment (tmin, tmax) of r meets (and every
 * unbounded one), nearest subtrees first, until visit returns true.
 * Returns true if a visit stopped it. */
typedef bool (*BvhVisit)(void *ctx, const Object *o);
bool bvh_segment(const Bvh *b, const Ray *r, double tmin, double tmax, unsigned skip_flags,
                 BvhVisit visit, void *ctx, BvhCounts *counts);

/* A shaft (Haines and Wallace, "Shaft culling for efficient ray-traced
 * radiosity", Eurographics Workshop on Rendering 1991): the convex hull of
 * point p and the box [lo, hi], which holds every segment from p to a
 * point of the box (the shadow feelers from one point to an area light).
 * lo and hi are padded already (see bvh_shaft_init). */
typedef struct BvhShaft {
    double p[3], lo[3], hi[3];
    double hlo[3], hhi[3]; /* the hull's own box */
    double scale;          /* largest |coordinate| of p and the box */
    double tmin;           /* feelers start there (render_ray_tmin) */
    /* Lines in the projections along the axes, through p and a corner of
     * the box, with the whole box on one side (bvh.c: shaft_box). */
    struct {
        int i, j;      /* the projection's axes */
        double cx, cy; /* the corner - p */
        bool neg, pos; /* the box lies on the side <= 0, >= 0 */
    } line[12];
    int n_lines;
    double rlo[3], rhi[3]; /* the box's lo and hi - p */
    double dmax;           /* largest |corner - p|_1 */
} BvhShaft;

/* The shaft from p to the box [lo, hi] (unpadded: the box of every point
 * a feeler may end at), for feelers whose crossings count from tmin on
 * (unit directions). */
void bvh_shaft_init(BvhShaft *s, Vec3 p, Vec3 lo, Vec3 hi, double tmin);

/* Most objects (bounded and unbounded each) a shaft list holds; beyond
 * that bvh_shaft_list gives up (the shaft then culls too little to pay). */
#define BVH_SHAFT_MAX 32

/* The objects of a tree that may meet a shaft, as a flat Bvh (`sub`, which
 * points into the struct: do not copy it). */
typedef struct BvhShaftList {
    Bvh sub;
    Object *objs[BVH_SHAFT_MAX];
    BBox boxes[BVH_SHAFT_MAX];
    const Object *unb[BVH_SHAFT_MAX];
    uint32_t unb_order[BVH_SHAFT_MAX];
} BvhShaftList;

/* Fill out->sub with the objects of b (none of skip_flags) whose boxes
 * may meet shaft s, and every unbounded one but the untransformed planes
 * no feeler of the shaft can cross after tmin, such that bvh_segment on
 * out->sub, for any segment inside the shaft, gives its visitor the same
 * objects that have a crossing of the segment, in the same order, as
 * bvh_segment on b (objects whose boxes the segment misses are never
 * visited by either; those of the list may be visited where b's tree
 * would not, and then have no crossing).  False (out unusable) when more
 * than BVH_SHAFT_MAX objects qualify, or when the order could differ: b's
 * tree splits along an axis on which feelers of the shaft run both ways,
 * and more than one object of the list could let light through (not
 * OBJ_OPAQUE, which CSG nodes never are), so the order of the filtering could round
 * differently. */
bool bvh_shaft_list(const Bvh *b, const BvhShaft *s, unsigned skip_flags, BvhShaftList *out);

/* Bytes held by the built structure (nodes and prim arrays). */
size_t bvh_bytes(const Bvh *b);

#endif /* PT_BVH_H */
