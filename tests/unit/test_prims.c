/* test_prims.c — tests stage: the cylinder, cone, torus and disc primitives
 * (src/shapes): hits, normals, inside, open ends, a cone's zero-radius tip,
 * tangent rays, rays along the axis, far and scaled rays, bounds.
 * Expected values are worked out by hand from the geometry in each case's
 * comment (axis-aligned rays, so the crossings are where a coordinate
 * reaches a radius).
 *
 * With arguments `--pov K FILE.ppm` it instead compares the silhouette of
 * scene K of pov_scenes[] with POV-Ray's render of the same object
 * (tests/unit/prims_pov.sh makes the render): same orthographic camera,
 * one ray per pixel centre. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/arena.h"
#include "shapes/shapes.h"

static int failures, checks;

#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        checks++;                                                                                  \
        if (!(cond)) {                                                                             \
            failures++;                                                                            \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                                            \
            printf(__VA_ARGS__);                                                                   \
            printf("\n");                                                                          \
        }                                                                                          \
    } while (0)

static Arena arena;

/* All hits of o along o + t d, t in (tmin, inf), sorted; returns count. */
static int hits(const Object *o, Vec3 org, Vec3 dir, double tmin, Hit *h, int cap)
{
    Hit buf[16];
    HitList l;
    hitlist_init(&l, buf, 16);
    Ray r = {org, dir};
    object_intersect(o, &r, tmin, INFINITY, &l);
    int n = l.n < cap ? l.n : cap;
    for (int i = 0; i < n; i++)
        h[i] = l.hits[i];
    hitlist_free(&l);
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && h[j].t < h[j - 1].t; j--) {
            Hit t = h[j];
            h[j] = h[j - 1];
            h[j - 1] = t;
        }
    return n;
}

/* Compare the sorted hit parameters with want[] (relative tolerance tol)
 * and, if wn != NULL, the unit normals with wn[] (angle tolerance 1e-12). */
static void expect(const char *what, const Object *o, Vec3 org, Vec3 dir, double tmin, int nwant,
                   const double *want, const Vec3 *wn, double tol)
{
    Hit h[16];
    int n = hits(o, org, dir, tmin, h, 16);
    int ok = n == nwant;
    double worst = 0, worst_n = 0;
    for (int i = 0; ok && i < n; i++) {
        double e = fabs(h[i].t - want[i]) / fabs(want[i]);
        worst = fmax(worst, e);
        ok = e <= tol;
        if (wn) {
            Vec3 nn = object_normal(&h[i], v3_madd(org, dir, h[i].t));
            Vec3 w = v3_norm(wn[i]);
            double ang = atan2(v3_len(v3_cross(nn, w)), v3_dot(nn, w));
            worst_n = fmax(worst_n, ang);
            ok = ok && ang <= 1e-12;
        }
    }
    CHECK(ok, "%s: %d hits (want %d), worst |dt|/t %.3g, worst normal angle %.3g", what, n, nwant,
          worst, worst_n);
    if (!ok)
        for (int i = 0; i < n; i++)
            printf("    hit %d: t=%.17g face=%d\n", i, h[i].t, h[i].face);
}

static void test_cylinder(void)
{
    /* y axis, y in [-1, 1], radius 1. */
    Object *c = cylinder_new(&arena, v3(0, -1, 0), v3(0, 1, 0), 1, false);
    Object *co = cylinder_new(&arena, v3(0, -1, 0), v3(0, 1, 0), 1, true);
    /* Across: x from -5 with d = 2x: x = -1 at t = 2, x = 1 at t = 3. */
    const double t1[] = {2, 3};
    const Vec3 n1[] = {{-1, 0, 0}, {1, 0, 0}};
    expect("cylinder across (non-unit d)", c, v3(-5, 0, 0), v3(2, 0, 0), 0, 2, t1, n1, 1e-15);
    expect("open cylinder across", co, v3(-5, 0, 0), v3(2, 0, 0), 0, 2, t1, n1, 1e-15);
    /* Along the axis (x = 0.5): caps y = -1 at t = 4, y = 1 at t = 6. */
    const double t2[] = {4, 6};
    const Vec3 n2[] = {{0, -1, 0}, {0, 1, 0}};
    expect("cylinder along axis", c, v3(0.5, -5, 0), v3(0, 1, 0), 0, 2, t2, n2, 1e-15);
    expect("cylinder on the axis", c, v3(0, -5, 0), v3(0, 1, 0), 0, 2, t2, n2, 1e-15);
    expect("open cylinder along axis: no hit", co, v3(0.5, -5, 0), v3(0, 1, 0), 0, 0, NULL, NULL, 0);
    /* Up through the bottom opening: o = (0,-3,0), d = (1,3,0): bottom cap
     * y = -1 at t = 2/3 (x = 2/3 < 1), wall x = 1 at t = 1 (y = 0). */
    const double t3[] = {2.0 / 3.0, 1};
    const Vec3 n3[] = {{0, -1, 0}, {1, 0, 0}};
    expect("cylinder cap then wall", c, v3(0, -3, 0), v3(1, 3, 0), 0, 2, t3, n3, 1e-15);
    expect("open cylinder: wall only", co, v3(0, -3, 0), v3(1, 3, 0), 0, 1, t3 + 1, n3 + 1, 1e-15);
    /* From inside: only the exit. */
    const double t4[] = {1};
    expect("cylinder from inside", c, v3(0, 0, 0), v3(1, 0, 0), 0, 1, t4, n1 + 1, 1e-15);
    /* Tangent: z = 1 line touches x^2 + z^2 = 1 at x = 0: 0 or 2 hits at t = 5. */
    Hit h[8];
    int n = hits(c, v3(-5, 0, 1), v3(1, 0, 0), 0, h, 8);
    CHECK(n == 0 || (n == 2 && fabs(h[0].t - 5) < 1e-7 && fabs(h[1].t - 5) < 1e-7),
          "cylinder tangent: %d hits", n);
    /* Miss beside, miss beyond the ends. */
    CHECK(hits(c, v3(-5, 0, 1.01), v3(1, 0, 0), 0, h, 8) == 0, "cylinder miss beside");
    CHECK(hits(c, v3(-5, 1.5, 0), v3(1, 0, 0), 0, h, 8) == 0, "cylinder miss beyond cap");
    /* Inside: the solid, open or not (POV-Ray 3.7 renders an open
     * cylinder's CSG inside as the closed one's). */
    CHECK(object_inside(c, v3(0, 0, 0)) && object_inside(co, v3(0.5, 0.5, 0)), "cylinder inside");
    CHECK(!object_inside(c, v3(0, 1.5, 0)) && !object_inside(co, v3(1.5, 0, 0)), "cylinder outside");
    /* Bounds of a slanted cylinder: every hit point inside. */
    Object *s = cylinder_new(&arena, v3(1, 2, 3), v3(-2, 0, 4), 0.7, false);
    BBox b = s->cls->bounds(s);
    int outside = 0, tested = 0;
    srand(7);
    for (int i = 0; i < 2000; i++) {
        Vec3 org = v3(rand() % 200 / 10.0 - 10, rand() % 200 / 10.0 - 10, rand() % 200 / 10.0 - 10);
        Vec3 tgt = v3(-0.5 + rand() % 100 / 100.0, 1 + rand() % 100 / 100.0, 3.5);
        int k = hits(s, org, v3_sub(tgt, org), 0, h, 8);
        for (int j = 0; j < k; j++, tested++) {
            Vec3 p = v3_madd(org, v3_sub(tgt, org), h[j].t);
            outside += p.x < b.lo.x - 1e-12 || p.y < b.lo.y - 1e-12 || p.z < b.lo.z - 1e-12 ||
                       p.x > b.hi.x + 1e-12 || p.y > b.hi.y + 1e-12 || p.z > b.hi.z + 1e-12;
        }
    }
    CHECK(tested > 500 && outside == 0, "slanted cylinder bounds: %d of %d hits outside", outside, tested);
    /* Degenerate (base == cap): never hit. */
    Object *dg = cylinder_new(&arena, v3(0, 0, 0), v3(0, 0, 0), 1, false);
    CHECK(hits(dg, v3(-5, 0, 0), v3(1, 0, 0), 0, h, 8) == 0, "degenerate cylinder");
}

static void test_cone(void)
{
    /* y in [0, 2], base radius 1, tip (radius 0) at y = 2: rho(y) = 1 - y/2. */
    Object *c = cone_new(&arena, v3(0, 0, 0), 1, v3(0, 2, 0), 0, false);
    /* At y = 1, rho = 0.5: x = -0.5 at t = 4.5, x = 0.5 at t = 5.5; the
     * normal is the radial direction tilted by -k u, k = -1/2. */
    const double t1[] = {4.5, 5.5};
    const Vec3 n1[] = {{-1, 0.5, 0}, {1, 0.5, 0}};
    expect("cone across", c, v3(-5, 1, 0), v3(1, 0, 0), 0, 2, t1, n1, 1e-15);
    /* The same with base radius 0 at the base: rho = y/2, at y = 1 0.5 too. */
    Object *c0 = cone_new(&arena, v3(0, 0, 0), 0, v3(0, 2, 0), 1, false);
    const Vec3 n0[] = {{-1, -0.5, 0}, {1, -0.5, 0}};
    expect("cone with zero base radius", c0, v3(-5, 1, 0), v3(1, 0, 0), 0, 2, t1, n0, 1e-15);
    /* Down the axis from y = 5: the tip at t = 3 (a double root of the wall
     * at the apex: 1 or 2 hits there), the base cap at t = 5. */
    Hit h[8];
    int n = hits(c, v3(0, 5, 0), v3(0, -1, 0), 0, h, 8);
    int tip = 0, cap = 0;
    for (int i = 0; i < n; i++) {
        tip += fabs(h[i].t - 3) < 1e-12;
        cap += fabs(h[i].t - 5) < 1e-15 && h[i].face == CYL_FACE_BASE;
    }
    CHECK(tip >= 1 && cap == 1 && tip + cap == n, "cone along the axis through the tip: %d hits", n);
    Vec3 nc = object_normal(&h[n - 1], v3(0, 0, 0));
    CHECK(fabs(nc.y + 1) < 1e-15, "cone base cap normal -y");
    /* Open cone along the axis: the tip only. */
    Object *co = cone_new(&arena, v3(0, 0, 0), 1, v3(0, 2, 0), 0.5, true);
    CHECK(hits(co, v3(0.1, 5, 0), v3(0, -1, 0), 0, h, 8) == 0, "open cone along the axis: no hit");
    /* Truncated closed cone r 1 -> 0.5 along axis: caps at t = 3 and t = 5. */
    Object *ct = cone_new(&arena, v3(0, 0, 0), 1, v3(0, 2, 0), 0.5, false);
    const double t2[] = {3, 5};
    const Vec3 n2[] = {{0, 1, 0}, {0, -1, 0}};
    expect("truncated cone along axis", ct, v3(0.1, 5, 0), v3(0, -1, 0), 0, 2, t2, n2, 1e-15);
    /* Along a generator direction (A = 0): ray parallel to the wall line
     * x = 1 - y/2 offset inward: o = (0.5,-1,0) + s(-1,2,0)... one wall hit. */
    n = hits(c, v3(0.5, -1, 0), v3(-1, 2, 0), 0, h, 8);
    CHECK(n == 2, "cone ray parallel to a generator: %d hits (base cap + wall)", n);
    /* Inside. */
    CHECK(object_inside(c, v3(0, 1, 0)) && object_inside(c, v3(0.4, 1, 0)), "cone inside");
    CHECK(!object_inside(c, v3(0.6, 1, 0)) && !object_inside(c, v3(0, 2.5, 0)) &&
              !object_inside(c, v3(0, -0.1, 0)),
          "cone outside");
    CHECK(object_inside(co, v3(0, 1, 0)), "open cone has the solid's inside");
    BBox b = c->cls->bounds(c);
    CHECK(b.lo.x == -1 && b.hi.x == 1 && b.lo.y == 0 && b.hi.y == 2 && b.lo.z == -1 && b.hi.z == 1,
          "cone bounds");
}

static void test_torus(void)
{
    for (int st = 0; st < 2; st++) {
        char what[128];
        const char *m = st ? "sturm" : "closed";
        /* R = 2, r = 0.5: along x at y = 0 crossings x = -2.5, -1.5, 1.5, 2.5. */
        Object *t = torus_new(&arena, 2, 0.5, st);
        const double t1[] = {2.5, 3.5, 6.5, 7.5};
        const Vec3 n1[] = {{-1, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {1, 0, 0}};
        snprintf(what, sizeof what, "%s torus across", m);
        expect(what, t, v3(-5, 0, 0), v3(1, 0, 0), 0, 4, t1, n1, 1e-14);
        snprintf(what, sizeof what, "%s torus across, tmin 3", m);
        expect(what, t, v3(-5, 0, 0), v3(1, 0, 0), 3, 3, t1 + 1, n1 + 1, 1e-14);
        /* Down through the tube at x = 2: y = 0.5 at t = 4.5, -0.5 at 5.5. */
        const double t2[] = {4.5, 5.5};
        const Vec3 n2[] = {{0, 1, 0}, {0, -1, 0}};
        snprintf(what, sizeof what, "%s torus through the tube", m);
        const double t2s[] = {1.5, 5.5 / 3}; /* d = -3y: a third of the above */
        expect(what, t, v3(2, 5, 0), v3(0, -3, 0), 0, 2, t2s, n2, 1e-14);
        expect(what, t, v3(2, 5, 0), v3(0, -1, 0), 0, 2, t2, n2, 1e-14);
        /* Along the y axis through the hole: nothing. */
        Hit h[8];
        CHECK(hits(t, v3(0, -5, 0), v3(0, 1, 0), 0, h, 8) == 0, "%s torus axis ray", m);
        /* Tangent over the top of the tube (y = 0.5): double roots at x = +-2
         * (t = 3, 7); any count 0..4, each within sqrt(eps) of them. */
        int n = hits(t, v3(-5, 0.5, 0), v3(1, 0, 0), 0, h, 8), near = 0;
        for (int i = 0; i < n; i++)
            near += fabs(h[i].t - 3) < 1e-6 || fabs(h[i].t - 7) < 1e-6;
        CHECK(near == n && n <= 4, "%s torus tangent: %d hits, %d near the tangent points", m, n, near);
        /* Thin torus R = 1, r = 1e-3 (ratio 1e-3). */
        Object *th = torus_new(&arena, 1, 1e-3, st);
        const double t3[] = {5 - 1.001, 5 - 0.999, 5 + 0.999, 5 + 1.001};
        snprintf(what, sizeof what, "%s thin torus 1e-3", m);
        expect(what, th, v3(-5, 0, 0), v3(1, 0, 0), 0, 4, t3, n1, 1e-13);
        Object *th2 = torus_new(&arena, 1, 1e-6, st);
        const double t4[] = {5 - 1.000001, 5 - 0.999999, 5 + 0.999999, 5 + 1.000001};
        snprintf(what, sizeof what, "%s thin torus 1e-6", m);
        expect(what, th2, v3(-5, 0, 0), v3(1, 0, 0), 0, 4, t4, n1, 1e-12);
        /* Huge (x 1e4) and tiny (x 1e-4) versions of the first case. */
        Object *hg = torus_new(&arena, 2e4, 0.5e4, st);
        const double t5[] = {2.5e4, 3.5e4, 6.5e4, 7.5e4};
        snprintf(what, sizeof what, "%s torus x1e4", m);
        expect(what, hg, v3(-5e4, 0, 0), v3(1, 0, 0), 0, 4, t5, n1, 1e-14);
        Object *tn = torus_new(&arena, 2e-4, 0.5e-4, st);
        const double t6[] = {2.5e-4, 3.5e-4, 6.5e-4, 7.5e-4};
        snprintf(what, sizeof what, "%s torus x1e-4", m);
        expect(what, tn, v3(-5e-4, 0, 0), v3(1, 0, 0), 0, 4, t6, n1, 1e-12);
        /* From 1e6 away. */
        const double t7[] = {1e6 - 2.5, 1e6 - 1.5, 1e6 + 1.5, 1e6 + 2.5};
        snprintf(what, sizeof what, "%s torus from 1e6", m);
        expect(what, t, v3(-1e6, 0, 0), v3(1, 0, 0), 0, 4, t7, n1, 1e-15);
        CHECK(object_inside(t, v3(2, 0, 0)) && object_inside(t, v3(0, 0.4, -2)), "%s torus inside", m);
        CHECK(!object_inside(t, v3(0, 0, 0)) && !object_inside(t, v3(2, 0.6, 0)), "%s torus outside", m);
        BBox b = t->cls->bounds(t);
        CHECK(b.lo.x == -2.5 && b.hi.y == 0.5 && b.hi.z == 2.5, "%s torus bounds", m);
    }
}

static void test_disc(void)
{
    /* Centre (0,1,0), normal 2y (stored unit), radius 2, hole 0.5. */
    Object *d = disc_new(&arena, v3(0, 1, 0), v3(0, 2, 0), 2, 0.5);
    const double t1[] = {2};
    const Vec3 n1[] = {{0, 1, 0}};
    expect("disc hit (d = -2y)", d, v3(1, 5, 0), v3(0, -2, 0), 0, 1, t1, n1, 1e-15);
    Hit h[4];
    CHECK(hits(d, v3(0.2, 5, 0), v3(0, -1, 0), 0, h, 4) == 0, "disc hole");
    CHECK(hits(d, v3(2.1, 5, 0), v3(0, -1, 0), 0, h, 4) == 0, "disc beyond radius");
    CHECK(hits(d, v3(-5, 1, 0), v3(1, 0, 0), 0, h, 4) == 0, "ray in the disc's plane");
    CHECK(hits(d, v3(1, -5, 0), v3(0, -1, 0), 0, h, 4) == 0, "disc behind the ray");
    /* Inside: the half-space below (behind the normal), any distance. */
    CHECK(object_inside(d, v3(5, 0, 0)) && !object_inside(d, v3(0, 2, 0)), "disc inside");
    BBox b = d->cls->bounds(d);
    CHECK(b.lo.x == -2 && b.hi.x == 2 && b.lo.y == 1 && b.hi.y == 1 && b.hi.z == 2, "disc bounds");
}

/* ---- silhouettes against POV-Ray ------------------------------------------ */

/* Objects in POV-Ray syntax and the same built here; the script reads the
 * POV-Ray text with --list. */
static const char *const pov_scenes[] = {
    "cylinder { <-1,-1,0.5>, <1,1.2,-0.3>, 0.6 }",
    "cylinder { <-1,-1,0.5>, <1,1.2,-0.3>, 0.6 open }",
    "cone { <-1.5,-1,0>, 1.0, <1,1,0.5>, 0.2 }",
    "cone { <0,-1,0>, 0, <0,1.2,0>, 1 }",
    "torus { 1.2, 0.4 rotate <60,20,0> }",
    "torus { 1.2, 0.4 sturm rotate <60,20,0> }",
    "torus { 1.5, 0.01 rotate <80,0,0> }",
    "disc { <0,0,0>, <0.3,0.5,-1>, 1.5, 0.6 }",
};
#define N_POV_SCENES ((int)(sizeof pov_scenes / sizeof pov_scenes[0]))

static Object *pov_object(int k)
{
    static Transform rot[3];
    Object *o = NULL;
    switch (k) {
    case 0: return cylinder_new(&arena, v3(-1, -1, 0.5), v3(1, 1.2, -0.3), 0.6, false);
    case 1: return cylinder_new(&arena, v3(-1, -1, 0.5), v3(1, 1.2, -0.3), 0.6, true);
    case 2: return cone_new(&arena, v3(-1.5, -1, 0), 1.0, v3(1, 1, 0.5), 0.2, false);
    case 3: return cone_new(&arena, v3(0, -1, 0), 0, v3(0, 1.2, 0), 1, false);
    case 4:
    case 5:
        o = torus_new(&arena, 1.2, 0.4, k == 5);
        transform_rotate(&rot[k - 4], v3(60, 20, 0));
        o->trans = &rot[k - 4];
        return o;
    case 6:
        o = torus_new(&arena, 1.5, 0.01, false);
        transform_rotate(&rot[2], v3(80, 0, 0));
        o->trans = &rot[2];
        return o;
    default: return disc_new(&arena, v3(0, 0, 0), v3(0.3, 0.5, -1), 1.5, 0.6);
    }
}

/* Read a binary PPM's first channel (8 or 16 bit); NULL on error. */
static unsigned char *read_ppm(const char *path, int *w, int *h)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    int vals[3], nv = 0, c;
    if (fgetc(f) != 'P' || fgetc(f) != '6') {
        fclose(f);
        return NULL;
    }
    while (nv < 3 && (c = fgetc(f)) != EOF) {
        if (c == '#') {
            while ((c = fgetc(f)) != EOF && c != '\n')
                ;
        } else if (c >= '0' && c <= '9') {
            ungetc(c, f);
            if (fscanf(f, "%d", &vals[nv]) != 1)
                break;
            nv++;
        }
    }
    fgetc(f); /* the one whitespace byte after maxval */
    if (nv < 3 || vals[0] <= 0 || vals[1] <= 0) {
        fclose(f);
        return NULL;
    }
    *w = vals[0];
    *h = vals[1];
    int bpp = vals[2] > 255 ? 6 : 3;
    unsigned char *px = malloc((size_t)*w * *h), *row = malloc((size_t)*w * bpp);
    for (int j = 0; px && row && j < *h; j++) {
        if (fread(row, bpp, *w, f) != (size_t)*w) {
            free(px);
            px = NULL;
            break;
        }
        for (int i = 0; i < *w; i++)
            px[j * *w + i] = row[i * bpp];
    }
    free(row);
    fclose(f);
    return px;
}

/* Compare with POV-Ray's render: camera { orthographic location <0,0,-10>
 * direction z right 4*x up 4*y }, the object white with ambient 1 on black.
 * Pass: every pixel that differs lies on povtrace's silhouette (a
 * neighbour has the other value: a ray within a pixel of tangency, where
 * POV-Ray's absolute tolerances and ours decide differently), and at most
 * 1% of the object's pixels differ. */
static int pov_compare(int k, const char *path)
{
    int w, h;
    unsigned char *pov = read_ppm(path, &w, &h);
    if (!pov) {
        printf("cannot read %s\n", path);
        return 1;
    }
    Object *o = pov_object(k);
    unsigned char *me = malloc((size_t)w * h);
    if (!o || !me)
        return 1;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            double x = ((i + 0.5) / w - 0.5) * 4, y = (0.5 - (j + 0.5) / h) * 4;
            Hit hb[1];
            me[j * w + i] = hits(o, v3(x, y, -10), v3(0, 0, 1), 0, hb, 1) > 0;
        }
    long npov = 0, nme = 0, diff = 0, interior = 0;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            int a = pov[j * w + i] > 128, b = me[j * w + i];
            npov += a;
            nme += b;
            if (a == b)
                continue;
            diff++;
            int edge = 0;
            for (int dj = -1; dj <= 1; dj++)
                for (int di = -1; di <= 1; di++) {
                    int ii = i + di, jj = j + dj;
                    if (ii >= 0 && jj >= 0 && ii < w && jj < h && me[jj * w + ii] != b)
                        edge = 1;
                }
            interior += !edge;
        }
    int ok = interior == 0 && diff * 100 <= npov;
    printf("%s: POV-Ray %ld px, povtrace %ld px, %ld differ (%ld off the silhouette) %s\n",
           pov_scenes[k], npov, nme, diff, interior, ok ? "PASS" : "FAIL");
    free(pov);
    free(me);
    return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc == 2 && !strcmp(argv[1], "--list")) {
        for (int k = 0; k < N_POV_SCENES; k++)
            printf("%s\n", pov_scenes[k]);
        return 0;
    }
    if (argc == 4 && !strcmp(argv[1], "--pov")) {
        int k = atoi(argv[2]);
        if (k < 0 || k >= N_POV_SCENES)
            return 2;
        arena_init(&arena);
        int r = pov_compare(k, argv[3]);
        arena_free(&arena);
        return r;
    }
    arena_init(&arena);
    test_cylinder();
    test_cone();
    test_torus();
    test_disc();
    arena_free(&arena);
    printf("test_prims: %d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
