/* test_uv.c — unit tests of the surface coordinates uv_mapping uses
 * (ObjectClass.uv of sphere, box, torus, mesh, bicubic_patch, and
 * render_hit_uv's fallback for kinds without one).  The expected values
 * are POV-Ray 3.7's, read off 16-bit renders of uv-mapped gradient x and
 * gradient y pigments (so to about 1e-3: the pixel centre's position), and
 * the box layout of the manual's "UV Mapping" figure. */
#include <math.h>
#include <stdio.h>

#include "render/render.h"
#include "scene/scene.h"
#include "shapes/bicubic.h"
#include "shapes/mesh.h"
#include "shapes/shapes.h"

#include "check.h"

/* (u, v) where the ray from o along d first meets object ob; false if it
 * misses. */
static int uv_at(const Object *ob, Vec3 o, Vec3 d, double uv[2])
{
    Hit buf[16];
    HitList hl;
    hitlist_init(&hl, buf, 16);
    Ray r = {o, d};
    int n = object_intersect(ob, &r, 1e-9, 1e30, &hl);
    if (n == 0) {
        hitlist_free(&hl);
        return 0;
    }
    Hit best = hl.hits[0];
    for (int i = 1; i < n; i++)
        if (hl.hits[i].t < best.t)
            best = hl.hits[i];
    hitlist_free(&hl);
    Vec3 q = render_hit_uv(&best, v3_madd(o, d, best.t));
    uv[0] = q.x;
    uv[1] = q.y;
    return 1;
}

static void expect(const Object *ob, Vec3 o, Vec3 d, double eu, double ev, double tol,
                   const char *what)
{
    double uv[2] = {NAN, NAN};
    int hit = uv_at(ob, o, d, uv);
    char b[200];
    snprintf(b, sizeof b, "%s: (%.4f, %.4f), expected (%.4f, %.4f)", what, uv[0], uv[1], eu, ev);
    check(hit && fabs(uv[0] - eu) <= tol && fabs(uv[1] - ev) <= tol, b);
}

/* Front hit (from -z) at screen point (x, y) of an object in the z = 0
 * region. */
static void front(const Object *ob, double x, double y, double eu, double ev, double tol,
                  const char *what)
{
    expect(ob, v3(x, y, -10), v3(0, 0, 1), eu, ev, tol, what);
}

int main(void)
{
    Arena a;
    arena_init(&a);
    const double M = 1.5e-3; /* a measured figure's precision */

    /* Sphere: measured points of the front half (radius 1 at the origin). */
    Object *s = sphere_new(&a, v3(0, 0, 0), 1);
    front(s, 0.01, -0.01, 0.752, 0.497, M, "sphere front centre");
    front(s, 0.41, -0.01, 0.817, 0.497, M, "sphere right of centre");
    front(s, 0.41, 0.39, 0.823, 0.628, M, "sphere upper right");
    front(s, -0.39, -0.41, 0.680, 0.366, M, "sphere lower left");
    /* The same with the centre elsewhere: (u, v) follow the centre. */
    Object *s2 = sphere_new(&a, v3(5, -3, 2), 2);
    expect(s2, v3(5.02, -3.02, -10), v3(0, 0, 1), 0.752, 0.497, M, "moved sphere");
    /* Poles and the seam, from the definition the points fit. */
    expect(s, v3(0, 10, 0), v3(0, -1, 0), 0.0, 1.0, 1e-9, "sphere north pole v = 1");
    expect(s, v3(10, 0, 1e-9), v3(-1, 0, 0), 0.0, 0.5, 1e-6, "sphere +x: u = 0");
    expect(s, v3(0, 0, 10), v3(0, 0, -1), 0.25, 0.5, 1e-9, "sphere back (+z): u = .25");

    /* Torus 2, .8 in the x-z plane, seen from +y (the probe rendered it
     * with its axis towards the camera): object points measured. */
    Object *t = torus_new(&a, 2, 0.8, false);
    expect(t, v3(2.01, 10, 0.01), v3(0, -1, 0), 0.4992, 0.7480, M, "torus top, +x");
    expect(t, v3(2.31, 10, 0.49), v3(0, -1, 0), 0.4667, 0.6754, M, "torus outer side");
    expect(t, v3(1.61, 10, 0.49), v3(0, -1, 0), 0.4530, 0.8149, M, "torus inner side");
    expect(t, v3(0.31, 10, 2.09), v3(0, -1, 0), 0.2734, 0.7275, M, "torus +z");
    expect(t, v3(-1.49, 10, -1.51), v3(0, -1, 0), 0.8739, 0.7258, M, "torus -x -z");
    expect(t, v3(0.09, 10, -2.51), v3(0, -1, 0), 0.7443, 0.6396, M, "torus -z outer");

    /* Box -1..1: face centres and corners of the manual's cross. */
    Object *bx = box_new(&a, v3(-1, -1, -1), v3(1, 1, 1));
    double th = 1.0 / 3.0;
    front(bx, 0, 0, 0.875, 0.5, 1e-9, "box -z face centre");
    front(bx, -0.999999, -0.999999, 1.0, th, 1e-6, "box -z face, -x -y corner");
    expect(bx, v3(0, 0, 10), v3(0, 0, -1), 0.375, 0.5, 1e-9, "box +z face centre");
    expect(bx, v3(-10, 0.5, 0.5), v3(1, 0, 0), 0.1875, th * 1.75, 1e-9, "box -x face");
    expect(bx, v3(10, 0.5, 0.5), v3(-1, 0, 0), 0.5625, th * 1.75, 1e-9, "box +x face");
    expect(bx, v3(0.5, 10, 0.5), v3(0, -1, 0), 0.4375, 2 * th + 0.25 * th, 1e-9, "box +y face");
    expect(bx, v3(0.5, -10, 0.5), v3(0, 1, 0), 0.4375, 0.75 * th, 1e-9, "box -y face");

    /* Mesh: barycentric blend of the uv vectors (mesh2 with uv_indices). */
    Vec3 mv[3] = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}};
    MeshTri mt = {{0, 1, 2}, {-1, -1, -1}, -1};
    double muv[4][2] = {{0.1, 0.2}, {0.9, 0.3}, {0.2, 0.8}, {0.5, 0.5}};
    int32_t mix[1][3] = {{3, 0, 1}};
    MeshUv mu = {(const double(*)[2])muv, 4, mix};
    Object *m = mesh_new_uv(&a, mv, 3, NULL, 0, &mt, 1, NULL, &mu);
    /* At (x, y) the weights are 1 - s - t, s, t with s = (x+1)/2, t = (y+1)/2. */
    front(m, -0.5, -0.5, 0.5 * 0.5 + 0.25 * 0.1 + 0.25 * 0.9, 0.5 * 0.5 + 0.25 * 0.2 + 0.25 * 0.3,
          1e-9, "mesh2 uv_indices blend");
    /* Measured: uv_indices <3,0,1>, near vertex 0 (the probe's point). */
    front(m, -0.79, -0.79, 0.496, 0.450, 2e-2, "mesh2 near vertex 0");
    MeshTri mt2 = {{0, 1, 2}, {-1, -1, -1}, -1};
    Object *m0 = mesh_new(&a, mv, 3, NULL, 0, &mt2, 1, NULL);
    front(m0, -0.5, -0.5, 0, 0, 0, "mesh without uv vectors: (0, 0)");

    /* Bicubic patch: flat square 0..3 in x (second index) and y (first). */
    Vec3 cp[16];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            cp[4 * i + j] = v3(j, i, 0);
    Object *bp = bicubic_new(&a, cp, 1, 0, 3, 3);
    front(bp, 0.3, 2.4, 0.1, 0.8, 1e-9, "patch default uv: (x/3, y/3)");
    double uvc[4][2] = {{0.1, 0.2}, {0.9, 0.1}, {0.8, 0.9}, {0.2, 0.7}};
    bicubic_set_uv(bp, (const double(*)[2])uvc);
    {
        double S = 0.5, T = 0.25;
        double eu = (1 - S) * (1 - T) * 0.1 + S * (1 - T) * 0.9 + S * T * 0.8 + (1 - S) * T * 0.2;
        double ev = (1 - S) * (1 - T) * 0.2 + S * (1 - T) * 0.1 + S * T * 0.9 + (1 - S) * T * 0.7;
        front(bp, 3 * S, 3 * T, eu, ev, 1e-9, "patch uv_vectors: bilinear at a grid point");
    }

    /* No uv of its own: the world x, y (measured on plane, cylinder, disc,
     * triangle), also under a transform. */
    Object *pl = plane_new(&a, v3(0, 0, -1), -3);
    front(pl, 0.3, -2.2, 0.3, -2.2, 1e-9, "plane: world x, y");

    arena_free(&a);
    printf("test_uv: %d checks, %d failures\n", checks, failures);
    return failures != 0;
}
