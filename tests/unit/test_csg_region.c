/* test_csg_region.c — unit tests of the world boxes csg_region_box()
 * (src/shapes/csg_region.c) gives intersections, differences and clipped_by
 * nodes of unbounded quadrics and planes: the boxes worked out by hand for
 * a few regions (each in the comment beside it), unbounded regions left
 * infinite, and two properties with seeded random samples: every sampled
 * point inside the node lies in its box, and every hit of a random ray
 * does (so no ray that hits the node is culled by the box). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene/arena.h"
#include "scene/scene.h"
#include "shapes/csg.h"
#include "shapes/shapes.h"

#include "shape_check.h"

static Object *csg2(Arena *a, CsgKind k, Object *x, Object *y)
{
    Object *kids[2] = {x, y};
    return csg_new(a, k, kids, 2);
}

static Object *csg3(Arena *a, CsgKind k, Object *x, Object *y, Object *z)
{
    Object *kids[3] = {x, y, z};
    return csg_new(a, k, kids, 3);
}

static Object *quadric(Arena *a, double A, double B, double C, double G, double H, double I,
                       double J)
{
    return quadric_new(a, v3(A, B, C), v3(0, 0, 0), v3(G, H, I), J);
}

static bool box_near(BBox b, Vec3 lo, Vec3 hi, double tol)
{
    return fabs(b.lo.x - lo.x) < tol && fabs(b.lo.y - lo.y) < tol && fabs(b.lo.z - lo.z) < tol &&
           fabs(b.hi.x - hi.x) < tol && fabs(b.hi.y - hi.y) < tol && fabs(b.hi.z - hi.z) < tol;
}

static bool in_box(BBox b, Vec3 p)
{
    return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z &&
           p.z <= b.hi.z;
}

/* Fixed-seed uniform numbers (a 64-bit LCG, Knuth's MMIX constants). */
static unsigned long long rng_state = 12345;
static double rnd(double lo, double hi)
{
    rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

/* The two properties for node o (prepared), sampling the cube of half-size
 * `reach` around the origin: inside points, and the hits of rays from a
 * sphere of radius 3 reach aimed at points of the cube. */
static void check_contains(const Object *o, double reach, const char *what)
{
    BBox b = object_world_box(o);
    char msg[160];
    int inside = 0, bad_in = 0, nhits = 0, bad_hit = 0;
    for (int i = 0; i < 200000; i++) {
        Vec3 p = v3(rnd(-reach, reach), rnd(-reach, reach), rnd(-reach, reach));
        if (!object_inside(o, p))
            continue;
        inside++;
        if (!in_box(b, p))
            bad_in++;
    }
    for (int i = 0; i < 20000; i++) {
        Vec3 u = v3_norm(v3(rnd(-1, 1), rnd(-1, 1), rnd(-1, 1)));
        Vec3 org = v3_scale(u, 3 * reach);
        Vec3 aim = v3(rnd(-reach, reach), rnd(-reach, reach), rnd(-reach, reach));
        Hit h[16];
        int k = collect_hits(o, org, v3_sub(aim, org), 0, 1e30, h, 16);
        for (int j = 0; j < k; j++) {
            nhits++;
            Vec3 p = v3_madd(org, v3_sub(aim, org), h[j].t);
            if (!in_box(b, p))
                bad_hit++;
        }
    }
    snprintf(msg, sizeof msg, "%s: %d of %d inside points outside the box", what, bad_in, inside);
    check(inside > 100 && bad_in == 0, msg);
    snprintf(msg, sizeof msg, "%s: %d of %d hits outside the box", what, bad_hit, nhits);
    check(nhits > 100 && bad_hit == 0, msg);
}

int main(void)
{
    Arena ar;
    arena_init(&ar);
    char msg[160];

    /* The paraboloid y > x^2 + z^2 below the plane y = 2: in its own frame
     * 0 <= y <= 2 and x^2, z^2 <= 2. */
    Object *par = csg2(&ar, CSG_INTERSECTION, quadric(&ar, 1, 0, 1, 0, -1, 0, 0),
                       plane_new(&ar, v3(0, 1, 0), 2));
    object_prepare(par);
    BBox b = object_world_box(par);
    snprintf(msg, sizeof msg, "paraboloid cut at y = 2: box %g %g %g .. %g %g %g", b.lo.x, b.lo.y,
             b.lo.z, b.hi.x, b.hi.y, b.hi.z);
    check(box_near(b, v3(-sqrt(2), 0, -sqrt(2)), v3(sqrt(2), 2, sqrt(2)), 1e-4), msg);
    check_contains(par, 3, "paraboloid cut at y = 2");

    /* The same turned by -20 degrees about z and moved: the frame box's
     * corners under the transform (POV-Ray's min_extent/max_extent give
     * 1.67107, -0.98369, -1.41421 .. 5.01297, 1.86307, 1.41421). */
    Transform tr, mv;
    transform_rotate(&tr, v3(0, 0, -20));
    transform_translate(&mv, v3(3, -0.5, 0));
    transform_compose(&tr, &mv);
    Object *par2 = csg2(&ar, CSG_INTERSECTION, quadric(&ar, 1, 0, 1, 0, -1, 0, 0),
                        plane_new(&ar, v3(0, 1, 0), 2));
    object_transform(&ar, par2, &tr);
    object_prepare(par2);
    b = object_world_box(par2);
    check(box_near(b, v3(1.67107, -0.98369, -1.41421), v3(5.01297, 1.86307, 1.41421), 1e-4),
          "turned paraboloid: POV-Ray's box");
    check_contains(par2, 6, "turned paraboloid");

    /* shapes.inc's Cylinder_Y (x^2 + z^2 < 1) clipped by y < 1.2, then by
     * -y < 1 (nested clip nodes), scaled <0.5, 1, 0.5>: x, z in +-0.5, y
     * in -1 .. 1.2. */
    Object *cyl =
        csg2(&ar, CSG_CLIP, quadric(&ar, 1, 0, 1, 0, 0, 0, -1), plane_new(&ar, v3(0, 1, 0), 1.2));
    Object *cyl2 = csg2(&ar, CSG_CLIP, cyl, plane_new(&ar, v3(0, -1, 0), 1));
    Transform sc;
    transform_scale(&sc, v3(0.5, 1, 0.5));
    object_transform(&ar, cyl2, &sc);
    object_prepare(cyl2);
    b = object_world_box(cyl2);
    check(box_near(b, v3(-0.5, -1, -0.5), v3(0.5, 1.2, 0.5), 1e-4), "clipped Cylinder_Y box");
    check_contains(cyl2, 2, "clipped Cylinder_Y");

    /* The one-sheet hyperboloid x^2 + z^2 < y^2 + 0.3 between y = -1 and
     * y = 1 (not convex): x^2, z^2 <= 1.3. */
    Object *hyp = csg3(&ar, CSG_INTERSECTION, quadric(&ar, 1, -1, 1, 0, 0, 0, -0.3),
                       plane_new(&ar, v3(0, 1, 0), 1), plane_new(&ar, v3(0, -1, 0), 1));
    object_prepare(hyp);
    b = object_world_box(hyp);
    check(box_near(b, v3(-sqrt(1.3), -1, -sqrt(1.3)), v3(sqrt(1.3), 1, sqrt(1.3)), 1e-4),
          "hyperboloid slab box");
    check_contains(hyp, 2, "hyperboloid slab");

    /* A difference: the cylinder below y = 1 minus the half-space below
     * y = -1 leaves -1 <= y <= 1. */
    Object *cut = csg2(&ar, CSG_INTERSECTION, quadric(&ar, 1, 0, 1, 0, 0, 0, -1),
                       plane_new(&ar, v3(0, 1, 0), 1));
    Object *dif = csg2(&ar, CSG_DIFFERENCE, cut, plane_new(&ar, v3(0, 1, 0), -1));
    object_prepare(dif);
    b = object_world_box(dif);
    check(box_near(b, v3(-1, -1, -1), v3(1, 1, 1), 1e-4), "difference of half-spaces box");
    check_contains(dif, 2, "difference of half-spaces");

    /* A sphere cut by a plane: the lower half, y in -1 .. 0. */
    Object *half = csg2(&ar, CSG_INTERSECTION, sphere_new(&ar, v3(0, 0, 0), 1),
                        plane_new(&ar, v3(0, 1, 0), 0));
    object_prepare(half);
    b = object_world_box(half);
    check(box_near(b, v3(-1, -1, -1), v3(1, 0, 1), 1e-4), "half sphere box");

    /* Unbounded regions keep an infinite box: the cylinder below y = 1
     * (open downwards), and the slab outside an inverted cylinder. */
    object_prepare(cut);
    b = object_world_box(cut);
    check(bbox_is_infinite(&b), "cylinder below a plane: unbounded");
    Object *outq = quadric(&ar, 1, 0, 1, 0, 0, 0, -1);
    outq->flags |= OBJ_INVERSE;
    Object *slab = csg3(&ar, CSG_INTERSECTION, outq, plane_new(&ar, v3(0, 1, 0), 1),
                        plane_new(&ar, v3(0, -1, 0), 1));
    object_prepare(slab);
    b = object_world_box(slab);
    check(bbox_is_infinite(&b), "slab outside a cylinder: unbounded");

    /* An empty region (y > 2 and y < 1) gives up rather than guess: the
     * box stays what the children give (infinite). */
    Object *none = csg2(&ar, CSG_INTERSECTION, plane_new(&ar, v3(0, -1, 0), -2),
                        plane_new(&ar, v3(0, 1, 0), 1));
    object_prepare(none);
    b = object_world_box(none);
    check(bbox_is_infinite(&b), "empty region: no box made up");

    arena_free(&ar);
    printf("%d checks, %d failures\n", checks, failures);
    return failures != 0;
}
