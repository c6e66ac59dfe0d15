/* polytri.h — shapes stage: the flat primitives polygon (polygon.c),
 * triangle and smooth_triangle (triangle.c).  None of them has an inside
 * (POV-Ray: a point is never inside them). */
#ifndef PT_SHAPES_POLYTRI_H
#define PT_SHAPES_POLYTRI_H

#include <math.h>

#include "scene/scene.h"

/* A planar polygon: edges in the plane's own 2-D frame (origin `q0`, axes
 * `ax`, `ay`, unit normal `normal`).  Each edge i runs from
 * (ex0[i], ey0[i]) to (ex1[i], ey1[i]). */
typedef struct Polygon {
    Object base;
    Vec3 normal, q0, ax, ay;
    int nedges;
    double *ex0, *ey0, *ex1, *ey1;
    BBox box;
} Polygon;

/* Triangle and smooth triangle share one layout; `vn` (unit vertex
 * normals) is used by the smooth kind only. */
typedef struct Triangle {
    Object base;
    Vec3 p[3];
    Vec3 vn[3];
} Triangle;

extern const ObjectClass polygon_class;
extern const ObjectClass triangle_class;
extern const ObjectClass smooth_triangle_class;

/* Why polygon_new refused a point list. */
typedef enum PolygonStatus {
    POLYGON_OK,
    POLYGON_TOO_FEW,    /* fewer than 3 points */
    POLYGON_DEGENERATE, /* all points on one line (no plane) */
    POLYGON_NOMEM,
    POLYGON_NOT_PLANAR  /* built, but never hit (POV-Ray drops such a polygon) */
} PolygonStatus;

/* A polygon from POV-Ray's point list pts[0..n-1]: a sub-polygon ends
 * where its first point is repeated, the next point starts another; an
 * unclosed last sub-polygon is closed.  The inside is the even-odd fill of
 * all sub-polygons together.  *unclosed is set when the last sub-polygon
 * had to be closed (POV-Ray warns).  NULL with *st saying why on failure. */
Object *polygon_new(Arena *a, const Vec3 *pts, int n, PolygonStatus *st, bool *unclosed);
Object *triangle_new(Arena *a, Vec3 p0, Vec3 p1, Vec3 p2);
/* Vertex normals are normalised; a zero one is replaced by the face normal. */
Object *smooth_triangle_new(Arena *a, Vec3 p0, Vec3 n0, Vec3 p1, Vec3 n1, Vec3 p2, Vec3 n2);

/* The watertight ray/triangle test on its own (for tests): true if the ray
 * meets triangle p0 p1 p2 at some t in (tmin, tmax); then *t and the
 * barycentric weights b[3] of p0, p1, p2 are set. */
bool triangle_ray(const Vec3 p[3], const Ray *r, double tmin, double tmax, double *t,
                  double b[3]);

/* triangle_ray in two steps, for many triangles met by one ray (a mesh):
 * the ray's part (its dominant axis and shear: three divisions) once,
 * then each triangle.  triangle_ray_pre is false for a zero direction
 * (no triangle is met); the two steps give triangle_ray's results bit for
 * bit. */
typedef struct TriRay {
    Vec3 o;
    int kx, ky, kz;
    double sx, sy, sz;
} TriRay;
bool triangle_ray_pre(const Ray *r, TriRay *q);
bool triangle_ray_hit(const Vec3 p[3], const TriRay *q, double tmin, double tmax, double *t,
                      double b[3]);

/* triangle_ray_hit's own two steps, for vertices shared by several
 * triangles (a small mesh shears each vertex once per ray): the sheared
 * coordinates of vertex p, then the test on a triangle's three. */
static inline void triangle_ray_shear(const TriRay *q, Vec3 p, double *x, double *y, double *z)
{
    Vec3 d = v3_sub(p, q->o);
    double qv[3] = {d.x, d.y, d.z};
    *x = qv[q->kx] - q->sx * qv[q->kz];
    *y = qv[q->ky] - q->sy * qv[q->kz];
    *z = q->sz * qv[q->kz];
}
/* a*b - c*d with Kahan's algorithm (see the top of triangle.c). */
static inline double tri_det2(double a, double b, double c, double d)
{
    double w = c * d;
    double e = fma(-c, d, w); /* exact: w - c*d */
    double f = fma(a, b, -w);
    return f + e;
}

/* Relative error bound of a*b - c*d computed plainly: each product and
 * the difference round once (3 units of 2^-53 of |a b| + |c d| at most);
 * twice that, for margin. */
#define TRI_DET_ERR 6.7e-16
/* Absolute part of that bound: products that underflow round by up to
 * 2^-1075 each, far below this. */
#define TRI_DET_TINY 1e-300

/* The sign of a*b - c*d where the plain computation is far enough from
 * zero to be sure of it: 1 or -1; 0 when it is not sure. */
static inline int tri_sign_certain(double a, double b, double c, double d)
{
    double ab = a * b, cd = c * d;
    double v = ab - cd, e = TRI_DET_ERR * (fabs(ab) + fabs(cd)) + TRI_DET_TINY;
    return v > e ? 1 : v < -e ? -1 : 0;
}

/* The test on a triangle's three sheared vertices (triangle_ray_hit's
 * second step), inline: a mesh runs it for every triangle it tries. */
static inline bool triangle_ray_hit_sheared(const double X[3], const double Y[3], const double Z[3],
                                            double tmin, double tmax, double *tout, double b[3])
{
    /* U weights p0 (edge p1 p2), V weights p1 (edge p2 p0), W weights p2.
     * A hit needs all three of one sign (or zero).  Most triangles a ray
     * is tested against are missed by far: the plain determinants, whose
     * sign is certain beyond their error bound, settle those without the
     * fma-based ones (det2's sign is the exact sign, so the decision is
     * the same). */
    int sg = tri_sign_certain(X[2], Y[1], Y[2], X[1]);
    int sv = tri_sign_certain(X[0], Y[2], Y[0], X[2]);
    if (sg * sv < 0)
        return false;
    sg += sv;
    sv = tri_sign_certain(X[1], Y[0], Y[1], X[0]);
    if (sg * sv < 0)
        return false;
    double U = tri_det2(X[2], Y[1], Y[2], X[1]);
    double V = tri_det2(X[0], Y[2], Y[0], X[2]);
    double W = tri_det2(X[1], Y[0], Y[1], X[0]);
    if ((U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0))
        return false;
    double det = U + V + W;
    if (det == 0.0)
        return false;
    double T = U * Z[0] + V * Z[1] + W * Z[2];
    double t = T / det;
    if (!(t > tmin && t < tmax))
        return false;
    *tout = t;
    b[0] = U / det;
    b[1] = V / det;
    b[2] = W / det;
    return true;
}

#endif /* PT_SHAPES_POLYTRI_H */
