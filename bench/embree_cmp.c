/* embree_cmp.c — bench only (make bench, when Embree 3 is installed): the
 * yardstick for povtrace's BVH.  The same N random spheres (default 10^6,
 * centres uniform in [-10,10]^3, radius 0.1, as bench/scenes/spheres_1m.pov)
 * are given to Embree 3 as built-in sphere points and to povtrace as Sphere
 * objects; both build with 2 threads and trace the same W x H primary rays
 * of a pinhole camera at <0,0,-30> on one thread.  Prints build seconds,
 * primary rays per second, hit counts (which must agree to within the
 * float/double difference at silhouettes) and the ratios.  Never linked into
 * povtrace.
 *
 * Usage: embree_cmp [N [W H [RUNS]]] */
#include <embree3/rtcore.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "accel/bvh.h"
#include "scene/scene.h"

#include "bench_util.h"

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return v[n / 2];
}

/* Camera ray through pixel (x, y): image plane at z = -29 spanning 4/3 x 1
 * (POV-Ray's default camera geometry, direction length 1). */
static void camera_ray(int x, int y, int w, int h, float o[3], float d[3])
{
    double sx = ((x + 0.5) / w - 0.5) * (4.0 / 3.0), sy = 0.5 - (y + 0.5) / h;
    double l = sqrt(sx * sx + sy * sy + 1.0);
    o[0] = 0;
    o[1] = 0;
    o[2] = -30;
    d[0] = (float)(sx / l);
    d[1] = (float)(sy / l);
    d[2] = (float)(1.0 / l);
}

int main(int argc, char **argv)
{
    rs = 88172645463325252ull; /* fixed seed */
    int n = argc > 1 ? atoi(argv[1]) : 1000000;
    int w = argc > 3 ? atoi(argv[2]) : 640, h = argc > 3 ? atoi(argv[3]) : 480;
    int runs = argc > 4 ? atoi(argv[4]) : 5;
    if (n < 1 || w < 1 || h < 1 || runs < 1 || runs > 64)
        return 2;
    float *pts = malloc((size_t)n * 4 * sizeof *pts);
    if (!pts)
        return 2;
    for (int i = 0; i < n; i++) {
        pts[4 * i] = (float)(rnd() * 20 - 10);
        pts[4 * i + 1] = (float)(rnd() * 20 - 10);
        pts[4 * i + 2] = (float)(rnd() * 20 - 10);
        pts[4 * i + 3] = 0.1f;
    }
    double eb[64], er[64], pb[64], pr[64];
    long ehits = 0, phits = 0;
    long nrays = (long)w * h;

    RTCDevice dev = rtcNewDevice("threads=2");
    if (!dev) {
        fprintf(stderr, "embree_cmp: rtcNewDevice failed\n");
        return 2;
    }
    for (int run = 0; run < runs; run++) {
        /* Embree: build (geometry setup + commit) and trace. */
        double t0 = now();
        RTCScene sc = rtcNewScene(dev);
        RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        float *v = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                           4 * sizeof(float), (size_t)n);
        for (size_t i = 0; i < 4 * (size_t)n; i++)
            v[i] = pts[i];
        rtcCommitGeometry(g);
        rtcAttachGeometry(sc, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(sc);
        double t1 = now();
        struct RTCIntersectContext ictx;
        rtcInitIntersectContext(&ictx);
        ehits = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                struct RTCRayHit rh;
                float o[3], d[3];
                camera_ray(x, y, w, h, o, d);
                rh.ray.org_x = o[0];
                rh.ray.org_y = o[1];
                rh.ray.org_z = o[2];
                rh.ray.dir_x = d[0];
                rh.ray.dir_y = d[1];
                rh.ray.dir_z = d[2];
                rh.ray.tnear = 0.0f;
                rh.ray.tfar = INFINITY;
                rh.ray.mask = ~0u;
                rh.ray.flags = 0;
                rh.ray.time = 0.0f;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(sc, &ictx, &rh);
                ehits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
            }
        double t2 = now();
        rtcReleaseScene(sc);
        eb[run] = t1 - t0;
        er[run] = nrays / (t2 - t1);

        /* povtrace: Sphere objects in an arena (as the parser makes them),
         * world boxes, BVH; then nearest hits. */
        Arena a;
        arena_init(&a);
        Object **objs = malloc((size_t)n * sizeof *objs);
        if (!objs)
            return 2;
        for (int i = 0; i < n; i++) {
            objs[i] = sphere_new(&a, v3(pts[4 * i], pts[4 * i + 1], pts[4 * i + 2]), pts[4 * i + 3]);
            if (!objs[i])
                return 2;
        }
        double u0 = now();
        for (int i = 0; i < n; i++)
            object_prepare(objs[i]);
        Bvh b;
        if (!bvh_build(&b, objs, n, 2, BVH_AUTO))
            return 2;
        double u1 = now();
        phits = 0;
        BvhCounts tests = {0};
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                float o[3], d[3];
                camera_ray(x, y, w, h, o, d);
                Ray r = {v3(o[0], o[1], o[2]), v3(d[0], d[1], d[2])};
                Hit hit;
                phits += bvh_nearest(&b, &r, 0.0, DBL_MAX, 0, &hit, &tests);
            }
        double u2 = now();
        pb[run] = u1 - u0;
        pr[run] = nrays / (u2 - u1);
        bvh_free(&b);
        free(objs);
        arena_free(&a);
    }
    rtcReleaseDevice(dev);
    double mb_e = median(eb, runs), mr_e = median(er, runs);
    double mb_p = median(pb, runs), mr_p = median(pr, runs);
    printf("embree_cmp: %d spheres, %dx%d primary rays, %d runs (medians; machine shared, noisy)\n",
           n, w, h, runs);
    printf("%-10s %12s %16s %10s\n", "", "build s", "primary Mray/s", "hits");
    printf("%-10s %12.3f %16.3f %10ld\n", "embree3", mb_e, mr_e * 1e-6, ehits);
    printf("%-10s %12.3f %16.3f %10ld\n", "povtrace", mb_p, mr_p * 1e-6, phits);
    printf("ratio povtrace/embree: build time %.2fx, ray throughput %.2fx (goal: build <= 2x, "
           "throughput >= 0.5x)\n",
           mb_p / mb_e, mr_p / mr_e);
    free(pts);
    return 0;
}
