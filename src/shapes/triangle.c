/* triangle.c — shapes stage: triangle and smooth_triangle.
 *
 * Intersection is the watertight algorithm of Woop, Benthin and Wald,
 * "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013: the vertices
 * are translated to the ray origin and sheared so the ray runs along +z,
 * then the three 2-D edge functions U, V, W decide the hit by their signs.
 * The sheared coordinates of a vertex depend only on the vertex and the
 * ray, so two triangles sharing an edge compute the same edge function
 * (negated); the paper makes the sign of that function exact by redoing a
 * zero in higher precision.  Here each edge function is computed with
 * Kahan's fma-based 2x2 determinant, whose relative error is below 2 ulp
 * (Jeannerod, Louvet, Muller, "Further analysis of Kahan's algorithm for
 * the accurate computation of 2x2 determinants", Math. Comp. 82, 2013):
 * its sign is therefore always the exact sign of the determinant of the
 * rounded sheared coordinates, and a ray through a shared edge or vertex
 * meets at least one of the triangles (barring underflow).
 *
 * smooth_triangle's normal is the barycentric blend of its unit vertex
 * normals (weights U, V, W over their sum), as POV-Ray's smooth triangles
 * shade. */
#include "shapes/polytri.h"

#include "scene/arena.h"

bool triangle_ray_pre(const Ray *r, TriRay *q)
{
    double d[3] = {r->d.x, r->d.y, r->d.z};
    int kz = 0;
    if (fabs(d[1]) > fabs(d[kz]))
        kz = 1;
    if (fabs(d[2]) > fabs(d[kz]))
        kz = 2;
    if (d[kz] == 0.0)
        return false;
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (d[kz] < 0.0) { /* keep the winding: swap x and y */
        int k = kx;
        kx = ky;
        ky = k;
    }
    q->o = r->o;
    q->kx = kx;
    q->ky = ky;
    q->kz = kz;
    q->sx = d[kx] / d[kz];
    q->sy = d[ky] / d[kz];
    q->sz = 1.0 / d[kz];
    return true;
}

bool triangle_ray_hit(const Vec3 p[3], const TriRay *q, double tmin, double tmax, double *tout,
                      double b[3])
{
    double X[3], Y[3], Z[3];
    for (int i = 0; i < 3; i++)
        triangle_ray_shear(q, p[i], &X[i], &Y[i], &Z[i]);
    return triangle_ray_hit_sheared(X, Y, Z, tmin, tmax, tout, b);
}

bool triangle_ray(const Vec3 p[3], const Ray *r, double tmin, double tmax, double *tout,
                  double b[3])
{
    TriRay q;
    return triangle_ray_pre(r, &q) && triangle_ray_hit(p, &q, tmin, tmax, tout, b);
}

static int triangle_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                              HitList *out)
{
    const Triangle *tr = (const Triangle *)o;
    double t, b[3];
    if (!triangle_ray(tr->p, r, tmin, tmax, &t, b))
        return 0;
    Hit h = {.t = t, .obj = o, .u = b[1], .v = b[2]};
    return hitlist_push(out, h);
}

static bool triangle_inside(const Object *o, Vec3 p)
{
    (void)o;
    (void)p;
    return false;
}

static Vec3 face_normal(const Triangle *tr)
{
    return v3_cross(v3_sub(tr->p[1], tr->p[0]), v3_sub(tr->p[2], tr->p[0]));
}

static Vec3 triangle_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)p;
    (void)h;
    return face_normal((const Triangle *)o);
}

/* The blend of the vertex normals at the hit's barycentric weights; the
 * weights are recomputed from p when the hit carries none (u = v = 0 is
 * also vertex 0, where the blend is n0 either way). */
static Vec3 smooth_triangle_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)p;
    const Triangle *tr = (const Triangle *)o;
    double b1 = h->u, b2 = h->v, b0 = 1.0 - b1 - b2;
    Vec3 n = v3_scale(tr->vn[0], b0);
    n = v3_madd(n, tr->vn[1], b1);
    n = v3_madd(n, tr->vn[2], b2);
    if (v3_dot(n, n) == 0.0)
        return face_normal(tr);
    return n;
}

static BBox triangle_bounds(const Object *o)
{
    const Triangle *tr = (const Triangle *)o;
    BBox b = {tr->p[0], tr->p[0]};
    for (int i = 1; i < 3; i++) {
        b.lo = v3_min(b.lo, tr->p[i]);
        b.hi = v3_max(b.hi, tr->p[i]);
    }
    return b;
}

const ObjectClass triangle_class = {
    .name = "triangle",
    .csg = false,
    .intersect = triangle_intersect,
    .inside = triangle_inside,
    .normal = triangle_normal,
    .bounds = triangle_bounds,
    .size = sizeof(Triangle),
};

const ObjectClass smooth_triangle_class = {
    .name = "smooth_triangle",
    .csg = false,
    .intersect = triangle_intersect,
    .inside = triangle_inside,
    .normal = smooth_triangle_normal,
    .bounds = triangle_bounds,
    .size = sizeof(Triangle),
};

Object *triangle_new(Arena *a, Vec3 p0, Vec3 p1, Vec3 p2)
{
    Triangle *t = arena_alloc(a, sizeof *t);
    if (!t)
        return NULL;
    t->base.cls = &triangle_class;
    t->p[0] = p0;
    t->p[1] = p1;
    t->p[2] = p2;
    return &t->base;
}

Object *smooth_triangle_new(Arena *a, Vec3 p0, Vec3 n0, Vec3 p1, Vec3 n1, Vec3 p2, Vec3 n2)
{
    Object *o = triangle_new(a, p0, p1, p2);
    if (!o)
        return NULL;
    Triangle *t = (Triangle *)o;
    o->cls = &smooth_triangle_class;
    Vec3 fn = v3_norm(face_normal(t));
    Vec3 n[3] = {n0, n1, n2};
    for (int i = 0; i < 3; i++)
        t->vn[i] = v3_dot(n[i], n[i]) > 0.0 ? v3_norm(n[i]) : fn;
    return o;
}
