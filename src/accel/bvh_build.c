/* bvh_build.c — render stage (acceleration): BVH construction.  Binned
 * SAH after Wald, "On fast construction of SAH-based bounding volume
 * hierarchies" (IEEE Symposium on Interactive Ray Tracing 2007): at each
 * node the centroids are binned along all three axes, the split plane with
 * the least surface area cost among the bin boundaries is taken, and the
 * object references are partitioned in place.  The binary splits are
 * grouped into 4-wide nodes as they are made (each node takes up to three
 * splits, the largest box split first; Wald, Benthin and Boulos, "Getting
 * rid of packets: efficient SIMD single-ray traversal using multi-branching
 * BVHs", IEEE RT 2008, collapse a binary tree the same way), so the binary
 * tree is never stored: the splits, hence the leaves and their order, are
 * those the binary build made.  A node's inner children are allocated
 * together from an atomic counter, so subtrees build in parallel (threads
 * for the top nodes' children) into one flat node array. */
#include "accel/bvh.h"

#include "accel/box4.h"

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
 * binary tree is at most 128 levels deep and never outgrows the traversal
 * stack (bvh.c: BVH_STACK) whatever the SAH would choose for a
 * pathological distribution. */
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

/* Origins farther than this many root-box sizes from the tree's box are
 * moved to it before the float box tests (accel/box4.h). */
#define BVH_FAR 64.0

/* Alignment of the node array: a node is two whole cache lines. */
#define BVH_NODE_ALIGN 64

/* The first BVH_NODE_ALIGN boundary in block m (allocated
 * BVH_NODE_ALIGN bytes larger than the nodes need). */
static BvhNode *nodes_align(void *m)
{
    uintptr_t a = ((uintptr_t)m + BVH_NODE_ALIGN - 1) & ~(uintptr_t)(BVH_NODE_ALIGN - 1);
    return (BvhNode *)a;
}

typedef struct Build {
    BvhNode *nodes;
    atomic_uint used;
    PrimRef *ref;
    uint32_t *order; /* leaf order, filled as subtrees release their references */
    size_t page;     /* the system's page size */
    int spawn_depth; /* subtrees above this depth may get their own thread */
} Build;


/* Outward rounding to float (box4.h's, shared with the traversal). */
static float round_down(double v) { return box4_down(v); }
static float round_up(double v) { return box4_up(v); }

static double half_area(const float lo[3], const float hi[3])
{
    double dx = (double)hi[0] - lo[0], dy = (double)hi[1] - lo[1], dz = (double)hi[2] - lo[2];
    return dx * dy + dy * dz + dz * dx;
}

/* Four floats, of which the build uses lanes 0-2 (x, y, z); lane 3 holds
 * whatever the load brought along and is never read.  SSE where the
 * compiler targets it (every x86-64), plain C otherwise; both give the
 * same bits (min, max, add, sub, mul of single floats). */
#if defined(__SSE2__)
#include <emmintrin.h>
typedef __m128 F4;
static inline F4 f4_load(const float *p) { return _mm_loadu_ps(p); }
static inline void f4_store(float *p, F4 a) { _mm_storeu_ps(p, a); }
static inline F4 f4_set1(float v) { return _mm_set1_ps(v); }
static inline F4 f4_min(F4 a, F4 b) { return _mm_min_ps(a, b); }
static inline F4 f4_max(F4 a, F4 b) { return _mm_max_ps(a, b); }
static inline F4 f4_add(F4 a, F4 b) { return _mm_add_ps(a, b); }
static inline F4 f4_sub(F4 a, F4 b) { return _mm_sub_ps(a, b); }
static inline F4 f4_mul(F4 a, F4 b) { return _mm_mul_ps(a, b); }
/* Truncation toward zero of each lane (lanes are in [0, BVH_BINS)). */
static inline void f4_trunc(F4 a, int32_t k[4]) { _mm_storeu_si128((__m128i *)k, _mm_cvttps_epi32(a)); }
#else
typedef struct F4 {
    float v[4];
} F4;
static inline F4 f4_load(const float *p) { F4 r = {{p[0], p[1], p[2], p[3]}}; return r; }
static inline void f4_store(float *p, F4 a) { memcpy(p, a.v, sizeof a.v); }
static inline F4 f4_set1(float v) { F4 r = {{v, v, v, v}}; return r; }
#define F4_LANES(expr) do { for (int l_ = 0; l_ < 4; l_++) r.v[l_] = (expr); } while (0)
static inline F4 f4_min(F4 a, F4 b) { F4 r; F4_LANES(a.v[l_] < b.v[l_] ? a.v[l_] : b.v[l_]); return r; }
static inline F4 f4_max(F4 a, F4 b) { F4 r; F4_LANES(a.v[l_] > b.v[l_] ? a.v[l_] : b.v[l_]); return r; }
static inline F4 f4_add(F4 a, F4 b) { F4 r; F4_LANES(a.v[l_] + b.v[l_]); return r; }
static inline F4 f4_sub(F4 a, F4 b) { F4 r; F4_LANES(a.v[l_] - b.v[l_]); return r; }
static inline F4 f4_mul(F4 a, F4 b) { F4 r; F4_LANES(a.v[l_] * b.v[l_]); return r; }
static inline void f4_trunc(F4 a, int32_t k[4])
{
    for (int l = 0; l < 3; l++) /* lane 3 may be any bits: not converted */
        k[l] = (int32_t)a.v[l];
    k[3] = 0;
}
#endif

/* A reference's box as two F4s: lo in lanes 0-2 of ref->b[0..3], hi in
 * lanes 0-2 of ref->b[3..6] (the 28-byte record is read in two overlapping
 * loads; lane 3 is hi.x and the index). */
static inline F4 ref_lo(const PrimRef *r) { return f4_load(r->b); }
static inline F4 ref_hi(const PrimRef *r) { return f4_load(r->b + 3); }

/* The bounds of a set of boxes. */
typedef struct Box4 {
    F4 lo, hi;
} Box4;

static void box4_empty(Box4 *b)
{
    b->lo = f4_set1(INFINITY);
    b->hi = f4_set1(-INFINITY);
}

static inline void box4_add(Box4 *b, F4 lo, F4 hi)
{
    b->lo = f4_min(b->lo, lo);
    b->hi = f4_max(b->hi, hi);
}

static double box4_half_area(const Box4 *b)
{
    float lo[4], hi[4];
    f4_store(lo, b->lo);
    f4_store(hi, b->hi);
    return half_area(lo, hi);
}

/* Box and centroid bounds of a range of references.  Centroids are kept
 * doubled (lo + hi: one add, no multiply), in binning and partitioning
 * alike. */
typedef struct Range {
    Box4 box, cen;
} Range;

static void range_empty(Range *r)
{
    box4_empty(&r->box);
    box4_empty(&r->cen);
}

static inline void range_add(Range *r, F4 lo, F4 hi)
{
    box4_add(&r->box, lo, hi);
    F4 c = f4_add(lo, hi);
    box4_add(&r->cen, c, c);
}

/* Binning parameters of one node: bin k of axis a holds the doubled
 * centroids c with trunc(clamp((c - cmin) * scale, 0, top)) = k. */
typedef struct Binning {
    F4 cmin, scale, top;
    int nbins;
} Binning;

/* The bins of box (lo, hi) along the three axes, in k[0..2].  Binning and
 * partitioning both call this, so they agree on every reference. */
static inline void bins_of(const Binning *bn, F4 lo, F4 hi, int32_t k[4])
{
    F4 t = f4_mul(f4_sub(f4_add(lo, hi), bn->cmin), bn->scale);
    t = f4_min(f4_max(t, f4_set1(0.0f)), bn->top);
    f4_trunc(t, k);
}

/* Set up the binning of a node with centroid bounds cen and nbins bins:
 * axes whose centroids do not spread get scale 0 (every reference in bin
 * 0; the sweep skips them). */
static void binning_init(Binning *bn, const Box4 *cen, int nbins)
{
    float lo[4], hi[4], sc[4] = {0, 0, 0, 0};
    f4_store(lo, cen->lo);
    f4_store(hi, cen->hi);
    for (int a = 0; a < 3; a++) {
        float ext = hi[a] - lo[a];
        sc[a] = ext > 0.0f && isfinite(ext) ? (float)(nbins * (1.0 - 1e-6) / ext) : 0.0f;
    }
    lo[3] = 0.0f;
    bn->cmin = f4_load(lo);
    bn->scale = f4_load(sc);
    bn->top = f4_set1((float)(nbins - 1));
    bn->nbins = nbins;
}

/* The bins of one node along the three axes: bounds and counts. */
typedef struct Bins {
    Box4 box[3][BVH_BINS];
    uint32_t cnt[3][BVH_BINS];
} Bins;

typedef struct BinJob {
    const Build *bd;
    uint32_t lo, hi;
    const Binning *bn;
    Bins out;
} BinJob;

/* Bin ref[lo, hi) under bn into out (cleared first). */
static void bin_refs(const Build *bd, uint32_t lo, uint32_t hi, const Binning *bn, Bins *out)
{
    for (int a = 0; a < 3; a++)
        for (int k = 0; k < bn->nbins; k++) {
            box4_empty(&out->box[a][k]);
            out->cnt[a][k] = 0;
        }
    for (uint32_t i = lo; i < hi; i++) {
        F4 l = ref_lo(&bd->ref[i]), h = ref_hi(&bd->ref[i]);
        int32_t k[4];
        bins_of(bn, l, h, k);
        for (int a = 0; a < 3; a++) {
            box4_add(&out->box[a][k[a]], l, h);
            out->cnt[a][k[a]]++;
        }
    }
}

static void *bin_job_main(void *arg)
{
    BinJob *j = arg;
    bin_refs(j->bd, j->lo, j->hi, j->bn, &j->out);
    return NULL;
}

/* Best binned SAH split of ref[lo, hi) under binning bn: sets *axis (-1
 * if no axis has a spread of centroids) and *split (first bin of the
 * right side), and returns the cost sum(area * count) of the two sides.
 * With `parallel`, a second thread bins the upper half (the top nodes of
 * a big tree: at the root the other threads would otherwise wait). */
static double sah_split(const Build *bd, uint32_t lo, uint32_t hi, const Binning *bn,
                        bool parallel, int *axis, int *split)
{
    Bins bins;
    int nbins = bn->nbins;
    float sc[4];
    f4_store(sc, bn->scale);
    BinJob job;
    job.bd = bd;
    job.lo = lo + (hi - lo) / 2;
    job.hi = hi;
    job.bn = bn;
    pthread_t tid;
    bool two = parallel && pthread_create(&tid, NULL, bin_job_main, &job) == 0;
    bin_refs(bd, lo, two ? job.lo : hi, bn, &bins);
    if (two) {
        pthread_join(tid, NULL);
        for (int a = 0; a < 3; a++)
            for (int k = 0; k < nbins; k++) {
                box4_add(&bins.box[a][k], job.out.box[a][k].lo, job.out.box[a][k].hi);
                bins.cnt[a][k] += job.out.cnt[a][k];
            }
    }
    double best = INFINITY;
    *axis = -1;
    for (int a = 0; a < 3; a++) {
        if (sc[a] == 0.0f)
            continue;
        /* Sweep from the right for the right-side areas, then from the left. */
        double rarea[BVH_BINS];
        uint32_t rn[BVH_BINS];
        Box4 acc;
        box4_empty(&acc);
        uint32_t c = 0;
        for (int k = nbins - 1; k > 0; k--) {
            box4_add(&acc, bins.box[a][k].lo, bins.box[a][k].hi);
            c += bins.cnt[a][k];
            rarea[k] = c ? box4_half_area(&acc) : 0.0;
            rn[k] = c;
        }
        box4_empty(&acc);
        c = 0;
        for (int k = 0; k < nbins - 1; k++) {
            box4_add(&acc, bins.box[a][k].lo, bins.box[a][k].hi);
            c += bins.cnt[a][k];
            if (c == 0 || rn[k + 1] == 0)
                continue;
            double cost = box4_half_area(&acc) * c + rarea[k + 1] * rn[k + 1];
            if (cost < best) {
                best = cost;
                *axis = a;
                *split = k + 1;
            }
        }
    }
    return best;
}

/* Decide whether ref[lo, hi) (bounds rg, at depth `depth` of the binary
 * tree) is a leaf; if not, partition it: ref[lo, *mid) and ref[*mid, hi)
 * are the two sides (bounds sub[0] and sub[1]), split along *axis (side 0
 * holds the lower centroids).  Returns false for a leaf.  (Each level
 * reads the references twice: binning and partitioning; the sides' bounds
 * come from the partition pass.) */
static bool split_range(Build *bd, uint32_t lo, uint32_t hi, const Range *rg, int depth,
                        uint32_t *mid_out, Range sub[2], int *axis_out)
{
    uint32_t n = hi - lo;
    float blo[4], bhi[4];
    f4_store(blo, rg->box.lo);
    f4_store(bhi, rg->box.hi);
    /* Objects dearer than a sphere (cone, torus, CSG, mesh...) end in leaves
     * of their own, so the leaf box is the object's box and a ray missing it
     * never pays for the object's test (a list of four cones was tested
     * whole by every ray meeting the leaf). */
    bool costly = false;
    if (n <= BVH_MAX_LEAF)
        for (uint32_t i = lo; i < hi && !costly; i++)
            costly = (bd->ref[i].idx & REF_COSTLY) != 0;
    if (n <= BVH_TRIVIAL_LEAF && !(costly && n > 1))
        return false;
    Binning bn;
    binning_init(&bn, &rg->cen, n < 4 * (BVH_BINS - 4) ? 4 + (int)n / 4 : BVH_BINS);
    int axis = -1, split = 0;
    double cost = INFINITY;
    if (depth < BVH_MEDIAN_DEPTH)
        cost = sah_split(bd, lo, hi, &bn, depth < bd->spawn_depth && n >= 2 * BVH_PARALLEL_MIN,
                         &axis, &split);
    double area = half_area(blo, bhi);
    if (n <= BVH_MAX_LEAF && !costly) {
        double sc = axis < 0 ? INFINITY : BVH_COST_NODE + BVH_COST_OBJ * cost / fmax(area, DBL_MIN);
        if (!(area > 0.0) || n * BVH_COST_OBJ <= sc)
            return false;
    }

    range_empty(&sub[0]);
    range_empty(&sub[1]);
    uint32_t mid;
    if (axis >= 0) {
        /* Each reference is examined once: kept on the left, or swapped to
         * the right end (the one swapped in is examined next). */
        uint32_t i = lo, j = hi;
        Range l = sub[0], r = sub[1]; /* locals: kept in registers */
        while (i < j) {
            F4 bl = ref_lo(&bd->ref[i]), bh = ref_hi(&bd->ref[i]);
            int32_t k[4];
            bins_of(&bn, bl, bh, k);
            if (k[axis] < split) {
                range_add(&l, bl, bh);
                i++;
            } else {
                PrimRef t = bd->ref[i];
                bd->ref[i] = bd->ref[--j];
                bd->ref[j] = t;
                range_add(&r, bl, bh);
            }
        }
        sub[0] = l;
        sub[1] = r;
        mid = i;
    } else {
        /* No spread (or the median depth): halve by count along the widest
         * centroid axis, order within it left as it is. */
        float clo[4], chi[4];
        f4_store(clo, rg->cen.lo);
        f4_store(chi, rg->cen.hi);
        axis = 0;
        for (int a = 1; a < 3; a++)
            if (chi[a] - clo[a] > chi[axis] - clo[axis])
                axis = a;
        mid = lo + n / 2;
        for (uint32_t i = lo; i < hi; i++)
            range_add(&sub[i >= mid], ref_lo(&bd->ref[i]), ref_hi(&bd->ref[i]));
    }
    *mid_out = mid;
    *axis_out = axis;
    return true;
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

/* One part of a node under construction: a range of references that is
 * a child slot of the node, or (PART_SPLIT) already split into two sides
 * that will start a child node of its own. */
typedef enum PartState { PART_OPEN, PART_LEAF, PART_SPLIT } PartState;
typedef struct Part {
    uint32_t lo, hi;
    Range rg;
    int depth; /* in the binary tree */
    PartState state;
    uint32_t mid; /* PART_SPLIT: the sides, their bounds and axis */
    Range sub[2];
    int axis;
    int shape; /* its entry in the node's NodeShape */
} Part;

/* The binary splits a node collapses (at most BVH_WIDTH - 1), as a small
 * tree: entry 0 is the root; an entry with axis >= 0 is a split with
 * children kid[0] (lower side) and kid[1], one with axis < 0 is child
 * slot `slot`. */
typedef struct NodeShape {
    struct {
        int axis, kid[2], slot;
    } e[2 * BVH_WIDTH - 1];
    int n;
} NodeShape;

/* The slots in the order a ray of octant oct visits them (the side it
 * comes from first at each split), into seq; returns how many. */
static int shape_order(const NodeShape *sh, unsigned oct, int seq[BVH_WIDTH])
{
    int stack[BVH_WIDTH], sp = 0, n = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        int i = stack[--sp];
        if (sh->e[i].axis < 0) {
            seq[n++] = sh->e[i].slot;
            continue;
        }
        int first = (oct >> sh->e[i].axis) & 1;
        stack[sp++] = sh->e[i].kid[1 - first];
        stack[sp++] = sh->e[i].kid[first];
    }
    return n;
}

/* Ranges whose references a node hands back once they are built (see
 * BVH_RELEASE_REFS): each split of a part of more than BVH_RELEASE_REFS
 * references makes at most two. */
typedef struct Releases {
    uint32_t lo[2 * BVH_WIDTH], hi[2 * BVH_WIDTH];
    bool done[2 * BVH_WIDTH];
    int n;
} Releases;

/* Hand back every release range that ends at or before `upto` (its
 * references are built: the parts are built in reference order). */
static void releases_upto(Build *bd, Releases *rel, uint32_t upto)
{
    for (int r = 0; r < rel->n; r++)
        if (!rel->done[r] && rel->hi[r] <= upto) {
            refs_release(bd, rel->lo[r], rel->hi[r]);
            rel->done[r] = true;
        }
}

static void build_node4(Build *bd, uint32_t node, const Part *start);

typedef struct Job {
    Build *bd;
    uint32_t node[BVH_WIDTH];
    const Part *part[BVH_WIDTH];
    int n;
} Job;

static void *job_main(void *arg)
{
    Job *j = arg;
    for (int k = 0; k < j->n; k++)
        build_node4(j->bd, j->node[k], j->part[k]);
    return NULL;
}

/* Replace split part i of p[0..*np) by its two sides (open parts, in
 * reference order), recording the split in sh and the sides that must be
 * handed back in rel. */
static void part_expand(Part *p, int *np, int i, NodeShape *sh, Releases *rel)
{
    Part s = p[i]; /* p[i] and p[i + 1] are overwritten below */
    for (int k = *np - 1; k > i; k--)
        p[k + 1] = p[k];
    (*np)++;
    uint32_t bounds[3] = {s.lo, s.mid, s.hi};
    int e = s.shape;
    sh->e[e].axis = s.axis;
    for (int side = 0; side < 2; side++) {
        Part *c = &p[i + side];
        /* Field by field: a compound literal would clear sub[] too. */
        c->lo = bounds[side];
        c->hi = bounds[side + 1];
        c->rg = s.sub[side];
        c->depth = s.depth + 1;
        c->state = PART_OPEN;
        c->shape = sh->n;
        sh->e[e].kid[side] = sh->n;
        sh->e[sh->n].axis = -1;
        sh->n++;
        if (s.hi - s.lo > BVH_RELEASE_REFS && c->hi - c->lo <= BVH_RELEASE_REFS) {
            rel->lo[rel->n] = c->lo;
            rel->hi[rel->n] = c->hi;
            rel->done[rel->n++] = false;
        }
    }
}

/* Decide open part p: a leaf, or split (its sides kept in it). */
static void part_decide(Build *bd, Part *p)
{
    p->state = split_range(bd, p->lo, p->hi, &p->rg, p->depth, &p->mid, p->sub, &p->axis)
                   ? PART_SPLIT
                   : PART_LEAF;
}

/* Build node `node` from part `start` (open: decided here; split: its
 * two sides are the node's first two parts) and its subtree.  The node's
 * parts are split further, the largest box first (as Embree's BVH4 from a
 * binary builder does), until there are BVH_WIDTH of them or only leaves
 * are left; then every part still open is decided, and each split one
 * becomes a child node. */
static void build_node4(Build *bd, uint32_t node, const Part *start)
{
    Part p[BVH_WIDTH + 1];
    NodeShape sh = {.n = 1};
    sh.e[0].axis = -1;
    Releases rel = {.n = 0};
    int np = 1;
    p[0] = *start;
    p[0].shape = 0;
    if (p[0].state == PART_OPEN)
        part_decide(bd, &p[0]);
    uint32_t top_mid = p[0].mid; /* the first split (when there is one) */
    if (p[0].state == PART_SPLIT)
        part_expand(p, &np, 0, &sh, &rel);
    while (np < BVH_WIDTH) {
        int best = -1;
        double area = -1.0;
        for (int k = 0; k < np; k++) {
            if (p[k].state != PART_OPEN)
                continue;
            double a = box4_half_area(&p[k].rg.box);
            if (a > area) {
                area = a;
                best = k;
            }
        }
        if (best < 0)
            break;
        part_decide(bd, &p[best]);
        if (p[best].state == PART_SPLIT)
            part_expand(p, &np, best, &sh, &rel);
    }
    for (int k = 0; k < np; k++)
        if (p[k].state == PART_OPEN)
            part_decide(bd, &p[k]);

    BvhNode *nd = &bd->nodes[node];
    int n_inner = 0;
    for (int k = 0; k < np; k++)
        n_inner += p[k].state == PART_SPLIT;
    uint32_t c = n_inner ? atomic_fetch_add(&bd->used, (unsigned)n_inner) : 0;
    uint32_t kid_node[BVH_WIDTH];
    for (int k = 0; k < BVH_WIDTH; k++) {
        if (k < np) {
            float lo[4], hi[4];
            f4_store(lo, p[k].rg.box.lo);
            f4_store(hi, p[k].rg.box.hi);
            for (int a = 0; a < 3; a++) {
                nd->box[2 * a][k] = lo[a];
                nd->box[2 * a + 1][k] = hi[a];
            }
            if (p[k].state == PART_SPLIT) {
                kid_node[k] = c++;
                nd->child[k] = kid_node[k];
            } else {
                nd->child[k] = bvh_leaf_ref((uint32_t)p[k].lo, (uint32_t)(p[k].hi - p[k].lo));
            }
            sh.e[p[k].shape].slot = k;
        } else {
            for (int a = 0; a < 3; a++) {
                nd->box[2 * a][k] = INFINITY;
                nd->box[2 * a + 1][k] = -INFINITY;
            }
            nd->child[k] = 0;
        }
    }
    nd->n_child = (uint8_t)np;
    nd->order = 0;
    for (unsigned oct = 0; oct < 8; oct++) {
        int seq[BVH_WIDTH], n = shape_order(&sh, oct, seq);
        for (int k = np; k < BVH_WIDTH; k++)
            seq[n++] = k;
        uint64_t b = 0;
        for (int k = 0; k < BVH_WIDTH; k++)
            b |= (uint64_t)seq[k] << (2 * k);
        nd->order |= b << (8 * oct);
    }
    memset(nd->pad_, 0, sizeof nd->pad_);

    /* The top nodes' children build in parallel: the two sides of the
     * node's first split on two threads, or each child on its own when
     * the thread budget allows four. */
    int d = start->depth;
    if (d < bd->spawn_depth && start->hi - start->lo >= BVH_PARALLEL_MIN && n_inner > 1) {
        Job job[BVH_WIDTH];
        pthread_t tid[BVH_WIDTH];
        bool started[BVH_WIDTH] = {false};
        int nj = 0;
        bool per_child = bd->spawn_depth - d >= 2;
        for (int k = 0; k < np; k++) {
            if (p[k].state != PART_SPLIT)
                continue;
            int g = per_child ? nj : (p[k].lo >= top_mid);
            if (g >= nj) {
                job[g] = (Job){.bd = bd, .n = 0};
                nj = g + 1;
            }
            job[g].node[job[g].n] = kid_node[k];
            job[g].part[job[g].n++] = &p[k];
        }
        for (int g = 1; g < nj; g++)
            started[g] = pthread_create(&tid[g], NULL, job_main, &job[g]) == 0;
        for (int g = 0; g < nj; g++)
            if (!started[g])
                job_main(&job[g]);
        for (int g = 1; g < nj; g++)
            if (started[g])
                pthread_join(tid[g], NULL);
        releases_upto(bd, &rel, UINT32_MAX);
        return;
    }
    for (int k = 0; k < np; k++) {
        if (p[k].state == PART_SPLIT)
            build_node4(bd, kid_node[k], &p[k]);
        releases_upto(bd, &rel, p[k].hi);
    }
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
 * (infinite for unbounded ones) for the per-object box test in bvh.c,
 * rounded outward to float as the tree's boxes are: the same margin around
 * every object in both forms (a sphere's box c +- r is rounded to double,
 * and a ray parallel to a face, tangent to the sphere within that rounding,
 * must not lose a hit the sphere's own test gives it). */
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
        if (box_usable(&w)) {
            w.lo = v3(round_down(w.lo.x), round_down(w.lo.y), round_down(w.lo.z));
            w.hi = v3(round_up(w.hi.x), round_up(w.hi.y), round_up(w.hi.z));
        }
        b->boxes[i] = box_usable(&w) ? w : bbox_infinite();
    }
    return true;
}

/* One chunk of the first pass: objs[lo, hi) into ref[lo, hi), bounded
 * objects from the front (nb of them), the scene indices of the others
 * from the back (nu), and the bounds of the bounded ones. */
typedef struct FillJob {
    Build *bd;
    Object *const *objs;
    int lo, hi, nb, nu;
    Range rg;
} FillJob;

static void *fill_chunk(void *arg)
{
    FillJob *f = arg;
    PrimRef *ref = f->bd->ref;
    range_empty(&f->rg);
    f->nb = f->nu = 0;
    for (int i = f->lo; i < f->hi; i++) {
        BBox w = object_world_box(f->objs[i]);
        if (box_usable(&w)) {
            PrimRef *r = &ref[f->lo + f->nb++];
            ref_set(r, &w, (uint32_t)i);
            if (f->objs[i]->cls != &sphere_class)
                r->idx |= REF_COSTLY;
            range_add(&f->rg, ref_lo(r), ref_hi(r));
        } else
            ref[f->hi - 1 - f->nu++].idx = (uint32_t)i;
    }
    return NULL;
}

/* Most threads of the first pass (chunks of at least BVH_PARALLEL_MIN). */
#define BVH_FILL_THREADS 8

/* The first pass over the world boxes, in up to `threads` chunks at once:
 * afterwards ref[0, nb) holds the bounded objects in scene order (bounds
 * *all) and ref[n - 1 - u].idx, u < nu, the scene index of the u-th
 * unbounded one, exactly as one pass over the whole array leaves them.
 * Returns false if memory ran out (gathering more than a few unbounded
 * objects from several chunks takes an array). */
static bool fill_refs(Build *bd, Object *const *objs, int n, int threads, Range *all, int *nb,
                      int *nu)
{
    int nt = threads < 1 ? 1 : threads > BVH_FILL_THREADS ? BVH_FILL_THREADS : threads;
    if (nt > 1 && n / nt < BVH_PARALLEL_MIN)
        nt = n / BVH_PARALLEL_MIN > 1 ? n / BVH_PARALLEL_MIN : 1;
    FillJob job[BVH_FILL_THREADS];
    pthread_t tid[BVH_FILL_THREADS];
    bool started[BVH_FILL_THREADS] = {false};
    for (int t = 0; t < nt; t++) {
        job[t] = (FillJob){.bd = bd, .objs = objs, .lo = (int)((long long)n * t / nt),
                           .hi = (int)((long long)n * (t + 1) / nt)};
        if (t > 0)
            started[t] = pthread_create(&tid[t], NULL, fill_chunk, &job[t]) == 0;
    }
    for (int t = 0; t < nt; t++)
        if (!started[t])
            fill_chunk(&job[t]);
    for (int t = 1; t < nt; t++)
        if (started[t])
            pthread_join(tid[t], NULL);
    /* Join the chunks: bounded runs moved down to the front, unbounded
     * indices (at most n, usually none) gathered in scene order first. */
    int total_nu = 0;
    for (int t = 0; t < nt; t++)
        total_nu += job[t].nu;
    uint32_t unb_small[64], *unb = unb_small;
    if (total_nu > 64 && !(unb = pt_malloc((size_t)total_nu * sizeof *unb)))
        return false;
    range_empty(all);
    int at = 0, u = 0;
    for (int t = 0; t < nt; t++) {
        for (int k = 0; k < job[t].nu; k++)
            unb[u++] = bd->ref[job[t].hi - 1 - k].idx;
        if (at != job[t].lo)
            memmove(&bd->ref[at], &bd->ref[job[t].lo], (size_t)job[t].nb * sizeof *bd->ref);
        at += job[t].nb;
        box4_add(&all->box, job[t].rg.box.lo, job[t].rg.box.hi);
        box4_add(&all->cen, job[t].rg.cen.lo, job[t].rg.cen.hi);
    }
    for (int k = 0; k < u; k++)
        bd->ref[n - 1 - k].idx = unb[k];
    if (unb != unb_small)
        pt_free(unb);
    *nb = at;
    *nu = total_nu;
    return true;
}

bool bvh_build(Bvh *b, Object *const *objs, int n, int threads, BvhMode mode)
{
    *b = (Bvh){0};
    if (mode == BVH_FORCE_LIST || n < (mode == BVH_AUTO ? BVH_MIN_OBJECTS : 1))
        return flat_list(b, objs, n);
    Build bd = {0};
    /* A big buffer (huge pages): filling it was 60 % of the 1M-sphere
     * loop's page faults. */
    bd.ref = pt_big_calloc((size_t)n * sizeof *bd.ref);
    if (!bd.ref)
        return false;
    Range all;
    int nb, nu;
    if (!fill_refs(&bd, objs, n, threads, &all, &nb, &nu)) {
        pt_big_free(bd.ref);
        return false;
    }
    if (nb == 0 || (mode == BVH_AUTO && nb < BVH_MIN_OBJECTS)) {
        pt_big_free(bd.ref);
        return flat_list(b, objs, n);
    }
    if (nb > BVH_MAX_PRIMS) {
        pt_big_free(bd.ref);
        return false;
    }
    b->objs = objs;
    /* At most nb + 1 nodes: every node but a lone root has two children or
     * more, and the leaves hold one object or more.  Pages past the used
     * nodes are never touched. */
    size_t cap = (size_t)nb + 1, bytes = cap * sizeof(BvhNode) + BVH_NODE_ALIGN;
    b->nodes_mem = pt_malloc(bytes);
    b->order = pt_big_calloc((size_t)nb * sizeof *b->order);
    if (nu) {
        b->unbounded = pt_malloc((size_t)nu * sizeof *b->unbounded);
        b->unb_order = pt_malloc((size_t)nu * sizeof *b->unb_order);
    }
    if (b->nodes_mem) {
        b->nodes = nodes_align(b->nodes_mem);
        /* The node array of 10^6 spheres is ~30 MB written once in build
         * order; its 4 KiB page faults were an eighth of the build's time
         * on this VM (perf: the first store to each node page). */
        pt_advise_huge(b->nodes_mem, bytes);
    }
    bd.nodes = b->nodes;
    if (!b->nodes_mem || !b->order || (nu && (!b->unbounded || !b->unb_order))) {
        pt_big_free(bd.ref);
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
    bd.order = b->order;
    long pg = sysconf(_SC_PAGESIZE);
    bd.page = pg > 0 ? (size_t)pg : 4096;
    /* Fills b->order (leaf order: scene indices) subtree by subtree. */
    Part root = {.lo = 0, .hi = (uint32_t)nb, .rg = all, .depth = 0, .state = PART_OPEN};
    build_node4(&bd, 0, &root);
    float rlo[4], rhi[4];
    f4_store(rlo, all.box.lo);
    f4_store(rhi, all.box.hi);
    double ext = 0.0;
    for (int a = 0; a < 3; a++) {
        b->root_lo[a] = rlo[a];
        b->root_hi[a] = rhi[a];
        ext = fmax(ext, (double)rhi[a] - rlo[a]);
    }
    /* An origin within BVH_FAR root sizes of the root box rounds to float
     * by at most ~2^-24 BVH_FAR of them: below the boxes' own sizes. */
    for (int a = 0; a < 3; a++) {
        b->far_lo[a] = rlo[a] - BVH_FAR * ext;
        b->far_hi[a] = rhi[a] + BVH_FAR * ext;
    }
    if ((uint32_t)nb <= BVH_RELEASE_REFS)
        refs_release(&bd, 0, (uint32_t)nb);
    pt_big_free(bd.ref);
    b->n_nodes = (int)atomic_load(&bd.used);
    b->n_prims = nb;
    /* Shrink to the nodes used; the copy keeps its place in the block only
     * if realloc keeps the block's alignment, so the nodes are moved back
     * to a 64-byte boundary when it did not. */
    size_t off = (size_t)((char *)b->nodes - (char *)b->nodes_mem);
    size_t used = (size_t)b->n_nodes * sizeof(BvhNode);
    void *shrunk = pt_realloc(b->nodes_mem, used + BVH_NODE_ALIGN);
    if (shrunk) {
        BvhNode *at = nodes_align(shrunk);
        if ((char *)at != (char *)shrunk + off)
            memmove(at, (char *)shrunk + off, used);
        b->nodes_mem = shrunk;
        b->nodes = at;
    }
    return true;
}
