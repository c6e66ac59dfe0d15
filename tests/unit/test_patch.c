/* test_patch.c — unit tests of bicubic_patch (src/shapes/bicubic.c):
 * the surface evaluation against an independent de Casteljau evaluation,
 * the tessellation layout (rays aimed at the centroid of each expected
 * triangle — grid along the first control index for u, diagonal from
 * (u0,v0) to (u1,v1) — hit there with the expected (u, v)), the smooth
 * normal at grid vertices (the true surface normal), and watertightness
 * (rays aimed at every grid vertex and shared-edge point of a strongly
 * bent patch, from random directions, never slip through). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene/scene.h"
#include "shapes/bicubic.h"

static int failures, checks;

static void check(int ok, const char *what)
{
    checks++;
    if (!ok) {
        failures++;
        if (failures < 20)
            printf("FAIL: %s\n", what);
    }
}

static unsigned long long rng = 88172645463325252ull;
static double rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static Vec3 lerp(Vec3 a, Vec3 b, double t) { return v3_add(a, v3_scale(v3_sub(b, a), t)); }

/* de Casteljau on a row of four points. */
static Vec3 casteljau(const Vec3 p[4], double t)
{
    Vec3 a = lerp(p[0], p[1], t), b = lerp(p[1], p[2], t), c = lerp(p[2], p[3], t);
    return lerp(lerp(a, b, t), lerp(b, c, t), t);
}

/* u along the first index: each column j is reduced along i first. */
static Vec3 ref_eval(const Vec3 cp[16], double u, double v)
{
    Vec3 col[4];
    for (int j = 0; j < 4; j++) {
        Vec3 c[4] = {cp[j], cp[4 + j], cp[8 + j], cp[12 + j]};
        col[j] = casteljau(c, u);
    }
    return casteljau(col, v);
}

static int hits(const Object *o, Vec3 org, Vec3 dir, Hit *first)
{
    Hit buf[16];
    HitList hl;
    hitlist_init(&hl, buf, 16);
    Ray r = {org, dir};
    int n = object_intersect(o, &r, 0, 1e30, &hl);
    if (n && first) {
        *first = hl.hits[0];
        for (int i = 1; i < n; i++)
            if (hl.hits[i].t < first->t)
                *first = hl.hits[i];
    }
    hitlist_free(&hl);
    return n;
}

static void bent(Vec3 cp[16])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            cp[4 * i + j] = v3(j, ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 2.5 : 0.3 * i * j - 0.4 * j, i * 1.1);
}

int main(void)
{
    Arena a;
    arena_init(&a);
    Vec3 cp[16];
    bent(cp);
    /* 1. evaluation */
    double worst = 0;
    for (int k = 0; k < 1000; k++) {
        double u = rnd(), v = rnd();
        Vec3 d = v3_sub(bicubic_eval(cp, u, v, NULL, NULL), ref_eval(cp, u, v));
        worst = fmax(worst, v3_len(d));
    }
    check(worst < 1e-12, "bicubic_eval agrees with de Casteljau");
    printf("eval: worst |difference| over 1000 (u,v): %.3g\n", worst);
    /* Derivatives against central differences. */
    double dworst = 0;
    for (int k = 0; k < 200; k++) {
        double u = 0.1 + 0.8 * rnd(), v = 0.1 + 0.8 * rnd(), h = 1e-6;
        Vec3 du, dv;
        bicubic_eval(cp, u, v, &du, &dv);
        Vec3 fu = v3_scale(v3_sub(ref_eval(cp, u + h, v), ref_eval(cp, u - h, v)), 0.5 / h);
        Vec3 fv = v3_scale(v3_sub(ref_eval(cp, u, v + h), ref_eval(cp, u, v - h)), 0.5 / h);
        dworst = fmax(dworst, fmax(v3_len(v3_sub(du, fu)), v3_len(v3_sub(dv, fv))));
    }
    check(dworst < 1e-6, "derivatives agree with central differences");
    printf("derivatives: worst difference %.3g\n", dworst);

    /* 2. layout: u_steps 2, v_steps 3 (4 x 8 cells) */
    int us = 2, vs = 3, nu = 4, nv = 8;
    Object *o = bicubic_new(&a, cp, 1, 0.0, us, vs);
    check(o != NULL, "bicubic_new");
    object_prepare(o);
    int layout_bad = 0, uv_bad = 0;
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++)
            for (int k = 0; k < 2; k++) {
                double pu[3], pv[3];
                pu[0] = (double)i / nu;
                pv[0] = (double)j / nv;
                pu[1] = (double)(i + 1) / nu;
                pv[1] = (double)(j + (k == 0 ? 0 : 1)) / nv;
                pu[2] = (double)(i + (k == 0 ? 1 : 0)) / nu;
                pv[2] = (double)(j + 1) / nv;
                Vec3 c = v3(0, 0, 0);
                double cu = 0, cv = 0;
                for (int m = 0; m < 3; m++) {
                    c = v3_add(c, v3_scale(ref_eval(cp, pu[m], pv[m]), 1.0 / 3));
                    cu += pu[m] / 3;
                    cv += pv[m] / 3;
                }
                /* Aim from above along a slightly tilted direction. */
                Vec3 dir = v3_norm(v3(0.05, -1, 0.03));
                Vec3 org = v3_sub(c, v3_scale(dir, 10));
                Hit h = {0}; /* set by hits() or below; GCC -O3 could not tell */
                int n = hits(o, org, dir, &h);
                Vec3 p = v3_madd(org, dir, n ? h.t : 0);
                /* The nearest hit may be another fold of the patch in front:
                 * only judge rays whose nearest hit is this triangle. */
                if (!n || v3_len(v3_sub(p, c)) > 1e-9) {
                    Hit buf[16];
                    HitList hl;
                    hitlist_init(&hl, buf, 16);
                    Ray r = {org, dir};
                    int nn = object_intersect(o, &r, 0, 1e30, &hl);
                    int found = 0;
                    for (int q = 0; q < nn; q++) {
                        Vec3 pq = v3_madd(org, dir, hl.hits[q].t);
                        if (v3_len(v3_sub(pq, c)) < 1e-9) {
                            found = 1;
                            h = hl.hits[q];
                        }
                    }
                    hitlist_free(&hl);
                    if (!found) {
                        layout_bad++;
                        continue;
                    }
                }
                if (fabs(h.u - cu) > 1e-9 || fabs(h.v - cv) > 1e-9)
                    uv_bad++;
            }
    check(layout_bad == 0, "every expected triangle is hit at its centroid");
    check(uv_bad == 0, "hit (u,v) is the parameter centroid");
    printf("layout: %d of %d triangle centroids missed, %d wrong (u,v)\n", layout_bad,
           2 * nu * nv, uv_bad);

    /* 3. normals at grid vertices = the true surface normal */
    const Bicubic *b = (const Bicubic *)o;
    double nworst = 0;
    for (int i = 1; i < nu; i++)
        for (int j = 1; j < nv; j++) {
            double u = (double)i / nu, v = (double)j / nv;
            Vec3 du, dv;
            bicubic_eval(cp, u, v, &du, &dv);
            Vec3 n = v3_norm(v3_cross(du, dv));
            /* A hit a hair from the vertex inside the piece whose (u0,v0)
             * corner it is, triangle 0. */
            int pc = -1;
            for (int k = 0; k < b->npiece; k++)
                if (b->piece[k].u0 == u && b->piece[k].v0 == v)
                    pc = k;
            check(pc >= 0, "every grid vertex is a piece corner");
            Hit h = {1, o, 2 * pc + 0, u + 1e-9, v + 1e-10};
            Vec3 got = v3_norm(b->base.cls->normal(o, v3(0, 0, 0), &h));
            nworst = fmax(nworst, v3_len(v3_sub(got, n)));
        }
    check(nworst < 1e-6, "vertex normals are the surface normals");
    printf("normals: worst difference at grid vertices %.3g\n", nworst);

    /* 4. watertightness at grid vertices and shared edges */
    Object *w = bicubic_new(&a, cp, 0, 0.0, 3, 3);
    object_prepare(w);
    int rays = 0, slips = 0;
    for (int i = 0; i <= 8; i++)
        for (int j = 0; j <= 8; j++)
            for (int e = 0; e < 3; e++) {
                double u = i / 8.0 + (e == 1 ? 1 / 16.0 : 0), v = j / 8.0 + (e == 2 ? 1 / 16.0 : 0);
                if (u > 1 || v > 1 || i == 0 || j == 0 || (e == 0 && (i == 8 || j == 8)))
                    continue; /* interior vertices and edges only */
                if ((e == 1 && j == 8) || (e == 2 && i == 8))
                    continue;
                /* Edge midpoints: the midpoint of the tessellated edge. */
                Vec3 target;
                if (e == 0)
                    target = ref_eval(cp, u, v);
                else if (e == 1)
                    target = lerp(ref_eval(cp, i / 8.0, v), ref_eval(cp, (i + 1) / 8.0, v), 0.5);
                else
                    target = lerp(ref_eval(cp, u, j / 8.0), ref_eval(cp, u, (j + 1) / 8.0), 0.5);
                Vec3 du, dv;
                bicubic_eval(cp, u, v, &du, &dv);
                Vec3 sn = v3_norm(v3_cross(du, dv));
                for (int k = 0; k < 40; k++) {
                    Vec3 dir = v3_norm(v3(rnd() - 0.5, -1, rnd() - 0.5));
                    /* Near edge-on, a ray may pass the fold between two
                     * triangles: keep rays that cross the surface. */
                    if (fabs(v3_dot(dir, sn)) < 0.1)
                        continue;
                    Vec3 org = v3_sub(target, v3_scale(dir, 7));
                    rays++;
                    if (!hits(w, org, dir, NULL))
                        slips++;
                }
            }
    check(slips == 0, "no ray through a shared vertex or edge slips through");
    printf("watertight: %d rays at shared vertices/edges, %d slipped\n", rays, slips);

    /* 5. exact mode: hits lie on the ray and the true surface; every hit of
     * a dense tessellation (u_steps = v_steps = 8) away from silhouettes
     * has an exact hit near it. */
    Object *ex = bicubic_new(&a, cp, 1, 0.0, 0, 0);
    bicubic_set_exact(ex);
    object_prepare(ex);
    Object *dense = bicubic_new(&a, cp, 1, 0.0, 8, 8);
    object_prepare(dense);
    int exact_hits = 0, off_ray = 0, missed = 0, judged = 0;
    double worst_off = 0;
    for (int k = 0; k < 20000; k++) {
        Vec3 target = v3(rnd() * 3.4 - 0.2, rnd() * 2.5 - 0.5, rnd() * 3.6 - 0.1);
        Vec3 org = v3(rnd() * 12 - 4.5, 6 + rnd() * 3, rnd() * 12 - 4.5);
        if (k % 3 == 0)
            org.y = rnd() * 3 - 1; /* low rays: many grazing the folds */
        Ray r = {org, v3_norm(v3_sub(target, org))};
        Hit eb[32], db[32];
        HitList el, dl;
        hitlist_init(&el, eb, 32);
        hitlist_init(&dl, db, 32);
        int ne = object_intersect(ex, &r, 1e-9, 1e30, &el);
        int nd = object_intersect(dense, &r, 1e-9, 1e30, &dl);
        exact_hits += ne;
        for (int i = 0; i < ne; i++) {
            Vec3 s = ref_eval(cp, el.hits[i].u, el.hits[i].v);
            Vec3 p = v3_madd(r.o, r.d, el.hits[i].t);
            double off = v3_len(v3_sub(s, p));
            worst_off = fmax(worst_off, off);
            if (off > 1e-8)
                off_ray++;
        }
        for (int i = 0; i < nd; i++) {
            Vec3 du, dv;
            bicubic_eval(cp, dl.hits[i].u, dl.hits[i].v, &du, &dv);
            Vec3 n = v3_norm(v3_cross(du, dv));
            if (fabs(v3_dot(n, r.d)) < 0.1)
                continue; /* near a silhouette the tessellation itself is off */
            judged++;
            int found = 0;
            for (int j = 0; j < ne; j++)
                if (fabs(el.hits[j].t - dl.hits[i].t) < 2e-3)
                    found = 1;
            if (!found) {
                missed++;
                printf("miss: t %.9g u %.9g v %.9g cos %.3g, exact hits %d:", dl.hits[i].t,
                       dl.hits[i].u, dl.hits[i].v, v3_dot(n, r.d), ne);
                for (int j = 0; j < ne; j++)
                    printf(" (t %.9g u %.6g v %.6g)", el.hits[j].t, el.hits[j].u, el.hits[j].v);
                printf("\n");
            }
        }
        hitlist_free(&el);
        hitlist_free(&dl);
    }
    check(off_ray == 0, "exact hits lie on the surface at their (u,v)");
    check(missed == 0, "exact mode misses no hit of the dense tessellation");
    printf("exact: 20000 rays, %d hits, worst |S(u,v) - ray(t)| %.3g; %d dense-tessellation "
           "hits judged, %d without an exact hit\n",
           exact_hits, worst_off, judged, missed);

    arena_free(&a);
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
