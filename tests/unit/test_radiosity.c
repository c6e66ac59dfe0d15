/* test_radiosity.c — tests of radiosity (src/render/radiosity.c): the
 * sample directions are cosine-weighted (their moments and the share of
 * them within a cone, from the cosine density p(theta) = cos / pi), Ward's
 * reuse weight on hand-computed cases, the pretrace steps, and whole
 * renders whose value follows from the definition (a plane under a uniform
 * sky receives exactly the sky; the same scene with 1 and 2 threads gives
 * the same pixels), and the cache lookup against a brute-force scan in the
 * order of summation it defines, on random caches with a fixed seed. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "povtrace.h"
#include "render/radiosity.h"

#include "check.h"

static void test_directions(int n)
{
    char what[128];
    double mz = 0.0, mx = 0.0, my = 0.0;
    int unit = 1, up = 1, cone60 = 0;
    int bins[10] = {0};
    for (int i = 0; i < n; i++) {
        Vec3 d = radiosity_direction(i, n);
        unit &= fabs(v3_len(d) - 1.0) < 1e-12;
        up &= d.z > 0.0;
        mx += d.x;
        my += d.y;
        mz += d.z;
        cone60 += d.z > 0.5;
        /* Under the cosine density, cos^2(theta) is uniform on [0, 1]. */
        int b = (int)(d.z * d.z * 10.0);
        bins[b > 9 ? 9 : b]++;
    }
    mx /= n;
    my /= n;
    mz /= n;
    snprintf(what, sizeof what, "n=%d: directions unit length", n);
    check(unit, what);
    snprintf(what, sizeof what, "n=%d: directions in the upper hemisphere", n);
    check(up, what);
    /* E[cos theta] = integral of cos^2 / pi over the hemisphere = 2/3. */
    snprintf(what, sizeof what, "n=%d: mean cosine %.5f is 2/3", n, mz);
    check(fabs(mz - 2.0 / 3.0) < 0.5 / n + 1e-3, what);
    snprintf(what, sizeof what, "n=%d: mean x %.4f, y %.4f near 0", n, mx, my);
    check(fabs(mx) < 0.02 && fabs(my) < 0.02, what);
    /* P(theta < 60 deg) = sin^2(60 deg) = 3/4. */
    snprintf(what, sizeof what, "n=%d: %d of them within 60 degrees (3/4)", n, cone60);
    check(abs(cone60 - (3 * n + 2) / 4) <= 1, what);
    for (int b = 0; b < 10; b++) {
        snprintf(what, sizeof what, "n=%d: cos^2 bin %d holds %d (n/10)", n, b, bins[b]);
        check(abs(bins[b] * 10 - n) <= 10, what);
    }
}

static int close_to(double a, double b) { return fabs(a - b) < 1e-9; }

static void test_weights(void)
{
    RadEntry e = {.p = v3(0, 0, 0), .n = v3(0, 0, 1), .e = rgb(1, 1, 1), .r = 1.0};
    Vec3 up = v3(0, 0, 1);
    /* eps = dist / r + sqrt(1 - n.n'), w = 1/eps - 1/a. */
    check(close_to(radiosity_weight(&e, v3(0.25, 0, 0), up, 0.5), 2.0), "in-plane 0.25: w 2");
    check(close_to(radiosity_weight(&e, v3(0, 0.1, 0), up, 0.5), 8.0), "in-plane 0.1: w 8");
    check(radiosity_weight(&e, v3(0.5, 0, 0), up, 0.5) == 0.0, "at the bound: w 0");
    check(radiosity_weight(&e, v3(0.7, 0, 0), up, 0.5) == 0.0, "beyond the bound: w 0");
    e.r = 2.0;
    check(close_to(radiosity_weight(&e, v3(0.5, 0, 0), up, 0.5), 2.0), "radius 2: 0.5 away w 2");
    e.r = 1.0;
    /* 1 - cos = 0.04: eps 0.2 at the entry's own position. */
    Vec3 tilt = v3(sqrt(1.0 - 0.96 * 0.96), 0, 0.96);
    check(close_to(radiosity_weight(&e, v3(0, 0, 0), tilt, 0.5), 3.0), "tilted normal: w 3");
    check(radiosity_weight(&e, v3(0, 0, 0), v3(0, 0, -1), 0.5) == 0.0, "opposite normal: w 0");
    /* Ward's in-front test: the entry 0.1 above p (in front of it) is
     * rejected, 0.1 below it (behind) kept. */
    check(radiosity_weight(&e, v3(0, 0, -0.1), up, 0.5) == 0.0, "entry in front: w 0");
    check(close_to(radiosity_weight(&e, v3(0, 0, 0.1), up, 0.5), 8.0), "entry behind: w 8");
    check(radiosity_weight(&e, v3(0, 0, 0), up, 0.5) > 1e5, "at the entry: very large w");
}

static void test_steps(void)
{
    Radiosity r = {.pretrace_start = 0.08, .pretrace_end = 0.01};
    double s[32];
    int k = radiosity_pretrace_steps(&r, 320, s, 32);
    check(k == 4 && close_to(s[0], 25.6) && close_to(s[3], 3.2), "0.08..0.01 at 320: 4 steps");
    r.pretrace_end = 0.02;
    k = radiosity_pretrace_steps(&r, 320, s, 32);
    check(k == 3 && close_to(s[2], 6.4), "0.08..0.02 at 320: 3 steps");
    r.pretrace_end = 0.08;
    check(radiosity_pretrace_steps(&r, 320, s, 32) == 1, "start = end: 1 step");
    r.pretrace_start = 1.0;
    r.pretrace_end = 0.0001;
    k = radiosity_pretrace_steps(&r, 8, s, 32);
    check(k == 4 && s[3] == 1.0, "steps stop at one pixel");
}

/* Render `src` at w x h with nt threads into a new buffer. */
static float *render(const char *src, int w, int h, int nt)
{
    PtOptions o;
    pt_options_default(&o);
    o.width = w;
    o.height = h;
    o.threads = nt;
    PtScene *ps;
    PtError err;
    if (pt_parse_string(src, strlen(src), "test.pov", &o, &ps, &err) != PT_OK) {
        printf("parse: %s\n", err.text);
        return NULL;
    }
    float *buf = malloc((size_t)w * h * 4 * sizeof *buf);
    PtStats st;
    if (!buf || pt_render(ps, &o, buf, &st, &err) != PT_OK) {
        printf("render: %s\n", err.text);
        free(buf);
        buf = NULL;
    }
    pt_scene_free(ps);
    return buf;
}

static void test_renders(void)
{
    /* A plane under a sky of rgb 1, no light: every sample ray sees 1, so
     * the plane shows diffuse * pigment = .8 * .5 = .4, its ambient .3
     * unused (radiosity replaces it). */
    const char *sky = "#version 3.7; global_settings { assumed_gamma 1 radiosity { count 50 "
                      "recursion_limit 1 } } camera { location <0,3,-3> look_at 0 } "
                      "sky_sphere { pigment { rgb 1 } } "
                      "plane { y, 0 pigment { rgb .5 } finish { ambient .3 diffuse .8 } }";
    float *a = render(sky, 24, 18, 1);
    check(a != NULL, "uniform sky renders");
    if (a) {
        int ok = 1;
        for (int i = 0; i < 24 * 18; i++)
            ok &= fabs(a[4 * i] - 0.4) < 1e-6 && fabs(a[4 * i + 2] - 0.4) < 1e-6;
        check(ok, "uniform sky: every pixel .4");
    }
    free(a);
    /* A room with a light, two bounces: 1 and 2 threads agree exactly. */
    const char *room = "#version 3.7; global_settings { assumed_gamma 1 radiosity { count 40 "
                       "recursion_limit 2 pretrace_end .04 } } "
                       "camera { location <0,1,-2> look_at <0,1,0> } "
                       "light_source { <0.5,1.8,-1> rgb 1 } "
                       "box { <-2,0,-3>, <2,2,2> inverse pigment { rgb .8 } } "
                       "sphere { <0.3,0.5,0>, 0.5 pigment { rgb <1,.2,.2> } }";
    float *b1 = render(room, 40, 30, 1), *b2 = render(room, 40, 30, 2);
    check(b1 && b2, "room renders");
    if (b1 && b2)
        check(memcmp(b1, b2, 40 * 30 * 4 * sizeof *b1) == 0, "room: 1 and 2 threads agree");
    free(b1);
    free(b2);
}

/* ---- the lookup against a brute-force scan ------------------------------ */

static uint64_t rng_state = 0x2545F4914F6CDD1Dull;

/* xorshift64*: uniform in [0, 1), fixed seed. */
static double rnd(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 0x2545F4914F6CDD1Dull) >> 11) * (1.0 / 9007199254740992.0);
}

static Vec3 rnd_unit(void)
{
    for (;;) {
        Vec3 v = v3(2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1);
        double l = v3_len(v);
        if (l > 0.1 && l <= 1.0)
            return v3_scale(v, 1.0 / l);
    }
}

/* The order a lookup sums in, by brute force over the whole cache: the
 * grid of cells cell0 * 2^L (cell0 twice the least reach error_bound *
 * 2^depth * r, origin the entries' least corner; an entry lies at the
 * smallest level whose cell is twice its reach), levels ascending, at
 * each the 2 x 2 x 2 cells nearest p (x fastest), each cell's entries in
 * cache order; then the job's entries in the order taken. */
#define REF_LEVELS 48
#define REF_BITS 19

static uint64_t ref_key(int L, int64_t x, int64_t y, int64_t z)
{
    const uint64_t m = (1u << REF_BITS) - 1;
    return (uint64_t)L << (3 * REF_BITS) | ((uint64_t)x & m) << (2 * REF_BITS) |
           ((uint64_t)y & m) << REF_BITS | ((uint64_t)z & m);
}

typedef struct RefCache {
    const RadEntry *e;
    int n;
    double cell0;
    Vec3 origin;
    uint64_t *key;
} RefCache;

static void ref_build(RefCache *rc, const RadEntry *e, int n, double eb)
{
    rc->e = e;
    rc->n = n;
    double mn = INFINITY;
    Vec3 lo = e[0].p;
    for (int i = 0; i < n; i++) {
        double r = 2.0 * (ldexp(eb, e[i].depth) * e[i].r);
        if (r > 0.0 && r < mn)
            mn = r;
        lo = v3_min(lo, e[i].p);
    }
    rc->cell0 = isfinite(mn) ? mn : 1.0;
    rc->origin = lo;
    rc->key = malloc((size_t)n * sizeof *rc->key);
    for (int i = 0; i < n; i++) {
        int L = 0;
        double cs = rc->cell0, reach = ldexp(eb, e[i].depth) * e[i].r;
        while (cs < 2.0 * reach && L < REF_LEVELS - 1) {
            cs *= 2.0;
            L++;
        }
        cs = ldexp(rc->cell0, L);
        Vec3 q = v3_sub(e[i].p, lo);
        rc->key[i] = ref_key(L, (int64_t)floor(q.x / cs), (int64_t)floor(q.y / cs),
                             (int64_t)floor(q.z / cs));
    }
}

static int ref_lookup(const RefCache *rc, const RadEntry *loc, int nloc, Vec3 p, Vec3 n, int depth,
                      double a, Rgb *sum, double *wsum)
{
    int found = 0;
    for (int L = 0; L < REF_LEVELS; L++) {
        double cs = ldexp(rc->cell0, L);
        Vec3 q = v3_sub(p, rc->origin);
        int64_t ix = (int64_t)floor(q.x / cs - 0.5), iy = (int64_t)floor(q.y / cs - 0.5),
                iz = (int64_t)floor(q.z / cs - 0.5);
        for (int k = 0; k < 8; k++) {
            uint64_t key = ref_key(L, ix + (k & 1), iy + ((k >> 1) & 1), iz + (k >> 2));
            for (int i = 0; i < rc->n; i++) {
                if (rc->key[i] != key || rc->e[i].depth != depth)
                    continue;
                double w = radiosity_weight(&rc->e[i], p, n, a);
                if (w > 0.0) {
                    *sum = rgb_madd(*sum, rc->e[i].e, w);
                    *wsum += w;
                    found++;
                }
            }
        }
    }
    for (int i = 0; i < nloc; i++) {
        if (loc[i].depth != depth)
            continue;
        double w = radiosity_weight(&loc[i], p, n, a);
        if (w > 0.0) {
            *sum = rgb_madd(*sum, loc[i].e, w);
            *wsum += w;
            found++;
        }
    }
    return found;
}

/* A random entry: on one of three planes (a floor, a wall, a tilted one)
 * or anywhere in a box, all about size wide, radius proportional to the distance from cam
 * (0.015 to 0.2 of it, as minimum_reuse and maximum_reuse clamp it) or
 * now and then far outside that, depth 0 to 2. */
static RadEntry rnd_entry(Vec3 cam, double size)
{
    RadEntry e;
    double u = (rnd() - 0.5) * size, v = (rnd() - 0.5) * size;
    switch ((int)(rnd() * 4)) {
    case 0:
        e.p = v3(u, 0, v), e.n = v3(0, 1, 0);
        break;
    case 1:
        e.p = v3(u, v + 0.5 * size, 2), e.n = v3(0, 0, -1);
        break;
    case 2:
        e.p = v3(u, 0.5 * v + 0.25 * size, 0.5 * v), e.n = v3_norm(v3(0, 1, -1));
        break;
    default:
        e.p = v3(u, rnd() * 5, v), e.n = rnd_unit();
        break;
    }
    if (rnd() < 0.2) /* bent normals: some cosines below 1 */
        e.n = v3_norm(v3_add(e.n, v3_scale(rnd_unit(), 0.3)));
    double eye = v3_len(v3_sub(e.p, cam));
    e.r = eye * (0.015 + 0.185 * rnd());
    double x = rnd();
    if (x < 0.01)
        e.r = 1e6; /* reaches everything */
    else if (x < 0.02)
        e.r = 1e-9;
    e.e = rgb(rnd(), rnd(), rnd());
    e.depth = (int)(rnd() * 3);
    return e;
}

/* Cache of n random entries taken by two jobs in a pass, lookups under the
 * pass's bound (the fast path) and others, with and without job-local
 * entries: each equal to the brute-force scan to the last bit. */
static void test_lookup(int n, double size, double eb, double lef, int nq)
{
    char what[200];
    Radiosity rs = {.error_bound = eb, .low_error_factor = lef, .recursion_limit = 3};
    Scene s;
    memset(&s, 0, sizeof s);
    s.globals.radiosity = &rs;
    s.camera.location = v3(0, 2, -25);
    bool nomem;
    RadCache *c = radiosity_new(&s, &nomem);
    RadLocal *l = radiosity_local_new(), *job = radiosity_local_new();
    RadEntry *e = malloc((size_t)n * sizeof *e), loc[40];
    check(c && l && job && e, "lookup: cache and lists made");
    if (!c || !l || !job || !e)
        return;
    for (int i = 0; i < n; i++)
        e[i] = rnd_entry(s.camera.location, size);
    /* Entries sharing a position, and one on a cell's bound. */
    e[1].p = e[0].p;
    e[2].p = v3(0, 0, 0);
    int bad = 0;
    check(radiosity_pass_begin(c, 2, true), "lookup: pass begins");
    for (int j = 0; j < 2; j++) {
        radiosity_job_begin(l);
        for (int i = j * n / 2; i < (j + 1) * n / 2; i++)
            bad += !radiosity_local_add(l, &e[i]);
        check(radiosity_job_end(c, l, j), "lookup: job ends");
    }
    check(bad == 0 && radiosity_pass_end(c), "lookup: pass ends");
    check(radiosity_count(c) == n, "lookup: every entry in the cache");
    RefCache rc;
    ref_build(&rc, e, n, eb);
    radiosity_job_begin(job);
    int nloc = 0;
    for (int pass = 0; pass < 2; pass++) {
        bool pre = pass == 0;
        check(radiosity_pass_begin(c, 1, pre), "lookup: pass begins");
        int same = 0, used = 0, fast = 0, edges = 0;
        for (int q = 0; q < nq; q++) {
            /* Near an entry (most lookups), or anywhere. */
            const RadEntry *near = &e[(int)(rnd() * n)];
            double spread = rnd() < 0.8 ? near->r * 0.3 : 3.0;
            Vec3 p = v3_add(near->p, v3_scale(rnd_unit(), spread * rnd()));
            Vec3 nn = rnd() < 0.8 ? near->n : rnd_unit();
            if (q % 7 == 0)
                p = near->p; /* exactly at an entry */
            int depth = rnd() < 0.8 ? near->depth : (int)(rnd() * 4);
            double a = pre ? eb * lef : eb;
            if (depth > 0)
                a = ldexp(a, depth);
            if (q % 5 == 4)
                a *= q % 2 ? 0.5 : 1.5; /* not the pass's: the slow paths */
            fast += q % 5 != 4;
            int edge = q % 11 == 0 && depth == near->depth;
            if (edge) {
                /* At the edge of the entry's reach, in its plane: its
                 * weight is just positive, or just 0. */
                Vec3 u = v3_norm(v3_cross(near->n, rnd_unit()));
                double f = 1.0 + (rnd() - 0.5) * 1e-13;
                p = v3_add(near->p, v3_scale(u, a * near->r * f));
                nn = near->n;
                edges++;
            }
            if (q % 3 == 0 && nloc < 40) {
                /* A value the job took. */
                loc[nloc] = rnd_entry(s.camera.location, size);
                loc[nloc].p = v3_add(p, v3_scale(rnd_unit(), 0.5 * rnd()));
                bad += !radiosity_local_add(job, &loc[nloc]);
                nloc++;
            }
            Rgb s1 = rgb(0, 0, 0), s2 = rgb(0, 0, 0);
            double w1 = 0.0, w2 = 0.0;
            int f1 = radiosity_lookup(c, job, p, nn, depth, a, &s1, &w1);
            int f2 = ref_lookup(&rc, loc, nloc, p, nn, depth, a, &s2, &w2);
            same +=
                f1 == f2 && memcmp(&s1, &s2, sizeof s1) == 0 && memcmp(&w1, &w2, sizeof w1) == 0;
            used += f2;
        }
        snprintf(what, sizeof what,
                 "lookup n=%d eb=%g %s: %d of %d lookups (%d fast, %d at an entry's reach) "
                 "equal brute force (%d values used)",
                 n, eb, pre ? "pretrace" : "final", same, nq, fast, edges, used);
        check(same == nq && used > 2 * nq, what);
    }
    check(bad == 0, "lookup: job entries added");
    free(rc.key);
    free(e);
    radiosity_local_free(l);
    radiosity_local_free(job);
    radiosity_free(c);
}

/* Entries on both sides of the cell where the grid's keys wrap (2^19
 * cells from the origin): the sum still runs through the 8 cells in the
 * order of their unwrapped coordinates. */
static void test_lookup_wrap(void)
{
    Radiosity rs = {.error_bound = 0.4, .low_error_factor = 0.5, .recursion_limit = 1};
    Scene s;
    memset(&s, 0, sizeof s);
    s.globals.radiosity = &rs;
    bool nomem;
    RadCache *c = radiosity_new(&s, &nomem);
    RadLocal *l = radiosity_local_new(), *job = radiosity_local_new();
    if (!c || !l || !job) {
        check(0, "wrap: cache made");
        return;
    }
    /* r 1: reach 0.4, cells 0.8 wide, all at level 0; the origin at 0. */
    const double edge = 0.8 * (1 << 19);
    RadEntry e[25];
    e[0] = (RadEntry){v3(0, 0, 0), v3(0, 1, 0), rgb(1, 1, 1), 1.0, 0};
    for (int i = 1; i < 25; i++) {
        double x = edge + (i % 2 ? -1 : 1) * 0.01 * i;
        e[i] = (RadEntry){v3(x, 0, 0.001 * i), v3(0, 1, 0), rgb(rnd(), rnd(), rnd()), 1.0, 0};
    }
    radiosity_pass_begin(c, 1, true);
    radiosity_job_begin(l);
    for (int i = 0; i < 25; i++)
        radiosity_local_add(l, &e[i]);
    radiosity_job_end(c, l, 0);
    radiosity_pass_end(c);
    RefCache rc;
    ref_build(&rc, e, 25, 0.4);
    int same = 0, used = 0;
    for (int pass = 0; pass < 2; pass++) {
        radiosity_pass_begin(c, 1, pass == 0);
        double a = pass == 0 ? 0.2 : 0.4;
        for (int q = 0; q < 20; q++) {
            Vec3 p = v3(edge + 0.02 * (q - 10), 0, 0.01);
            Rgb s1 = rgb(0, 0, 0), s2 = rgb(0, 0, 0);
            double w1 = 0.0, w2 = 0.0;
            int f1 = radiosity_lookup(c, job, p, v3(0, 1, 0), 0, a, &s1, &w1);
            int f2 = ref_lookup(&rc, NULL, 0, p, v3(0, 1, 0), 0, a, &s2, &w2);
            same +=
                f1 == f2 && memcmp(&s1, &s2, sizeof s1) == 0 && memcmp(&w1, &w2, sizeof w1) == 0;
            used += f2;
        }
    }
    char what[96];
    snprintf(what, sizeof what, "wrap: %d of 40 lookups equal brute force (%d values used)", same,
             used);
    check(same == 40 && used > 40 * 15, what);
    free(rc.key);
    radiosity_local_free(l);
    radiosity_local_free(job);
    radiosity_free(c);
}

int main(void)
{
    test_directions(35);
    test_directions(200);
    test_directions(1600);
    test_weights();
    test_steps();
    test_renders();
    test_lookup(600, 10, 0.4, 0.6, 2000);
    test_lookup(2000, 40, 1.8, 0.5, 1000);
    test_lookup(300, 2, 0.1, 1.6, 2000);
    test_lookup_wrap();
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
