/* test_polytri.c — unit tests of the flat primitives (src/shapes/polygon.c,
 * triangle.c): triangle hits with hand-derived t and barycentric weights,
 * edges and vertices, parallel and backward rays, smooth_triangle normals,
 * watertightness of a triangle fan (rays aimed at shared edges and the
 * shared vertex never slip through), and polygon sub-polygon rules (hole,
 * even-odd overlap, unclosed list, collinear and non-coplanar points). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene/scene.h"
#include "shapes/polytri.h"

#include "check.h"

static bool near(double a, double b, double e) { return fabs(a - b) <= e; }

static int nhits(const Object *o, Vec3 org, Vec3 dir, Hit *first)
{
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    Ray r = {org, dir};
    int n = object_intersect(o, &r, 0, 1e30, &hl);
    if (n && first)
        *first = hl.hits[0];
    hitlist_free(&hl);
    return n;
}

/* xorshift64: a fixed random sequence so a failure can be replayed. */
static unsigned long long rng = 88172645463325252ULL;
static double urand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static void test_triangle(Arena *a)
{
    Object *t = triangle_new(a, v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    Hit h;
    /* (0.25, 0.25) = 0.5 p0 + 0.25 p1 + 0.25 p2; plane z = 0 one unit away. */
    check(nhits(t, v3(0.25, 0.25, -1), v3(0, 0, 1), &h) == 1 && near(h.t, 1, 1e-15) &&
              near(h.u, 0.25, 1e-15) && near(h.v, 0.25, 1e-15),
          "triangle: interior hit, t = 1, weights (0.5, 0.25, 0.25)");
    check(nhits(t, v3(0.25, 0.25, 1), v3(0, 0, -2), &h) == 1 && near(h.t, 0.5, 1e-15),
          "triangle: from the other side, unnormalised direction (t = 0.5)");
    check(nhits(t, v3(0.6, 0.6, -1), v3(0, 0, 1), NULL) == 0, "triangle: beyond the hypotenuse");
    check(nhits(t, v3(-0.01, 0.5, -1), v3(0, 0, 1), NULL) == 0, "triangle: left of the y edge");
    check(nhits(t, v3(0.5, 0, -1), v3(0, 0, 1), NULL) == 1, "triangle: on an edge counts");
    check(nhits(t, v3(0, 0, -1), v3(0, 0, 1), NULL) == 1, "triangle: on a vertex counts");
    check(nhits(t, v3(0.2, 0.2, 1), v3(1, 0, 0), NULL) == 0, "triangle: parallel ray misses");
    check(nhits(t, v3(0.2, 0.2, 1), v3(0, 0, 1), NULL) == 0, "triangle: behind the origin");
    /* Oblique: from (0,0,-2) toward (0.2,0.3,0): t = 1 along d = (0.2,0.3,2). */
    check(nhits(t, v3(0, 0, -2), v3(0.2, 0.3, 2), &h) == 1 && near(h.t, 1, 1e-15) &&
              near(h.u, 0.2, 1e-15) && near(h.v, 0.3, 1e-15),
          "triangle: oblique ray, weights (0.5, 0.2, 0.3)");
    Vec3 n = object_normal(&h, v3(0.2, 0.3, 0));
    check(near(fabs(n.z), 1, 1e-15), "triangle normal along z");
    check(!object_inside(t, v3(0.2, 0.2, 0)), "a triangle has no inside");

    /* smooth_triangle: normals blended by the weights. */
    Object *s = smooth_triangle_new(a, v3(0, 0, 0), v3(0, 0, -2), v3(1, 0, 0), v3(1, 0, -1),
                                    v3(0, 1, 0), v3(0, 1, -1));
    nhits(s, v3(0, 0, -1), v3(0, 0, 1), &h);
    n = object_normal(&h, v3(0, 0, 0));
    check(near(n.x, 0, 1e-15) && near(n.y, 0, 1e-15) && near(n.z, -1, 1e-15),
          "smooth_triangle at vertex 0: its (normalised) normal");
    nhits(s, v3(0.25, 0.25, -1), v3(0, 0, 1), &h);
    n = object_normal(&h, v3(0.25, 0.25, 0));
    /* 0.5 (0,0,-1) + 0.25 (1,0,-1)/sqrt2 + 0.25 (0,1,-1)/sqrt2, normalised. */
    double c = 0.25 / sqrt(2.0);
    Vec3 w = v3_norm(v3(c, c, -0.5 - 2 * c));
    check(near(n.x, w.x, 1e-14) && near(n.y, w.y, 1e-14) && near(n.z, w.z, 1e-14),
          "smooth_triangle: barycentric blend of unit vertex normals");
}

/* A fan of K triangles around c; rays from random origins aimed exactly
 * at points of the shared edges and at c itself must hit at least one
 * triangle (watertightness).  Two fans: a planar one seen from both sides,
 * and a pyramid (c raised by `lift`, open base) seen from below the middle
 * of its base, so that every ray crosses the surface once from inside: no
 * ray is a silhouette ray, where a miss would be legitimate. */
static void fan_case(Arena *a, double lift, bool both_sides, const char *name)
{
    enum { K = 7, RAYS = 20000 };
    Object *fan[K];
    Vec3 c = v3(0.3, -0.2, lift), rim[K];
    for (int i = 0; i < K; i++) {
        double ang = 2 * M_PI * i / K + 0.1;
        rim[i] = v3(0.3 + 1.7 * cos(ang), -0.2 + 1.3 * sin(ang), 0);
    }
    for (int i = 0; i < K; i++)
        fan[i] = triangle_new(a, c, rim[i], rim[(i + 1) % K]);
    int slipped = 0;
    for (int r = 0; r < RAYS; r++) {
        int e = r % K;
        /* A point on shared edge c -> rim[e] (every 50th ray: c itself). */
        double s = (r % 50 == 0) ? 0.0 : urand();
        Vec3 p = v3_add(c, v3_scale(v3_sub(rim[e], c), s));
        Vec3 o = v3(urand() * 8 - 4, urand() * 8 - 4, -1 - urand() * 5);
        if (both_sides && (r & 1))
            o.z = -o.z;
        if (!both_sides) /* under the base: the ray enters through it */
            o = v3(0.3 + urand() - 0.5, -0.2 + urand() - 0.5, o.z);
        Vec3 d = v3_sub(p, o);
        int total = 0;
        for (int i = 0; i < K; i++)
            total += nhits(fan[i], o, d, NULL);
        if (total == 0)
            printf("slipped: ray %d to edge %d at s = %.17g from (%g, %g, %g)\n", r, e, s, o.x,
                   o.y, o.z);
        slipped += total == 0;
    }
    char msg[128];
    snprintf(msg, sizeof msg, "%s fan: %d rays at shared edges/vertex, %d slipped through", name,
             RAYS, slipped);
    check(slipped == 0, msg);
    printf("%s\n", msg);
}

static void test_fan(Arena *a)
{
    fan_case(a, 0.0, true, "planar");
    fan_case(a, 0.7, false, "pyramid");
}

static void test_polygon(Arena *a)
{
    PolygonStatus st;
    bool unclosed;
    /* Square 0..4 with a square hole 1..3 (two sub-polygons). */
    Vec3 sq[] = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}, {0, 0, 0},
                 {1, 1, 0}, {3, 1, 0}, {3, 3, 0}, {1, 3, 0}, {1, 1, 0}};
    Object *p = polygon_new(a, sq, 10, &st, &unclosed);
    check(p && st == POLYGON_OK && !unclosed, "square with hole built, closed");
    Hit h;
    check(nhits(p, v3(0.5, 2, -3), v3(0, 0, 1), &h) == 1 && near(h.t, 3, 1e-15),
          "ring hit at t = 3");
    check(nhits(p, v3(2, 2, -3), v3(0, 0, 1), NULL) == 0, "hole: no hit");
    check(nhits(p, v3(5, 2, -3), v3(0, 0, 1), NULL) == 0, "outside: no hit");
    check(nhits(p, v3(2, 2, -3), v3(1, 0, 0), NULL) == 0, "parallel: no hit");
    Vec3 n = object_normal(&h, v3(0.5, 2, 0));
    check(near(fabs(n.z), 1, 1e-15), "polygon normal along z");
    check(!object_inside(p, v3(0.5, 2, 0)), "a polygon has no inside");

    /* Two overlapping triangles: the overlap is filled an even number of
     * times, so it is empty.  T1 = (0,0) (4,0) (0,4); T2 = (1,1) (5,1) (1,5). */
    Vec3 ov[] = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 0},
                 {1, 1, 0}, {5, 1, 0}, {1, 5, 0}, {1, 1, 0}};
    p = polygon_new(a, ov, 8, &st, &unclosed);
    check(nhits(p, v3(0.5, 0.5, -1), v3(0, 0, 1), NULL) == 1, "overlap: only T1");
    check(nhits(p, v3(1.5, 1.5, -1), v3(0, 0, 1), NULL) == 0, "overlap: both = empty");
    check(nhits(p, v3(4, 1.5, -1), v3(0, 0, 1), NULL) == 1, "overlap: only T2");

    /* Unclosed list (POV-Ray closes it): a triangle without its repeat. */
    Vec3 un[] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
    p = polygon_new(a, un, 3, &st, &unclosed);
    check(p && st == POLYGON_OK && unclosed, "unclosed list reported");
    check(nhits(p, v3(0.5, 0.5, 1), v3(0, 0, -1), NULL) == 1, "unclosed list closed: hit");

    /* Concave (an arrow head): the notch is outside. */
    Vec3 cc[] = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {2, 1, 0}, {0, 4, 0}};
    p = polygon_new(a, cc, 5, &st, &unclosed);
    check(nhits(p, v3(2, 2, -1), v3(0, 0, 1), NULL) == 0, "concave notch: no hit");
    check(nhits(p, v3(3.5, 2, -1), v3(0, 0, 1), NULL) == 1, "concave arm: hit");

    /* A tilted one: the unit square rotated into the plane x + z = 0. */
    Vec3 tl[] = {{0, 0, 0}, {1, 0, -1}, {1, 1, -1}, {0, 1, 0}, {0, 0, 0}};
    p = polygon_new(a, tl, 5, &st, &unclosed);
    /* Ray along +z at (0.5, 0.5): meets x + z = 0 at z = -0.5, t = 2.5 from z = -3. */
    check(nhits(p, v3(0.5, 0.5, -3), v3(0, 0, 1), &h) == 1 && near(h.t, 2.5, 1e-14),
          "tilted polygon hit at t = 2.5");

    Vec3 col[] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 0, 0}};
    p = polygon_new(a, col, 4, &st, &unclosed);
    check(!p && st == POLYGON_DEGENERATE, "collinear points rejected");
    p = polygon_new(a, col, 2, &st, &unclosed);
    check(!p && st == POLYGON_TOO_FEW, "two points rejected");
    Vec3 np[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1e-6}};
    p = polygon_new(a, np, 4, &st, &unclosed);
    check(p && st == POLYGON_NOT_PLANAR && nhits(p, v3(0.5, 0.5, -1), v3(0, 0, 1), NULL) == 0,
          "non-coplanar points: built but never hit (POV-Ray drops it)");
}

int main(void)
{
    Arena a;
    arena_init(&a);
    test_triangle(&a);
    test_fan(&a);
    test_polygon(&a);
    arena_free(&a);
    printf("test_polytri: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
