/* area.c — render stage: soft shadows of area lights.  An area light is a
 * grid of n1 x n2 point lights; the light reaching a point is the average
 * of the shadow feelers sent to them, taken as POV-Ray 3.7 takes it
 * (found by comparing renders of a sphere's shadow on a plane, 2x2 to 9x9
 * grids, adaptive 0 to 3 and none):
 *
 * - sample (u, v) sits at centre + axis1 (u/(n1-1) - 1/2) + axis2 (v/(n2-1)
 *   - 1/2), so the outer samples lie on the rectangle's edges (a side of 1
 *   sample: on the centre line);
 * - the grid [0, n1-1] x [0, n2-1] is a block; a block's four corners are
 *   sampled (each grid sample at most once per point); a block wider than
 *   one step in either direction is split into four blocks, each counting
 *   1/4, along each axis into [lo, floor(mid)] and [ceil(mid), hi] (a 4x1
 *   grid weighs its samples 1/4 each, a 6x1 grid 1/8 1/4 1/8 1/8 1/4 1/8), when its level (0 for the whole grid)
 *   is below `adaptive` or two neighbouring corners differ by more than
 *   AREA_ADAPT_THRESHOLD; otherwise its value is the mean of its corners.
 *   Without `adaptive` every block is split: a 3x3 grid weighs its corner
 *   samples 1/16, its edge samples 1/8 and its centre 1/4.
 *
 * POV-Ray's jitter is random from render to render; ours moves each sample
 * by up to half a grid step in both directions with a hash of the point lit
 * and the sample index, so renders are repeatable and thread-independent. */
#include "render/render.h"

#include <stdint.h>
#include <string.h>

#include "util/alloc.h"

/* Two corner samples whose colours (sum of the absolute r, g, b
 * differences) differ by more than this make a block split (measured:
 * adaptive 0 over a light of rgb 1 splits where the corners disagree, and
 * never over a light of rgb 0.03, whose corners differ by at most 0.09). */
#define AREA_ADAPT_THRESHOLD 0.1

/* Samples cached on the stack; bigger grids use the heap (or, if memory
 * runs out, recompute shared corners: only slower). */
#define AREA_STACK_SAMPLES 289

/* What one light's shadow samples need. */
typedef struct AreaLight {
    const RenderCtx *ctx;
    RenderCounters *cnt;
    const Light *l;
    Vec3 p, axis1, axis2;
    uint64_t hp; /* area_point_hash(p), when the light jitters */
    const Bvh *objs; /* the objects that may shadow p from the light */
    double tmin;
    Rgb lc;
} AreaLight;

/* The block recursion's state: the sampler and its cache. */
typedef struct AreaGrid {
    int n1, n2, adaptive;
    RenderAreaSampler sample;
    void *data;
    Rgb *cache;       /* n1 * n2 samples, NULL: none */
    unsigned char *have;
} AreaGrid;

/* splitmix64 finaliser: a well-mixed 64-bit hash step. */
static uint64_t area_mix(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static uint64_t area_bits(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

/* The part of the jitter hash that depends on the point p only (taken
 * once per point lit, not once per sample). */
static uint64_t area_point_hash(Vec3 p)
{
    uint64_t h = area_mix(area_bits(p.x));
    h = area_mix(h ^ area_bits(p.y));
    return area_mix(h ^ area_bits(p.z));
}

/* Jitter offsets in [-1/2, 1/2) grid steps for sample (u, v) seen from
 * the point of hash hp (area_point_hash).  The 24-bit halves go through
 * int64_t (exact, and cheaper to convert than uint64_t) and are scaled by
 * 2^-24 (exact, as the division was). */
static void area_jitter(uint64_t hp, int u, int v, double *ju, double *jv)
{
    uint64_t h = area_mix(hp ^ ((uint64_t)(unsigned)u << 32 | (unsigned)v));
    const double step = 1.0 / (double)(1ull << 24);
    *ju = (double)(int64_t)(h >> 40) * step - 0.5;
    *jv = (double)(int64_t)(h & 0xffffffu) * step - 0.5;
}

Vec3 render_area_sample_pos(const Light *l, Vec3 axis1, Vec3 axis2, double u, double v)
{
    Vec3 q = l->pos;
    if (l->area_n1 > 1)
        q = v3_madd(q, axis1, u / (l->area_n1 - 1) - 0.5);
    if (l->area_n2 > 1)
        q = v3_madd(q, axis2, v / (l->area_n2 - 1) - 0.5);
    return q;
}

/* The light arriving from grid sample (u, v) (a RenderAreaSampler). */
static Rgb area_light_sample(void *data, int u, int v)
{
    AreaLight *a = data;
    double fu = u, fv = v;
    if (a->l->area_jitter) {
        double ju, jv;
        area_jitter(a->hp, u, v, &ju, &jv);
        fu += ju;
        fv += jv;
    }
    Vec3 q = render_area_sample_pos(a->l, a->axis1, a->axis2, fu, fv);
    Vec3 d = v3_sub(q, a->p);
    double dist = v3_len(d);
    if (!(dist > 0.0))
        return a->lc;
    return render_shadow_filter(a->ctx, a->cnt, a->objs, a->l, a->p, v3_scale(d, 1.0 / dist), dist,
                                a->tmin, a->lc);
}

/* The light arriving from a sample when nothing can stand in the way of
 * any feeler (a RenderAreaSampler): the feeler would find no crossing. */
static Rgb area_light_clear(void *data, int u, int v)
{
    (void)u;
    (void)v;
    const AreaLight *a = data;
    return a->lc;
}

/* Take grid sample (u, v) (index k) and keep it in the cache, if any. */
static Rgb area_sample_take(AreaGrid *a, int u, int v, size_t k)
{
    Rgb c = a->sample(a->data, u, v);
    if (a->cache) {
        a->cache[k] = c;
        a->have[k] = 1;
    }
    return c;
}

/* Grid sample (u, v), each taken at most once when there is a cache (the
 * check inline: most calls find the sample there). */
static inline Rgb area_sample(AreaGrid *a, int u, int v)
{
    size_t k = (size_t)v * (size_t)a->n1 + (size_t)u;
    if (a->cache && a->have[k])
        return a->cache[k];
    return area_sample_take(a, u, v, k);
}

static double area_diff(Rgb a, Rgb b)
{
    return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}

/* Value of block [u1, u2] x [v1, v2] at subdivision level `level`. */
/* A block split because its level is below `adaptive` does not look at
 * its corners: each of them is a corner of one of its sub-blocks, and is
 * taken there (samples do not depend on the order they are taken in, so
 * the grid's value is the same; without `adaptive` only the smallest
 * blocks take samples, instead of every level taking its four corners
 * again from the cache). */
static Rgb area_block(AreaGrid *a, int u1, int v1, int u2, int v2, int level)
{
    bool splits = u2 - u1 > 1 || v2 - v1 > 1;
    Rgb c00, c10, c01, c11;
    if (!(splits && level < a->adaptive)) {
        c00 = area_sample(a, u1, v1);
        c10 = area_sample(a, u2, v1);
        c01 = area_sample(a, u1, v2);
        c11 = area_sample(a, u2, v2);
    }
    if (splits &&
        (level < a->adaptive || area_diff(c00, c10) > AREA_ADAPT_THRESHOLD ||
         area_diff(c10, c11) > AREA_ADAPT_THRESHOLD || area_diff(c11, c01) > AREA_ADAPT_THRESHOLD ||
         area_diff(c01, c00) > AREA_ADAPT_THRESHOLD)) {
        /* Halves [u1, floor(mid)] and [ceil(mid), u2]: they share the
         * middle sample only when the span is even. */
        int ul = (u1 + u2) / 2, uh = (u1 + u2 + 1) / 2;
        int vl = (v1 + v2) / 2, vh = (v1 + v2 + 1) / 2;
        Rgb s = area_block(a, u1, v1, ul, vl, level + 1);
        s = rgb_add(s, area_block(a, uh, v1, u2, vl, level + 1));
        s = rgb_add(s, area_block(a, u1, vh, ul, v2, level + 1));
        s = rgb_add(s, area_block(a, uh, vh, u2, v2, level + 1));
        return rgb_scale(s, 0.25);
    }
    return rgb_scale(rgb_add(rgb_add(c00, c10), rgb_add(c01, c11)), 0.25);
}

Rgb render_area_combine(int n1, int n2, int adaptive, RenderAreaSampler sample, void *data)
{
    AreaGrid a = {.n1 = n1, .n2 = n2, .adaptive = adaptive, .sample = sample, .data = data};
    Rgb sbuf[AREA_STACK_SAMPLES];
    unsigned char hbuf[AREA_STACK_SAMPLES];
    size_t n = (size_t)n1 * (size_t)n2;
    void *heap = NULL;
    if (n <= AREA_STACK_SAMPLES) {
        a.cache = sbuf;
        a.have = hbuf;
    } else if ((heap = pt_malloc(n * (sizeof(Rgb) + 1))) != NULL) {
        a.cache = heap;
        a.have = (unsigned char *)(a.cache + n);
    }
    if (a.have)
        memset(a.have, 0, n);
    Rgb r = area_block(&a, 0, 0, n1 - 1, n2 - 1, 0);
    pt_free(heap);
    return r;
}

/* Half the extent of the sample grid along one axis of n samples, in
 * units of the axis: 1/2, and half a step more for jitter (render_area_
 * sample_pos does not use the axis of a 1-sample side). */
static double area_half_span(int n, bool jitter)
{
    if (n <= 1)
        return 0.0;
    return 0.5 + (jitter ? 0.5 / (n - 1) : 0.0);
}

/* Every feeler from p to light l ends in the box returned: the light's
 * parallelogram (widened by the jitter). */
static BBox area_sample_box(const Light *l)
{
    double h1 = area_half_span(l->area_n1, l->area_jitter);
    double h2 = area_half_span(l->area_n2, l->area_jitter);
    Vec3 a1 = l->area_axis1, a2 = l->area_axis2;
    Vec3 e = v3(h1 * fabs(a1.x) + h2 * fabs(a2.x), h1 * fabs(a1.y) + h2 * fabs(a2.y),
                h1 * fabs(a1.z) + h2 * fabs(a2.z));
    BBox b = {v3_sub(l->pos, e), v3_add(l->pos, e)};
    return b;
}

/* The feelers of one point to one light all lie in the shaft from the
 * point to the light's sample box: only the objects that may meet it are
 * tried (bvh_shaft_list, which keeps bvh_segment's order, so the light
 * arriving is the same to the bit), else the whole scene. */
Rgb render_area_shadow(const RenderCtx *ctx, RenderCounters *cnt, const Light *l, Vec3 p,
                       double tmin, Rgb lc)
{
    AreaLight a = {.ctx = ctx,
                   .cnt = cnt,
                   .l = l,
                   .p = p,
                   .axis1 = l->area_axis1,
                   .axis2 = l->area_axis2,
                   .tmin = tmin,
                   .lc = lc,
                   .objs = &ctx->bvh};
    if (l->area_jitter)
        a.hp = area_point_hash(p);
    BvhShaft sh;
    BBox lb = area_sample_box(l);
    bvh_shaft_init(&sh, p, lb.lo, lb.hi, tmin);
    BvhShaftList list;
    if (bvh_shaft_list(&ctx->bvh, &sh, OBJ_NO_SHADOW, &list)) {
        a.objs = &list.sub;
        if (list.sub.n_prims == 0 && list.sub.n_unbounded == 0) {
            /* Each feeler would leave the light as it is and empty the
             * light's shadow cache slot (render_shadow_filter); the grid
             * of equal samples is combined once per colour. */
            ptrdiff_t li = l - ctx->scene->lights;
            if (li < 0 || li >= RENDER_SHADOW_CACHE)
                return render_area_combine(l->area_n1, l->area_n2, l->area_adaptive,
                                           area_light_clear, &a);
            cnt->shadow_last[li] = NULL;
            if (!cnt->area_clear_have[li] || memcmp(&cnt->area_clear_in[li], &lc, sizeof lc)) {
                cnt->area_clear_in[li] = lc;
                cnt->area_clear_out[li] = render_area_combine(
                    l->area_n1, l->area_n2, l->area_adaptive, area_light_clear, &a);
                cnt->area_clear_have[li] = true;
            }
            return cnt->area_clear_out[li];
        }
    }
    return render_area_combine(l->area_n1, l->area_n2, l->area_adaptive, area_light_sample, &a);
}
