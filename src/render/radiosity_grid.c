/* radiosity_grid.c — render stage: the radiosity cache's lookup
 * structures (radiosity_cache.h).  The order grid gives every entry a
 * cell whose place fixes the order in which a lookup sums what it finds
 * (so the rounding, and the images, do not depend on how it was found);
 * the scan grids, one per bounce depth and rebuilt at each pass, list
 * every entry in the cells its box of reach overlaps, so that a lookup
 * reads one cell per level.  radiosity_lookup is here. */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "render/radiosity_cache.h"
#include "util/alloc.h"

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

/* radiosity_cache.h: the order grid, then a scan grid per depth. */
bool rad_grids_build(RadCache *c)
{
    rad_grids_free(c);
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
        rad_grids_free(c);
        return false;
    }
    c->ngrid = maxd + 1;
    for (int d = 0; d < c->ngrid; d++) {
        if (!grid_fill(c, &c->grid[d], d, rad_pass_bound(c, d))) {
            rad_grids_free(c);
            return false;
        }
    }
    c->grid_n = c->n;
    c->grid_pretrace = c->pretrace;
    c->grid_valid = true;
    return true;
}

void rad_grids_free(RadCache *c)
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

/* radiosity_cache.h (the job lists' and the lookup scratch's growth). */
bool rad_room_for_one(void **arr, int *cap, int n, size_t elem)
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

/* ---- lookups --------------------------------------------------------- */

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
    if (k->nuse == l->ucap &&
        !rad_room_for_one((void **)&l->use, &l->ucap, k->nuse, sizeof *l->use)) {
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
