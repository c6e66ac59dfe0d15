/* polytri.h — shapes stage: the flat primitives polygon (polygon.c),
 * triangle and smooth_triangle (triangle.c).  None of them has an inside
 * (POV-Ray: a point is never inside them). */
#ifndef PT_SHAPES_POLYTRI_H
#define PT_SHAPES_POLYTRI_H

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

#endif /* PT_SHAPES_POLYTRI_H */
