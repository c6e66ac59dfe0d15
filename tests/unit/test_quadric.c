/* test_quadric.c — tests of the quadric primitive (src/shapes/quadric.c):
 * the coefficient order (A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x +
 * H y + I z + J, each coefficient probed alone), the inside test (negative
 * inside), outward normals, the hits of a unit sphere written as a quadric,
 * and unbounded bounds.  (Exact intersection checks: tests/cgal/exact_prims.) */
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
    check(bbox_is_infinite(&(BBox){s->cls->bounds(s).lo, s->cls->bounds(s).hi}), "unbounded");
    arena_free(&a);
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
