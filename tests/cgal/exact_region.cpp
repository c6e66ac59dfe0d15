// exact_region.cpp — tests stage (CGAL exact check): the world boxes that
// csg_region.c gives intersection, difference and clipped_by nodes of
// quadrics and planes, against points of the exact region.
//
// Every input (the children's stored coefficients, their inverse matrices,
// the ray origins and directions) is a double, hence a rational.  Along a
// random ray o + t d each child's surface is met where, in the child's own
// space (x = inv (o + t d), exactly), its quadric (or plane) vanishes: a
// polynomial in t with exact rational coefficients (CGAL::Gmpq), whose real
// roots are found exactly and located to ~2^-200 (exact_roots.h); the rays
// are aimed at povtrace's box and a little beyond its faces.  Such a
// point, rounded to a rational, is tested exactly against every child's
// inside (a node's rule: intersection all, difference the first and not
// the others, clip the object's surface and the clipping objects), its
// boundary included within BAND (the root's location error is ~1e-60 of
// the values tested, BAND is far above it and far below any gap).  A point
// of the region must lie in povtrace's box (an exact comparison with its
// double bounds): no hit of the node can then be culled by it.  Random
// quadrics of every kind (ellipsoid, cylinder, cone, paraboloids,
// hyperboloids), 1 to 3 planes, random inverse flags, transforms on the
// node or on each child, and nested clip nodes.  Prints one line per node
// kind; exit 0 iff no region point falls outside a box and enough boxes
// were finite for the check to mean something.
#include <cstdio>
#include <random>
#include <vector>

#include "exact_roots.h"

extern "C" {
#include "math/matrix.h"
#include "scene/arena.h"
}
#include "scene/scene.h"
#include "shapes/csg.h"
#include "shapes/shapes.h"

static const double BAND = 1e-24;

static std::mt19937_64 rng(20261218);
static double uni(double lo, double hi)
{
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

struct QV {
    Q x, y, z;
};

// x = inv p, exactly.
static QV to_local(const Object *o, const QV &p)
{
    if (!o->trans)
        return p;
    const Matrix &m = o->trans->inv;
    QV r;
    r.x = Q(m.m[0][0]) * p.x + Q(m.m[0][1]) * p.y + Q(m.m[0][2]) * p.z + Q(m.m[0][3]);
    r.y = Q(m.m[1][0]) * p.x + Q(m.m[1][1]) * p.y + Q(m.m[1][2]) * p.z + Q(m.m[1][3]);
    r.z = Q(m.m[2][0]) * p.x + Q(m.m[2][1]) * p.y + Q(m.m[2][2]) * p.z + Q(m.m[2][3]);
    return r;
}

// The direction part only (no translation).
static QV to_local_dir(const Object *o, const QV &d)
{
    if (!o->trans)
        return d;
    const Matrix &m = o->trans->inv;
    QV r;
    r.x = Q(m.m[0][0]) * d.x + Q(m.m[0][1]) * d.y + Q(m.m[0][2]) * d.z;
    r.y = Q(m.m[1][0]) * d.x + Q(m.m[1][1]) * d.y + Q(m.m[1][2]) * d.z;
    r.z = Q(m.m[2][0]) * d.x + Q(m.m[2][1]) * d.y + Q(m.m[2][2]) * d.z;
    return r;
}

// The child's defining polynomial at local point x (quadric Q, plane n.x -
// dist), with the size of its terms in *mag.
static Q leaf_value(const Object *o, const QV &x, double *mag)
{
    if (o->cls == &plane_class) {
        const Plane *p = (const Plane *)o;
        Q v = Q(p->normal.x) * x.x + Q(p->normal.y) * x.y + Q(p->normal.z) * x.z - Q(p->dist);
        *mag = 1.0 + std::fabs(CGAL::to_double(x.x)) + std::fabs(CGAL::to_double(x.y)) +
               std::fabs(CGAL::to_double(x.z)) + std::fabs(p->dist);
        return v;
    }
    const Quadric *q = (const Quadric *)o;
    Q v = Q(q->a) * x.x * x.x + Q(q->b) * x.y * x.y + Q(q->c) * x.z * x.z + Q(q->d) * x.x * x.y +
          Q(q->e) * x.x * x.z + Q(q->f) * x.y * x.z + Q(q->g) * x.x + Q(q->h) * x.y +
          Q(q->i) * x.z + Q(q->j);
    double s = 1.0 + std::fabs(CGAL::to_double(x.x)) + std::fabs(CGAL::to_double(x.y)) +
               std::fabs(CGAL::to_double(x.z));
    *mag = s * s *
           (1.0 + std::fabs(q->a) + std::fabs(q->b) + std::fabs(q->c) + std::fabs(q->d) +
            std::fabs(q->e) + std::fabs(q->f) + std::fabs(q->g) + std::fabs(q->h) +
            std::fabs(q->i) + std::fabs(q->j));
    return v;
}

// Is world point p in the closure of leaf o's inside (its inverse flag
// applied; within BAND)?
static bool leaf_in(const Object *o, const QV &p)
{
    double mag;
    double v = CGAL::to_double(leaf_value(o, to_local(o, p), &mag));
    if (o->flags & OBJ_INVERSE)
        v = -v;
    return v <= BAND * mag;
}

// Is p in the closure of leaf o's outside?
static bool leaf_out(const Object *o, const QV &p)
{
    double mag;
    double v = CGAL::to_double(leaf_value(o, to_local(o, p), &mag));
    if (o->flags & OBJ_INVERSE)
        v = -v;
    return v >= -BAND * mag;
}

// Is p in the closure of the region node o's hits lie in?  surface: p is
// on the surface of a clip's object (the only surface its hits are on), so
// that object's inside is not asked.
static bool node_in(const Object *o, const QV &p, bool surface)
{
    if (o->cls != &csg_class)
        return surface || leaf_in(o, p);
    const Csg *c = (const Csg *)o;
    bool in = true;
    for (int j = 0; j < c->n && in; j++) {
        const Object *ch = c->children[j];
        if (c->kind == CSG_CLIP && j == 0)
            in = node_in(ch, p, surface);
        else if (c->kind == CSG_DIFFERENCE && j > 0)
            in = ch->cls == &csg_class || leaf_out(ch, p);
        else
            in = node_in(ch, p, false);
    }
    if (o->flags & OBJ_INVERSE)
        return true; /* the outside of a node: not bounded by it */
    return in;
}

// Every leaf under o.
static void leaves(const Object *o, std::vector<const Object *> &out)
{
    if (o->cls != &csg_class) {
        out.push_back(o);
        return;
    }
    const Csg *c = (const Csg *)o;
    for (int j = 0; j < c->n; j++)
        leaves(c->children[j], out);
}

// Exact roots t of leaf o's polynomial along o + t d, t in (0, 4] (the
// rays below reach the box at t < 1).
static void leaf_roots(const Object *o, Vec3 org, Vec3 dir, std::vector<ExactRoot> &roots)
{
    QV wo = {Q(org.x), Q(org.y), Q(org.z)}, wd = {Q(dir.x), Q(dir.y), Q(dir.z)};
    QV lo = to_local(o, wo), ld = to_local_dir(o, wd);
    QPoly p;
    if (o->cls == &plane_class) {
        const Plane *pl = (const Plane *)o;
        Q a = Q(pl->normal.x) * ld.x + Q(pl->normal.y) * ld.y + Q(pl->normal.z) * ld.z;
        Q b =
            Q(pl->normal.x) * lo.x + Q(pl->normal.y) * lo.y + Q(pl->normal.z) * lo.z - Q(pl->dist);
        p = {a, b};
    } else {
        const Quadric *q = (const Quadric *)o;
        auto bil = [&](const QV &u, const QV &v) {
            return Q(q->a) * u.x * v.x + Q(q->b) * u.y * v.y + Q(q->c) * u.z * v.z +
                   Q(q->d) * (u.x * v.y + u.y * v.x) / Q(2) +
                   Q(q->e) * (u.x * v.z + u.z * v.x) / Q(2) +
                   Q(q->f) * (u.y * v.z + u.z * v.y) / Q(2);
        };
        Q a = bil(ld, ld);
        Q b = Q(2) * bil(lo, ld) + Q(q->g) * ld.x + Q(q->h) * ld.y + Q(q->i) * ld.z;
        Q c = bil(lo, lo) + Q(q->g) * lo.x + Q(q->h) * lo.y + Q(q->i) * lo.z + Q(q->j);
        p = {a, b, c};
    }
    roots.clear();
    exact_real_roots(p, 0.0, 4.0, roots);
}

static bool in_box(const BBox &b, const QV &p)
{
    return p.x >= Q(b.lo.x) && p.x <= Q(b.hi.x) && p.y >= Q(b.lo.y) && p.y <= Q(b.hi.y) &&
           p.z >= Q(b.lo.z) && p.z <= Q(b.hi.z);
}

// A random quadric of one of the kinds, scaled and (sometimes) inverted.
static Object *rand_quadric(Arena *a)
{
    double s = uni(0.3, 2.0), k = uni(0.1, 1.0);
    Object *q;
    switch (rng() % 6) {
    case 0: /* ellipsoid */
        q = quadric_new(a, v3(1, uni(0.2, 3), uni(0.2, 3)), v3(0, 0, 0), v3(0, 0, 0), -s);
        break;
    case 1: /* cylinder */
        q = quadric_new(a, v3(1, 0, uni(0.2, 3)), v3(0, 0, 0), v3(0, 0, 0), -s);
        break;
    case 2: /* cone */
        q = quadric_new(a, v3(1, -k, 1), v3(0, 0, 0), v3(0, 0, 0), 0);
        break;
    case 3: /* elliptic paraboloid */
        q = quadric_new(a, v3(1, 0, uni(0.2, 3)), v3(0, 0, 0), v3(0, -s, 0), 0);
        break;
    case 4: /* one-sheet hyperboloid */
        q = quadric_new(a, v3(1, -k, 1), v3(0, 0, 0), v3(0, 0, 0), -s);
        break;
    default: /* two-sheet hyperboloid */
        q = quadric_new(a, v3(-1, k, -1), v3(0, 0, 0), v3(0, 0, 0), -s);
        break;
    }
    if (rng() % 5 == 0)
        q->flags |= OBJ_INVERSE;
    return q;
}

static Object *rand_plane(Arena *a)
{
    Vec3 n = v3_norm(v3(uni(-1, 1), uni(-1, 1), uni(-1, 1)));
    Object *p = plane_new(a, n, uni(-1.5, 1.5));
    if (rng() % 5 == 0)
        p->flags |= OBJ_INVERSE;
    return p;
}

static void rand_transform(Transform *t)
{
    Transform s, r, m;
    transform_scale(&s, v3(uni(0.3, 3), uni(0.3, 3), uni(0.3, 3)));
    transform_rotate(&r, v3(uni(0, 360), uni(0, 360), uni(0, 360)));
    transform_translate(&m, v3(uni(-3, 3), uni(-3, 3), uni(-3, 3)));
    *t = s;
    transform_compose(t, &r);
    transform_compose(t, &m);
}

int main()
{
    const char *names[] = {"intersection", "difference", "clip", "nested clip"};
    bool ok = true;
    for (int kind = 0; kind < 4; kind++) {
        long nodes = 0, finite = 0, points = 0, in_region = 0, outside = 0;
        for (int it = 0; it < 400; it++) {
            Arena ar;
            arena_init(&ar);
            bool each = rng() % 2 == 0; /* a transform per child, or one on the node */
            std::vector<Object *> kids;
            kids.push_back(rand_quadric(&ar));
            int np = 1 + (int)(rng() % 3);
            for (int i = 0; i < np; i++)
                kids.push_back(rand_plane(&ar));
            if (each)
                for (Object *k : kids) {
                    Transform t;
                    rand_transform(&t);
                    object_transform(&ar, k, &t);
                }
            Object *node;
            if (kind == 0)
                node = csg_new(&ar, CSG_INTERSECTION, kids.data(), (int)kids.size());
            else if (kind == 1)
                node = csg_new(&ar, CSG_DIFFERENCE, kids.data(), (int)kids.size());
            else if (kind == 2)
                node = csg_new(&ar, CSG_CLIP, kids.data(), (int)kids.size());
            else {
                Object *inner = csg_new(&ar, CSG_CLIP, kids.data(), 2);
                std::vector<Object *> outer = {inner};
                outer.insert(outer.end(), kids.begin() + 2, kids.end());
                outer.push_back(rand_plane(&ar));
                node = csg_new(&ar, CSG_CLIP, outer.data(), (int)outer.size());
            }
            if (!each) {
                Transform t;
                rand_transform(&t);
                object_transform(&ar, node, &t);
            }
            object_prepare(node);
            BBox box = object_world_box(node);
            nodes++;
            if (bbox_is_infinite(&box)) {
                arena_free(&ar);
                continue;
            }
            finite++;
            /* the surfaces hits come from: a clip's object only */
            std::vector<const Object *> lv;
            if (kind >= 2)
                lv.push_back(kids[0]);
            else
                leaves(node, lv);
            std::vector<ExactRoot> roots;
            for (int ray = 0; ray < 400; ray++) {
                Vec3 u = v3_norm(v3(uni(-1, 1), uni(-1, 1), uni(-1, 1)));
                /* aimed at the box, a little beyond its faces too */
                Vec3 mid = v3_scale(v3_add(box.lo, box.hi), 0.5), half = v3_sub(box.hi, mid);
                Vec3 org = v3_add(mid, v3_scale(u, 12 + 4 * v3_len(half)));
                Vec3 aim = v3(mid.x + uni(-1.1, 1.1) * half.x, mid.y + uni(-1.1, 1.1) * half.y,
                              mid.z + uni(-1.1, 1.1) * half.z);
                Vec3 dir = v3_sub(aim, org);
                for (const Object *l : lv) {
                    leaf_roots(l, org, dir, roots);
                    for (const ExactRoot &r : roots) {
                        Q t = Q(r.hi) + Q(r.lo);
                        QV p = {Q(org.x) + t * Q(dir.x), Q(org.y) + t * Q(dir.y),
                                Q(org.z) + t * Q(dir.z)};
                        points++;
                        if (!node_in(node, p, true))
                            continue;
                        in_region++;
                        if (!in_box(box, p))
                            outside++;
                    }
                }
            }
            arena_free(&ar);
        }
        bool pass = outside == 0 && finite >= 20 && in_region >= 1000;
        std::printf("exact_region %-13s nodes %4ld finite boxes %4ld surface points %7ld in "
                    "region %6ld outside the box %ld  %s\n",
                    names[kind], nodes, finite, points, in_region, outside, pass ? "ok" : "FAIL");
        ok = ok && pass;
    }
    return ok ? 0 : 1;
}
