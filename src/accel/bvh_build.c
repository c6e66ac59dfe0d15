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

#include "util/alloc.h"

/* Bins per axis; Wald finds 16 gives nearly full-sweep SAH quality. */
#define BVH_BINS 16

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

typedef struct Build {
    BvhNode *nodes;
    atomic_uint used;
    float (*box)[6]; /* per object: lo xyz, hi xyz (float, rounded outward) */
    uint32_t *ref;
    int spawn_depth; /* subtrees above this depth may get their own thread */
} Build;

typedef struct Job {
    Build *bd;
    uint32_t node, lo, hi;
    int depth;
} Job;

static void build_node(Build *bd, uint32_t node, uint32_t lo, uint32_t hi, int depth);

static void *job_main(void *arg)
{
    Job *j = arg;
    build_node(j->bd, j->node, j->lo, j->hi, j->depth);
    return NULL;
}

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

static void bin_add(Bin *b, const float *bx)
{
    for (int a = 0; a < 3; a++) {
        b->lo[a] = fminf(b->lo[a], bx[a]);
        b->hi[a] = fmaxf(b->hi[a], bx[3 + a]);
    }
}

/* Build the subtree of node `node` over ref[lo, hi). */
static void build_node(Build *bd, uint32_t node, uint32_t lo, uint32_t hi, int depth)
{
    BvhNode *nd = &bd->nodes[node];
    uint32_t n = hi - lo;
    float cmin[3] = {INFINITY, INFINITY, INFINITY}, cmax[3] = {-INFINITY, -INFINITY, -INFINITY};
    Bin all;
    bin_empty(&all);
    for (uint32_t i = lo; i < hi; i++) {
        const float *bx = bd->box[bd->ref[i]];
        bin_add(&all, bx);
        for (int a = 0; a < 3; a++) {
            float c = 0.5f * (bx[a] + bx[3 + a]);
            cmin[a] = fminf(cmin[a], c);
            cmax[a] = fmaxf(cmax[a], c);
        }
    }
    memcpy(nd->b[0], all.lo, sizeof all.lo);
    memcpy(nd->b[1], all.hi, sizeof all.hi);
    nd->first = lo;
    nd->count = (uint16_t)n;
    nd->axis = 0;
    if (n <= 1)
        return;

    /* Bin along every axis with a spread of centroids. */
    int best_axis = -1, best_split = 0;
    double best_cost = INFINITY;
    double scale[3];
    if (depth < BVH_MEDIAN_DEPTH) {
        Bin bins[3][BVH_BINS];
        for (int a = 0; a < 3; a++) {
            double ext = (double)cmax[a] - cmin[a];
            scale[a] = ext > 0.0 && isfinite(ext) ? BVH_BINS * (1.0 - 1e-6) / ext : 0.0;
            for (int k = 0; k < BVH_BINS; k++)
                bin_empty(&bins[a][k]);
        }
        for (uint32_t i = lo; i < hi; i++) {
            const float *bx = bd->box[bd->ref[i]];
            for (int a = 0; a < 3; a++) {
                if (scale[a] == 0.0)
                    continue;
                double c = 0.5 * ((double)bx[a] + bx[3 + a]);
                int k = (int)((c - cmin[a]) * scale[a]);
                k = k < 0 ? 0 : k >= BVH_BINS ? BVH_BINS - 1 : k;
                bin_add(&bins[a][k], bx);
                bins[a][k].n++;
            }
        }
        for (int a = 0; a < 3; a++) {
            if (scale[a] == 0.0)
                continue;
            /* Sweep from the right for the right-side areas, then from the left. */
            double rarea[BVH_BINS];
            uint32_t rn[BVH_BINS];
            Bin acc;
            bin_empty(&acc);
            uint32_t cnt = 0;
            for (int k = BVH_BINS - 1; k > 0; k--) {
                bin_add(&acc, bins[a][k].lo); /* lo/hi adjacent: 6 floats */
                cnt += bins[a][k].n;
                rarea[k] = cnt ? half_area(acc.lo, acc.hi) : 0.0;
                rn[k] = cnt;
            }
            bin_empty(&acc);
            cnt = 0;
            for (int k = 0; k < BVH_BINS - 1; k++) {
                bin_add(&acc, bins[a][k].lo);
                cnt += bins[a][k].n;
                if (cnt == 0 || rn[k + 1] == 0)
                    continue;
                double cost = half_area(acc.lo, acc.hi) * cnt + rarea[k + 1] * rn[k + 1];
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_split = k + 1;
                }
            }
        }
    }
    double area = half_area(all.lo, all.hi);
    if (n <= BVH_MAX_LEAF) {
        double split = best_axis < 0 ? INFINITY
                                     : BVH_COST_NODE + BVH_COST_OBJ * best_cost / fmax(area, DBL_MIN);
        if (!(area > 0.0) || n * BVH_COST_OBJ <= split)
            return; /* a leaf */
    }

    uint32_t mid;
    int axis;
    if (best_axis >= 0) {
        axis = best_axis;
        uint32_t i = lo, j = hi;
        while (i < j) {
            const float *bx = bd->box[bd->ref[i]];
            double c = 0.5 * ((double)bx[axis] + bx[3 + axis]);
            int k = (int)((c - cmin[axis]) * scale[axis]);
            if (k < best_split) {
                i++;
            } else {
                uint32_t t = bd->ref[i];
                bd->ref[i] = bd->ref[--j];
                bd->ref[j] = t;
            }
        }
        mid = i;
    } else {
        /* No spread (or the median depth): halve by count along the widest
         * centroid axis, order within it left as it is. */
        axis = 0;
        for (int a = 1; a < 3; a++)
            if ((double)cmax[a] - cmin[a] > (double)cmax[axis] - cmin[axis])
                axis = a;
        mid = lo + n / 2;
    }
    uint32_t c = atomic_fetch_add(&bd->used, 2);
    nd->first = c;
    nd->count = 0;
    nd->axis = (uint16_t)axis;
    if (depth < bd->spawn_depth && n >= BVH_PARALLEL_MIN) {
        pthread_t tid;
        Job j = {bd, c + 1, mid, hi, depth + 1};
        if (pthread_create(&tid, NULL, job_main, &j) == 0) {
            build_node(bd, c, lo, mid, depth + 1);
            pthread_join(tid, NULL);
            return;
        }
    }
    build_node(bd, c, lo, mid, depth + 1);
    build_node(bd, c + 1, mid, hi, depth + 1);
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

bool bvh_build(Bvh *b, Object *const *objs, int n, int threads, bool force_flat)
{
    *b = (Bvh){0};
    int nb = 0;
    for (int i = 0; i < n; i++)
        nb += box_usable(&objs[i]->wbox);
    if (force_flat || nb < BVH_MIN_OBJECTS) {
        b->flat = true;
        b->prims = (const Object **)objs;
        b->n_prims = n;
        return true;
    }
    int nu = n - nb;
    b->prims = pt_malloc((size_t)nb * sizeof *b->prims);
    b->order = pt_malloc((size_t)nb * sizeof *b->order);
    b->nodes = pt_malloc((size_t)(2 * nb) * sizeof *b->nodes);
    if (nu) {
        b->unbounded = pt_malloc((size_t)nu * sizeof *b->unbounded);
        b->unb_order = pt_malloc((size_t)nu * sizeof *b->unb_order);
    }
    Build bd = {.nodes = b->nodes};
    bd.box = pt_malloc((size_t)nb * sizeof *bd.box);
    bd.ref = b->order; /* built in place: the order array is the reference list */
    if (!b->prims || !b->order || !b->nodes || !bd.box || (nu && (!b->unbounded || !b->unb_order))) {
        pt_free(bd.box);
        bvh_free(b);
        return false;
    }
    int k = 0;
    for (int i = 0; i < n; i++) {
        const BBox *w = &objs[i]->wbox;
        if (!box_usable(w)) {
            b->unbounded[b->n_unbounded] = objs[i];
            b->unb_order[b->n_unbounded++] = (uint32_t)i;
            continue;
        }
        float *f = bd.box[k];
        f[0] = round_down(w->lo.x);
        f[1] = round_down(w->lo.y);
        f[2] = round_down(w->lo.z);
        f[3] = round_up(w->hi.x);
        f[4] = round_up(w->hi.y);
        f[5] = round_up(w->hi.z);
        bd.ref[k] = (uint32_t)k;
        b->prims[k++] = objs[i]; /* temporarily in bounded order */
    }
    for (int t = threads; t > 1; t >>= 1)
        bd.spawn_depth++;
    atomic_store(&bd.used, 1);
    build_node(&bd, 0, 0, (uint32_t)nb, 0);
    pt_free(bd.box);
    b->n_nodes = (int)atomic_load(&bd.used);
    b->n_prims = nb;
    /* ref[] holds bounded indices in leaf order: turn it into prims[] and
     * the scene indices (order[]), using the unbounded count to map back. */
    const Object **leaf = pt_malloc((size_t)nb * sizeof *leaf);
    if (!leaf) {
        bvh_free(b);
        return false;
    }
    for (int i = 0; i < nb; i++)
        leaf[i] = b->prims[b->order[i]];
    pt_free(b->prims);
    b->prims = leaf;
    /* The scene index of a bounded object is recovered by walking the scene
     * once: bounded index k <-> scene index scene_of[k]. */
    uint32_t *scene_of = pt_malloc((size_t)nb * sizeof *scene_of);
    if (!scene_of) {
        bvh_free(b);
        return false;
    }
    for (int i = 0, kk = 0; i < n; i++)
        if (box_usable(&objs[i]->wbox))
            scene_of[kk++] = (uint32_t)i;
    for (int i = 0; i < nb; i++)
        b->order[i] = scene_of[b->order[i]];
    pt_free(scene_of);
    BvhNode *shrunk = pt_realloc(b->nodes, (size_t)b->n_nodes * sizeof *b->nodes);
    if (shrunk)
        b->nodes = shrunk;
    return true;
}
