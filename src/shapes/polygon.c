/* polygon.c — shapes stage: POV-Ray's planar polygon.
 *
 * Construction finds the plane (Newell's method, robust for concave and
 * nearly collinear point lists), a 2-D frame in it, and the edge list of
 * the sub-polygons (POV-Ray's rule: a sub-polygon is closed when its first
 * point comes again; an unclosed last one is closed).  A ray hit is the
 * plane crossing whose 2-D point the crossing-number rule (count the edges
 * crossed by a ray along +x in the plane, odd = inside) puts inside, which
 * gives POV-Ray's even-odd fill across overlapping and nested
 * sub-polygons.  Edges use the half-open rule y0 <= y < y1, so a point on a
 * vertex is counted once. */
#include "shapes/polytri.h"

#include "scene/arena.h"

/* Relative size of the Newell normal (against the squared extent of the
 * points) below which the points are taken as collinear: no plane. */
#define POLYGON_COLLINEAR_REL 1e-20
/* Largest distance of a point from the polygon's plane for the points to
 * count as coplanar.  Absolute, as POV-Ray 3.7's test is: measured, a unit
 * square with one corner lifted by 1e-10 renders, by 3e-10 it vanishes
 * (the same at 100x the size).  A non-coplanar polygon is never hit. */
#define POLYGON_COPLANAR_EPS 2e-10

static int polygon_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                             HitList *out)
{
    const Polygon *pg = (const Polygon *)o;
    double dn = v3_dot(pg->normal, r->d);
    if (dn == 0.0)
        return 0;
    /* Distance from the polygon's own origin: no cancellation with far
     * ray origins (n.o - dist would subtract two large numbers). */
    double t = v3_dot(pg->normal, v3_sub(pg->q0, r->o)) / dn;
    if (!(t > tmin && t < tmax))
        return 0;
    Vec3 q = v3_sub(v3_madd(r->o, r->d, t), pg->q0);
    double x = v3_dot(q, pg->ax), y = v3_dot(q, pg->ay);
    bool in = false;
    for (int i = 0; i < pg->nedges; i++) {
        double y0 = pg->ey0[i], y1 = pg->ey1[i];
        if ((y0 <= y) == (y1 <= y))
            continue;
        double x0 = pg->ex0[i], x1 = pg->ex1[i];
        double xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0);
        if (x < xc)
            in = !in;
    }
    if (!in)
        return 0;
    Hit h = {.t = t, .obj = o};
    return hitlist_push(out, h);
}

static bool polygon_inside(const Object *o, Vec3 p)
{
    (void)o;
    (void)p;
    return false;
}

static Vec3 polygon_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)p;
    (void)h;
    return ((const Polygon *)o)->normal;
}

static BBox polygon_bounds(const Object *o) { return ((const Polygon *)o)->box; }

const ObjectClass polygon_class = {
    .name = "polygon",
    .csg = false,
    .intersect = polygon_intersect,
    .inside = polygon_inside,
    .normal = polygon_normal,
    .bounds = polygon_bounds,
    .size = sizeof(Polygon),
};

static bool same_point(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

/* Contract: from POV-Ray's point list, the edges as index pairs into pts
 * (ia[k] -> ib[k]); returns their number (at most n).  *unclosed says the
 * last sub-polygon was closed here. */
static int sub_polygon_edges(const Vec3 *pts, int n, int *ia, int *ib, bool *unclosed)
{
    int ne = 0, start = 0;
    *unclosed = false;
    for (int i = 1; i < n; i++) {
        if (i - 1 < start)
            continue; /* pts[i] starts a new sub-polygon */
        ia[ne] = i - 1;
        ib[ne] = i;
        ne++;
        if (same_point(pts[i], pts[start]) && i > start) {
            start = i + 1; /* closed; the next point starts another */
        }
    }
    if (start < n && n - start >= 2) {
        /* The last sub-polygon was never closed: close it. */
        ia[ne] = n - 1;
        ib[ne] = start;
        ne++;
        *unclosed = true;
    } else if (start < n) {
        *unclosed = true; /* a lone trailing point: nothing to close */
    }
    return ne;
}

Object *polygon_new(Arena *a, const Vec3 *pts, int n, PolygonStatus *st, bool *unclosed)
{
    *unclosed = false;
    if (n < 3) {
        *st = POLYGON_TOO_FEW;
        return NULL;
    }
    /* Newell's normal over all points, about their first point. */
    Vec3 nrm = v3(0, 0, 0);
    BBox box = {pts[0], pts[0]};
    for (int i = 0; i < n; i++) {
        Vec3 c = v3_sub(pts[i], pts[0]), d = v3_sub(pts[(i + 1) % n], pts[0]);
        nrm = v3_add(nrm, v3_cross(c, d));
        box.lo = v3_min(box.lo, pts[i]);
        box.hi = v3_max(box.hi, pts[i]);
    }
    Vec3 ext = v3_sub(box.hi, box.lo);
    double e2 = v3_dot(ext, ext);
    if (!(v3_len(nrm) > POLYGON_COLLINEAR_REL * e2)) {
        *st = POLYGON_DEGENERATE;
        return NULL;
    }
    nrm = v3_norm(nrm);
    Polygon *pg = arena_alloc(a, sizeof *pg);
    int *ia = arena_alloc(a, (size_t)n * sizeof *ia);
    int *ib = arena_alloc(a, (size_t)n * sizeof *ib);
    double *buf = arena_alloc(a, 4 * (size_t)n * sizeof *buf);
    if (!pg || !ia || !ib || !buf) {
        *st = POLYGON_NOMEM;
        return NULL;
    }
    pg->base.cls = &polygon_class;
    pg->normal = nrm;
    pg->q0 = pts[0];
    /* In-plane axes: ax along the world axis least aligned with the normal,
     * made orthogonal to it. */
    Vec3 w = fabs(nrm.x) < 0.6 ? v3(1, 0, 0) : fabs(nrm.y) < 0.6 ? v3(0, 1, 0) : v3(0, 0, 1);
    pg->ax = v3_norm(v3_sub(w, v3_scale(nrm, v3_dot(w, nrm))));
    pg->ay = v3_cross(nrm, pg->ax);
    pg->nedges = sub_polygon_edges(pts, n, ia, ib, unclosed);
    *st = POLYGON_OK;
    for (int i = 0; i < n; i++) {
        if (fabs(v3_dot(nrm, v3_sub(pts[i], pg->q0))) > POLYGON_COPLANAR_EPS) {
            pg->nedges = 0; /* POV-Ray drops it: nothing to hit */
            *st = POLYGON_NOT_PLANAR;
        }
    }
    pg->ex0 = buf;
    pg->ey0 = buf + n;
    pg->ex1 = buf + 2 * n;
    pg->ey1 = buf + 3 * n;
    for (int k = 0; k < pg->nedges; k++) {
        Vec3 p = v3_sub(pts[ia[k]], pg->q0), q = v3_sub(pts[ib[k]], pg->q0);
        pg->ex0[k] = v3_dot(p, pg->ax);
        pg->ey0[k] = v3_dot(p, pg->ay);
        pg->ex1[k] = v3_dot(q, pg->ax);
        pg->ey1[k] = v3_dot(q, pg->ay);
    }
    pg->box = box;
    return &pg->base;
}
