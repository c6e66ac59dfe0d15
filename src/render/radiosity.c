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

/* Levels of the lookup grid (cell sizes cell0 * 2^L). */
#define RAD_LEVELS 48
/* Cell index bits per axis in a grid key (wrapping beyond only adds
 * candidates, which the weight test rejects). */
#define RAD_KEY_BITS 19

struct RadLocal {
    RadEntry *e;
    int n, cap;
    bool nomem;
};

typedef struct RadJob {
    RadEntry *e;
    int n;
} RadJob;

/* One grid cell: the entries whose position lies in it at its level,
 * order[start .. start + len). */
typedef struct RadCell {
    uint64_t key;
    int start, len;
} RadCell;

struct RadCache {
    const Scene *scene;
    const Radiosity *rs;
    RadEntry *e;
    int n, cap;
    /* Lookup grid over e[] (rebuilt by radiosity_pass_end). */
    double cell0;
    Vec3 origin;
    uint64_t level_mask;
    RadCell *cells;
    size_t ncells_cap; /* power of two, 0: no grid */
    int *order;
    /* The pass under way. */
    bool pretrace;
    RadJob *jobs;
    int njobs;
};

Vec3 radiosity_direction(int i, int n)
{
    double r2 = (i + 0.5) / n;
    double r = sqrt(r2), phi = i * RAD_GOLDEN_ANGLE;
    return v3(r * cos(phi), r * sin(phi), sqrt(r2 < 1.0 ? 1.0 - r2 : 0.0));
}

double radiosity_weight(const RadEntry *e, Vec3 p, Vec3 n, double a)
{
    Vec3 d = v3_sub(p, e->p);
    double dist = v3_len(d);
    double cosn = v3_dot(n, e->n);
    if (cosn <= 0.0)
        return 0.0;
    double eps = dist / e->r + sqrt(cosn < 1.0 ? 1.0 - cosn : 0.0);
    if (eps >= a)
        return 0.0;
    if (v3_dot(d, v3_add(n, e->n)) * 0.5 < -RAD_FRONT_TOL * e->r)
        return 0.0;
    if (eps < RAD_EPS_MIN * a)
        eps = RAD_EPS_MIN * a;
    return 1.0 / eps - 1.0 / a;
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

void radiosity_free(RadCache *c)
{
    if (!c)
        return;
    free_jobs(c);
    pt_free(c->e);
    pt_free(c->cells);
    pt_free(c->order);
    pt_free(c);
}

RadLocal *radiosity_local_new(void) { return pt_calloc(1, sizeof(RadLocal)); }

void radiosity_local_free(RadLocal *l)
{
    if (l)
        pt_free(l->e);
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

bool radiosity_pass_begin(RadCache *c, int jobs, bool pretrace)
{
    free_jobs(c);
    c->pretrace = pretrace;
    if (!pretrace)
        return true;
    c->jobs = pt_calloc((size_t)jobs, sizeof *c->jobs);
    if (!c->jobs)
        return false;
    c->njobs = jobs;
    return true;
}

void radiosity_job_begin(RadLocal *l)
{
    l->n = 0;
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
    l->n = 0;
    return ok;
}

/* ---- the lookup grid ------------------------------------------------- */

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

static double level_size(const RadCache *c, int L) { return ldexp(c->cell0, L); }

static uint64_t entry_key(const RadCache *c, const RadEntry *e, int L)
{
    double cs = level_size(c, L);
    Vec3 q = v3_sub(e->p, c->origin);
    return cell_key(L, (int64_t)floor(q.x / cs), (int64_t)floor(q.y / cs),
                    (int64_t)floor(q.z / cs));
}

typedef struct KeyIdx {
    uint64_t key;
    int idx;
} KeyIdx;

static int keyidx_cmp(const void *a, const void *b)
{
    const KeyIdx *x = a, *y = b;
    if (x->key != y->key)
        return x->key < y->key ? -1 : 1;
    return (x->idx > y->idx) - (x->idx < y->idx);
}

static bool grid_build(RadCache *c)
{
    pt_free(c->cells);
    pt_free(c->order);
    c->cells = NULL;
    c->order = NULL;
    c->ncells_cap = 0;
    c->level_mask = 0;
    if (c->n == 0)
        return true;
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
    KeyIdx *ki = pt_malloc((size_t)c->n * sizeof *ki);
    c->order = pt_malloc((size_t)c->n * sizeof *c->order);
    size_t cap = 16;
    while (cap < 2 * (size_t)c->n)
        cap *= 2;
    c->cells = pt_calloc(cap, sizeof *c->cells);
    if (!ki || !c->order || !c->cells) {
        pt_free(ki);
        return false;
    }
    for (int i = 0; i < c->n; i++) {
        int L = entry_level(c, &c->e[i]);
        c->level_mask |= 1ull << L;
        ki[i] = (KeyIdx){entry_key(c, &c->e[i], L), i};
    }
    qsort(ki, (size_t)c->n, sizeof *ki, keyidx_cmp);
    c->ncells_cap = cap;
    for (int i = 0; i < c->n;) {
        int j = i;
        while (j < c->n && ki[j].key == ki[i].key) {
            c->order[j] = ki[j].idx;
            j++;
        }
        /* len 0 marks an empty slot: every stored cell has len >= 1. */
        size_t h = key_hash(ki[i].key, cap - 1);
        while (c->cells[h].len)
            h = (h + 1) & (cap - 1);
        c->cells[h] = (RadCell){ki[i].key, i, j - i};
        i = j;
    }
    pt_free(ki);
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
    return add == 0 ? true : grid_build(c);
}

/* Sum of weight * irradiance over the entries of `depth` usable at (p, n)
 * under bound a, from the cache and from the job's own list; returns how
 * many were usable. */
static int gather(const RadCache *c, const RadLocal *l, Vec3 p, Vec3 n, int depth, double a,
                  Rgb *sum, double *wsum)
{
    int found = 0;
    for (int L = 0; c->ncells_cap && L < RAD_LEVELS; L++) {
        if (!(c->level_mask & (1ull << L)))
            continue;
        double cs = level_size(c, L);
        Vec3 q = v3_sub(p, c->origin);
        int64_t ix = (int64_t)floor(q.x / cs - 0.5), iy = (int64_t)floor(q.y / cs - 0.5),
                iz = (int64_t)floor(q.z / cs - 0.5);
        for (int k = 0; k < 8; k++) {
            uint64_t key = cell_key(L, ix + (k & 1), iy + ((k >> 1) & 1), iz + (k >> 2));
            size_t h = key_hash(key, c->ncells_cap - 1);
            while (c->cells[h].len && c->cells[h].key != key)
                h = (h + 1) & (c->ncells_cap - 1);
            const RadCell *cell = &c->cells[h];
            for (int m = 0; m < cell->len; m++) {
                const RadEntry *e = &c->e[c->order[cell->start + m]];
                if (e->depth != depth)
                    continue;
                double w = radiosity_weight(e, p, n, a);
                if (w > 0.0) {
                    *sum = rgb_madd(*sum, e->e, w);
                    *wsum += w;
                    found++;
                }
            }
        }
    }
    for (int i = 0; i < l->n; i++) {
        const RadEntry *e = &l->e[i];
        if (e->depth != depth)
            continue;
        double w = radiosity_weight(e, p, n, a);
        if (w > 0.0) {
            *sum = rgb_madd(*sum, e->e, w);
            *wsum += w;
            found++;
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
    uint64_t z = b[0] * 0x9E3779B97F4A7C15ull ^ b[1] * 0xBF58476D1CE4E5B9ull ^
                 b[2] * 0x94D049BB133111EBull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* A new value at (p, n), bounce `depth`: the mean colour of the sample
 * rays and the harmonic mean distance of what they hit. */
static RadEntry take_sample(const RenderCtx *ctx, RenderCounters *cnt, Vec3 p, Vec3 n,
                            double tmin, int level, int depth)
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
    /* Half the rays per bounce deeper (measured: POV-Ray's statistics for
     * count 300, recursion_limit 2 give 300 rays per depth-0 value and
     * 150 per depth-1 value). */
    int nrays = rs->count >> depth;
    if (nrays < 1)
        nrays = 1;
    for (int i = 0; i < nrays; i++) {
        Vec3 dl = radiosity_direction(i, nrays);
        Ray r = {p, v3_norm(v3_add(v3_add(v3_scale(t1, dl.x), v3_scale(t2, dl.y)),
                                   v3_scale(n, dl.z)))};
        Hit h;
        if (render_nearest(ctx, cnt, &r, tmin, OBJ_NO_RADIOSITY, &h) && h.t > 0.0)
            inv += 1.0 / h.t;
        double tr;
        Rgb col = render_trace(ctx, cnt, &r, tmin, level + 1, 1.0, &air, OBJ_NO_RADIOSITY, &tr);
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

static void local_push(RadLocal *l, const RadEntry *e)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 64;
        RadEntry *ne = pt_realloc(l->e, (size_t)cap * sizeof *ne);
        if (!ne) {
            l->nomem = true;
            return;
        }
        l->e = ne;
        l->cap = cap;
    }
    l->e[l->n++] = *e;
}

Rgb radiosity_irradiance(const RenderCtx *ctx, RenderCounters *cnt, Vec3 p, Vec3 n,
                         double tmin, int level)
{
    const RadCache *c = ctx->rad;
    if (!c || !cnt->rad)
        return rgb(0, 0, 0);
    const Radiosity *rs = c->rs;
    int depth = cnt->rad_depth;
    if (depth >= rs->recursion_limit)
        return rgb(0, 0, 0);
    double a = c->pretrace ? rs->error_bound * rs->low_error_factor : rs->error_bound;
    int need = c->pretrace || rs->always_sample ? rs->nearest_count : 1;
    if (depth > 0) {
        /* Deeper bounces: one value suffices and the bound doubles per
         * bounce (RAD_DEEP_BOUND). */
        a = ldexp(a, depth);
        need = 1;
    }
    Rgb sum = rgb(0, 0, 0);
    double wsum = 0.0;
    int found = gather(c, cnt->rad, p, n, depth, a, &sum, &wsum);
    Rgb e;
    if (found >= need && wsum > 0.0) {
        e = rgb_scale(sum, 1.0 / wsum);
    } else {
        RadEntry ne = take_sample(ctx, cnt, p, n, tmin, level, depth);
        local_push(cnt->rad, &ne);
        e = ne.e;
    }
    return rgb_scale(e, rs->brightness);
}
