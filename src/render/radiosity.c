/* radiosity.c — render stage: radiosity (POV-Ray 3.7, manual 3.4.4.3),
 * Ward's irradiance cache (Ward, Rubinstein & Clear, "A Ray Tracing
 * Solution for Diffuse Interreflection", SIGGRAPH 1988).
 *
 * With radiosity on, a surface's ambient term is replaced by
 *   diffuse * pigment * brightness * E
 * where E is the light arriving over the hemisphere around the normal
 * (measured on POV-Ray 3.7: under a sky_sphere of rgb 1, a plane of rgb .5,
 * diffuse .8, ambient .3 renders .4 exactly; brightness 2 gives .8 and
 * emission adds as without radiosity).
 *
 * A new value of E at p traces `count` rays in cosine-weighted directions
 * (radiosity_direction) and takes their mean colour; the surfaces those
 * rays see get their own E one bounce deeper, up to recursion_limit
 * bounces (ambient 0 beyond).  Values are cached with the harmonic mean
 * distance of the rays' hits as their radius of validity (clamped to
 * [minimum_reuse, maximum_reuse] times the distance from the camera) and
 * reused at nearby points by Ward's weight (radiosity_weight) under
 * error_bound.
 *
 * The cache is filled by the pretrace: mosaic passes over the image at
 * steps from pretrace_start down to pretrace_end of its width, halving,
 * with the error bound lowered by low_error_factor; there a lookup needs
 * nearest_count values, else a new one is traced.  In the final render a
 * lookup uses whatever values lie within error_bound, and traces a new one
 * (kept for the rest of its job only) where there is none; always_sample
 * on makes it ask for nearest_count as in the pretrace.
 *
 * Determinism: during a pass every lookup reads the cache as the previous
 * pass left it plus the values its own job (a row or a block) took; the
 * jobs' values are appended in job order when the pass ends.  So the image
 * does not depend on the thread count.
 *
 * Not done: gradients (Ward & Heckbert 1992), `normal` and `media` (no
 * normal perturbation or media exist yet), adc_bailout (secondary rays of
 * sample rays use the global one), importance. */
#include "render/radiosity.h"

#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "render/render.h"
#include "util/alloc.h"

/* pi (3 - sqrt 5): the golden angle, which spreads successive spiral
 * points evenly in angle (Vogel's spiral). */
#define RAD_GOLDEN_ANGLE 2.39996322972865332
/* Ward's "in front" test tolerates entries this fraction of their radius
 * in front of the point: the rounding of hit points on one flat surface
 * puts each a few ulps off the other's plane. */
#define RAD_FRONT_TOL 1e-3
/* Smallest error estimate used for a weight (relative to the bound): a
 * lookup exactly at an entry's position would otherwise divide by 0. */
#define RAD_EPS_MIN 1e-6
/* RAD_DEEP_BOUND: values of bounce d >= 1 are reused under error_bound *
 * 2^d, and one usable value is enough even in the pretrace.  Measured on
 * scenes/radiosity_emission.pov (count 300, recursion_limit 2): POV-Ray's
 * statistics count 1581 depth-0 and 2551 depth-1 values over the three
 * pretrace passes; asking nearest_count depth-1 values under error_bound
 * gave 2274 and 50838 here, this rule 2274 and 3539 (with error_bound
 * unchanged at depth 1: 10062), at the same image figures. */

/* Levels of the grid that fixes the order of summation (cell sizes
 * cell0 * 2^L). */
#define RAD_LEVELS 48
/* Cell index bits per axis in a grid key (wrapping beyond only adds
 * candidates, which the weight test rejects). */
#define RAD_KEY_BITS 19
/* The scan grid's cells at level L are cell0 * 2^L / 2^RAD_SCAN_SPLIT
 * wide: a quarter of the order grid's, so that an entry's box (its reach
 * is a quarter to a half of its level's cell) is 2 to 4 of them wide.
 * Measured on scenes/radiosity_emission.pov (callgrind, whole render,
 * when the scan grids came): halves 5.16 G instructions, quarters 4.78 G,
 * eighths 4.79 G (with several times the lists' memory). */
#define RAD_SCAN_SPLIT 2
/* Most scan cells an entry's box may span per axis: at most 2^SPLIT of
 * them wide (its reach is at most half its level's cell), so it touches
 * 2^SPLIT + 2 at most, with the slack; wider boxes (the top level's, and those of a
 * pretrace bound above error_bound) and entries with no finite box go to
 * a list every lookup scans. */
#define RAD_SPAN_MAX ((1 << RAD_SCAN_SPLIT) + 2)
/* An entry's box is its reach a * r widened by this fraction, plus
 * RAD_BOX_SLACK_ABS times each coordinate's magnitude: more than the
 * rounding of the weight's distance (a few ulps) and of the box's bounds,
 * so that every entry of positive weight has a box holding the point. */
#define RAD_BOX_SLACK 1e-6
#define RAD_BOX_SLACK_ABS 1e-12
/* Boxes and queries are placed in scan cells only within this many cells
 * of the origin (below 2^53: floor and the integer conversion are exact);
 * entries beyond go to the every-lookup list, and a point beyond lies in
 * no entry's box at that level. */
#define RAD_COORD_MAX 1e15
/* Smallest reach a scan box is made for: below it the squares of the
 * distance test could underflow (such an entry goes to the every-lookup
 * list, which skips the distance pre-test). */
#define RAD_REACH_MIN 1e-140
/* The distance pre-test drops an entry when |p - e.p|^2 exceeds
 * (a * e.r)^2 by more than this fraction: Ward's test needs
 * |p - e.p| / e.r < a, and the pre-test must never drop an entry the
 * full test (radiosity_weight, a few ulps of rounding) would keep. */
#define RAD_DIST2_SLACK 1e-6

/* Bounce depths whose sample directions are tabled by radiosity_new
 * (deeper ones, if recursion_limit allowed them, are computed per ray). */
#define RAD_DIR_DEPTHS 32

/* An entry as a lookup scans it; its colour and order key are read only
 * for the entries of positive weight.  idx: its place in RadCache.e (or
 * RadLocal.e for a job's entries). */
typedef struct RadRec {
    Vec3 p;
    double t2; /* scan grids: (a * r)^2 (1 + RAD_DIST2_SLACK), a the grid's */
    double r;  /* (p and t2 first: the pre-test reads one cache line) */
    Vec3 n;
    int idx;
} RadRec;

/* A job's records of one bounce depth, in the order taken. */
typedef struct RadRecs {
    RadRec *r;
    int n, cap;
} RadRecs;

/* An entry of positive weight found by a lookup, with its order key
 * ((level, cell, index) in the order grid). */
typedef struct RadUse {
    uint64_t order;
    double w;
    int idx;
} RadUse;

struct RadLocal {
    RadEntry *e; /* the job's entries in the order taken */
    int n, cap;
    RadRecs *depth; /* their records by bounce depth */
    int ndepth;
    RadUse *use; /* scratch of radiosity_lookup */
    int ucap;
    bool nomem;
};

typedef struct RadJob {
    RadEntry *e;
    int n;
} RadJob;

/* One scan cell: the records whose box overlaps it, list[start ..
 * start + len) in scan order (key RAD_SLOT_EMPTY: an empty hash slot). */
typedef struct RadSlot {
    uint64_t key;
    uint32_t start, len;
} RadSlot;

/* The scan grid of one bounce depth: each entry's box (a * r about its
 * position, a the pass's error bound at that depth) is listed in every
 * scan cell of its level it overlaps, so a lookup reads one cell per
 * level.  Built by radiosity_pass_begin. */
typedef struct RadGrid {
    RadRec *rec; /* the depth's entries, by (level, cell z, y, x, index) */
    int nrec;
    RadSlot *slot;
    size_t cap; /* power of two; 0: no cells */
    uint32_t *list;
    uint32_t *wide; /* records scanned at every lookup, ascending */
    int nwide;
    double a; /* the bound the boxes were made for */
    int nlev;
    unsigned char lev[RAD_LEVELS]; /* levels holding boxes, ascending */
    /* Per level (indexed as lev): the least and greatest distance from
     * the camera of a point in one of its boxes (widened as the boxes
     * are), so that a lookup skips the levels whose boxes lie nearer or
     * farther than its point: values reach about their distance from the
     * camera times a factor (minimum_reuse to maximum_reuse), so only a
     * few levels hold values near a given point. */
    double dlo[RAD_LEVELS], dhi[RAD_LEVELS];
} RadGrid;

struct RadCache {
    const Scene *scene;
    const Radiosity *rs;
    /* dir[d][i] = radiosity_direction(i, sample_rays(rs, d)) for d below
     * recursion_limit and RAD_DIR_DEPTHS (saves a sincos per ray). */
    Vec3 *dir[RAD_DIR_DEPTHS];
    RadEntry *e;
    int n, cap;
    /* The order grid over e[]: entry i lies in cell key[i] (level and
     * cell coordinates); a lookup sums its usable entries in the order of
     * (level, place of the cell among the 2 x 2 x 2 cells nearest the
     * point, index).  That was the order of the lookup itself before the
     * scan grids, kept so that the sums' rounding and so the images stay
     * as they were. */
    double cell0;
    Vec3 origin;
    double lsize[RAD_LEVELS]; /* cell0 * 2^L */
    double sinv[RAD_LEVELS];  /* 1 / scan cell size at L */
    uint64_t *key;
    /* Scan grids by depth, built for the first grid_n entries and the
     * pass kind grid_pretrace (valid: built at all). */
    RadGrid *grid;
    int ngrid;
    int grid_n;
    bool grid_pretrace, grid_valid;
    /* The pass under way, and its error bound per depth below
     * RAD_DIR_DEPTHS (pass_bound). */
    bool pretrace;
    double bound[RAD_DIR_DEPTHS];
    RadJob *jobs;
    int njobs;
};

Vec3 radiosity_direction(int i, int n)
{
    double r2 = (i + 0.5) / n;
    double r = sqrt(r2), phi = i * RAD_GOLDEN_ANGLE;
    return v3(r * cos(phi), r * sin(phi), sqrt(r2 < 1.0 ? 1.0 - r2 : 0.0));
}

/* Ward's weight of an entry at ep, unit normal en, radius er (the one
 * arithmetic of radiosity_weight, shared by the lookups), given 1 / a and
 * RAD_EPS_MIN * a. */
static inline double weight_k(Vec3 ep, Vec3 en, double er, Vec3 p, Vec3 n, double a, double inv_a,
                              double eps_min)
{
    Vec3 d = v3_sub(p, ep);
    double dist = v3_len(d);
    double cosn = v3_dot(n, en);
    if (cosn <= 0.0)
        return 0.0;
    double eps = dist / er + sqrt(cosn < 1.0 ? 1.0 - cosn : 0.0);
    if (eps >= a)
        return 0.0;
    if (v3_dot(d, v3_add(n, en)) * 0.5 < -RAD_FRONT_TOL * er)
        return 0.0;
    if (eps < eps_min)
        eps = eps_min;
    return 1.0 / eps - inv_a;
}

/* weight_k with its constants: 1 / a and RAD_EPS_MIN * a (computed once
 * per lookup by the scans, the same values). */
static inline double weight_at(Vec3 ep, Vec3 en, double er, Vec3 p, Vec3 n, double a)
{
    return weight_k(ep, en, er, p, n, a, 1.0 / a, RAD_EPS_MIN * a);
}

double radiosity_weight(const RadEntry *e, Vec3 p, Vec3 n, double a)
{
    return weight_at(e->p, e->n, e->r, p, n, a);
}

/* Sample rays of a new value at bounce `depth`: half as many per bounce
 * deeper (measured: POV-Ray's statistics for count 300, recursion_limit 2
 * give 300 rays per depth-0 value and 150 per depth-1 value), at least 1. */
static int sample_rays(const Radiosity *rs, int depth)
{
    int nrays = rs->count >> depth;
    return nrays < 1 ? 1 : nrays;
}

RadCache *radiosity_new(const Scene *s, bool *nomem)
{
    *nomem = false;
    const Radiosity *rs = s->globals.radiosity;
    if (!rs)
        return NULL;
    RadCache *c = pt_calloc(1, sizeof *c);
    if (!c) {
        *nomem = true;
        return NULL;
    }
    c->scene = s;
    c->rs = rs;
    for (int d = 0; d < rs->recursion_limit && d < RAD_DIR_DEPTHS; d++) {
        int n = sample_rays(rs, d);
        c->dir[d] = pt_malloc((size_t)n * sizeof *c->dir[d]);
        if (!c->dir[d]) {
            radiosity_free(c);
            *nomem = true;
            return NULL;
        }
        for (int i = 0; i < n; i++)
            c->dir[d][i] = radiosity_direction(i, n);
    }
    return c;
}

static void free_jobs(RadCache *c)
{
    for (int j = 0; j < c->njobs; j++)
        pt_free(c->jobs[j].e);
    pt_free(c->jobs);
    c->jobs = NULL;
    c->njobs = 0;
}

static void free_grids(RadCache *c)
{
    for (int d = 0; d < c->ngrid; d++) {
        RadGrid *g = &c->grid[d];
        pt_free(g->rec);
        pt_free(g->slot);
        pt_free(g->list);
        pt_free(g->wide);
    }
    pt_free(c->grid);
    pt_free(c->key);
    c->grid = NULL;
    c->key = NULL;
    c->ngrid = 0;
    c->grid_n = 0;
    c->grid_valid = false;
}

void radiosity_free(RadCache *c)
{
    if (!c)
        return;
    free_jobs(c);
    free_grids(c);
    for (int d = 0; d < RAD_DIR_DEPTHS; d++)
        pt_free(c->dir[d]);
    pt_free(c->e);
    pt_free(c);
}

RadLocal *radiosity_local_new(void) { return pt_calloc(1, sizeof(RadLocal)); }

void radiosity_local_free(RadLocal *l)
{
    if (!l)
        return;
    pt_free(l->e);
    for (int d = 0; d < l->ndepth; d++)
        pt_free(l->depth[d].r);
    pt_free(l->depth);
    pt_free(l->use);
    pt_free(l);
}

int radiosity_count(const RadCache *c) { return c ? c->n : 0; }

int radiosity_pretrace_steps(const Radiosity *r, int w, double *step, int max)
{
    double s = r->pretrace_start * w, end = r->pretrace_end * w;
    int k = 0;
    /* Halve from start while the step stays at or above end (a relative
     * 1e-9 slack keeps .08 -> .01 at four passes despite rounding). */
    while (k < max) {
        step[k++] = s < 1.0 ? 1.0 : s;
        s *= 0.5;
        if (s < end * (1.0 - 1e-9) || step[k - 1] <= 1.0)
            break;
    }
    return k;
}

static void local_clear(RadLocal *l)
{
    l->n = 0;
    for (int d = 0; d < l->ndepth; d++)
        l->depth[d].n = 0;
}

void radiosity_job_begin(RadLocal *l)
{
    local_clear(l);
    l->nomem = false;
}

bool radiosity_job_end(RadCache *c, RadLocal *l, int j)
{
    bool ok = !l->nomem;
    if (c->pretrace && j >= 0 && j < c->njobs && l->n > 0) {
        RadEntry *e = pt_malloc((size_t)l->n * sizeof *e);
        if (e) {
            memcpy(e, l->e, (size_t)l->n * sizeof *e);
            c->jobs[j] = (RadJob){e, l->n};
        } else {
            ok = false;
        }
    }
    local_clear(l);
    return ok;
}

/* ---- the order grid -------------------------------------------------- */

static uint64_t cell_key(int level, int64_t ix, int64_t iy, int64_t iz)
{
    const uint64_t m = (1u << RAD_KEY_BITS) - 1;
    return (uint64_t)level << (3 * RAD_KEY_BITS) | ((uint64_t)ix & m) << (2 * RAD_KEY_BITS) |
           ((uint64_t)iy & m) << RAD_KEY_BITS | ((uint64_t)iz & m);
}

static size_t key_hash(uint64_t k, size_t mask)
{
    k ^= k >> 31;
    k *= 0x9E3779B97F4A7C15ull;
    k ^= k >> 29;
    return (size_t)k & mask;
}

/* The largest distance at which entry e can be reused (eps < a needs
 * |p - e.p| < a * e.r, a at most error_bound * 2^depth). */
static double reach(const RadCache *c, const RadEntry *e)
{
    return ldexp(c->rs->error_bound, e->depth) * e->r;
}

static int entry_level(const RadCache *c, const RadEntry *e)
{
    /* Smallest L with cell0 * 2^L >= 2 * reach: then only the 2 x 2 x 2
     * cells nearest a point can hold entries reaching it. */
    int L = 0;
    double cs = c->cell0;
    while (cs < 2.0 * reach(c, e) && L < RAD_LEVELS - 1) {
        cs *= 2.0;
        L++;
    }
    return L;
}

static uint64_t entry_key(const RadCache *c, const RadEntry *e, int L)
{
    double cs = c->lsize[L];
    Vec3 q = v3_sub(e->p, c->origin);
    return cell_key(L, (int64_t)floor(q.x / cs), (int64_t)floor(q.y / cs),
                    (int64_t)floor(q.z / cs));
}

/* The order grid: cell0 (the smallest cell reaching twice an entry's
 * reach), the origin (the least corner of the entries) and each entry's
 * cell.  False on out-of-memory. */
static bool order_build(RadCache *c)
{
    double mn = INFINITY;
    Vec3 lo = c->e[0].p;
    for (int i = 0; i < c->n; i++) {
        double r = 2.0 * reach(c, &c->e[i]);
        if (r > 0.0 && r < mn)
            mn = r;
        lo = v3_min(lo, c->e[i].p);
    }
    c->cell0 = isfinite(mn) ? mn : 1.0;
    c->origin = lo;
    for (int L = 0; L < RAD_LEVELS; L++) {
        c->lsize[L] = ldexp(c->cell0, L);
        c->sinv[L] = 1.0 / ldexp(c->cell0, L - RAD_SCAN_SPLIT);
    }
    c->key = pt_malloc((size_t)c->n * sizeof *c->key);
    if (!c->key)
        return false;
    for (int i = 0; i < c->n; i++)
        c->key[i] = entry_key(c, &c->e[i], entry_level(c, &c->e[i]));
    return true;
}

/* Where a point of world coordinate v lies along one axis of the scan
 * grid (origin o, inverse cell size inv), in cells: non-decreasing in v,
 * as every rounded operation in it is. */
static inline double scan_coord(double v, double o, double inv)
{
    return (v - o) * inv;
}

/* floor(t) for |t| < RAD_COORD_MAX, inline (libm's floor is a call on
 * x86-64 without SSE4.1). */
static inline int64_t floor_small(double t)
{
    int64_t i = (int64_t)t;
    return i - ((double)i > t);
}

/* ---- the scan grids -------------------------------------------------- */

/* The scan cells [lo, hi] (per axis) that record r's box overlaps at
 * level L under bound a; false if the box is not finite, is too small for
 * the distance pre-test, spans more than RAD_SPAN_MAX cells or lies
 * beyond RAD_COORD_MAX. */
static bool box_cells(const RadCache *c, const RadRec *r, int L, double a, int64_t lo[3],
                      int64_t hi[3])
{
    double h = a * r->r;
    if (!(h >= RAD_REACH_MIN) || !isfinite(h))
        return false;
    h += h * RAD_BOX_SLACK;
    const double v[3] = {r->p.x, r->p.y, r->p.z}, o[3] = {c->origin.x, c->origin.y, c->origin.z};
    for (int k = 0; k < 3; k++) {
        double s = h + fabs(v[k]) * RAD_BOX_SLACK_ABS;
        double tl = scan_coord(v[k] - s, o[k], c->sinv[L]);
        double th = scan_coord(v[k] + s, o[k], c->sinv[L]);
        if (!(fabs(tl) < RAD_COORD_MAX && fabs(th) < RAD_COORD_MAX))
            return false;
        lo[k] = floor_small(tl);
        hi[k] = floor_small(th);
        if (hi[k] - lo[k] >= RAD_SPAN_MAX)
            return false;
    }
    return true;
}

/* Key of an empty slot (no cell has it: levels stay below 64). */
#define RAD_SLOT_EMPTY UINT64_MAX

/* Slot of key in g's table: the cell's, or the empty one it would take. */
static inline RadSlot *slot_find(const RadGrid *g, uint64_t key)
{
    size_t h = key_hash(key, g->cap - 1);
    while (g->slot[h].key != key && g->slot[h].key != RAD_SLOT_EMPTY)
        h = (h + 1) & (g->cap - 1);
    return &g->slot[h];
}

/* A table of cap empty slots (NULL: out of memory). */
static RadSlot *slots_new(size_t cap)
{
    RadSlot *s = pt_malloc(cap * sizeof *s);
    if (s)
        for (size_t i = 0; i < cap; i++)
            s[i] = (RadSlot){RAD_SLOT_EMPTY, 0, 0};
    return s;
}

/* Doubles g's table (its cells keep their key, start and len). */
static bool slots_grow(RadGrid *g)
{
    RadSlot *old = g->slot, *s = slots_new(2 * g->cap);
    if (!s)
        return false;
    size_t ocap = g->cap;
    g->slot = s;
    g->cap = 2 * ocap;
    for (size_t i = 0; i < ocap; i++)
        if (old[i].key != RAD_SLOT_EMPTY)
            *slot_find(g, old[i].key) = old[i];
    pt_free(old);
    return true;
}

/* A record's place in the scan order: its order-grid cell as (level,
 * z, y, x) and its index, so that a cell's list holds the records of one
 * order-grid cell together, those cells in the order a lookup sums them
 * (but for the key's wrap), and each cell's records in cache order. */
typedef struct RadSortRec {
    uint64_t zyx;
    RadRec r;
} RadSortRec;

static int sortrec_cmp(const void *a, const void *b)
{
    const RadSortRec *x = a, *y = b;
    if (x->zyx != y->zyx)
        return x->zyx < y->zyx ? -1 : 1;
    return (x->r.idx > y->r.idx) - (x->r.idx < y->r.idx);
}

/* The records of depth d in scan order (NULL: out of memory). */
static RadRec *grid_records(const RadCache *c, int d, int n)
{
    RadSortRec *t = pt_malloc((size_t)n * sizeof *t);
    RadRec *r = pt_malloc((size_t)n * sizeof *r);
    if (!t || !r) {
        pt_free(t);
        pt_free(r);
        return NULL;
    }
    const uint64_t m = (1u << RAD_KEY_BITS) - 1;
    int k = 0;
    for (int i = 0; i < c->n; i++) {
        if (c->e[i].depth != d)
            continue;
        uint64_t key = c->key[i];
        uint64_t zyx = (key >> (3 * RAD_KEY_BITS)) << (3 * RAD_KEY_BITS) |
                       (key & m) << (2 * RAD_KEY_BITS) | (key & (m << RAD_KEY_BITS)) |
                       (key >> (2 * RAD_KEY_BITS) & m);
        t[k++] = (RadSortRec){zyx, {.p = c->e[i].p, .r = c->e[i].r, .n = c->e[i].n, .idx = i}};
    }
    qsort(t, (size_t)n, sizeof *t, sortrec_cmp);
    for (int i = 0; i < n; i++)
        r[i] = t[i].r;
    pt_free(t);
    return r;
}

/* Fills g with the entries of depth d, boxes under bound a: the records,
 * then a count of each cell's boxes, then the lists (each in scan order).
 * False on out-of-memory. */
static bool grid_fill(RadCache *c, RadGrid *g, int d, double a)
{
    g->a = a;
    for (int i = 0; i < c->n; i++)
        g->nrec += c->e[i].depth == d;
    if (g->nrec == 0)
        return true;
    g->rec = grid_records(c, d, g->nrec);
    g->wide = pt_malloc((size_t)g->nrec * sizeof *g->wide);
    g->cap = 64;
    while (g->cap < 2 * (size_t)g->nrec)
        g->cap *= 2;
    g->slot = slots_new(g->cap);
    if (!g->rec || !g->wide || !g->slot)
        return false;
    for (int i = 0; i < g->nrec; i++) {
        /* The pre-test's bound under the grid's a (look_try). */
        double t = a * g->rec[i].r;
        g->rec[i].t2 = t * t * (1.0 + RAD_DIST2_SLACK);
    }
    uint64_t levels = 0;
    double dlo[RAD_LEVELS], dhi[RAD_LEVELS];
    Vec3 cam = c->scene->camera.location;
    size_t total = 0, used = 0;
    int64_t lo[3], hi[3];
    for (int i = 0; i < g->nrec; i++) {
        const RadRec *r = &g->rec[i];
        int L = (int)(c->key[r->idx] >> (3 * RAD_KEY_BITS));
        if (!box_cells(c, r, L, a, lo, hi)) {
            g->wide[g->nwide++] = (uint32_t)i;
            continue;
        }
        /* The box's reach about the camera distance, widened as the box
         * is (the distances' rounding is a few ulps of them). */
        double de = v3_len(v3_sub(r->p, cam)), h = a * r->r;
        double s = h + h * RAD_BOX_SLACK + de * RAD_BOX_SLACK_ABS;
        if (!(levels & (1ull << L))) {
            levels |= 1ull << L;
            dlo[L] = INFINITY;
            dhi[L] = -INFINITY;
        }
        if (de - s < dlo[L])
            dlo[L] = de - s;
        if (de + s > dhi[L])
            dhi[L] = de + s;
        for (int64_t z = lo[2]; z <= hi[2]; z++)
            for (int64_t y = lo[1]; y <= hi[1]; y++)
                for (int64_t x = lo[0]; x <= hi[0]; x++) {
                    uint64_t key = cell_key(L, x, y, z);
                    RadSlot *sl = slot_find(g, key);
                    if (sl->key != key) {
                        if (2 * (used + 1) > g->cap) {
                            if (!slots_grow(g))
                                return false;
                            sl = slot_find(g, key);
                        }
                        sl->key = key;
                        used++;
                    }
                    sl->len++;
                    total++;
                }
    }
    if (total > UINT32_MAX)
        return false;
    g->list = pt_malloc((total ? total : 1) * sizeof *g->list);
    if (!g->list)
        return false;
    uint32_t at = 0;
    for (size_t h = 0; h < g->cap; h++) {
        g->slot[h].start = at;
        at += g->slot[h].len;
        g->slot[h].len = 0;
    }
    for (int i = 0; i < g->nrec; i++) {
        int L = (int)(c->key[g->rec[i].idx] >> (3 * RAD_KEY_BITS));
        if (!box_cells(c, &g->rec[i], L, a, lo, hi))
            continue;
        for (int64_t z = lo[2]; z <= hi[2]; z++)
            for (int64_t y = lo[1]; y <= hi[1]; y++)
                for (int64_t x = lo[0]; x <= hi[0]; x++) {
                    RadSlot *sl = slot_find(g, cell_key(L, x, y, z));
                    g->list[sl->start + sl->len++] = (uint32_t)i;
                }
    }
    for (int L = 0; L < RAD_LEVELS; L++) {
        if (levels & (1ull << L)) {
            g->lev[g->nlev] = (unsigned char)L;
            g->dlo[g->nlev] = dlo[L];
            g->dhi[g->nlev] = dhi[L];
            g->nlev++;
        }
    }
    return true;
}

/* The error bound of the pass under way at bounce `depth`: error_bound,
 * times low_error_factor in the pretrace, times 2^depth (RAD_DEEP_BOUND). */
static double pass_bound(const RadCache *c, int depth)
{
    const Radiosity *rs = c->rs;
    double a = c->pretrace ? rs->error_bound * rs->low_error_factor : rs->error_bound;
    return depth > 0 ? ldexp(a, depth) : a;
}

/* The order grid and the scan grids for the cache as it stands and the
 * pass kind under way (c->pretrace).  False on out-of-memory (the cache
 * then has no grids). */
static bool grids_build(RadCache *c)
{
    free_grids(c);
    if (c->n == 0)
        return true;
    if (!order_build(c))
        return false;
    int maxd = 0;
    for (int i = 0; i < c->n; i++)
        if (c->e[i].depth > maxd)
            maxd = c->e[i].depth;
    c->grid = pt_calloc((size_t)maxd + 1, sizeof *c->grid);
    if (!c->grid) {
        free_grids(c);
        return false;
    }
    c->ngrid = maxd + 1;
    for (int d = 0; d < c->ngrid; d++) {
        if (!grid_fill(c, &c->grid[d], d, pass_bound(c, d))) {
            free_grids(c);
            return false;
        }
    }
    c->grid_n = c->n;
    c->grid_pretrace = c->pretrace;
    c->grid_valid = true;
    return true;
}

bool radiosity_pass_begin(RadCache *c, int jobs, bool pretrace)
{
    free_jobs(c);
    c->pretrace = pretrace;
    for (int d = 0; d < RAD_DIR_DEPTHS; d++)
        c->bound[d] = pass_bound(c, d);
    if (!c->grid_valid || c->grid_n != c->n || c->grid_pretrace != pretrace)
        if (!grids_build(c))
            return false;
    if (!pretrace)
        return true;
    c->jobs = pt_calloc((size_t)jobs, sizeof *c->jobs);
    if (!c->jobs)
        return false;
    c->njobs = jobs;
    return true;
}

bool radiosity_pass_end(RadCache *c)
{
    int add = 0;
    for (int j = 0; j < c->njobs; j++)
        add += c->jobs[j].n;
    if (add > 0) {
        if (c->n + add > c->cap) {
            int cap = c->cap ? c->cap : 256;
            while (cap < c->n + add)
                cap *= 2;
            RadEntry *e = pt_realloc(c->e, (size_t)cap * sizeof *e);
            if (!e) {
                free_jobs(c);
                return false;
            }
            c->e = e;
            c->cap = cap;
        }
        for (int j = 0; j < c->njobs; j++) {
            if (c->jobs[j].n == 0)
                continue; /* its list may be NULL: memcpy must not see it */
            memcpy(c->e + c->n, c->jobs[j].e, (size_t)c->jobs[j].n * sizeof *c->e);
            c->n += c->jobs[j].n;
        }
    }
    free_jobs(c);
    return true;
}

/* ---- lookups --------------------------------------------------------- */

/* Room in the array *arr of *cap elements of `elem` bytes, n in use, for
 * one more: doubled when full (64 to begin with); false when out of
 * memory (the array is then as it was). */
static bool room_for_one(void **arr, int *cap, int n, size_t elem)
{
    if (n < *cap)
        return true;
    int nc = *cap ? 2 * *cap : 64;
    void *na = pt_realloc(*arr, (size_t)nc * elem);
    if (!na)
        return false;
    *arr = na;
    *cap = nc;
    return true;
}

/* A lookup under way: the point, its bound, the usable entries found so
 * far (in l->use) and, per level of the order grid, the least corner of
 * the 2 x 2 x 2 cells nearest the point (computed when first needed). */
typedef struct RadLook {
    const RadCache *c;
    RadLocal *l;
    Vec3 p, n, q;             /* q: p - origin */
    double a, inv_a, eps_min; /* the bound, 1 / a, RAD_EPS_MIN * a */
    int nuse;
    /* direct: usable entries are summed into sum, wsum as they come, which
     * is their order while their keys rise (past the last one, `last`);
     * broken: one came out of order (the lookup then starts again listing
     * them in l->use for sorting). */
    bool direct, broken;
    uint64_t last;
    Rgb sum;
    double wsum;
    uint64_t have;
    int64_t anc[RAD_LEVELS][3];
} RadLook;

/* Considers cache record r: if its weight is positive and the order grid
 * has it in one of the 8 cells nearest the point at its level (those the
 * order of summation visits), it is summed (direct) or joins the usable
 * list with its order key (level, place of its cell among the 8, index). */
static inline void look_try(RadLook *k, const RadRec *r)
{
    double w = weight_k(r->p, r->n, r->r, k->p, k->n, k->a, k->inv_a, k->eps_min);
    if (!(w > 0.0))
        return;
    const RadCache *c = k->c;
    uint64_t key = c->key[r->idx];
    int L = (int)(key >> (3 * RAD_KEY_BITS));
    if (!(k->have & (1ull << L))) {
        /* As the 8 cells' corner has always been computed. */
        double cs = c->lsize[L];
        k->anc[L][0] = (int64_t)floor(k->q.x / cs - 0.5);
        k->anc[L][1] = (int64_t)floor(k->q.y / cs - 0.5);
        k->anc[L][2] = (int64_t)floor(k->q.z / cs - 0.5);
        k->have |= 1ull << L;
    }
    /* The key's coordinates less the corner's, modulo the key's wrap
     * (the level bits above each field vanish in the mask). */
    const uint64_t m = (1u << RAD_KEY_BITS) - 1;
    uint64_t dx = ((key >> (2 * RAD_KEY_BITS)) - (uint64_t)k->anc[L][0]) & m;
    uint64_t dy = ((key >> RAD_KEY_BITS) - (uint64_t)k->anc[L][1]) & m;
    uint64_t dz = (key - (uint64_t)k->anc[L][2]) & m;
    if ((dx | dy | dz) > 1)
        return;
    uint64_t order = (uint64_t)L << 40 | (dx + 2 * dy + 4 * dz) << 32 | (uint64_t)r->idx;
    if (k->direct) {
        if (order < k->last) {
            k->broken = true;
            return;
        }
        k->last = order;
        k->sum = rgb_madd(k->sum, c->e[r->idx].e, w);
        k->wsum += w;
        k->nuse++;
        return;
    }
    RadLocal *l = k->l;
    if (k->nuse == l->ucap && !room_for_one((void **)&l->use, &l->ucap, k->nuse, sizeof *l->use)) {
        l->nomem = true;
        return;
    }
    l->use[k->nuse++] = (RadUse){order, w, r->idx};
}

static int use_cmp(const void *a, const void *b)
{
    const RadUse *x = a, *y = b;
    return (x->order > y->order) - (x->order < y->order);
}

/* Sorts u[0 .. n) by order key: by insertion when few (they come nearly
 * sorted, level by level), else by qsort (the keys are distinct). */
static void use_sort(RadUse *u, int n)
{
    if (n > 64) {
        qsort(u, (size_t)n, sizeof *u, use_cmp);
        return;
    }
    for (int i = 1; i < n; i++) {
        RadUse x = u[i];
        int j = i;
        for (; j > 0 && u[j - 1].order > x.order; j--)
            u[j] = u[j - 1];
        u[j] = x;
    }
}

/* The cache's usable entries of depth d: from the scan grid (one cell per
 * level, the wide list) when its boxes cover bound a, else from all of
 * the depth's records; left in k->l->use, unsorted. */
static void look_cache(RadLook *k, int d)
{
    const RadCache *c = k->c;
    const RadGrid *g = &c->grid[d];
    if (!(k->a <= g->a)) {
        for (int i = 0; i < g->nrec; i++)
            look_try(k, &g->rec[i]);
        return;
    }
    /* The distance pre-test is safe when the bound is the one the boxes
     * were made for (the grid's, whose boxes all reach at least
     * RAD_REACH_MIN): r->t2 is then the square of r's reach, widened by
     * RAD_DIST2_SLACK. */
    bool pre = k->a == g->a;
    const RadRec *rec = g->rec;
    Vec3 p = k->p, o = c->origin;
    double dq = v3_len(v3_sub(p, c->scene->camera.location));
    for (int i = 0; i < g->nlev; i++) {
        if (!(dq >= g->dlo[i] && dq <= g->dhi[i]))
            continue;
        int L = g->lev[i];
        double inv = c->sinv[L];
        double tx = scan_coord(p.x, o.x, inv), ty = scan_coord(p.y, o.y, inv),
               tz = scan_coord(p.z, o.z, inv);
        if (!(fabs(tx) < RAD_COORD_MAX && fabs(ty) < RAD_COORD_MAX && fabs(tz) < RAD_COORD_MAX))
            continue;
        uint64_t key = cell_key(L, floor_small(tx), floor_small(ty), floor_small(tz));
        const RadSlot *s = slot_find(g, key);
        if (s->key != key)
            continue;
        const uint32_t *list = g->list + s->start;
        uint32_t len = s->len;
        if (!pre) {
            for (uint32_t m = 0; m < len; m++)
                look_try(k, &rec[list[m]]);
            continue;
        }
        for (uint32_t m = 0; m < len; m++) {
            const RadRec *r = &rec[list[m]];
            Vec3 dd = v3_sub(p, r->p);
            if (v3_dot(dd, dd) > r->t2)
                continue;
            look_try(k, r);
        }
    }
    for (int i = 0; i < g->nwide; i++)
        look_try(k, &rec[g->wide[i]]);
}

int radiosity_lookup(const RadCache *c, RadLocal *l, Vec3 p, Vec3 n, int depth, double a, Rgb *sum,
                     double *wsum)
{
    int found = 0;
    if (depth >= 0 && depth < c->ngrid && c->grid[depth].nrec > 0) {
        RadLook k; /* anc[] is filled as needed: no initialiser clearing it */
        k.c = c;
        k.l = l;
        k.p = p;
        k.n = n;
        k.q = v3_sub(p, c->origin);
        k.a = a;
        k.inv_a = 1.0 / a;
        k.eps_min = RAD_EPS_MIN * a;
        k.nuse = 0;
        k.have = 0;
        /* Summed as found unless the every-lookup list (scanned last,
         * whatever its levels) has members. */
        k.direct = c->grid[depth].nwide == 0;
        k.broken = false;
        k.last = 0;
        k.sum = *sum;
        k.wsum = *wsum;
        look_cache(&k, depth);
        if (k.direct && !k.broken) {
            *sum = k.sum;
            *wsum = k.wsum;
        } else {
            if (k.direct) { /* out of order: again, listing them */
                k.direct = false;
                k.nuse = 0;
                look_cache(&k, depth);
            }
            use_sort(l->use, k.nuse);
            for (int i = 0; i < k.nuse; i++) {
                const RadUse *u = &l->use[i];
                *sum = rgb_madd(*sum, c->e[u->idx].e, u->w);
                *wsum += u->w;
            }
        }
        found += k.nuse;
    }
    if (depth >= 0 && depth < l->ndepth) {
        const RadRecs *rl = &l->depth[depth];
        for (int i = 0; i < rl->n; i++) {
            const RadRec *r = &rl->r[i];
            Vec3 d = v3_sub(p, r->p);
            double t = a * r->r;
            if (t >= RAD_REACH_MIN && v3_dot(d, d) > t * t * (1.0 + RAD_DIST2_SLACK))
                continue;
            double w = weight_at(r->p, r->n, r->r, p, n, a);
            if (w > 0.0) {
                *sum = rgb_madd(*sum, l->e[r->idx].e, w);
                *wsum += w;
                found++;
            }
        }
    }
    return found;
}

/* A fixed-seed hash of a point to [0, 1) (the rotation of the direction
 * set when count has a larger second value). */
static double point_hash(Vec3 p)
{
    uint64_t b[3];
    memcpy(b, &p, sizeof b);
    uint64_t z =
        b[0] * 0x9E3779B97F4A7C15ull ^ b[1] * 0xBF58476D1CE4E5B9ull ^ b[2] * 0x94D049BB133111EBull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* A new value at (p, n), bounce `depth`: the mean colour of the sample
 * rays and the harmonic mean distance of what they hit. */
static RadEntry take_sample(const RenderCtx *ctx, RenderCounters *cnt, Vec3 p, Vec3 n, double tmin,
                            int level, int depth)
{
    const RadCache *c = ctx->rad;
    const Radiosity *rs = c->rs;
    /* An orthonormal frame (t1, t2, n): t1 perpendicular to n in the
     * plane of n and the axis it is least aligned with. */
    Vec3 ax = fabs(n.x) < fabs(n.y) ? (fabs(n.x) < fabs(n.z) ? v3(1, 0, 0) : v3(0, 0, 1))
                                    : (fabs(n.y) < fabs(n.z) ? v3(0, 1, 0) : v3(0, 0, 1));
    Vec3 t1 = v3_norm(v3_cross(ax, n));
    Vec3 t2 = v3_cross(n, t1);
    if (rs->count_pool > rs->count) {
        /* More directions than rays: each value turns the set by its own
         * angle about the normal, covering more directions in all. */
        double th = 2.0 * M_PI * point_hash(p), ct = cos(th), st = sin(th);
        Vec3 u = v3_add(v3_scale(t1, ct), v3_scale(t2, st));
        t2 = v3_cross(n, u);
        t1 = u;
    }
    MediumStack air = {.n = 0};
    Rgb sum = rgb(0, 0, 0);
    double inv = 0.0;
    int saved = cnt->rad_depth;
    cnt->rad_depth = depth + 1;
    int nrays = sample_rays(rs, depth);
    const Vec3 *dir = depth < RAD_DIR_DEPTHS ? c->dir[depth] : NULL;
    for (int i = 0; i < nrays; i++) {
        Vec3 dl = dir ? dir[i] : radiosity_direction(i, nrays);
        Ray r = {
            p, v3_norm(v3_add(v3_add(v3_scale(t1, dl.x), v3_scale(t2, dl.y)), v3_scale(n, dl.z)))};
        double tr, th;
        Rgb col =
            render_trace_hit(ctx, cnt, &r, tmin, level + 1, 1.0, &air, OBJ_NO_RADIOSITY, &tr, &th);
        if (th < INFINITY && th > 0.0)
            inv += 1.0 / th;
        if (rs->max_sample > 0.0) {
            double m = rgb_max(col);
            if (m > rs->max_sample)
                col = rgb_scale(col, rs->max_sample / m);
        }
        sum = rgb_add(sum, col);
    }
    cnt->rad_depth = saved;
    Rgb e = rgb_scale(sum, 1.0 / nrays);
    if (rs->gray_threshold > 0.0) {
        double g = (e.r + e.g + e.b) / 3.0, k = 1.0 - rs->gray_threshold;
        e = rgb(g + k * (e.r - g), g + k * (e.g - g), g + k * (e.b - g));
    }
    double eye = v3_len(v3_sub(p, ctx->scene->camera.location));
    double R = inv > 0.0 ? nrays / inv : INFINITY;
    double rmin = rs->minimum_reuse * eye, rmax = rs->maximum_reuse * eye;
    if (R > rmax)
        R = rmax;
    if (R < rmin)
        R = rmin;
    if (!(R > 0.0))
        R = DBL_MIN;
    return (RadEntry){p, n, e, R, depth};
}

bool radiosity_local_add(RadLocal *l, const RadEntry *e)
{
    int d = e->depth;
    if (d < 0)
        return false;
    if (d >= l->ndepth) {
        int nd = d + 1;
        RadRecs *dl = pt_realloc(l->depth, (size_t)nd * sizeof *dl);
        if (!dl)
            goto nomem;
        memset(dl + l->ndepth, 0, (size_t)(nd - l->ndepth) * sizeof *dl);
        l->depth = dl;
        l->ndepth = nd;
    }
    RadRecs *rl = &l->depth[d];
    if (!room_for_one((void **)&rl->r, &rl->cap, rl->n, sizeof *rl->r) ||
        !room_for_one((void **)&l->e, &l->cap, l->n, sizeof *l->e))
        goto nomem;
    rl->r[rl->n++] = (RadRec){.p = e->p, .r = e->r, .n = e->n, .idx = l->n};
    l->e[l->n++] = *e;
    return true;
nomem:
    l->nomem = true;
    return false;
}

Rgb radiosity_irradiance(const RenderCtx *ctx, RenderCounters *cnt, Vec3 p, Vec3 n, double tmin,
                         int level)
{
    const RadCache *c = ctx->rad;
    if (!c || !cnt->rad)
        return rgb(0, 0, 0);
    const Radiosity *rs = c->rs;
    int depth = cnt->rad_depth;
    if (depth >= rs->recursion_limit)
        return rgb(0, 0, 0);
    double a = depth < RAD_DIR_DEPTHS ? c->bound[depth] : pass_bound(c, depth);
    /* Deeper bounces: one value suffices (RAD_DEEP_BOUND). */
    int need = depth > 0 ? 1 : c->pretrace || rs->always_sample ? rs->nearest_count : 1;
    Rgb sum = rgb(0, 0, 0);
    double wsum = 0.0;
    int found = radiosity_lookup(c, cnt->rad, p, n, depth, a, &sum, &wsum);
    Rgb e;
    if (found >= need && wsum > 0.0) {
        e = rgb_scale(sum, 1.0 / wsum);
    } else {
        RadEntry ne = take_sample(ctx, cnt, p, n, tmin, level, depth);
        (void)radiosity_local_add(cnt->rad, &ne); /* failure: l->nomem */
        e = ne.e;
    }
    return rgb_scale(e, rs->brightness);
}
