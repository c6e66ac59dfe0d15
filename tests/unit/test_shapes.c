/* test_shapes.c — unit tests of the shapes stage (src/shapes): sphere, plane
 * and box hits from outside and inside, tangent and grazing rays, zero
 * direction components, non-unit directions, transformed objects, normals
 * and inside tests.  Every expected value is worked out by hand in the
 * comment beside it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene/scene.h"
#include "shapes/shapes.h"

#include "shape_check.h"

static int hits(const Object *o, Vec3 org, Vec3 dir, double tmin, double tmax, Hit out[8])
{
    return collect_hits(o, org, dir, tmin, tmax, out, 8);
}

static int near(double a, double b, double rel) { return fabs(a - b) <= rel * fmax(1.0, fabs(b)); }

static int veq(Vec3 a, Vec3 b, double tol)
{
    return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

static Vec3 normal_at(const Hit *h, Vec3 org, Vec3 dir)
{
    return object_normal(h, v3_madd(org, dir, h->t));
}

static void test_sphere(Arena *a)
{
    Hit h[8];
    Object *s = sphere_new(a, v3(0, 0, 0), 1);
    /* From z=-5 along +z: |(0,0,-5+t)| = 1 -> t = 4, 6. */
    check(hits(s, v3(0, 0, -5), v3(0, 0, 1), 0, INFINITY, h) == 2 && h[0].t == 4 && h[1].t == 6,
          "sphere: outside ray hits at 4 and 6");
    check(veq(normal_at(&h[0], v3(0, 0, -5), v3(0, 0, 1)), v3(0, 0, -1), 0), "sphere: entry normal -z");
    /* Direction of length 2: t halves -> 2, 3. */
    check(hits(s, v3(0, 0, -5), v3(0, 0, 2), 0, INFINITY, h) == 2 && h[0].t == 2 && h[1].t == 3,
          "sphere: non-unit direction, t in the ray's own units");
    /* From the centre: only the exit at t = 1 lies ahead. */
    check(hits(s, v3(0, 0, 0), v3(1, 0, 0), 0, INFINITY, h) == 1 && h[0].t == 1,
          "sphere: inside ray hits once");
    /* The interval is honoured: (0, 5) keeps only t = 4. */
    check(hits(s, v3(0, 0, -5), v3(0, 0, 1), 0, 5, h) == 1 && h[0].t == 4, "sphere: tmax");
    /* Tangent: x = 1 touches at t = 5 (double root). */
    int n = hits(s, v3(1, 0, -5), v3(0, 0, 1), 0, INFINITY, h);
    check(n == 2 && h[0].t == 5 && h[1].t == 5, "sphere: tangent ray, double root at 5");
    check(hits(s, v3(1 + 1e-9, 0, -5), v3(0, 0, 1), 0, INFINITY, h) == 0, "sphere: just misses");
    /* Grazing: x = 1 - 1e-8 -> half-chord sqrt(1 - x^2) ~ sqrt(2e-8). */
    double x = 1 - 1e-8, hc = sqrt((1 - x) * (1 + x));
    n = hits(s, v3(x, 0, -5), v3(0, 0, 1), 0, INFINITY, h);
    check(n == 2 && near(h[0].t, 5 - hc, 1e-12) && near(h[1].t, 5 + hc, 1e-12), "sphere: grazing chord");
    /* Small and far: centre 1e8 away, radius 1e-3 -> t = 1e8 -+ 1e-3 to
     * about 1e-16 relative (the textbook b^2 - ac loses every digit here). */
    Object *far = sphere_new(a, v3(0, 0, 1e8), 1e-3);
    n = hits(far, v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, h);
    check(n == 2 && fabs(h[0].t - (1e8 - 1e-3)) < 1e-7 && fabs(h[1].t - (1e8 + 1e-3)) < 1e-7,
          "sphere: small far sphere keeps its chord");
    n = hits(far, v3(5e-4, 0, 0), v3(0, 0, 1), 0, INFINITY, h);
    hc = sqrt(1e-6 - 2.5e-7);
    check(n == 2 && fabs(h[1].t - h[0].t - 2 * hc) < 1e-7, "sphere: off-centre chord of small far sphere");
    /* Inside tests. */
    check(object_inside(s, v3(0.5, 0.5, 0.5)) && !object_inside(s, v3(0.8, 0.8, 0)), "sphere: inside");
    /* Transformed: scale <2,1,1> then translate <10,0,0>: an ellipsoid
     * with semi-axis 2 along x centred at x = 10.  From the origin along +x:
     * hits at x = 8 and 12; normal at x = 8 points -x. */
    Transform sc, tr;
    transform_scale(&sc, v3(2, 1, 1));
    transform_translate(&tr, v3(10, 0, 0));
    Object *e = sphere_new(a, v3(0, 0, 0), 1);
    object_transform(a, e, &sc);
    object_transform(a, e, &tr);
    n = hits(e, v3(0, 0, 0), v3(1, 0, 0), 0, INFINITY, h);
    check(n == 2 && near(h[0].t, 8, 1e-15) && near(h[1].t, 12, 1e-15), "sphere: scaled and moved");
    check(veq(normal_at(&h[0], v3(0, 0, 0), v3(1, 0, 0)), v3(-1, 0, 0), 1e-15), "sphere: transformed normal");
    /* A point on the ellipsoid at 45 degrees in object space: (2c, c, 0) +
     * (10,0,0) with c = 1/sqrt2; its normal is prop. to (c/2, c, 0)
     * (inverse transpose), i.e. (1, 2, 0)/sqrt5. */
    double c = 1 / sqrt(2.0);
    Hit hh = {.obj = e};
    check(veq(object_normal(&hh, v3(10 + 2 * c, c, 0)), v3(1 / sqrt(5.0), 2 / sqrt(5.0), 0), 1e-15),
          "sphere: ellipsoid normal is the inverse transpose");
    check(object_inside(e, v3(11.5, 0, 0)) && !object_inside(e, v3(10, 1.5, 0)), "sphere: transformed inside");
    BBox b = e->cls->bounds(e);
    object_prepare(e);
    BBox w = object_world_box(e);
    check(veq(b.lo, v3(-1, -1, -1), 0) && veq(w.lo, v3(8, -1, -1), 1e-15) &&
              veq(w.hi, v3(12, 1, 1), 1e-15), "sphere: bounds");
}

static void test_plane(Arena *a)
{
    Hit h[8];
    /* plane { <0,2,0>, 1 } is y = 1 (POV-Ray normalises the normal; a
     * box at 0.6 < y < 0.9 renders hidden under it from above). */
    Object *p = plane_new(a, v3(0, 2, 0), 1);
    check(hits(p, v3(0, 3, 0), v3(0, -1, 0), 0, INFINITY, h) == 1 && h[0].t == 2, "plane: hit from above at 2");
    check(hits(p, v3(0, 3, 0), v3(0, -4, 0), 0, INFINITY, h) == 1 && h[0].t == 0.5, "plane: non-unit direction");
    check(hits(p, v3(0, 3, 0), v3(1, 0, 0), 0, INFINITY, h) == 0, "plane: parallel ray misses");
    check(hits(p, v3(0, 1, 0), v3(1, 0, 0), 0, INFINITY, h) == 0, "plane: ray inside the plane misses");
    check(hits(p, v3(0, 3, 0), v3(0, 1, 0), 0, INFINITY, h) == 0, "plane: ray away misses");
    /* From below at y = -1 going up and sideways: t = 2 along y. */
    check(hits(p, v3(5, -1, 7), v3(0.5, 1, -3), 0, INFINITY, h) == 1 && h[0].t == 2, "plane: from below");
    check(veq(normal_at(&h[0], v3(5, -1, 7), v3(0.5, 1, -3)), v3(0, 1, 0), 0), "plane: normal");
    check(object_inside(p, v3(0, 0, 0)) && !object_inside(p, v3(0, 2, 0)), "plane: inside is below");
    check(bbox_is_infinite(&(BBox){p->cls->bounds(p).lo, p->cls->bounds(p).hi}), "plane: unbounded");
    /* Rotated 90 about z: normal y -> -x, so the plane x = -1. */
    Transform r;
    transform_rotate(&r, v3(0, 0, 90));
    Object *q = plane_new(a, v3(0, 1, 0), 1);
    object_transform(a, q, &r);
    check(hits(q, v3(0, 0, 0), v3(-1, 0, 0), 0, INFINITY, h) == 1 && h[0].t == 1, "plane: rotated");
    check(veq(normal_at(&h[0], v3(0, 0, 0), v3(-1, 0, 0)), v3(-1, 0, 0), 1e-15), "plane: rotated normal");
}

static void test_box(Arena *a)
{
    Hit h[8];
    /* Corners given in any order. */
    Object *b = box_new(a, v3(1, 1, 1), v3(-1, -1, -1));
    check(hits(b, v3(0, 0, -5), v3(0, 0, 1), 0, INFINITY, h) == 2 && h[0].t == 4 && h[1].t == 6,
          "box: through the z faces at 4, 6");
    check(h[0].face == BOX_FACE_ZLO && h[1].face == BOX_FACE_ZHI, "box: faces");
    check(veq(normal_at(&h[0], v3(0, 0, -5), v3(0, 0, 1)), v3(0, 0, -1), 0), "box: entry normal");
    /* Zero x and y components with origin inside both slabs: only z
     * decides; outside a slab: no hit (no 0*inf = NaN). */
    check(hits(b, v3(0.5, -0.5, -5), v3(0, 0, 1), 0, INFINITY, h) == 2, "box: zero components inside slabs");
    check(hits(b, v3(2, 0, -5), v3(0, 0, 1), 0, INFINITY, h) == 0, "box: zero component outside slab");
    /* A ray lying in the face plane x = 1 (closed slab): enters and
     * leaves through z faces. */
    check(hits(b, v3(1, 0, -5), v3(0, 0, 1), 0, INFINITY, h) == 2 && h[0].t == 4, "box: ray in a face plane");
    /* From inside: one exit. */
    check(hits(b, v3(0, 0, 0), v3(0, 1, 0), 0, INFINITY, h) == 1 && h[0].t == 1 && h[0].face == BOX_FACE_YHI,
          "box: inside ray exits the top");
    /* Diagonal through the corner region: from (-3,-3,-3) along (1,1,1)
     * enters at t = 2 (corner -1,-1,-1) and leaves at t = 4. */
    int n = hits(b, v3(-3, -3, -3), v3(1, 1, 1), 0, INFINITY, h);
    check(n == 2 && h[0].t == 2 && h[1].t == 4, "box: through opposite corners");
    /* Oblique: from (-3, 0.5, 0) along (1, 0.25, 0): x slab t in [2, 4],
     * y slab: (1 - .5)/.25 = 2 ... (-1 - .5)/.25 = -6 -> [-6, 2]; so the
     * ray touches at t = 2 only (edge); then from (-3, 0, 0): y slab
     * [-4, 4], hits at 2 and 4. */
    n = hits(b, v3(-3, 0, 0), v3(1, 0.25, 0), 0, INFINITY, h);
    check(n == 2 && h[0].t == 2 && h[1].t == 4 && h[0].face == BOX_FACE_XLO && h[1].face == BOX_FACE_XHI,
          "box: oblique through x faces");
    n = hits(b, v3(-3, 0, 0), v3(1, 1, 0), 0, INFINITY, h);
    /* x slab [2, 4], y slab [-1, 1] -> empty: miss. */
    check(n == 0, "box: oblique miss");
    check(object_inside(b, v3(0.9, -0.9, 0)) && !object_inside(b, v3(1.1, 0, 0)), "box: inside");
    /* Rotated 45 degrees about y: the x face moves; from (-5,0,0) along +x
     * the first hit is the rotated edge at x = -sqrt2. */
    Transform r;
    transform_rotate(&r, v3(0, 45, 0));
    Object *rb = box_new(a, v3(-1, -1, -1), v3(1, 1, 1));
    object_transform(a, rb, &r);
    n = hits(rb, v3(-5, 0, 0), v3(1, 0, 0), 0, INFINITY, h);
    check(n == 2 && near(h[0].t, 5 - sqrt(2.0), 1e-14) && near(h[1].t, 5 + sqrt(2.0), 1e-14), "box: rotated");
    /* Just off the edge line in z, the hit is on a face whose normal is
     * rotated 45 degrees: (-1, 0, +-1)/sqrt2. */
    n = hits(rb, v3(-5, 0, 0.1), v3(1, 0, 0), 0, INFINITY, h);
    Vec3 nn = normal_at(&h[0], v3(-5, 0, 0.1), v3(1, 0, 0));
    check(n == 2 && fabs(nn.x + sqrt(0.5)) < 1e-14 && fabs(fabs(nn.z) - sqrt(0.5)) < 1e-14 && nn.y == 0,
          "box: rotated face normal");
}

int main(void)
{
    Arena a;
    arena_init(&a);
    test_sphere(&a);
    test_plane(&a);
    test_box(&a);
    arena_free(&a);
    printf("test_shapes: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
