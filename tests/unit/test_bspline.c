/* test_bspline.c — unit tests of bspline_patch (src/shapes/bspline.c): the
 * Bezier pieces (blossoming, degree elevation) reproduce the surface that
 * an independent Cox-de Boor evaluation gives, on random degrees, knot
 * vectors (clamped, unclamped, repeated interior knots) and control
 * grids; a clamped 4 x 4 cubic is its own Bezier patch; exact hits lie on
 * the surface; bspline_check rejects bad definitions. */
#include <math.h>
#include <stdio.h>

#include "scene/arena.h"
#include "scene/scene.h"
#include "shapes/bicubic.h"
#include "shapes/bspline.h"

#include "check.h"

static unsigned long long rng = 88172645463325252ull;
static double rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

#define MAXN 9

/* Random knots for n points of degree p: clamped or not, with repeats. */
static void random_knots(double *k, int n, int p)
{
    int m = n + p + 1;
    bool clamped = rnd() < 0.5;
    double x = 0;
    for (int i = 0; i < m; i++) {
        if (i > 0 && !(clamped && (i <= p || i >= n)) && rnd() > 0.2)
            x += 0.2 + rnd();
        k[i] = x;
    }
    /* Never more than p + 1 equal knots, and a non-empty domain. */
    for (int i = p + 1; i < m; i++)
        if (k[i] == k[i - p - 1])
            for (int j = i; j < m; j++)
                k[j] += 0.5;
}

int main(void)
{
    Arena a;
    arena_init(&a);

    /* 1. pieces against Cox-de Boor */
    double worst = 0;
    int defs = 0;
    for (int trial = 0; trial < 400 && defs < 300; trial++) {
        BsplineDef d;
        d.deg_u = 1 + (int)(rnd() * 3);
        d.deg_v = 1 + (int)(rnd() * 3);
        d.rows = d.deg_u + 1 + (int)(rnd() * (MAXN - d.deg_u - 1));
        d.cols = d.deg_v + 1 + (int)(rnd() * (MAXN - d.deg_v - 1));
        double ku[MAXN + 4], kv[MAXN + 4];
        Vec3 cp[MAXN * MAXN];
        random_knots(ku, d.rows, d.deg_u);
        random_knots(kv, d.cols, d.deg_v);
        for (int i = 0; i < d.rows * d.cols; i++)
            cp[i] = v3(rnd() * 4 - 2, rnd() * 4 - 2, rnd() * 4 - 2);
        d.knots_u = ku;
        d.knots_v = kv;
        d.cp = cp;
        char which;
        if (bspline_check(&d, &which))
            continue; /* e.g. an empty domain: drawn again */
        defs++;
        Bspline *b = (Bspline *)bspline_new(&a, &d, -1);
        check(b != NULL, "bspline_new");
        if (!b)
            continue;
        for (int i = 0; i < b->npu; i++)
            for (int j = 0; j < b->npv; j++) {
                const Bicubic *pc = b->piece[i * b->npv + j];
                for (int q = 0; q < 6; q++) {
                    double s = q == 0 ? 0.0 : q == 1 ? 1.0 : rnd(), t = q == 2 ? 1.0 : rnd();
                    Vec3 got = bicubic_eval(pc->cp, s, t, NULL, NULL);
                    double u = b->pu[i] + s * (b->pu[i + 1] - b->pu[i]);
                    double v = b->pv[j] + t * (b->pv[j + 1] - b->pv[j]);
                    /* Inside the span (the end knot belongs to the next one). */
                    if (u >= b->pu[i + 1] && i + 1 < b->npu)
                        u = nextafter(b->pu[i + 1], -INFINITY);
                    if (v >= b->pv[j + 1] && j + 1 < b->npv)
                        v = nextafter(b->pv[j + 1], -INFINITY);
                    Vec3 want = bspline_eval(&d, u, v);
                    double e = v3_len(v3_sub(got, want));
                    if (e > worst)
                        worst = e;
                }
            }
    }
    check(defs == 300, "300 random definitions");
    check(worst < 1e-9, "Bezier pieces reproduce the Cox-de Boor surface");
    printf("pieces: %d random definitions, worst |piece - Cox-de Boor| = %.3g\n", defs, worst);

    /* 2. a clamped bicubic B-spline is the Bezier patch of its points */
    {
        double k[8] = {0, 0, 0, 0, 1, 1, 1, 1};
        Vec3 cp[16];
        for (int i = 0; i < 16; i++)
            cp[i] = v3(i % 4, sin(i), i / 4);
        BsplineDef d = {3, 3, k, k, 4, 4, cp};
        Bspline *b = (Bspline *)bspline_new(&a, &d, -1);
        double e = 0;
        for (int i = 0; i < 16; i++)
            e = fmax(e, v3_len(v3_sub(b->piece[0]->cp[i], cp[i])));
        check(b->npu == 1 && b->npv == 1 && e < 1e-15, "clamped cubic = its Bezier patch");
    }

    /* 3. exact hits lie on the surface (at the knot parameters of the hit) */
    {
        double ku[7] = {0, 0, 0, 1, 2, 2, 2}, kv[9] = {0, 0, 0, 0, 1, 2, 2, 2, 2};
        Vec3 cp[4 * 5];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 5; c++)
                cp[r * 5 + c] = v3(c, ((r + c) % 2) * 1.5, r);
        BsplineDef d = {2, 3, ku, kv, 4, 5, cp};
        Object *o = bspline_new(&a, &d, -1);
        object_prepare(o);
        const Bspline *b = (const Bspline *)o;
        int hits = 0, bad = 0;
        double w = 0;
        for (int k = 0; k < 3000; k++) {
            Vec3 org = v3(rnd() * 8 - 2, 5 + rnd() * 3, rnd() * 8 - 2);
            Vec3 tgt = v3(rnd() * 4, rnd() * 1.5, rnd() * 3);
            Ray r = {org, v3_norm(v3_sub(tgt, org))};
            Hit buf[16];
            HitList hl;
            hitlist_init(&hl, buf, 16);
            int n = object_intersect(o, &r, 0, 1e30, &hl);
            for (int i = 0; i < n; i++) {
                const Hit *h = &hl.hits[i];
                int pi = h->face / b->per, iu = pi / b->npv, iv = pi % b->npv;
                double u = b->pu[iu] + h->u * (b->pu[iu + 1] - b->pu[iu]);
                double v = b->pv[iv] + h->v * (b->pv[iv + 1] - b->pv[iv]);
                Vec3 s = bspline_eval(&d, u, v), p = v3_madd(r.o, r.d, h->t);
                double e = v3_len(v3_sub(s, p));
                w = fmax(w, e);
                if (e > 1e-8)
                    bad++;
                Vec3 nn = object_normal(h, p);
                if (!(fabs(v3_len(nn) - 1) < 1e-9))
                    bad++;
                hits++;
            }
            hitlist_free(&hl);
        }
        check(hits > 1000 && bad == 0, "exact hits on the surface, unit normals");
        printf("hits: %d, worst |S(u,v) - ray(t)| = %.3g\n", hits, w);
    }

    /* 4. bad definitions */
    {
        Vec3 cp[16] = {{0}};
        double dec[8] = {0, 0, 0, 1, 0.5, 1, 1, 1}, rep[8] = {0, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 1},
               empty[8] = {0, 0, 0, 1, 1, 1, 1, 2}, ok[8] = {0, 0, 0, 0, 1, 1, 1, 1};
        char which;
        BsplineDef d = {3, 3, dec, ok, 4, 4, cp};
        check(bspline_check(&d, &which) != NULL && which == 'u', "decreasing knots rejected");
        d.knots_u = ok;
        d.knots_v = rep;
        check(bspline_check(&d, &which) != NULL && which == 'v', "5-fold knot rejected (cubic)");
        d.knots_v = empty;
        check(bspline_check(&d, &which) != NULL && which == 'v', "empty domain rejected");
        d.knots_v = ok;
        check(bspline_check(&d, &which) == NULL, "valid definition accepted");
        d.deg_u = 4;
        check(bspline_check(&d, &which) != NULL, "degree 4 rejected");
        d.deg_u = 3;
        d.rows = 3;
        check(bspline_check(&d, &which) != NULL, "too few rows rejected");
    }

    arena_free(&a);
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
