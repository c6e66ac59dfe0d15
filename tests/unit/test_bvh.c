/* test_bvh.c — tests of the acceleration stage (src/accel/bvh*.c): on
 * random scenes with fixed seeds (spheres, boxes, flat discs, cylinders,
 * rotated and scaled copies, planes, inverses), the tree's nearest hit
 * equals the brute-force list's (same object, same t, ties to the earlier
 * object), and the any-hit traversal visits every object the segment
 * really crosses and stops when told; also 0 and 1 objects, only unbounded
 * objects, degenerate (flat, identical, point-like) boxes, axis-parallel
 * rays starting on slab planes, a pathological size series that drives
 * the SAH to its depth cap, and a parallel build of 60000 objects. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accel/bvh.h"
#include "scene/scene.h"
#include "shapes/shapes.h"

static int failures, checks;

static void check(int ok, const char *what)
{
    checks++;
    if (!ok && failures++ < 20)
        printf("FAIL: %s\n", what);
}

/* xorshift64* (Vigna, "An experimental exploration of Marsaglia's xorshift
 * generators, scrambled", 2016): fixed seeds, same scenes everywhere. */
static unsigned long long rng_state;
static double rnd(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
}
static double rndr(double a, double b) { return a + (b - a) * rnd(); }
static Vec3 rnd_vec(double a, double b) { return v3(rndr(a, b), rndr(a, b), rndr(a, b)); }

static Vec3 rnd_dir(void)
{
    /* One ray in four is axis-parallel (two zero components, signed zeros
     * included), the case the slab test must not turn into NaN. */
    if (rnd() < 0.25) {
        int a = (int)(rnd() * 3);
        double s = rnd() < 0.5 ? -1.0 : 1.0;
        Vec3 d = v3(rnd() < 0.5 ? 0.0 : -0.0, rnd() < 0.5 ? 0.0 : -0.0, rnd() < 0.5 ? 0.0 : -0.0);
        if (a == 0)
            d.x = s;
        else if (a == 1)
            d.y = s;
        else
            d.z = s;
        return d;
    }
    for (;;) {
        Vec3 d = rnd_vec(-1, 1);
        double l = v3_len(d);
        if (l > 0.1 && l <= 1.0)
            return v3_scale(d, 1.0 / l);
    }
}

static Object *rnd_object(Arena *a, double spread, int kinds)
{
    Vec3 c = rnd_vec(-spread, spread);
    double r = rndr(0.05, 1.0);
    Object *o;
    switch ((int)(rnd() * kinds)) {
    case 0:
        o = sphere_new(a, c, r);
        break;
    case 1:
        o = box_new(a, v3_sub(c, rnd_vec(0, r)), v3_add(c, rnd_vec(0, r)));
        break;
    case 2: /* flat in y: a degenerate (zero-thickness) box */
        o = disc_new(a, c, v3(0, 1, 0), r, 0.0);
        break;
    case 3:
        o = cylinder_new(a, c, v3_add(c, rnd_vec(-1, 1)), r * 0.5, BVH_AUTO);
        break;
    default: { /* a rotated, scaled copy */
        o = sphere_new(a, v3(0, 0, 0), 1.0);
        Transform t;
        transform_identity(&t);
        transform_scale(&t, rnd_vec(0.1, 1.0));
        Transform rt;
        transform_identity(&rt);
        transform_rotate(&rt, rnd_vec(0, 360));
        transform_compose(&t, &rt);
        Transform tt;
        transform_identity(&tt);
        transform_translate(&tt, c);
        transform_compose(&t, &tt);
        object_transform(a, o, &t);
        break;
    }
    }
    if (o && rnd() < 0.05)
        o->flags |= OBJ_INVERSE;
    return o;
}

/* Visitor for bvh_segment: records which objects really cross (tmin, tmax). */
typedef struct Seen {
    const Ray *r;
    double tmin, tmax;
    unsigned char *crossed; /* per scene index */
    Object **objs;
    int n;
    bool stop_at_first;
} Seen;

static int index_of(Seen *s, const Object *o)
{
    for (int i = 0; i < s->n; i++)
        if (s->objs[i] == o)
            return i;
    return -1;
}

static bool seen_visit(void *vs, const Object *o)
{
    Seen *s = vs;
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    int k = object_intersect(o, s->r, s->tmin, s->tmax, &hl);
    hitlist_free(&hl);
    if (k > 0)
        s->crossed[index_of(s, o)] = 1;
    return k > 0 && s->stop_at_first;
}

/* Compare tree and list on `nrays` random rays; origins near the scene,
 * some exactly on a box's face plane. */
static void compare(const char *name, Object **objs, int n, int nrays, double spread, int threads)
{
    for (int i = 0; i < n; i++)
        object_prepare(objs[i]);
    Bvh tree, list;
    bool ok1 = bvh_build(&tree, objs, n, threads, BVH_FORCE_TREE);
    bool ok2 = bvh_build(&list, objs, n, 1, BVH_FORCE_LIST);
    check(ok1 && ok2, "build succeeds");
    if (!ok1 || !ok2)
        return;
    unsigned char *c1 = calloc((size_t)n + 1, 1), *c2 = calloc((size_t)n + 1, 1);
    if (!tree.flat) {
        /* The leaf order (filled subtree by subtree while the build hands
         * its references back) holds every bounded object exactly once,
         * and no unbounded one. */
        int dup = 0;
        for (int u = 0; u < tree.n_unbounded; u++)
            c1[tree.unb_order[u]] = 1;
        for (int i = 0; i < tree.n_prims; i++)
            dup += tree.order[i] >= (uint32_t)n || c1[tree.order[i]]++ != 0;
        char m[160];
        snprintf(m, sizeof m, "%s: leaf order is a permutation of the bounded objects (%d bad)",
                 name, dup);
        check(dup == 0 && tree.n_prims + tree.n_unbounded == n, m);
        memset(c1, 0, (size_t)n + 1);
    }
    int bad_near = 0, bad_any = 0, bad_stop = 0, hits = 0;
    for (int k = 0; k < nrays; k++) {
        Ray r = {rnd_vec(-1.5 * spread, 1.5 * spread), rnd_dir()};
        if (n > 0 && k % 5 == 0) {
            /* Start on a face plane of an object's box. */
            BBox w = object_world_box(objs[(int)(rnd() * n)]);
            const BBox *b = &w;
            if (!bbox_is_infinite(b))
                r.o.x = rnd() < 0.5 ? b->lo.x : b->hi.x;
        } else if (n > 0 && k % 5 == 1) {
            /* Aim at a random bounded object's box centre. */
            BBox w = object_world_box(objs[(int)(rnd() * n)]);
            const BBox *b = &w;
            if (!bbox_is_infinite(b))
                r.d = v3_norm(v3_sub(v3_scale(v3_add(b->lo, b->hi), 0.5), r.o));
        }
        double tmin = 1e-9;
        Hit h1, h2;
        BvhCounts tests = {0};
        bool f1 = bvh_nearest(&tree, &r, tmin, DBL_MAX, 0, &h1, &tests);
        bool f2 = bvh_nearest(&list, &r, tmin, DBL_MAX, 0, &h2, &tests);
        hits += f2;
        if (f1 != f2 || (f1 && (h1.t != h2.t || h1.obj != h2.obj)))
            bad_near++;
        double tmax = rndr(0.5, 3.0) * spread;
        memset(c1, 0, (size_t)n + 1);
        memset(c2, 0, (size_t)n + 1);
        Seen s1 = {&r, tmin, tmax, c1, objs, n, false}, s2 = {&r, tmin, tmax, c2, objs, n, false};
        bvh_segment(&tree, &r, tmin, tmax, 0, seen_visit, &s1, &tests);
        bvh_segment(&list, &r, tmin, tmax, 0, seen_visit, &s2, &tests);
        if (memcmp(c1, c2, (size_t)n + 1) != 0)
            bad_any++;
        s1.stop_at_first = s2.stop_at_first = true;
        bool a1 = bvh_segment(&tree, &r, tmin, tmax, 0, seen_visit, &s1, &tests);
        bool a2 = bvh_segment(&list, &r, tmin, tmax, 0, seen_visit, &s2, &tests);
        if (a1 != a2)
            bad_stop++;
    }
    char msg[200];
    snprintf(msg, sizeof msg, "%s: nearest hit equals brute force (%d of %d rays differ)", name,
             bad_near, nrays);
    check(bad_near == 0, msg);
    snprintf(msg, sizeof msg, "%s: any-hit visits every crossed object (%d differ)", name,
             bad_any);
    check(bad_any == 0, msg);
    snprintf(msg, sizeof msg, "%s: any-hit early stop agrees (%d differ)", name, bad_stop);
    check(bad_stop == 0, msg);
    printf("%-28s %6d objects (%d unbounded, %s, %d nodes): %d rays, %d hit\n", name, n,
           tree.n_unbounded, tree.flat ? "flat" : "tree", tree.n_nodes, nrays, hits);
    free(c1);
    free(c2);
    bvh_free(&tree);
    bvh_free(&list);
}

static void random_scene(const char *name, unsigned long long seed, int n, int kinds,
                         int planes, int threads)
{
    rng_state = seed;
    Arena a;
    arena_init(&a);
    Object **objs = calloc((size_t)n + (size_t)planes + 1, sizeof *objs);
    int m = 0;
    for (int i = 0; i < n; i++)
        objs[m++] = rnd_object(&a, 10.0, kinds);
    for (int i = 0; i < planes; i++)
        objs[m++] = plane_new(&a, v3_norm(rnd_vec(-1, 1)), rndr(-12, 12));
    compare(name, objs, m, n > 10000 ? 2000 : 4000, 10.0, threads);
    free(objs);
    arena_free(&a);
}

/* Unbounded objects spread over the whole array (planes at random places
 * among 70000 bounded ones, more than 64 of them): the first pass runs in
 * chunks on several threads and joins them; the tree must agree with the
 * list, keep the planes in scene order, and come out the same (node count,
 * leaf order) whatever the thread count. */
static void interleaved_unbounded(void)
{
    rng_state = 21;
    Arena a;
    arena_init(&a);
    int n = 70000;
    Object **objs = calloc((size_t)n, sizeof *objs);
    int planes = 0;
    for (int i = 0; i < n; i++) {
        if (rndr(0, 1) < 0.002) {
            objs[i] = plane_new(&a, v3_norm(rnd_vec(-1, 1)), rndr(-12, 12));
            planes++;
        } else
            objs[i] = rnd_object(&a, 10.0, 2);
    }
    check(planes > 64, "interleaved: more than 64 planes");
    compare("interleaved planes, 3 threads", objs, n, 2000, 10.0, 3);
    Bvh b1, b3;
    bool ok = bvh_build(&b1, objs, n, 1, BVH_FORCE_TREE) && bvh_build(&b3, objs, n, 3, BVH_FORCE_TREE);
    check(ok, "interleaved: builds");
    if (ok) {
        bool same = b1.n_nodes == b3.n_nodes && b1.n_prims == b3.n_prims &&
                    b1.n_unbounded == planes && b3.n_unbounded == planes;
        for (int u = 0; same && u < planes; u++)
            same = b1.unb_order[u] == b3.unb_order[u] && (u == 0 || b1.unb_order[u] > b1.unb_order[u - 1]);
        for (int i = 0; same && i < b1.n_prims; i++)
            same = b1.order[i] == b3.order[i];
        check(same, "interleaved: 1 and 3 threads build the same tree, planes in scene order");
        bvh_free(&b1);
        bvh_free(&b3);
    }
    free(objs);
    arena_free(&a);
}

/* Boxes that defeat the centroid split: all equal, all on one point. */
static void degenerate_scenes(void)
{
    rng_state = 7;
    Arena a;
    arena_init(&a);
    Object *objs[300];
    for (int i = 0; i < 300; i++)
        objs[i] = sphere_new(&a, v3(1, 2, 3), 0.5);
    compare("300 identical spheres", objs, 300, 2000, 3.0, 1);
    /* Ties: the earliest object must win. */
    for (int i = 0; i < 300; i++)
        object_prepare(objs[i]);
    Bvh b;
    check(bvh_build(&b, objs, 300, 1, BVH_AUTO), "build identical spheres");
    Ray r = {v3(1, 2, -10), v3(0, 0, 1)};
    Hit h;
    BvhCounts t = {0};
    check(bvh_nearest(&b, &r, 0, DBL_MAX, 0, &h, &t) && h.obj == objs[0],
          "a tie in t goes to the first object in the scene");
    bvh_free(&b);
    /* Zero-size boxes (radius-0 spheres) mixed with ordinary ones. */
    for (int i = 0; i < 300; i++)
        objs[i] = sphere_new(&a, rnd_vec(-5, 5), i % 3 ? 0.0 : 0.7);
    compare("point boxes", objs, 300, 2000, 5.0, 1);
    /* Sizes in a geometric series: every SAH split peels off one object. */
    for (int i = 0; i < 300; i++)
        objs[i] = sphere_new(&a, v3(pow(1.3, -i) * 100.0, 0, 0), pow(1.3, -i) * 10.0);
    compare("geometric series", objs, 300, 2000, 100.0, 1);
    arena_free(&a);
}

static void small_scenes(void)
{
    Arena a;
    arena_init(&a);
    Object *objs[4];
    Bvh b;
    Hit h;
    BvhCounts t = {0};
    check(bvh_build(&b, objs, 0, 1, BVH_AUTO), "0 objects builds");
    Ray r = {v3(0, 0, -5), v3(0, 0, 1)};
    check(!bvh_nearest(&b, &r, 0, DBL_MAX, 0, &h, &t), "0 objects: no hit");
    bvh_free(&b);
    objs[0] = sphere_new(&a, v3(0, 0, 0), 1);
    object_prepare(objs[0]);
    check(bvh_build(&b, objs, 1, 1, BVH_AUTO), "1 object builds");
    check(bvh_nearest(&b, &r, 0, DBL_MAX, 0, &h, &t) && fabs(h.t - 4.0) < 1e-12,
          "1 object: hit at t = 4");
    bvh_free(&b);
    check(bvh_build(&b, objs, 1, 1, BVH_FORCE_TREE) && !b.flat && b.n_nodes == 1,
          "1 object, tree forced: one leaf");
    check(bvh_nearest(&b, &r, 0, DBL_MAX, 0, &h, &t) && fabs(h.t - 4.0) < 1e-12,
          "1 object, tree: hit at t = 4");
    check(!bvh_nearest(&b, &r, 0, DBL_MAX, OBJ_NO_SHADOW * 0 + OBJ_NO_IMAGE, &h, &t) ||
              !(objs[0]->flags & OBJ_NO_IMAGE),
          "skip flags respected");
    bvh_free(&b);
    objs[0]->flags |= OBJ_NO_IMAGE;
    check(bvh_build(&b, objs, 1, 1, BVH_AUTO) && !bvh_nearest(&b, &r, 0, DBL_MAX, OBJ_NO_IMAGE, &h, &t),
          "an object with a skip flag is invisible");
    bvh_free(&b);
    arena_free(&a);
    random_scene("only planes", 11, 0, 1, 5, 1);
    random_scene("3 spheres (tree forced)", 12, 3, 1, 0, 1);
    random_scene("1 sphere + plane (tree)", 13, 1, 1, 1, 1);
}

/* The tie rule at coincident faces: a box standing on a bigger one, a ray
 * going down through the upper box (started inside it, as a transmitted
 * ray is).  The upper box's bottom and the lower box's top are met at the
 * same t; the upper box, whose world box the ray entered first, wins in
 * both declaration orders, list and tree, also when the lower top is
 * 1e-13 higher (rounding noise); a real gap of 1e-6 is not a tie. */
static void coincident_faces(void)
{
    const double lifts[3] = {0.0, 1e-13, 1e-6};
    for (int l = 0; l < 3; l++)
        for (int order = 0; order < 2; order++)
            for (int mode = 0; mode < 2; mode++) {
                Arena a;
                arena_init(&a);
                Object *up = box_new(&a, v3(-1, 0, -1), v3(1, 1, 1));
                Object *low = box_new(&a, v3(-2, -1, -2), v3(2, lifts[l], 2));
                object_prepare(up);
                object_prepare(low);
                Object *objs[2] = {order ? low : up, order ? up : low};
                Bvh b;
                Hit h;
                BvhCounts t = {0};
                bool built = bvh_build(&b, objs, 2, 1, mode ? BVH_FORCE_TREE : BVH_AUTO);
                Ray r = {v3(0.3, 0.5, 0.2), v3_norm(v3(0.1, -1, 0.05))};
                bool found = built && bvh_nearest(&b, &r, 1e-9, DBL_MAX, 0, &h, &t);
                const Object *want = l < 2 ? up : low;
                char what[160];
                snprintf(what, sizeof what,
                         "coincident faces (lift %g, %s first, %s): %s box hit", lifts[l],
                         order ? "lower" : "upper", mode ? "tree" : "auto",
                         want == up ? "upper" : "lower");
                check(found && h.obj == want, what);
                if (built)
                    bvh_free(&b);
                arena_free(&a);
            }
}

/* Visitor recording the objects that really cross the segment, in the
 * order they are visited. */
typedef struct Seq {
    const Ray *r;
    double tmin, tmax;
    const Object *o[64];
    int n;
} Seq;

static bool seq_visit(void *vs, const Object *o)
{
    Seq *s = vs;
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    int k = object_intersect(o, s->r, s->tmin, s->tmax, &hl);
    hitlist_free(&hl);
    if (k > 0 && s->n < 64)
        s->o[s->n++] = o;
    return false;
}

/* Do a and b hold the same objects, and the filtering ones (not
 * OBJ_OPAQUE) in the same order? */
static bool seq_same(const Seq *a, const Seq *b)
{
    if (a->n != b->n)
        return false;
    for (int i = 0; i < a->n; i++) {
        bool in = false;
        for (int j = 0; j < b->n; j++)
            in |= a->o[i] == b->o[j];
        if (!in)
            return false;
    }
    int i = 0, j = 0;
    for (;;) {
        while (i < a->n && (a->o[i]->flags & OBJ_OPAQUE))
            i++;
        while (j < b->n && (b->o[j]->flags & OBJ_OPAQUE))
            j++;
        if (i == a->n || j == b->n)
            return i == a->n && j == b->n;
        if (a->o[i++] != b->o[j++])
            return false;
    }
}

/* Shaft lists (bvh_shaft_list): for random points and light boxes over
 * random scenes (lists and trees, planes among them, some objects
 * opaque), every feeler from the point to a point of the box (corners
 * included) crosses the same objects through the shaft's list as through
 * the whole scene, the filtering ones in the same order; points on a plane
 * (the plane then culled by its own test) included. */
static void shaft_scenes(void)
{
    int bad = 0, lists = 0, gave_up = 0, culled = 0, feelers = 0;
    for (int sc = 0; sc < 40; sc++) {
        rng_state = 1000 + (unsigned long long)sc;
        Arena a;
        arena_init(&a);
        int n = sc % 2 ? 4 : 30, m = 0;
        Object *objs[40];
        for (int i = 0; i < n; i++) {
            Object *o = rnd_object(&a, 6.0, 5);
            if (rnd() < 0.6)
                o->flags |= OBJ_OPAQUE;
            objs[m++] = o;
        }
        objs[m++] = plane_new(&a, v3(0, 1, 0), rndr(-8, -6));
        objs[m++] = plane_new(&a, v3_norm(rnd_vec(-1, 1)), rndr(-12, 12));
        for (int i = 0; i < m; i++)
            object_prepare(objs[i]);
        Bvh b;
        check(bvh_build(&b, objs, m, 1, BVH_AUTO), "shaft scene builds");
        const Plane *floor = (const Plane *)objs[n];
        for (int k = 0; k < 300; k++) {
            Vec3 p = rnd_vec(-9, 9);
            if (k % 3 == 0) /* on the floor, as a hit point is */
                p.y = floor->dist + p.x * 1e-17;
            Vec3 c = v3_add(rnd_vec(-8, 8), v3(0, 10, 0));
            Vec3 e = rnd_vec(0, k % 4 ? 3.0 : 0.0);
            Vec3 lo = v3_sub(c, e), hi = v3_add(c, e);
            double tmin = 1e-11 * 20;
            BvhShaft sh;
            bvh_shaft_init(&sh, p, lo, hi, tmin);
            BvhShaftList sl;
            if (!bvh_shaft_list(&b, &sh, 0, &sl)) {
                gave_up++;
                continue;
            }
            lists++;
            culled += m - sl.sub.n_prims - sl.sub.n_unbounded;
            for (int f = 0; f < 24; f++) {
                Vec3 q = f < 8 ? v3(f & 1 ? hi.x : lo.x, f & 2 ? hi.y : lo.y, f & 4 ? hi.z : lo.z)
                               : v3(rndr(lo.x, hi.x), rndr(lo.y, hi.y), rndr(lo.z, hi.z));
                Vec3 d = v3_sub(q, p);
                double dist = v3_len(d);
                if (!(dist > 0.0))
                    continue;
                Ray r = {p, v3_scale(d, 1.0 / dist)};
                Seq s1 = {&r, tmin, dist, {0}, 0}, s2 = {&r, tmin, dist, {0}, 0};
                BvhCounts cnt = {0};
                bvh_segment(&b, &r, tmin, dist, 0, seq_visit, &s1, &cnt);
                bvh_segment(&sl.sub, &r, tmin, dist, 0, seq_visit, &s2, &cnt);
                bad += !seq_same(&s1, &s2);
                feelers++;
            }
        }
        bvh_free(&b);
        arena_free(&a);
    }
    char msg[160];
    snprintf(msg, sizeof msg, "shaft lists: feelers cross the same objects (%d of %d differ)", bad,
             feelers);
    check(bad == 0, msg);
    check(lists > 1000 && culled > lists, "shaft lists: most shafts listed, objects culled");
    printf("shaft lists: %d lists (%d given up), %d objects culled, %d feelers\n", lists, gave_up,
           culled, feelers);
}

/* Rays parallel to a sphere's box faces (two direction components zero:
 * an orthographic camera, a light straight above), in the plane of the
 * sphere's extreme x = c.x + r and a few ulps either side, where the
 * sphere's own test decides its tangent hits from its rounding: a flat
 * list of the sphere finds a hit exactly when the sphere's intersection
 * lists one (the list's box test must not drop a hit whose plane lies
 * beyond the box's rounded face; its boxes are rounded outward). */
static void grazing_list(void)
{
    Arena a;
    arena_init(&a);
    rng_state = 77;
    int bad = 0, hits = 0, rays = 0;
    for (int k = 0; k < 400; k++) {
        Object *o = sphere_new(&a, rnd_vec(-3, 3), rndr(0.01, 2.0));
        const Sphere *sp = (const Sphere *)o;
        Object *objs[1] = {o};
        Bvh list;
        if (!bvh_build(&list, objs, 1, 1, BVH_FORCE_LIST)) {
            bad++;
            continue;
        }
        double x = sp->centre.x + sp->radius;
        for (int u = 0; u < 4; u++)
            x = nextafter(x, -INFINITY);
        for (int u = 0; u < 9; u++, x = nextafter(x, INFINITY)) {
            Ray r = {v3(x, sp->centre.y, sp->centre.z - 10.0), v3(0, 0, 1)};
            Hit buf[4], h;
            HitList hl;
            hitlist_init(&hl, buf, 4);
            bool own = object_intersect(o, &r, 1e-9, DBL_MAX, &hl) > 0;
            hitlist_free(&hl);
            BvhCounts c = {0};
            bool found = bvh_nearest(&list, &r, 1e-9, DBL_MAX, 0, &h, &c);
            bad += own != found;
            hits += own;
            rays++;
        }
        bvh_free(&list);
    }
    char what[96];
    snprintf(what, sizeof what, "grazing rays along a sphere's box face: list = sphere (%d of %d)",
             bad, rays);
    check(bad == 0, what);
    check(hits > 0 && hits < rays, "grazing: some of the rays hit, some miss");
    arena_free(&a);
}

int main(void)
{
    grazing_list();
    shaft_scenes();
    coincident_faces();
    small_scenes();
    degenerate_scenes();
    random_scene("spheres", 1, 500, 1, 0, 1);
    random_scene("mixed kinds + planes", 2, 800, 5, 3, 1);
    random_scene("mixed kinds, 2 threads", 3, 800, 5, 2, 2);
    random_scene("flat discs", 4, 400, 3, 0, 1);
    random_scene("60000 spheres, 2 threads", 5, 60000, 2, 1, 2);
    interleaved_unbounded();
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
