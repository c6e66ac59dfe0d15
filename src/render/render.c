/* render.c — render stage: pt_render(), the driver.  Validates options,
 * prepares the scene (world bounds, the media around the camera), runs the
 * sampling passes over rows on a pool of pthreads sharing an atomic row
 * counter, and sums the per-thread statistics. */
#include "render/render.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "scene/ptscene.h"
#include "util/alloc.h"

/* Most threads started for one render. */
#define RENDER_MAX_THREADS 256

/* Method 1 bookkeeping per pixel. */
enum { M1_HAVE_GRID = 1, M1_DONE = 2 };

/* POV-Ray 3.7 renders in square blocks of this many pixels (its default
 * Render_Block_Size); method 1's decisions are made within a block. */
#define RENDER_BLOCK 32

typedef enum PassKind {
    PASS_PLAIN, PASS_CENTRES, PASS_BLOCKS, PASS_CORNERS, PASS_METHOD2,
    PASS_RAD_PRETRACE /* radiosity: one mosaic row of camera rays, colours dropped */
} PassKind;

typedef struct Pass {
    const RenderCtx *ctx;
    PassKind kind;
    int y0, y1, x0, x1; /* the window: rows [y0, y1), columns [x0, x1) */
    int jobs;           /* rows (or blocks) of this pass */
    atomic_int next;
    float *rgba;
    Sample *samples;           /* centres (w-strided) or corners ((w+1)-strided) */
    Sample *grid;              /* method 1: supersampled values (w-strided) */
    unsigned char *flags;      /* method 1: M1_* bits */
    int bw;                    /* method 1: blocks per block row */
    double rad_step;           /* radiosity pretrace: mosaic step in pixels */
    /* Progress report (stderr), written by the caller's thread only. */
    bool progress;
    int pass_no, n_passes;
    atomic_int done;              /* jobs finished */
    atomic_ullong rays;           /* rays traced so far in all passes */
    double t_start, next_report;  /* render start; next report time */
    atomic_bool nomem;            /* a job ran out of memory (radiosity) */
} Pass;

/* One per thread.  Aligned to a cache line (64 bytes on x86-64 and most
 * ARM cores) so that two threads' counters, incremented on every ray,
 * never share a line (false sharing). */
#define RENDER_CACHE_LINE 64
typedef struct Worker {
    _Alignas(RENDER_CACHE_LINE) Pass *pass;
    RenderCounters cnt;
    unsigned long long rays_reported; /* cnt.rays already added to pass->rays */
    bool reporter;                    /* the caller's thread: prints progress */
} Worker;

/* Seconds between progress reports. */
#define RENDER_PROGRESS_PERIOD 0.5

static double now_seconds(void);

/* One progress line on stderr: pass, percentage of its jobs, rays per
 * second over the render so far, and the time this pass still needs at
 * its rate so far. */
static void progress_report(Pass *p, bool final)
{
    double t = now_seconds();
    if (!final && t < p->next_report)
        return;
    p->next_report = t + RENDER_PROGRESS_PERIOD;
    int done = atomic_load(&p->done);
    double frac = p->jobs > 0 ? (double)done / p->jobs : 1.0;
    double el = t - p->t_start;
    double rate = el > 0.0 ? (double)atomic_load(&p->rays) / el : 0.0;
    double left = frac > 0.0 ? el * (1.0 - frac) / frac : 0.0;
    fprintf(stderr, "\rRendering: pass %d/%d %3.0f%%  %.3g rays/s  %.1f s left   %s",
            p->pass_no, p->n_passes, 100.0 * frac, rate, final ? 0.0 : left,
            final && p->pass_no == p->n_passes ? "\n" : "");
}

static void method1_block(Pass *p, RenderCounters *cnt, int blk);

/* Job j of pass p: row y0 + j, or block j. */
static void pass_job(Pass *p, RenderCounters *cnt, int j)
{
    int y = p->y0 + j;
    const RenderCtx *c = p->ctx;
    size_t w = (size_t)c->width;
    switch (p->kind) {
    case PASS_PLAIN:
        sample_row_plain(c, cnt, y, p->x0, p->x1, p->rgba);
        break;
    case PASS_CENTRES:
        sample_row_centres(c, cnt, y, p->x0, p->x1, p->samples + (size_t)y * w);
        break;
    case PASS_BLOCKS:
        method1_block(p, cnt, j);
        break;
    case PASS_CORNERS:
        sample_row_corners(c, cnt, y, p->x0, p->x1, p->samples + (size_t)y * (w + 1));
        break;
    case PASS_METHOD2:
        sample_row_method2(c, cnt, y, p->x0, p->x1, p->samples, p->rgba);
        break;
    case PASS_RAD_PRETRACE: {
        double py = p->y0 + (j + 0.5) * p->rad_step;
        for (double px = p->x0 + 0.5 * p->rad_step; px < p->x1; px += p->rad_step)
            (void)render_sample_at(c, cnt, px, py);
        break;
    }
    }
}

/* Job j with radiosity's per-job bookkeeping around it (radiosity.h). */
static void pass_job_rad(Pass *p, RenderCounters *cnt, int j)
{
    if (!p->ctx->rad) {
        pass_job(p, cnt, j);
        return;
    }
    radiosity_job_begin(cnt->rad);
    pass_job(p, cnt, j);
    if (!radiosity_job_end(p->ctx->rad, cnt->rad, j))
        atomic_store(&p->nomem, true);
}

static void *worker_main(void *arg)
{
    Worker *wk = arg;
    Pass *p = wk->pass;
    for (;;) {
        int j = atomic_fetch_add(&p->next, 1);
        if (j >= p->jobs)
            break;
        pass_job_rad(p, &wk->cnt, j);
        if (p->progress) {
            atomic_fetch_add(&p->done, 1);
            atomic_fetch_add(&p->rays, wk->cnt.rays - wk->rays_reported);
            wk->rays_reported = wk->cnt.rays;
            if (wk->reporter)
                progress_report(p, false);
        }
    }
    return NULL;
}

/* Run one pass over its rows on `nthreads` threads (the caller's thread
 * included).  Falls back to fewer threads if thread creation fails. */
static void run_pass(Pass *p, Worker *wk, int nthreads)
{
    pthread_t tid[RENDER_MAX_THREADS];
    bool started[RENDER_MAX_THREADS] = {false};
    atomic_store(&p->next, 0);
    atomic_store(&p->done, 0);
    p->pass_no++;
    for (int i = 0; i < nthreads; i++) {
        wk[i].pass = p;
        wk[i].reporter = i == 0;
    }
    for (int i = 1; i < nthreads; i++)
        started[i] = pthread_create(&tid[i], NULL, worker_main, &wk[i]) == 0;
    worker_main(&wk[0]);
    for (int i = 1; i < nthreads; i++)
        if (started[i])
            pthread_join(tid[i], NULL);
    if (p->progress)
        progress_report(p, true);
}

/* nt zeroed Workers on cache-line boundaries (pt_malloc gives 16-byte
 * alignment only): over-allocate a line and keep the raw pointer just
 * before the first Worker.  Free with free_workers(). */
static Worker *aligned_workers(int nt)
{
    size_t bytes = (size_t)nt * sizeof(Worker) + RENDER_CACHE_LINE + sizeof(void *);
    unsigned char *raw = pt_calloc(1, bytes);
    if (!raw)
        return NULL;
    uintptr_t a = ((uintptr_t)(raw + sizeof(void *)) + RENDER_CACHE_LINE - 1) &
                  ~(uintptr_t)(RENDER_CACHE_LINE - 1);
    ((void **)a)[-1] = raw;
    return (Worker *)a;
}

static void free_workers(Worker *wk)
{
    if (wk)
        pt_free(((void **)wk)[-1]);
}

/* Add one thread's counts for a kind to the stats (kinds by name, in
 * order of first appearance; more than PT_STATS_KINDS share the last). */
static void stats_add_kind(PtStats *st, const char *name, unsigned long long tests,
                           unsigned long long hits)
{
    int k = 0;
    while (k < st->n_kinds && strcmp(st->kinds[k].name, name) != 0)
        k++;
    if (k == st->n_kinds) {
        if (k == PT_STATS_KINDS)
            k--;
        else
            st->kinds[st->n_kinds++].name = name;
    }
    st->kinds[k].tests += tests;
    st->kinds[k].hits += hits;
}

static int thread_count(const PtOptions *opt, int rows)
{
    int n = opt->threads;
    if (n <= 0) {
        long c = sysconf(_SC_NPROCESSORS_ONLN);
        n = c > 0 ? (int)c : 1;
    }
    if (n > RENDER_MAX_THREADS)
        n = RENDER_MAX_THREADS;
    if (n > rows)
        n = rows > 0 ? rows : 1;
    return n;
}

static int fail(PtError *err, int code, const char *msg)
{
    if (err) {
        err->code = code;
        snprintf(err->text, sizeof err->text, "error: %s", msg);
    }
    return code;
}

/* Value of pixel i once supersampled, tracing it now if the parallel pass
 * did not. */
static Sample method1_grid(const RenderCtx *c, RenderCounters *cnt, Pass *p, size_t i)
{
    if (!(p->flags[i] & M1_HAVE_GRID)) {
        int x = (int)(i % (size_t)c->width), y = (int)(i / (size_t)c->width);
        p->grid[i] = sample_pixel_grid(c, cnt, x, y, p->samples[i]);
        p->flags[i] |= M1_HAVE_GRID;
    }
    return p->grid[i];
}

/* The method 1 decision for block `blk`, as POV-Ray 3.7 makes it.  The
 * image (render window) is cut into RENDER_BLOCK-square blocks, each
 * scanned row by row.  Pixel p's centre sample is compared (gamma-adjusted
 * sum of |dr|+|dg|+|db|, against the threshold) with its left and upper
 * neighbours: inside the block with their current value, which is already
 * the supersampled one if that neighbour was supersampled before; outside
 * the block with their centre sample, traced outside the window for its
 * top row and left column.  On a difference p is supersampled, and so is
 * that neighbour if it lies in the block and was not yet.  Fitted on two
 * 160x120 scenes by simulating the rule on POV-Ray's own centre and
 * supersampled images (without blocks 5 and 43 pixels off, comparing
 * centres only 205 and 392); it reproduces POV-Ray's +A output exactly
 * (no pixel off by more than 2/255) on the showcase, checker, camera,
 * antialias and lights scenes at +A0.1 +R3 and +A0.3 +R2.  Blocks read only centre samples
 * of other blocks, so they run in parallel and the image does not depend
 * on the thread count. */
static void method1_block(Pass *p, RenderCounters *cnt, int blk)
{
    const RenderCtx *c = p->ctx;
    size_t w = (size_t)c->width;
    double ig = c->opt->aa_gamma > 0.0 ? 1.0 / c->opt->aa_gamma : 1.0;
    double thr = c->opt->aa_threshold;
    int bx0 = p->x0 + (blk % p->bw) * RENDER_BLOCK, by0 = p->y0 + (blk / p->bw) * RENDER_BLOCK;
    int bx1 = bx0 + RENDER_BLOCK < p->x1 ? bx0 + RENDER_BLOCK : p->x1;
    int by1 = by0 + RENDER_BLOCK < p->y1 ? by0 + RENDER_BLOCK : p->y1;
    /* A pixel's current value is its grid value once M1_DONE is set, its
     * centre sample before: no separate array (32 bytes a pixel saved). */
#define M1_VAL(j) ((p->flags[j] & M1_DONE) ? &p->grid[j] : &p->samples[j])
    /* The centre samples of the block and of the row above and the column
     * left of it, as the threshold test sees them, mapped once each (3
     * pow calls a pixel, not up to 12 through sample_diff).  Index
     * (y - by0 + 1) * M1_SPAN + (x - bx0 + 1). */
    enum { M1_SPAN = RENDER_BLOCK + 1 };
    double cg[M1_SPAN * M1_SPAN][3];
    for (int y = by0 > p->y0 ? by0 - 1 : by0; y < by1; y++)
        for (int x = bx0 > p->x0 ? bx0 - 1 : bx0; x < bx1; x++)
            sample_aa_map(&p->samples[(size_t)y * w + (size_t)x], ig,
                          cg[(y - by0 + 1) * M1_SPAN + (x - bx0 + 1)]);
    /* The window's top row and left column are compared with centre
     * samples of the row above and the column left of the window, traced
     * here (they are not pixels of the window; measured: without them 5
     * top-row pixels of scenes/checker.pov and 2 left-column ones of the
     * showcase at 160x120 +A0.1 +R3 are not supersampled where POV-Ray's
     * are). */
    bool top = by0 == p->y0, left = bx0 == p->x0;
    if (top)
        for (int x = bx0; x < bx1; x++) {
            Sample t = render_sample_at(c, cnt, x + 0.5, by0 - 0.5);
            sample_aa_map(&t, ig, cg[x - bx0 + 1]);
        }
    if (left)
        for (int y = by0; y < by1; y++) {
            Sample t = render_sample_at(c, cnt, bx0 - 0.5, y + 0.5);
            sample_aa_map(&t, ig, cg[(y - by0 + 1) * M1_SPAN]);
        }
    for (int y = by0; y < by1; y++) {
        for (int x = bx0; x < bx1; x++) {
            size_t i = (size_t)y * w + (size_t)x;
            const double *cp = cg[(y - by0 + 1) * M1_SPAN + (x - bx0 + 1)];
            bool ss = false;
            for (int k = 0; k < 2; k++) {
                size_t j = k == 0 ? i - 1 : i - w;
                bool inside = k == 0 ? x > bx0 : y > by0;
                /* The neighbour's current value: its grid value once
                 * supersampled (inside the block only), else its centre. */
                double gv[3];
                const double *ref;
                if (inside && (p->flags[j] & M1_DONE)) {
                    sample_aa_map(&p->grid[j], ig, gv);
                    ref = gv;
                } else {
                    ref = cg[(y - by0 + 1 - k) * M1_SPAN + (x - bx0 + 1 - (1 - k))];
                }
                if (sample_aa_diff(cp, ref) < thr)
                    continue;
                ss = true;
                if (inside && !(p->flags[j] & M1_DONE)) {
                    method1_grid(c, cnt, p, j);
                    p->flags[j] |= M1_DONE;
                }
            }
            if (ss) {
                method1_grid(c, cnt, p, i);
                p->flags[i] |= M1_DONE;
            }
        }
    }
    for (int y = by0; y < by1; y++)
        for (int x = bx0; x < bx1; x++)
            sample_put(p->rgba, c->width, x, y, *M1_VAL((size_t)y * w + (size_t)x));
#undef M1_VAL
}

static void camera_media(RenderCtx *c)
{
    const Scene *s = c->scene;
    c->camera_media.n = 0;
    for (int i = 0; i < s->n_objects && c->camera_media.n < RENDER_MAX_MEDIA; i++) {
        const Object *o = s->objects[i];
        if (o->interior && o->interior->ior != 1.0 && object_inside(o, s->camera.location))
            c->camera_media.in[c->camera_media.n++] = o->interior;
    }
    c->fog_off = false;
    for (int i = 0; s->n_fogs && i < s->n_objects && !c->fog_off; i++) {
        const Object *o = s->objects[i];
        c->fog_off = !(o->flags & OBJ_HOLLOW) && object_inside(o, s->camera.location);
    }
}

/* Most pretrace passes (pretrace_start / pretrace_end is at most 1 / the
 * smallest step, so this covers images up to 2^30 pixels wide). */
#define RENDER_RAD_MAX_PRETRACE 32

/* The radiosity cache and each worker's job list. */
static int radiosity_setup(RenderCtx *ctx, Worker *wk, int nt, PtError *err)
{
    bool nomem;
    ctx->rad = radiosity_new(ctx->scene, &nomem);
    if (!ctx->rad)
        return nomem ? fail(err, PT_ERR_NOMEM, "out of memory") : PT_OK;
    for (int i = 0; i < nt; i++) {
        wk[i].cnt.rad = radiosity_local_new();
        if (!wk[i].cnt.rad)
            return fail(err, PT_ERR_NOMEM, "out of memory");
    }
    return PT_OK;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

int pt_render(PtScene *ps, const PtOptions *opt, float *rgba, PtStats *stats, PtError *err)
{
    if (err) {
        err->code = PT_OK;
        err->text[0] = '\0';
    }
    if (!ps || !ps->scene || !opt || !rgba)
        return fail(err, PT_ERR_OPTION, "pt_render: missing scene, options or buffer");
    if (opt->width < 1 || opt->height < 1)
        return fail(err, PT_ERR_OPTION, "image width and height must be at least 1");
    Scene *s = ps->scene;
    int w = opt->width, h = opt->height;
    int y0 = opt->start_row, y1 = opt->end_row ? opt->end_row : h;
    int x0 = opt->start_col, x1 = opt->end_col ? opt->end_col : w;
    if (y0 < 0 || x0 < 0 || y1 > h || x1 > w || y0 >= y1 || x0 >= x1)
        return fail(err, PT_ERR_OPTION, "render window lies outside the image");

    double t0 = now_seconds();
    for (int i = 0; i < s->n_objects; i++) {
        object_prepare(s->objects[i]);
        render_mark_opaque(s->objects[i]);
    }
    RenderCtx ctx = {.scene = s, .opt = opt, .width = w, .height = h, .camera_tmin = NAN};
    if (s->camera.kind != CAM_ORTHOGRAPHIC)
        ctx.camera_tmin = render_ray_tmin(s->camera.location, 0.0);
    camera_media(&ctx);
    /* Pixels outside the render window are zero.  A full window writes
     * every pixel, and clearing first would only fault in the buffer's
     * pages twice as early, on one thread (measured: 10-20 ms of a
     * 320x240 render's preparation here, a VM where page faults are dear). */
    if (x0 != 0 || y0 != 0 || x1 != w || y1 != h)
        memset(rgba, 0, (size_t)w * (size_t)h * 4 * sizeof *rgba);

    int nt = thread_count(opt, y1 - y0 + 1);
    Worker *wk = aligned_workers(nt);
    if (!wk)
        return fail(err, PT_ERR_NOMEM, "out of memory");
    /* Every thread counts object tests in the same kind slots. */
    bvh_kinds_assign(&wk[0].cnt.bvh, s->objects, s->n_objects);
    for (int i = 1; i < nt; i++) {
        memcpy(wk[i].cnt.bvh.cls, wk[0].cnt.bvh.cls, sizeof wk[i].cnt.bvh.cls);
        wk[i].cnt.bvh.n_kinds = wk[0].cnt.bvh.n_kinds;
    }
    if (!bvh_build(&ctx.bvh, s->objects, s->n_objects, nt, BVH_AUTO)) {
        free_workers(wk);
        return fail(err, PT_ERR_NOMEM, "out of memory");
    }
    double t1 = now_seconds();

    int rc = PT_OK;
    Pass p = {.ctx = &ctx, .y0 = y0, .y1 = y1, .x0 = x0, .x1 = x1, .jobs = y1 - y0, .rgba = rgba};
    /* Progress when asked for, or when stderr is a terminal. */
    p.progress = opt->progress || isatty(STDERR_FILENO);
    p.n_passes = opt->antialias ? 2 : 1;
    p.t_start = t1;
    p.next_report = t1 + RENDER_PROGRESS_PERIOD;
    double rad_steps[RENDER_RAD_MAX_PRETRACE];
    int n_rad = 0;
    if (s->globals.radiosity) {
        rc = radiosity_setup(&ctx, wk, nt, err);
        if (rc == PT_OK)
            n_rad = radiosity_pretrace_steps(s->globals.radiosity, x1 - x0, rad_steps,
                                             RENDER_RAD_MAX_PRETRACE);
        p.n_passes += n_rad;
    }
    /* Radiosity's pretrace: mosaic passes filling the cache (radiosity.c). */
    for (int k = 0; rc == PT_OK && k < n_rad; k++) {
        p.kind = PASS_RAD_PRETRACE;
        p.rad_step = rad_steps[k];
        p.jobs = (int)ceil((y1 - y0) / rad_steps[k] - 0.5);
        if (p.jobs < 1)
            p.jobs = 1;
        if (!radiosity_pass_begin(ctx.rad, p.jobs, true))
            rc = fail(err, PT_ERR_NOMEM, "out of memory");
        else
            run_pass(&p, wk, nt);
        if (rc == PT_OK && (atomic_load(&p.nomem) || !radiosity_pass_end(ctx.rad)))
            rc = fail(err, PT_ERR_NOMEM, "out of memory");
    }
    if (rc == PT_OK && ctx.rad && !radiosity_pass_begin(ctx.rad, 0, false))
        rc = fail(err, PT_ERR_NOMEM, "out of memory");
    p.jobs = y1 - y0;
    if (rc != PT_OK) {
        /* nothing more to render */
    } else if (!opt->antialias) {
        p.kind = PASS_PLAIN;
        run_pass(&p, wk, nt);
    } else if (opt->aa_method == 2) {
        Sample *cor = pt_big_calloc(((size_t)w + 1) * ((size_t)h + 1) * sizeof *cor);
        if (!cor) {
            rc = fail(err, PT_ERR_NOMEM, "out of memory");
        } else {
            p.samples = cor;
            p.kind = PASS_CORNERS;
            p.jobs = y1 - y0 + 1; /* corner rows y0..y1 inclusive */
            run_pass(&p, wk, nt);
            p.jobs = y1 - y0;
            p.kind = PASS_METHOD2;
            run_pass(&p, wk, nt);
            pt_big_free(cor);
        }
    } else {
        size_t np = (size_t)w * (size_t)h;
        Sample *cen = pt_big_calloc(np * sizeof *cen);
        Sample *grid = pt_big_calloc(np * sizeof *grid);
        unsigned char *fl = pt_big_calloc(np);
        if (!cen || !grid || !fl) {
            rc = fail(err, PT_ERR_NOMEM, "out of memory");
        } else {
            p.samples = cen;
            p.grid = grid;
            p.flags = fl;
            p.kind = PASS_CENTRES;
            run_pass(&p, wk, nt);
            /* Blocks are the jobs of the second pass. */
            p.bw = (x1 - x0 + RENDER_BLOCK - 1) / RENDER_BLOCK;
            int bh = (y1 - y0 + RENDER_BLOCK - 1) / RENDER_BLOCK;
            p.kind = PASS_BLOCKS;
            p.jobs = p.bw * bh;
            run_pass(&p, wk, nt);
        }
        pt_big_free(cen);
        pt_big_free(grid);
        pt_big_free(fl);
    }
    double t2 = now_seconds();
    if (stats) {
        memset(stats, 0, sizeof *stats);
        for (int i = 0; i < nt; i++) {
            stats->rays += wk[i].cnt.rays;
            stats->shadow_rays += wk[i].cnt.shadow_rays;
            stats->samples += wk[i].cnt.samples;
            const BvhCounts *bc = &wk[i].cnt.bvh;
            stats->intersection_tests += bvh_count_tests(bc);
            stats->bbox_tests += bc->box_tests;
            stats->shadow_cache_hits += wk[i].cnt.shadow_cache_hits;
            /* Kinds in scene order; those never tested are not listed. */
            for (int k = 0; k < bc->n_kinds; k++)
                if (bc->kind_tests[k])
                    stats_add_kind(stats, bc->cls[k]->name, bc->kind_tests[k], bc->kind_hits[k]);
        }
        stats->parse_seconds = ps->parse_seconds;
        stats->prepare_seconds = t1 - t0;
        stats->trace_seconds = t2 - t1;
    }
    if (rc == PT_OK && atomic_load(&p.nomem))
        rc = fail(err, PT_ERR_NOMEM, "out of memory");
    if (stats)
        stats->radiosity_values = (unsigned long long)radiosity_count(ctx.rad);
    for (int i = 0; ctx.rad && i < nt; i++)
        radiosity_local_free(wk[i].cnt.rad);
    radiosity_free(ctx.rad);
    bvh_free(&ctx.bvh);
    free_workers(wk);
    return rc;
}
