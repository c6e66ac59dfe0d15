/* test_csg.c — unit tests of the CSG stage (src/shapes/csg.c): the hits and
 * inside tests of union, intersection, difference and merge, inverse,
 * clip and bound nodes, culling by child boxes, transforms pushed into the
 * children, and the deep copy.  Every expected value is worked out by hand
 * in the comment beside it.
 *
 * The two spheres used throughout: A at (-0.5,0,0) and B at (0.5,0,0),
 * radius 1.  The ray from (-5,0,0) along +x meets A at x = -1.5 and 0.5
 * (t = 3.5, 5.5) and B at x = -0.5 and 1.5 (t = 4.5, 6.5). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"
#include "shapes/csg.h"
#include "shapes/shapes.h"

#include "shape_check.h"

static int hits(const Object *o, Vec3 org, Vec3 dir, double tmin, double tmax, Hit out[16])
{
    return collect_hits(o, org, dir, tmin, tmax, out, 16);
}

static bool near(double a, double b) { return fabs(a - b) < 1e-12; }

/* Hits of o along the x axis from x = -5 equal to ts[0..n-1], each from
 * the leaf objs[i]? */
static void expect_x_hits(Object *o, int n, const double *ts, Object *const *objs,
                          const char *what)
{
    object_prepare(o);
    Hit h[16];
    int k = hits(o, v3(-5, 0, 0), v3(1, 0, 0), 0, 1e30, h);
    char msg[160];
    snprintf(msg, sizeof msg, "%s: %d hits (got %d)", what, n, k);
    check(k == n, msg);
    for (int i = 0; i < k && i < n; i++) {
        snprintf(msg, sizeof msg, "%s: hit %d at t=%g (got %.15g)", what, i, ts[i], h[i].t);
        check(near(h[i].t, ts[i]), msg);
        snprintf(msg, sizeof msg, "%s: hit %d belongs to its leaf", what, i);
        check(h[i].obj == objs[i], msg);
    }
}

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

/* The hits of o along the x axis from x = -5 for a ray that skips the
 * visibility flags `skip`, sorted by t, into ts (at most 8); how many. */
static int skip_hits(Object *o, unsigned skip, double ts[8])
{
    object_prepare(o);
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    hl.skip = skip;
    Ray r = {v3(-5, 0, 0), v3(1, 0, 0)};
    object_intersect(o, &r, 0, 1e30, &hl);
    int n = hl.n < 8 ? hl.n : 8;
    for (int i = 0; i < n; i++)
        ts[i] = hl.hits[i].t;
    hitlist_free(&hl);
    for (int i = 1; i < n; i++) /* insertion sort */
        for (int j = i; j > 0 && ts[j] < ts[j - 1]; j--) {
            double t = ts[j];
            ts[j] = ts[j - 1];
            ts[j - 1] = t;
        }
    return n;
}

/* A ray's visibility flags in the hit list: a union or merge leaves out a
 * child flagged for that ray, whole (a merge keeps the other child's
 * surface inside it), other rays still see it; intersection and difference
 * ignore children's flags. */
static void test_hidden_children(Arena *ar)
{
    double t[8];
    Object *A = sphere_new(ar, v3(-0.5, 0, 0), 1), *B = sphere_new(ar, v3(0.5, 0, 0), 1);
    A->flags |= OBJ_NO_IMAGE;
    /* union, camera ray: B's 4.5 and 6.5 only; a shadow ray: all four. */
    Object *u = csg2(ar, CSG_UNION, A, B);
    check(skip_hits(u, OBJ_NO_IMAGE, t) == 2 && near(t[0], 4.5) && near(t[1], 6.5),
          "union hides its no_image child from camera rays");
    check(skip_hits(u, OBJ_NO_SHADOW, t) == 4, "union shows its no_image child to shadow rays");
    /* merge: B whole (4.5 is inside A but A is not there for this ray). */
    Object *m = csg2(ar, CSG_MERGE, A, B);
    check(skip_hits(m, OBJ_NO_IMAGE, t) == 2 && near(t[0], 4.5) && near(t[1], 6.5),
          "merge hides its no_image child, keeping B's surface inside it");
    check(skip_hits(m, OBJ_NO_REFLECTION, t) == 2 && near(t[0], 3.5) && near(t[1], 6.5),
          "merge of a no_image child as usual for reflected rays");
    /* intersection and difference: the flag changes nothing. */
    Object *in = csg2(ar, CSG_INTERSECTION, A, B);
    check(skip_hits(in, OBJ_NO_IMAGE, t) == 2 && near(t[0], 4.5) && near(t[1], 5.5),
          "intersection ignores its child's no_image");
    Object *d = csg2(ar, CSG_DIFFERENCE, A, B);
    check(skip_hits(d, OBJ_NO_IMAGE, t) == 2 && near(t[0], 3.5) && near(t[1], 4.5),
          "difference ignores its child's no_image");
}

/* The hits of o along the x axis from x = -5 into ts (at most 8), in list
 * order, for a caller that stops at the first opaque hit; how many. */
static int stop_hits(Object *o, double ts[8])
{
    object_prepare(o);
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    hl.stop_opaque = true;
    Ray r = {v3(-5, 0, 0), v3(1, 0, 0)};
    object_intersect(o, &r, 0, 1e30, &hl);
    int n = hl.n < 8 ? hl.n : 8;
    for (int i = 0; i < n; i++)
        ts[i] = hl.hits[i].t;
    check(hl.stop_opaque, "stop_opaque is left as the caller set it");
    hitlist_free(&hl);
    return n;
}

/* A shadow feeler's list (HitList.stop_opaque) ends at the first kept hit
 * of an opaque leaf; a child's own first hit, which the node may reject,
 * does not end the node's list. */
static void test_stop_opaque(Arena *ar)
{
    Object *A = sphere_new(ar, v3(-0.5, 0, 0), 1), *B = sphere_new(ar, v3(0.5, 0, 0), 1);
    A->flags |= OBJ_OPAQUE;
    B->flags |= OBJ_OPAQUE;
    double t[8];
    /* intersection: A's entry 3.5 is outside B, its exit 5.5 is kept */
    Object *in = csg2(ar, CSG_INTERSECTION, A, B);
    check(stop_hits(in, t) == 1 && near(t[0], 5.5), "intersection stops at A's kept exit");
    /* union (A, B) inside an intersection with C (x from 0 to 2): the
     * union lists all of A's hits, so A's exit at x = 0.5 still counts */
    Object *C = sphere_new(ar, v3(1, 0, 0), 1);
    C->flags |= OBJ_OPAQUE;
    Object *nest = csg2(ar, CSG_INTERSECTION, csg2(ar, CSG_UNION, A, B), C);
    check(stop_hits(nest, t) == 1 && near(t[0], 5.5),
          "nested: the child's rejected hit is no stop");
    /* a non-opaque leaf does not stop the list */
    Object *D = sphere_new(ar, v3(-0.5, 0, 0), 1), *E = sphere_new(ar, v3(0.5, 0, 0), 1);
    E->flags |= OBJ_OPAQUE;
    Object *u = csg2(ar, CSG_UNION, D, E);
    check(stop_hits(u, t) == 3 && near(t[0], 3.5) && near(t[1], 5.5) && near(t[2], 4.5),
          "union: D's two hits, then E's entry");
}

/* The nearest hit (the first listed of equal ones) of o along (org, dir),
 * with the list asked for all hits or for the nearest only; false if none. */
static bool first_nearest(const Object *o, Vec3 org, Vec3 dir, bool nearest_only, Hit *best)
{
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    hl.nearest_only = nearest_only;
    Ray r = {org, dir};
    object_intersect(o, &r, 1e-6, 1e30, &hl);
    for (int k = 0; k < hl.n; k++)
        if (k == 0 || hl.hits[k].t < best->t)
            *best = hl.hits[k];
    bool any = hl.n > 0 && hl.nearest_only == nearest_only; /* left as set */
    hitlist_free(&hl);
    return any;
}

/* A list for the nearest hit only (HitList.nearest_only, bvh_nearest's)
 * gives the same nearest hit, leaf and all, as the full list: seeded
 * random rays through every kind of node, nested ones too. */
static void test_nearest_only(Arena *ar)
{
    Object *A = sphere_new(ar, v3(-0.5, 0, 0), 1), *B = sphere_new(ar, v3(0.5, 0, 0), 1);
    Object *C = box_new(ar, v3(-0.3, -2, -0.4), v3(0.3, 0.5, 2));
    Object *P = plane_new(ar, v3(0, 1, 1), 0.2);
    Object *nodes[] = {
        csg2(ar, CSG_UNION, A, B),
        csg2(ar, CSG_INTERSECTION, A, B),
        csg3(ar, CSG_DIFFERENCE, csg2(ar, CSG_UNION, A, B), C, P),
        csg2(ar, CSG_MERGE, csg2(ar, CSG_DIFFERENCE, A, C), B),
        csg2(ar, CSG_CLIP, csg2(ar, CSG_UNION, A, C), P),
    };
    unsigned long long seed = 99;
    int agree = 0, cases = 0;
    for (int n = 0; n < 5; n++) {
        object_prepare(nodes[n]);
        for (int i = 0; i < 4000; i++) {
            double v[6];
            for (int j = 0; j < 6; j++) {
                seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
                v[j] = (double)(seed >> 11) / 9007199254740992.0 * 4.0 - 2.0;
            }
            Vec3 org = v3_scale(v3(v[0], v[1], v[2]), 2.0);
            Vec3 dir = v3_sub(v3(v[3], v[4], v[5]), org);
            Hit a = {0}, b = {0};
            bool ha = first_nearest(nodes[n], org, dir, false, &a);
            bool hb = first_nearest(nodes[n], org, dir, true, &b);
            cases += ha;
            agree += ha == hb && (!ha || (a.t == b.t && a.obj == b.obj && a.face == b.face));
        }
    }
    char msg[96];
    snprintf(msg, sizeof msg, "nearest-only lists agree on %d of 20000 rays (%d hit)", agree,
             cases);
    check(agree == 20000 && cases > 2000, msg);
}

/* bounded_by's rules (CsgBoundRule), along the ray from (-5, 0, 0) in +x:
 * it meets A at t = 3.5 and 5.5, the box far_box (x in [2, 3], volume 1,
 * less than A's box of 8) beyond A at t = 7, and misses miss_box (the same
 * box raised by 2). */
static void test_bound_rules(Arena *ar)
{
    Object *A = sphere_new(ar, v3(-0.5, 0, 0), 1);
    Object *far_box = box_new(ar, v3(2, -0.5, -0.5), v3(3, 0.5, 0.5));
    Object *miss_box = box_new(ar, v3(2, 1.5, -0.5), v3(3, 2.5, 0.5)); /* off the ray */
    Object *big_box = box_new(ar, v3(-10, -10, -10), v3(10, 10, 10));
    struct {
        Object *bound;
        CsgBoundRule rule;
        int want;         /* hits along the axis */
        bool dropped;     /* after object_prepare */
        const char *what;
    } cases[] = {
        {far_box, CSG_BOUND_KEEP, 2, false, "kept bound the ray meets: A's two hits"},
        {miss_box, CSG_BOUND_KEEP, 0, false, "kept bound the ray misses: no hit"},
        {miss_box, CSG_BOUND_DROP, 2, true, "dropped bound: A's hits whatever it is"},
        {miss_box, CSG_BOUND_VOLUME, 0, false, "volume rule, bound box 1 < 8: kept"},
        {miss_box, CSG_BOUND_VOLUME_SIMPLE, 0, false, "volume rule (simple shape) as the other"},
        {big_box, CSG_BOUND_VOLUME, 2, true, "volume rule, bound box 8000 >= 8: dropped"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        Csg *c = (Csg *)csg2(ar, CSG_BOUND, A, cases[i].bound);
        c->bound_rule = (unsigned char)cases[i].rule;
        object_prepare(&c->base);
        Hit h[16];
        int k = hits(&c->base, v3(-5, 0, 0), v3(1, 0, 0), 0, 1e30, h);
        check(k == cases[i].want && c->bound_dropped == cases[i].dropped, cases[i].what);
    }
    /* A kept bound's node box is the object's (hits lie on it wherever the
     * ray met the bound), not the overlap of the two boxes (empty here). */
    Csg *c = (Csg *)csg2(ar, CSG_BOUND, A, far_box);
    object_prepare(&c->base);
    BBox b = object_world_box(&c->base);
    check(b.lo.x == -1.5 && b.hi.x == 0.5 && b.lo.y == -1 && b.hi.z == 1,
          "kept bound: the node's box is the object's");
}

int main(void)
{
    Arena ar;
    arena_init(&ar);
    Object *A = sphere_new(&ar, v3(-0.5, 0, 0), 1), *B = sphere_new(&ar, v3(0.5, 0, 0), 1);
    test_hidden_children(&ar);
    test_stop_opaque(&ar);
    test_nearest_only(&ar);
    test_bound_rules(&ar);

    /* union: all four surfaces. */
    Object *u = csg2(&ar, CSG_UNION, A, B);
    expect_x_hits(u, 4, (double[]){3.5, 4.5, 5.5, 6.5}, (Object *[]){A, B, A, B}, "union");
    /* intersection: B's entry (inside A) and A's exit (inside B). */
    Object *in = csg2(&ar, CSG_INTERSECTION, A, B);
    expect_x_hits(in, 2, (double[]){4.5, 5.5}, (Object *[]){B, A}, "intersection");
    /* difference A - B: A's entry, then B's entry (inside A, the cut face). */
    Object *d = csg2(&ar, CSG_DIFFERENCE, A, B);
    expect_x_hits(d, 2, (double[]){3.5, 4.5}, (Object *[]){A, B}, "difference");
    /* merge: only the outer surfaces. */
    Object *m = csg2(&ar, CSG_MERGE, A, B);
    expect_x_hits(m, 2, (double[]){3.5, 6.5}, (Object *[]){A, B}, "merge");

    /* Inside tests at x = -1 (A only), 0 (both), 1 (B only), 2 (none). */
    struct { Object *o; bool want[4]; const char *name; } ins[] = {
        {u, {true, true, true, false}, "union"},
        {in, {false, true, false, false}, "intersection"},
        {d, {true, false, false, false}, "difference"},
        {m, {true, true, true, false}, "merge"},
    };
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            char msg[96];
            snprintf(msg, sizeof msg, "%s inside at x=%d", ins[i].name, j - 1);
            check(object_inside(ins[i].o, v3(j - 1, 0, 0)) == ins[i].want[j], msg);
        }
    }

    /* inverse on the node flips its inside test only (hits unchanged). */
    Object *ui = csg2(&ar, CSG_UNION, A, B);
    ui->flags |= OBJ_INVERSE;
    check(!object_inside(ui, v3(0, 0, 0)) && object_inside(ui, v3(3, 0, 0)),
          "inverse union: inside outside both spheres");
    /* intersection with an inverse child = difference. */
    Object *Bi = sphere_new(&ar, v3(0.5, 0, 0), 1);
    Bi->flags |= OBJ_INVERSE;
    Object *ii = csg2(&ar, CSG_INTERSECTION, A, Bi);
    expect_x_hits(ii, 2, (double[]){3.5, 4.5}, (Object *[]){A, Bi}, "intersection with inverse");

    /* Difference with a plane: the half-space y < 0 removed from A (the
     * plane y = 0, normal +y, inside below).  Ray straight down x = -0.5
     * from y = 5: A's top at y = 1 (t = 4), the cut at y = 0 (t = 5). */
    Object *pl = plane_new(&ar, v3(0, 1, 0), 0);
    Object *dp = csg2(&ar, CSG_DIFFERENCE, A, pl);
    object_prepare(dp);
    Hit h[16];
    int k = hits(dp, v3(-0.5, 5, 0), v3(0, -1, 0), 0, 1e30, h);
    check(k == 2 && near(h[0].t, 4) && near(h[1].t, 5) && h[1].obj == pl,
          "sphere minus half-space: top of sphere and the cut plane");

    /* clip: A clipped by the box x <= 0 — its far side (t = 5.5 at x = 0.5)
     * is dropped, the near one kept; the box itself is no surface. */
    Object *bx = box_new(&ar, v3(-3, -3, -3), v3(0, 3, 3));
    Object *cl = csg2(&ar, CSG_CLIP, A, bx);
    expect_x_hits(cl, 1, (double[]){3.5}, (Object *[]){A}, "clipped_by");
    check(object_inside(cl, v3(-0.8, 0, 0)) && !object_inside(cl, v3(0.3, 0, 0)),
          "clipped object: inside only where both are");

    /* bound: a ray that misses the bounding box sees nothing, even where
     * the object is (bound deliberately smaller than A: POV-Ray trusts it). */
    Object *small = box_new(&ar, v3(-0.6, -0.1, -0.1), v3(-0.4, 0.1, 0.1));
    Object *bd = csg2(&ar, CSG_BOUND, A, small);
    object_prepare(bd);
    k = hits(bd, v3(-5, 0.5, 0), v3(1, 0, 0), 0, 1e30, h);
    check(k == 0, "bounded_by: ray missing the bound sees nothing");
    k = hits(bd, v3(-5, 0, 0), v3(1, 0, 0), 0, 1e30, h);
    check(k == 2 && near(h[0].t, 3.5) && near(h[1].t, 5.5), "bounded_by: ray through the bound");
    /* ray starting inside the bound, going away from it: still tested. */
    k = hits(bd, v3(-0.5, 0, 0), v3(0, 1, 0), 0, 1e30, h);
    check(k == 1 && near(h[0].t, 1), "bounded_by: ray starting inside the bound");

    /* Transforms are pushed into the children: union translated by +10 x. */
    Object *ut = csg2(&ar, CSG_UNION, sphere_new(&ar, v3(-0.5, 0, 0), 1),
                      sphere_new(&ar, v3(0.5, 0, 0), 1));
    Transform tr;
    transform_translate(&tr, v3(10, 0, 0));
    object_transform(&ar, ut, &tr);
    check(ut->trans == NULL, "a csg node keeps no transform of its own");
    object_prepare(ut);
    k = hits(ut, v3(-5, 0, 0), v3(1, 0, 0), 0, 1e30, h);
    check(k == 4 && near(h[0].t, 13.5) && near(h[3].t, 16.5), "translated union hits");
    BBox utb = object_world_box(ut);
    check(near(utb.lo.x, 8.5) && near(utb.hi.x, 11.5), "translated union world box");

    /* Culling: a ray that misses both children's boxes gets no hits. */
    k = hits(u, v3(-5, 3, 0), v3(1, 0, 0), 0, 1e30, h);
    check(k == 0, "ray above the union");

    /* Deep copy: transforming the copy leaves the original alone. */
    Object *cp = object_copy(&ar, u);
    check(cp && cp != u && ((Csg *)cp)->children != ((Csg *)u)->children &&
              ((Csg *)cp)->children[0] != A,
          "object_copy copies the children");
    transform_translate(&tr, v3(0, 100, 0));
    object_transform(&ar, cp, &tr);
    object_prepare(u);
    k = hits(u, v3(-5, 0, 0), v3(1, 0, 0), 0, 1e30, h);
    check(k == 4, "original unaffected by the copy's transform");
    object_prepare(cp);
    k = hits(cp, v3(-5, 100, 0), v3(1, 0, 0), 0, 1e30, h);
    check(k == 4 && near(h[0].t, 3.5) && h[0].obj != A, "copy moved, with its own leaves");

    /* Nested: (A u B) n C, C = sphere at x = 1.5 radius 0.5 (x in [1, 2]):
     * kept are B's exit at x = 1.5 (t = 6.5, inside C) and C's entry at
     * x = 1 (t = 6, inside B). */
    Object *C = sphere_new(&ar, v3(1.5, 0, 0), 0.5);
    Object *nest = csg2(&ar, CSG_INTERSECTION, csg2(&ar, CSG_UNION, A, B), C);
    expect_x_hits(nest, 2, (double[]){6, 6.5}, (Object *[]){C, B}, "nested intersection");

    /* An empty intersection's bounds: no ray meets it. */
    Object *far = sphere_new(&ar, v3(50, 0, 0), 1);
    Object *empty = csg2(&ar, CSG_INTERSECTION, A, far);
    object_prepare(empty);
    BBox eb = object_world_box(empty);
    check(eb.lo.x > eb.hi.x, "disjoint intersection has an empty box");
    k = hits(empty, v3(-5, 0, 0), v3(1, 0, 0), 0, 1e30, h);
    check(k == 0, "disjoint intersection: no hits");

    /* Coincident faces: box F = [-1,1]^3 minus G = [-.5,.5]^2 x [-1,.2],
     * whose front faces share z = -1.  Closed solids in exact arithmetic:
     * F's face inside G's footprint is on G's boundary, hence removed; G's
     * face is on F's boundary, hence kept.  Oblique rays make the rounded
     * hit point land on either side of z = -1: the first hit must still be
     * G's face at z = -1 for every ray. */
    Object *F = box_new(&ar, v3(-1, -1, -1), v3(1, 1, 1));
    Object *G = box_new(&ar, v3(-0.5, -0.5, -1), v3(0.5, 0.5, 0.2));
    Object *fg = csg2(&ar, CSG_DIFFERENCE, F, G);
    object_prepare(fg);
    int bad = 0;
    for (int i = 0; i < 1000; i++) {
        double a = (i % 37) / 37.0 - 0.5, b = (i % 23) / 23.0 - 0.5;
        Vec3 tgt = v3(0.8 * a, 0.8 * b, -1);
        Vec3 org = v3(0.3 * b - 0.1, 0.2 * a + 0.05, -7.3);
        k = hits(fg, org, v3_sub(tgt, org), 0, 1e30, h);
        if (k < 1 || h[0].obj != G || fabs(org.z + h[0].t * (tgt.z - org.z) + 1) > 1e-12)
            bad++;
    }
    char cmsg[96];
    snprintf(cmsg, sizeof cmsg, "flush-cut difference: %d of 1000 rays see other than G's face", bad);
    check(bad == 0, cmsg);

    /* Texture/interior promotion at prepare time, top-down through nested
     * nodes; a child's own texture wins. */
    static const Texture tx_outer, tx_own;
    static const Interior in_outer = {.ior = 1.5};
    Object *L1 = sphere_new(&ar, v3(0, 0, 0), 1), *L2 = sphere_new(&ar, v3(1, 0, 0), 1);
    Object *L3 = sphere_new(&ar, v3(2, 0, 0), 1);
    L2->texture = &tx_own;
    Object *inner = csg2(&ar, CSG_UNION, L1, L2);
    Object *outer = csg2(&ar, CSG_MERGE, inner, L3);
    outer->texture = &tx_outer;
    outer->interior = &in_outer;
    check(L1->texture == NULL, "no promotion before prepare");
    object_prepare(outer);
    check(inner->texture == &tx_outer && L1->texture == &tx_outer && L3->texture == &tx_outer,
          "node texture promoted to untextured children at every depth");
    check(L2->texture == &tx_own, "a child's own texture is kept");
    check(L1->interior == &in_outer && L2->interior == &in_outer, "interior promoted");

    arena_free(&ar);
    printf("test_csg: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
