/* test_quadric.c — tests of the quadric primitive (src/shapes/quadric.c):
 * the coefficient order (A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x +
 * H y + I z + J, each coefficient probed alone), the inside test (negative
 * inside), outward normals, the hits of a unit sphere written as a quadric,
 * and the bounds (an ellipsoid's box, none for the rest).  (Exact intersection checks: tests/cgal/exact_prims.) */
#include <math.h>
#include <stdio.h>

#include "scene/scene.h"
#include "shapes/shapes.h"

#include "check.h"

int main(void)
{
    Arena a;
    arena_init(&a);
    /* Coefficient k alone at the point (2, 3, 5): the term's value. */
    const double want[10] = {4, 9, 25, 6, 10, 15, 2, 3, 5, 1};
    for (int k = 0; k < 10; k++) {
        double c[10] = {0};
        c[k] = 1;
        Object *o = quadric_new(&a, v3(c[0], c[1], c[2]), v3(c[3], c[4], c[5]),
                                v3(c[6], c[7], c[8]), c[9]);
        check(o && quadric_eval((const Quadric *)o, v3(2, 3, 5)) == want[k], "coefficient order");
    }
    Object *s = quadric_new(&a, v3(1, 1, 1), v3(0, 0, 0), v3(0, 0, 0), -1);
    check(s != NULL, "allocated");
    check(s->cls->inside(s, v3(0.5, 0, 0)) && !s->cls->inside(s, v3(1.5, 0, 0)),
          "inside where negative");
    Ray r = {v3(-3, 0, 0), v3(1, 0, 0)};
    Hit buf[4];
    HitList hl;
    hitlist_init(&hl, buf, 4);
    int n = object_intersect(s, &r, 0, INFINITY, &hl);
    double t0 = n == 2 ? fmin(hl.hits[0].t, hl.hits[1].t) : 0;
    double t1 = n == 2 ? fmax(hl.hits[0].t, hl.hits[1].t) : 0;
    check(n == 2 && fabs(t0 - 2) < 1e-15 && fabs(t1 - 4) < 1e-15, "unit sphere hits at 2 and 4");
    Hit h = {.t = 2, .obj = s};
    Vec3 nn = object_normal(&h, v3(-1, 0, 0));
    check(fabs(nn.x + 1) < 1e-15 && fabs(nn.y) < 1e-15, "outward unit normal");
    hl.n = 0;
    check(object_intersect(s, &r, 2.5, 3.5, &hl) == 0, "no hits outside (tmin, tmax)");
    hitlist_free(&hl);
    /* Bounds: an ellipsoid gets its box, widened by no more than 1e-8;
     * other quadrics none. */
    BBox b = s->cls->bounds(s);
    check(!bbox_is_infinite(&b) && fabs(b.lo.x + 1) < 1e-8 && fabs(b.hi.z - 1) < 1e-8 &&
              b.lo.y <= -1 && b.hi.y >= 1,
          "unit sphere quadric bounded by [-1, 1]^3");
    /* (x-1)^2/4 + (y+2)^2 + (z-3)^2/9 - 1 expanded: its box is x in
     * [-1, 3], y in [-3, -1], z in [0, 6]. */
    Object *e = quadric_new(&a, v3(0.25, 1, 1.0 / 9), v3(0, 0, 0), v3(-0.5, 4, -2.0 / 3),
                            0.25 + 4 + 1 - 1);
    b = e->cls->bounds(e);
    check(fabs(b.lo.x + 1) < 1e-8 && fabs(b.hi.x - 3) < 1e-8 && fabs(b.lo.y + 3) < 1e-8 &&
              fabs(b.hi.y + 1) < 1e-8 && fabs(b.lo.z) < 1e-8 && fabs(b.hi.z - 6) < 1e-8,
          "shifted ellipsoid's box");
    /* A rotated ellipsoid, x^2 + y^2 + 2 z^2 + xy = 1: the box half-widths
     * are sqrt((A^-1)_ii) = sqrt(4/3), sqrt(4/3), sqrt(1/2). */
    Object *t = quadric_new(&a, v3(1, 1, 2), v3(1, 0, 0), v3(0, 0, 0), -1);
    b = t->cls->bounds(t);
    check(fabs(b.hi.x - sqrt(4.0 / 3)) < 1e-8 && fabs(b.hi.y - sqrt(4.0 / 3)) < 1e-8 &&
              fabs(b.hi.z - sqrt(0.5)) < 1e-8,
          "rotated ellipsoid's box");
    const double unb[][10] = {
        {1, 1, 0, 0, 0, 0, 0, 0, 0, -1},  /* cylinder */
        {1, 1, -1, 0, 0, 0, 0, 0, 0, 0},  /* cone */
        {1, 1, 0, 0, 0, 0, 0, 0, -1, 0},  /* paraboloid */
        {-1, -1, -1, 0, 0, 0, 0, 0, 0, 1}, /* outside of a sphere */
        {1, 1, 1, 2, 0, 0, 0, 0, 0, -1},  /* (x + y)^2 + z^2: semi-definite */
    };
    for (int k = 0; k < 5; k++) {
        const double *c = unb[k];
        Object *u = quadric_new(&a, v3(c[0], c[1], c[2]), v3(c[3], c[4], c[5]),
                                v3(c[6], c[7], c[8]), c[9]);
        b = u->cls->bounds(u);
        check(bbox_is_infinite(&b), "non-ellipsoid quadric unbounded");
    }
    arena_free(&a);
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
