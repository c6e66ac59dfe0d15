/* radiosity_cache.h — render stage, internal to radiosity: the
 * irradiance cache's data (entries, per-job lists, the order grid that
 * fixes the order of summation and the per-depth scan grids a lookup
 * reads), shared by radiosity.c (the cache's life, passes and new
 * values) and radiosity_grid.c (the grids and the lookups). */
#ifndef PT_RENDER_RADIOSITY_CACHE_H
#define PT_RENDER_RADIOSITY_CACHE_H

#include <stdint.h>

#include "render/radiosity.h"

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

/* The error bound of the pass under way at bounce `depth`: error_bound,
 * times low_error_factor in the pretrace, times 2^depth (RAD_DEEP_BOUND). */
static inline double rad_pass_bound(const RadCache *c, int depth)
{
    const Radiosity *rs = c->rs;
    double a = c->pretrace ? rs->error_bound * rs->low_error_factor : rs->error_bound;
    return depth > 0 ? ldexp(a, depth) : a;
}

/* Room in the array *arr of *cap elements of `elem` bytes, n in use, for
 * one more: doubled when full (64 to begin with); false when out of
 * memory (the array is then as it was). */
bool rad_room_for_one(void **arr, int *cap, int n, size_t elem);

/* The order grid and the scan grids for the cache as it stands and the
 * pass kind under way (c->pretrace).  False on out-of-memory (the cache
 * then has no grids). */
bool rad_grids_build(RadCache *c);
/* Frees the grids (the cache then has none: grid_valid false). */
void rad_grids_free(RadCache *c);

#endif /* PT_RENDER_RADIOSITY_CACHE_H */
