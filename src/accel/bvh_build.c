/* bvh_build.c — render stage (acceleration): BVH construction.  Binned
 * SAH after Wald, "On fast construction of SAH-based bounding volume
 * hierarchies" (IEEE Symposium on Interactive Ray Tracing 2007): at each
 * node the centroids are binned along all three axes, the split plane with
 * the least surface area cost among the bin boundaries is taken, and the
 * object references are partitioned in place.  Children are allocated in
 * pairs from an atomic counter, so subtrees build in parallel (one thread
 * per top subtree) into one flat node array. */
#include "accel/bvh.h"

#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "shapes/shapes.h"
#include "util/alloc.h"

/* Bins per axis; Wald finds 16 gives nearly full-sweep SAH quality.  Small
 * nodes use fewer (4 + n/4): with 10^6 objects there are ~10^6 nodes and
 * clearing and sweeping 48 bins each was half the build time. */
#define BVH_BINS 16

/* Nodes of this many objects or fewer become leaves without an SAH
 * evaluation: two sphere tests cost about what two child box tests and
 * one sphere test do, and this halves the number of nodes binned. */
#define BVH_TRIVIAL_LEAF 2

/* SAH costs of one box test and one object test (relative).  Object tests
 * go through a transform and a function pointer, several box tests' worth:
 * 2 was faster than 1 on the 100k-sphere bench. */
#define BVH_COST_NODE 1.0
#define BVH_COST_OBJ 2.0

/* From this depth on nodes are split at the median (count halves), so the
 * tree never outgrows the traversal stack (bvh.c, 128 entries) whatever
 * the SAH would choose for a pathological distribution. */
#define BVH_MEDIAN_DEPTH 96

/* A subtree with fewer references than this is built on the calling
 * thread (starting a thread costs about as much as binning 10^4 boxes). */
#define BVH_PARALLEL_MIN 20000

/* A reference to one object during the build: its box (lo xyz, hi xyz,
 * float, rounded outward) and its scene index, whose top bit (REF_COSTLY)
 * marks an object that is not a sphere, so it gets a leaf of its own.
 * The records themselves are partitioned, so every pass reads memory in
 * order (an index array into a box array made the build 2x slower on 10^6
 * spheres: cache misses).  28 bytes: the array is live at the peak of a
 * million-sphere render (with the scene and the nodes), so the flag
 * shares the index's word instead of taking 4 bytes of its own. */
typedef struct PrimRef {
    float b[6];
    uint32_t idx; /* scene index | REF_COSTLY */
} PrimRef;
#define REF_COSTLY 0x80000000u /* scene indices are ints: below 2^31 */
#define REF_INDEX(r) ((r).idx & ~REF_COSTLY)

/* Subtrees of at most this many references hand theirs back as soon as
 * they are built: their scene indices go to the leaf order and the pages
 * of the reference array wholly inside them are returned to the kernel.
 * The references then never coexist with the whole node array: on 10^6
 * spheres the build's peak fell from 28 + 37 MB (references + nodes) to
 * the nodes and the order.  (8192 references are 56 pages: the at most two
 * pages shared with a neighbouring range, kept until the end, are noise.) */
#define BVH_RELEASE_REFS 8192

typedef struct Build {
    BvhNode *nodes;
    atomic_uint used;
    PrimRef *ref;
    uint32_t *order; /* leaf order, filled as subtrees release their references */
    size_t page;     /* the system's page size */
    int spawn_depth; /* subtrees above this depth may get their own thread */
} Build;


static float round_down(double v)
{
    float f = (float)v;
    return (double)f > v ? nextafterf(f, -INFINITY) : f;
}

static float round_up(double v)
{
    float f = (float)v;
    return (double)f < v ? nextafterf(f, INFINITY) : f;
}

static double half_area(const float lo[3], const float hi[3])
{
    double dx = (double)hi[0] - lo[0], dy = (double)hi[1] - lo[1], dz = (double)hi[2] - lo[2];
    return dx * dy + dy * dz + dz * dx;
}

typedef struct Bin {
    float lo[3], hi[3];
    uint32_t n;
} Bin;

static void bin_empty(Bin *b)
{
    for (int a = 0; a < 3; a++) {
        b->lo[a] = INFINITY;
        b->hi[a] = -INFINITY;
    }
    b->n = 0;
}

/* Grow bin b by box bx (6 floats: lo, hi).  Plain comparisons, not
 * fminf/fmaxf: boxes here are never NaN, and these inline. */
static inline void bin_add(Bin *b, const float *bx)
{
    for (int a = 0; a < 3; a++) {
        b->lo[a] = bx[a] < b->lo[a] ? bx[a] : b->lo[a];
        b->hi[a] = bx[3 + a] > b->hi[a] ? bx[3 + a] : b->hi[a];
    }
}

/* Box and centroid bounds of a range of references. */
typedef struct Range {
    Bin box;
    float cmin[3], cmax[3];
} Range;

static void range_empty(Range *r)
{
    bin_empty(&r->box);
    for (int a = 0; a < 3; a++) {
        r->cmin[a] = INFINITY;
        r->cmax[a] = -INFINITY;
    }
}

static inline void range_add(Range *r, const float *bx)
{
    bin_add(&r->box, bx);
    for (int a = 0; a < 3; a++) {
        float c = 0.5f * (bx[a] + bx[3 + a]);
        r->cmin[a] = c < r->cmin[a] ? c : r->cmin[a];
        r->cmax[a] = c > r->cmax[a] ? c : r->cmax[a];
    }
}

/* Bin of box bx along axis a: the same float arithmetic in binning and in
 * partitioning, so both agree on every reference. */
static inline int bin_of(const float *bx, int a, float cmin, float scale, int nbins)
{
    int k = (int)((0.5f * (bx[a] + bx[3 + a]) - cmin) * scale);
    return k < 0 ? 0 : k >= nbins ? nbins - 1 : k;
}

typedef struct Job {
    Build *bd;
    uint32_t node, lo, hi;
    const struct Range *rg;
    int depth;
    uint32_t parent_n;
} Job;

static void build_sub(Build *bd, uint32_t node, uint32_t lo, uint32_t hi,
                      const struct Range *rg, int depth, uint32_t parent_n);

static void *job_main(void *arg)
{
    Job *j = arg;
    build_sub(j->bd, j->node, j->lo, j->hi, j->rg, j->depth, j->parent_n);
    return NULL;
}

/* Best binned SAH split of ref[lo, hi) (bounds rg): sets *axis (-1 if no
 * axis has a spread of centroids), *split (first bin of the right side),
 * scale[] and returns the cost sum(area * count) of the two sides. */
static double sah_split(const Build *bd, uint32_t lo, uint32_t hi, const Range *rg, int nbins,
                        int *axis, int *split, float scale[3])
{
    Bin bins[3][BVH_BINS];
    double best = INFINITY;
    *axis = -1;
    for (int a = 0; a < 3; a++) {
        float ext = rg->cmax[a] - rg->cmin[a];
        scale[a] = ext > 0.0f && isfinite(ext) ? (float)(nbins * (1.0 - 1e-6) / ext) : 0.0f;
        for (int k = 0; k < nbins; k++)
            bin_empty(&bins[a][k]);
    }
    for (uint32_t i = lo; i < hi; i++) {
        const float *bx = bd->ref[i].b;
        for (int a = 0; a < 3; a++) {
            if (scale[a] == 0.0f)
                continue;
            Bin *bn = &bins[a][bin_of(bx, a, rg->cmin[a], scale[a], nbins)];
            bin_add(bn, bx);
            bn->n++;
        }
    }
    for (int a = 0; a < 3; a++) {
        if (scale[a] == 0.0f)
            continue;
        /* Sweep from the right for the right-side areas, then from the left. */
        double rarea[BVH_BINS];
        uint32_t rn[BVH_BINS];
        Bin acc;
        bin_empty(&acc);
        uint32_t cnt = 0;
        for (int k = nbins - 1; k > 0; k--) {
            bin_add(&acc, bins[a][k].lo); /* lo, hi adjacent: 6 floats */
            cnt += bins[a][k].n;
            rarea[k] = cnt ? half_area(acc.lo, acc.hi) : 0.0;
            rn[k] = cnt;
        }
        bin_empty(&acc);
        cnt = 0;
        for (int k = 0; k < nbins - 1; k++) {
            bin_add(&acc, bins[a][k].lo);
            cnt += bins[a][k].n;
            if (cnt == 0 || rn[k + 1] == 0)
                continue;
            double cost = half_area(acc.lo, acc.hi) * cnt + rarea[k + 1] * rn[k + 1];
            if (cost < best) {
                best = cost;
                *axis = a;
                *split = k + 1;
            }
        }
    }
    return best;
}

/* Build the subtree of node `node` over ref[lo, hi), whose bounds are rg
 * (computed by the parent's partition pass, so each level reads the
 * references twice: binning and partitioning). */
static void build_node(Build *bd, uint32_t node, uint32_t lo, uint32_t hi, const Range *rg,
                       int depth)
{
    BvhNode *nd = &bd->nodes[node];
    uint32_t n = hi - lo;
    memcpy(nd->b[0], rg->box.lo, sizeof rg->box.lo);
    memcpy(nd->b[1], rg->box.hi, sizeof rg->box.hi);
    nd->first = lo;
    nd->count = (uint16_t)n;
    nd->axis = 0;
    /* Objects dearer than a sphere (cone, torus, CSG, mesh...) end in leaves
     * of their own, so the leaf box is the object's box and a ray missing it
     * never pays for the object's test (a list of four cones was tested
     * whole by every ray meeting the leaf). */
    bool costly = false;
    if (n <= BVH_MAX_LEAF)
        for (uint32_t i = lo; i < hi && !costly; i++)
            costly = (bd->ref[i].idx & REF_COSTLY) != 0;
    if (n <= BVH_TRIVIAL_LEAF && !(costly && n > 1))
        return;
    int nbins = n < 4 * (BVH_BINS - 4) ? 4 + (int)n / 4 : BVH_BINS;
    int axis = -1, split = 0;
    float scale[3];
    double cost = INFINITY;
    if (depth < BVH_MEDIAN_DEPTH)
        cost = sah_split(bd, lo, hi, rg, nbins, &axis, &split, scale);
    double area = half_area(rg->box.lo, rg->box.hi);
    if (n <= BVH_MAX_LEAF && !costly) {
        double sc = axis < 0 ? INFINITY : BVH_COST_NODE + BVH_COST_OBJ * cost / fmax(area, DBL_MIN);
        if (!(area > 0.0) || n * BVH_COST_OBJ <= sc)
            return; /* a leaf */
    }

    Range sub[2];
    range_empty(&sub[0]);
    range_empty(&sub[1]);
    uint32_t mid;
    if (axis >= 0) {
        /* Each reference is examined once: kept on the left, or swapped to
         * the right end (the one swapped in is examined next). */
        uint32_t i = lo, j = hi;
        while (i < j) {
            const float *bx = bd->ref[i].b;
            if (bin_of(bx, axis, rg->cmin[axis], scale[axis], nbins) < split) {
                range_add(&sub[0], bx);
                i++;
            } else {
                PrimRef t = bd->ref[i];
                bd->ref[i] = bd->ref[--j];
                bd->ref[j] = t;
                range_add(&sub[1], bd->ref[j].b);
            }
        }
        mid = i;
    } else {
        /* No spread (or the median depth): halve by count along the widest
         * centroid axis, order within it left as it is. */
        axis = 0;
        for (int a = 1; a < 3; a++)
            if (rg->cmax[a] - rg->cmin[a] > rg->cmax[axis] - rg->cmin[axis])
                axis = a;
        mid = lo + n / 2;
        for (uint32_t i = lo; i < hi; i++)
            range_add(&sub[i >= mid], bd->ref[i].b);
    }
    uint32_t c = atomic_fetch_add(&bd->used, 2);
    nd->first = c;
    nd->count = 0;
    nd->axis = (uint16_t)axis;
    if (depth < bd->spawn_depth && n >= BVH_PARALLEL_MIN) {
        pthread_t tid;
        Job j = {bd, c + 1, mid, hi, &sub[1], depth + 1, n};
        if (pthread_create(&tid, NULL, job_main, &j) == 0) {
            build_sub(bd, c, lo, mid, &sub[0], depth + 1, n);
            pthread_join(tid, NULL);
            return;
        }
    }
    build_sub(bd, c, lo, mid, &sub[0], depth + 1, n);
    build_sub(bd, c + 1, mid, hi, &sub[1], depth + 1, n);
}

/* The subtree over ref[lo, hi) is built: write its scene indices to the
 * leaf order and give the kernel back the pages wholly inside the range
 * (nothing reads these references again; a page is zero if touched). */
static void refs_release(Build *bd, uint32_t lo, uint32_t hi)
{
    for (uint32_t i = lo; i < hi; i++)
        bd->order[i] = REF_INDEX(bd->ref[i]);
#ifdef MADV_DONTNEED
    uintptr_t a = (uintptr_t)(bd->ref + lo), e = (uintptr_t)(bd->ref + hi);
    a = (a + bd->page - 1) & ~(uintptr_t)(bd->page - 1);
    e &= ~(uintptr_t)(bd->page - 1);
    if (e > a)
        (void)madvise((void *)a, e - a, MADV_DONTNEED); /* advice: failing only costs memory */
#endif
}

/* build_node, then, for a subtree at most BVH_RELEASE_REFS large whose
 * parent (of parent_n references; the root's is UINT32_MAX) is larger,
 * release its references.  Every reference is in exactly one such subtree,
 * as every node of more than BVH_MAX_LEAF references is split. */
static void build_sub(Build *bd, uint32_t node, uint32_t lo, uint32_t hi, const Range *rg,
                      int depth, uint32_t parent_n)
{
    build_node(bd, node, lo, hi, rg, depth);
    if (hi - lo <= BVH_RELEASE_REFS && parent_n > BVH_RELEASE_REFS)
        refs_release(bd, lo, hi);
}

/* An object the tree can hold: a finite, non-empty, NaN-free world box.
 * Everything else (planes, infinite CSG, boxes a kind could not bound) goes
 * to the unbounded list, which costs speed, never hits. */
static bool box_usable(const BBox *b)
{
    if (bbox_is_infinite(b))
        return false;
    return b->lo.x <= b->hi.x && b->lo.y <= b->hi.y && b->lo.z <= b->hi.z &&
           isfinite(b->lo.x + b->lo.y + b->lo.z + b->hi.x + b->hi.y + b->hi.z);
}

/* Store box w in the build record r, rounded outward to float. */
static void ref_set(PrimRef *r, const BBox *w, uint32_t idx)
{
    float *f = r->b;
    f[0] = round_down(w->lo.x);
    f[1] = round_down(w->lo.y);
    f[2] = round_down(w->lo.z);
    f[3] = round_up(w->hi.x);
    f[4] = round_up(w->hi.y);
    f[5] = round_up(w->hi.z);
    r->idx = idx;
}

/* The list form: the scene's array as it is, with each object's world box
 * (infinite for unbounded ones) for the per-object box test in bvh.c. */
static bool flat_list(Bvh *b, Object *const *objs, int n)
{
    b->flat = true;
    b->objs = objs;
    b->n_prims = n;
    if (n == 0)
        return true;
    b->boxes = pt_malloc((size_t)n * sizeof *b->boxes);
    if (!b->boxes)
        return false;
    for (int i = 0; i < n; i++) {
        BBox w = object_world_box(objs[i]);
        b->boxes[i] = box_usable(&w) ? w : bbox_infinite();
    }
    return true;
}

bool bvh_build(Bvh *b, Object *const *objs, int n, int threads, BvhMode mode)
{
    *b = (Bvh){0};
    if (mode == BVH_FORCE_LIST || n < (mode == BVH_AUTO ? BVH_MIN_OBJECTS : 1))
        return flat_list(b, objs, n);
    /* One pass over the world boxes: bounded objects fill ref from the
     * front, the scene indices of the others from the back. */
    Build bd = {0};
    bd.ref = pt_malloc((size_t)n * sizeof *bd.ref);
    if (!bd.ref)
        return false;
    int nb = 0, nu = 0;
    for (int i = 0; i < n; i++) {
        BBox w = object_world_box(objs[i]);
        if (box_usable(&w)) {
            ref_set(&bd.ref[nb], &w, (uint32_t)i);
            if (objs[i]->cls != &sphere_class)
                bd.ref[nb].idx |= REF_COSTLY;
            nb++;
        }
        else
            bd.ref[n - 1 - nu++].idx = (uint32_t)i;
    }
    if (nb == 0 || (mode == BVH_AUTO && nb < BVH_MIN_OBJECTS)) {
        pt_free(bd.ref);
        return flat_list(b, objs, n);
    }
    b->objs = objs;
    b->nodes = pt_malloc((size_t)(2 * nb) * sizeof *b->nodes);
    b->order = pt_malloc((size_t)nb * sizeof *b->order);
    if (nu) {
        b->unbounded = pt_malloc((size_t)nu * sizeof *b->unbounded);
        b->unb_order = pt_malloc((size_t)nu * sizeof *b->unb_order);
    }
    bd.nodes = b->nodes;
    if (!b->nodes || !b->order || (nu && (!b->unbounded || !b->unb_order))) {
        pt_free(bd.ref);
        bvh_free(b);
        return false;
    }
    for (int u = 0; u < nu; u++) { /* scene order */
        uint32_t i = bd.ref[n - 1 - u].idx;
        b->unbounded[b->n_unbounded] = objs[i];
        b->unb_order[b->n_unbounded++] = i;
    }
    for (int t = threads; t > 1; t >>= 1)
        bd.spawn_depth++;
    atomic_store(&bd.used, 1);
    Range all;
    range_empty(&all);
    for (int i = 0; i < nb; i++)
        range_add(&all, bd.ref[i].b);
    bd.order = b->order;
    long pg = sysconf(_SC_PAGESIZE);
    bd.page = pg > 0 ? (size_t)pg : 4096;
    /* Fills b->order (leaf order: scene indices) subtree by subtree. */
    build_sub(&bd, 0, 0, (uint32_t)nb, &all, 0, UINT32_MAX);
    pt_free(bd.ref);
    b->n_nodes = (int)atomic_load(&bd.used);
    b->n_prims = nb;
    BvhNode *shrunk = pt_realloc(b->nodes, (size_t)b->n_nodes * sizeof *b->nodes);
    if (shrunk)
        b->nodes = shrunk;
    return true;
}
