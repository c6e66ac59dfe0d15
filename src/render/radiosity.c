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

#include "render/radiosity_cache.h"
#include "render/render.h"
#include "util/alloc.h"

/* pi (3 - sqrt 5): the golden angle, which spreads successive spiral
 * points evenly in angle (Vogel's spiral). */
#define RAD_GOLDEN_ANGLE 2.39996322972865332

Vec3 radiosity_direction(int i, int n)
{
    double r2 = (i + 0.5) / n;
    double r = sqrt(r2), phi = i * RAD_GOLDEN_ANGLE;
    return v3(r * cos(phi), r * sin(phi), sqrt(r2 < 1.0 ? 1.0 - r2 : 0.0));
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

void radiosity_free(RadCache *c)
{
    if (!c)
        return;
    free_jobs(c);
    rad_grids_free(c);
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

bool radiosity_pass_begin(RadCache *c, int jobs, bool pretrace)
{
    free_jobs(c);
    c->pretrace = pretrace;
    for (int d = 0; d < RAD_DIR_DEPTHS; d++)
        c->bound[d] = rad_pass_bound(c, d);
    if (!c->grid_valid || c->grid_n != c->n || c->grid_pretrace != pretrace)
        if (!rad_grids_build(c))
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
    if (!rad_room_for_one((void **)&rl->r, &rl->cap, rl->n, sizeof *rl->r) ||
        !rad_room_for_one((void **)&l->e, &l->cap, l->n, sizeof *l->e))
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
    double a = depth < RAD_DIR_DEPTHS ? c->bound[depth] : rad_pass_bound(c, depth);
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
