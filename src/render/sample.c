/* sample.c — render stage: the per-row sampling passes (no anti-aliasing,
 * POV-Ray's adaptive method 1 and recursive method 2).  Every pass works on
 * whole rows and reads only data finished by an earlier pass, so the image
 * does not depend on how rows are shared among threads.
 *
 * Behaviour measured against POV-Ray 3.7 (-J, edge scenes swept across one
 * pixel):
 *  method 1: one sample at each pixel centre; a supersampled pixel is the
 *    mean of its centre sample and a depth x depth grid at (i + 0.5)/depth
 *    of the pixel (+R3 over a 2/3-covered pixel gives 7/10; +R4 steps at
 *    1/8, 3/8, 1/2, 5/8, 7/8); which pixels are supersampled is decided in
 *    render.c (method1_resolve);
 *  method 2: samples at pixel corners; a square whose four corners differ by
 *    more than the threshold is split in four, at most depth-1 times; a leaf
 *    is the mean of its corners (+AM2 +R2 over a .3-covered pixel gives .75).
 *  Comparisons use c^(1/Antialias_Gamma) of colours clipped to [0,1];
 *  averaging is done on the unclipped linear samples. */
#include "render/render.h"

#include <stdint.h>

/* Jitter: a fixed-seed integer hash (splitmix64 finaliser, Steele et al.,
 * "Fast splittable pseudorandom number generators", OOPSLA 2014) of the
 * sample's identity, mapped to [-0.5, 0.5).  Same scene, same image. */
static double jitter_hash(uint64_t a, uint64_t b, uint64_t c)
{
    uint64_t z = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^
                 (c + 0x2545F4914F6CDD1Dull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0) - 0.5;
}

static double aa_channel(double v, double inv_gamma)
{
    v = v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
    /* 0 and 1 are their own powers (inv_gamma > 0): black and clipped
     * white, common in flat regions, need no pow call. */
    return inv_gamma == 1.0 || v == 0.0 || v == 1.0 ? v : pow(v, inv_gamma);
}

/* Difference of two samples as POV-Ray's threshold test sees it. */
double sample_diff(const Sample *a, const Sample *b, double inv_gamma)
{
    return fabs(aa_channel(a->r, inv_gamma) - aa_channel(b->r, inv_gamma)) +
           fabs(aa_channel(a->g, inv_gamma) - aa_channel(b->g, inv_gamma)) +
           fabs(aa_channel(a->b, inv_gamma) - aa_channel(b->b, inv_gamma));
}

void sample_aa_map(const Sample *s, double inv_gamma, double out[3])
{
    out[0] = aa_channel(s->r, inv_gamma);
    out[1] = aa_channel(s->g, inv_gamma);
    out[2] = aa_channel(s->b, inv_gamma);
}

void sample_put(float *rgba, int w, int x, int y, Sample s)
{
    float *p = rgba + ((size_t)y * (size_t)w + (size_t)x) * 4;
    p[0] = (float)s.r;
    p[1] = (float)s.g;
    p[2] = (float)s.b;
    p[3] = (float)s.a;
}

void sample_row_centres(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                        Sample *row)
{
    for (int x = x0; x < x1; x++)
        row[x] = render_sample_at(ctx, cnt, x + 0.5, y + 0.5);
}

void sample_row_plain(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                      float *rgba)
{
    for (int x = x0; x < x1; x++)
        sample_put(rgba, ctx->width, x, y, render_sample_at(ctx, cnt, x + 0.5, y + 0.5));
}

/* Method 1: the supersampled value of pixel (x, y): the mean of its
 * centre sample c and a depth x depth grid.  A pure function of the pixel
 * (jitter is a hash of its position), so it may be computed early, in any
 * thread. */
Sample sample_pixel_grid(const RenderCtx *ctx, RenderCounters *cnt, int x, int y, Sample c)
{
    int n = ctx->opt->aa_depth < 1 ? 1 : ctx->opt->aa_depth;
    bool jit = ctx->opt->jitter && ctx->opt->jitter_amount > 0.0;
    Sample acc = c;
    for (int j = 0; j < n; j++) {
        for (int i = 0; i < n; i++) {
            double ox = (i + 0.5) / n, oy = (j + 0.5) / n;
            if (jit) {
                uint64_t id = (uint64_t)(j * n + i);
                ox += ctx->opt->jitter_amount * jitter_hash((uint64_t)x, (uint64_t)y, id) / n;
                oy += ctx->opt->jitter_amount * jitter_hash((uint64_t)y, (uint64_t)x, id + 1000) / n;
            }
            Sample s = render_sample_at(ctx, cnt, x + ox, y + oy);
            acc.r += s.r;
            acc.g += s.g;
            acc.b += s.b;
            acc.a += s.a;
        }
    }
    double k = 1.0 / (n * n + 1);
    Sample m = {acc.r * k, acc.g * k, acc.b * k, acc.a * k};
    return m;
}

/* Mean of the square with corners c[0] (top-left), c[1] (top-right),
 * c[2] (bottom-left), c[3] (bottom-right) at pixel position (px, py), size
 * `size`, subdividing while depth remains and the corners differ. */
static Sample subdivide(const RenderCtx *ctx, RenderCounters *cnt, double px, double py,
                        double size, const Sample c[4], int depth, double inv_gamma)
{
    double thr = ctx->opt->aa_threshold;
    bool split = false;
    if (depth > 0) {
        /* The corners' compared values are taken once (12 pow calls, not
         * up to 36 through sample_diff); the sums are the same expression
         * as sample_diff's, so the decisions are the same. */
        double g[4][3];
        for (int i = 0; i < 4; i++) {
            g[i][0] = aa_channel(c[i].r, inv_gamma);
            g[i][1] = aa_channel(c[i].g, inv_gamma);
            g[i][2] = aa_channel(c[i].b, inv_gamma);
        }
        for (int i = 0; i < 4 && !split; i++)
            for (int j = i + 1; j < 4 && !split; j++)
                split = fabs(g[i][0] - g[j][0]) + fabs(g[i][1] - g[j][1]) +
                            fabs(g[i][2] - g[j][2]) >= thr;
    }
    if (!split) {
        Sample m = {(c[0].r + c[1].r + c[2].r + c[3].r) * 0.25,
                    (c[0].g + c[1].g + c[2].g + c[3].g) * 0.25,
                    (c[0].b + c[1].b + c[2].b + c[3].b) * 0.25,
                    (c[0].a + c[1].a + c[2].a + c[3].a) * 0.25};
        return m;
    }
    double h = size * 0.5;
    Sample top = render_sample_at(ctx, cnt, px + h, py);
    Sample left = render_sample_at(ctx, cnt, px, py + h);
    Sample mid = render_sample_at(ctx, cnt, px + h, py + h);
    Sample right = render_sample_at(ctx, cnt, px + size, py + h);
    Sample bot = render_sample_at(ctx, cnt, px + h, py + size);
    Sample q[4][4] = {{c[0], top, left, mid},
                      {top, c[1], mid, right},
                      {left, mid, c[2], bot},
                      {mid, right, bot, c[3]}};
    double ox[4] = {0, h, 0, h}, oy[4] = {0, 0, h, h};
    Sample acc = {0, 0, 0, 0};
    for (int k = 0; k < 4; k++) {
        Sample s = subdivide(ctx, cnt, px + ox[k], py + oy[k], h, q[k], depth - 1, inv_gamma);
        acc.r += s.r;
        acc.g += s.g;
        acc.b += s.b;
        acc.a += s.a;
    }
    Sample m = {acc.r * 0.25, acc.g * 0.25, acc.b * 0.25, acc.a * 0.25};
    return m;
}

/* Method 2, second pass: `corners` holds (width+1) x (height+1) samples at
 * pixel corners. */
void sample_row_method2(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                        const Sample *corners, float *rgba)
{
    int w = ctx->width;
    size_t cw = (size_t)w + 1;
    double inv_gamma = ctx->opt->aa_gamma > 0.0 ? 1.0 / ctx->opt->aa_gamma : 1.0;
    int depth = ctx->opt->aa_depth - 1;
    for (int x = x0; x < x1; x++) {
        Sample c[4] = {corners[(size_t)y * cw + (size_t)x], corners[(size_t)y * cw + (size_t)x + 1],
                       corners[((size_t)y + 1) * cw + (size_t)x],
                       corners[((size_t)y + 1) * cw + (size_t)x + 1]};
        sample_put(rgba, w, x, y, subdivide(ctx, cnt, x, y, 1.0, c, depth, inv_gamma));
    }
}

void sample_row_corners(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                        Sample *row)
{
    for (int x = x0; x <= x1; x++)
        row[x] = render_sample_at(ctx, cnt, x, y);
}
