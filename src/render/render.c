/* render.c — render stage: pt_render(), the driver.  Validates options,
 * prepares the scene (world bounds, the media around the camera), runs the
 * sampling passes over rows on a pool of pthreads sharing an atomic row
 * counter, and sums the per-thread statistics. */
#include "render/render.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "scene/ptscene.h"
#include "util/alloc.h"

/* Most threads started for one render. */
#define RENDER_MAX_THREADS 256

typedef enum PassKind { PASS_PLAIN, PASS_CENTRES, PASS_METHOD1, PASS_CORNERS, PASS_METHOD2 } PassKind;

typedef struct Pass {
    const RenderCtx *ctx;
    PassKind kind;
    int y0, y1, x0, x1; /* rows [y0, y1), columns [x0, x1) */
    atomic_int next;
    float *rgba;
    Sample *samples;           /* centres (w-strided) or corners ((w+1)-strided) */
    const unsigned char *flags;
} Pass;

typedef struct Worker {
    Pass *pass;
    RenderCounters cnt;
} Worker;

static void pass_row(Pass *p, RenderCounters *cnt, int y)
{
    const RenderCtx *c = p->ctx;
    size_t w = (size_t)c->width;
    switch (p->kind) {
    case PASS_PLAIN:
        sample_row_plain(c, cnt, y, p->x0, p->x1, p->rgba);
        break;
    case PASS_CENTRES:
        sample_row_centres(c, cnt, y, p->x0, p->x1, p->samples + (size_t)y * w);
        break;
    case PASS_METHOD1:
        sample_row_method1(c, cnt, y, p->x0, p->x1, p->samples, p->flags, p->rgba);
        break;
    case PASS_CORNERS:
        sample_row_corners(c, cnt, y, p->x0, p->x1, p->samples + (size_t)y * (w + 1));
        break;
    case PASS_METHOD2:
        sample_row_method2(c, cnt, y, p->x0, p->x1, p->samples, p->rgba);
        break;
    }
}

static void *worker_main(void *arg)
{
    Worker *wk = arg;
    Pass *p = wk->pass;
    for (;;) {
        int y = p->y0 + atomic_fetch_add(&p->next, 1);
        if (y >= p->y1)
            break;
        pass_row(p, &wk->cnt, y);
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
    for (int i = 0; i < nthreads; i++)
        wk[i].pass = p;
    for (int i = 1; i < nthreads; i++)
        started[i] = pthread_create(&tid[i], NULL, worker_main, &wk[i]) == 0;
    worker_main(&wk[0]);
    for (int i = 1; i < nthreads; i++)
        if (started[i])
            pthread_join(tid[i], NULL);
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

/* Method 1 flags: a pixel and its left/upper neighbour are both marked when
 * their gamma-adjusted colours differ by at least the threshold. */
static void method1_flags(const RenderCtx *c, const Sample *cen, unsigned char *fl, int x0,
                          int x1, int y0, int y1)
{
    size_t w = (size_t)c->width;
    double ig = c->opt->aa_gamma > 0.0 ? 1.0 / c->opt->aa_gamma : 1.0;
    double thr = c->opt->aa_threshold;
    for (int y = y0; y < y1; y++) {
        for (int x = x0; x < x1; x++) {
            size_t i = (size_t)y * w + (size_t)x;
            if (x > x0 && sample_diff(&cen[i], &cen[i - 1], ig) >= thr)
                fl[i] = fl[i - 1] = 1;
            if (y > y0 && sample_diff(&cen[i], &cen[i - w], ig) >= thr)
                fl[i] = fl[i - w] = 1;
        }
    }
}

static void camera_media(RenderCtx *c)
{
    const Scene *s = c->scene;
    c->camera_media.n = 0;
    for (int i = 0; i < s->n_objects && c->camera_media.n < RENDER_MAX_MEDIA; i++) {
        const Object *o = s->objects[i];
        if (o->interior && o->interior->ior != 1.0 && object_inside(o, s->camera.location))
            c->camera_media.obj[c->camera_media.n++] = o;
    }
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
    for (int i = 0; i < s->n_objects; i++)
        object_prepare(s->objects[i]);
    RenderCtx ctx = {.scene = s, .opt = opt, .width = w, .height = h};
    camera_media(&ctx);
    memset(rgba, 0, (size_t)w * (size_t)h * 4 * sizeof *rgba);

    int nt = thread_count(opt, y1 - y0 + 1);
    Worker *wk = pt_calloc((size_t)nt, sizeof *wk);
    if (!wk)
        return fail(err, PT_ERR_NOMEM, "out of memory");
    double t1 = now_seconds();

    int rc = PT_OK;
    Pass p = {.ctx = &ctx, .y0 = y0, .y1 = y1, .x0 = x0, .x1 = x1, .rgba = rgba};
    if (!opt->antialias) {
        p.kind = PASS_PLAIN;
        run_pass(&p, wk, nt);
    } else if (opt->aa_method == 2) {
        Sample *cor = pt_malloc(((size_t)w + 1) * ((size_t)h + 1) * sizeof *cor);
        if (!cor) {
            rc = fail(err, PT_ERR_NOMEM, "out of memory");
        } else {
            p.samples = cor;
            p.kind = PASS_CORNERS;
            p.y1 = y1 + 1; /* corner rows y0..y1 inclusive */
            run_pass(&p, wk, nt);
            p.y1 = y1;
            p.kind = PASS_METHOD2;
            run_pass(&p, wk, nt);
            pt_free(cor);
        }
    } else {
        Sample *cen = pt_malloc((size_t)w * (size_t)h * sizeof *cen);
        unsigned char *fl = pt_calloc((size_t)w * (size_t)h, 1);
        if (!cen || !fl) {
            rc = fail(err, PT_ERR_NOMEM, "out of memory");
        } else {
            p.samples = cen;
            p.kind = PASS_CENTRES;
            run_pass(&p, wk, nt);
            method1_flags(&ctx, cen, fl, x0, x1, y0, y1);
            p.flags = fl;
            p.kind = PASS_METHOD1;
            run_pass(&p, wk, nt);
        }
        pt_free(cen);
        pt_free(fl);
    }
    double t2 = now_seconds();
    if (stats) {
        memset(stats, 0, sizeof *stats);
        for (int i = 0; i < nt; i++) {
            stats->rays += wk[i].cnt.rays;
            stats->shadow_rays += wk[i].cnt.shadow_rays;
            stats->samples += wk[i].cnt.samples;
            stats->intersection_tests += wk[i].cnt.tests;
        }
        stats->parse_seconds = ps->parse_seconds;
        stats->prepare_seconds = t1 - t0;
        stats->trace_seconds = t2 - t1;
    }
    pt_free(wk);
    return rc;
}
