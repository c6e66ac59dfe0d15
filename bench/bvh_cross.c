/* bvh_cross.c — bench only: where a BVH starts to beat the plain object
 * list.  For n = 1..48 random spheres (radius 0.3..1, centres in a 10-unit
 * cube, seen by camera-like rays from outside) and for n boxes, times
 * 200k nearest-hit queries through the plain list and through the tree, medians of 5 runs, and prints ns per ray for both and the smallest
 * n from which the tree stays faster (BVH_MIN_OBJECTS in src/accel/bvh.h
 * is set from this). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "accel/bvh.h"
#include "scene/scene.h"

#define RAYS 200000
#define RUNS 5

#include "bench_util.h"

/* Median ns per nearest-hit query over the fixed ray set. */
static double time_queries(const Bvh *b, const Ray *rays)
{
    double t[RUNS];
    for (int k = 0; k < RUNS; k++) {
        BvhCounts tests = {0};
        long hits = 0;
        double t0 = now();
        for (int i = 0; i < RAYS; i++) {
            Hit h;
            hits += bvh_nearest(b, &rays[i], 1e-9, DBL_MAX, 0, &h, &tests);
        }
        t[k] = (now() - t0) * 1e9 / RAYS + (hits < 0); /* keep hits live */
    }
    qsort(t, RUNS, sizeof *t, cmp_d);
    return t[RUNS / 2];
}

int main(void)
{
    rs = 0x2545F4914F6CDD1Dull; /* fixed seed */
    Ray *rays = malloc(RAYS * sizeof *rays);
    if (!rays)
        return 2;
    for (int i = 0; i < RAYS; i++) {
        Vec3 o = v3(rnd() * 4 - 2, rnd() * 4 - 2, -20);
        Vec3 tgt = v3(rnd() * 12 - 6, rnd() * 12 - 6, 0);
        rays[i].o = o;
        rays[i].d = v3_norm(v3_sub(tgt, o));
    }
    printf("bvh_cross: ns per nearest-hit query, %d rays, median of %d (shared machine: noisy)\n",
           RAYS, RUNS);
    printf("%4s %12s %12s %12s %12s\n", "n", "sph list", "sph tree", "box list", "box tree");
    int cross[2] = {-1, -1};
    for (int n = 1; n <= 48; n += (n < 16 ? 1 : 8)) {
        double res[4];
        for (int kind = 0; kind < 2; kind++) {
            Arena a;
            arena_init(&a);
            Object **objs = malloc((size_t)n * sizeof *objs);
            for (int i = 0; i < n; i++) {
                Vec3 c = v3(rnd() * 10 - 5, rnd() * 10 - 5, rnd() * 10 - 5);
                double r = 0.3 + 0.7 * rnd();
                objs[i] = kind == 0 ? sphere_new(&a, c, r)
                                    : box_new(&a, v3_sub(c, v3(r, r, r)), v3_add(c, v3(r, r, r)));
                object_prepare(objs[i]);
            }
            Bvh flat, tree;
            if (!bvh_build(&flat, objs, n, 1, BVH_FORCE_LIST))
                return 2;
            if (!bvh_build(&tree, objs, n, 1, BVH_FORCE_TREE))
                return 2;
            res[2 * kind] = time_queries(&flat, rays);
            res[2 * kind + 1] = time_queries(&tree, rays);
            if (res[2 * kind + 1] >= res[2 * kind])
                cross[kind] = -1;
            else if (cross[kind] < 0)
                cross[kind] = n;
            bvh_free(&flat);
            bvh_free(&tree);
            free(objs);
            arena_free(&a);
        }
        printf("%4d %12.1f %12.1f %12.1f %12.1f\n", n, res[0], res[1], res[2], res[3]);
    }
    printf("tree faster from n >= %d (spheres), %d (boxes); BVH_MIN_OBJECTS = %d\n", cross[0],
           cross[1], BVH_MIN_OBJECTS);
    free(rays);
    return 0;
}
