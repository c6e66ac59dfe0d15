/* mesh_bvh.c — shapes stage: the BVH of a mesh's triangles.  Built once
 * at construction by recursive median splits on the longest axis of the
 * centroid box (quickselect partition, O(n log n)); boxes stored as float
 * rounded outward; traversal collects every hit in (tmin, tmax) with the
 * watertight triangle routine of triangle.c, so rays through shared edges
 * and vertices do not slip between neighbouring triangles. */
#include <float.h>

#include "math/raybox.h"
#include "shapes/mesh.h"
#include "shapes/polytri.h"

/* Depth of the traversal stack; the median split keeps depth below
 * log2(ntri) + 1, so 64 covers any mesh that fits in memory. */
#define MESH_STACK 64

/* Node boxes are widened by this fraction of their size plus two float
 * steps: a ray through a vertex on a box face must not be rejected by the
 * rounding of the slab test (measured: exact float boxes let 1% of the
 * rays aimed at shared vertices slip). */
#define MESH_BOX_PAD 1e-7

static float down(double x)
{
    float f = (float)x;
    if ((double)f > x)
        f = nextafterf(f, -FLT_MAX);
    return nextafterf(nextafterf(f, -FLT_MAX), -FLT_MAX);
}

static float up(double x)
{
    float f = (float)x;
    if ((double)f < x)
        f = nextafterf(f, FLT_MAX);
    return nextafterf(nextafterf(f, FLT_MAX), FLT_MAX);
}

static double centroid(const Mesh *m, const MeshTri *t, int axis)
{
    double s = 0;
    for (int k = 0; k < 3; k++)
        s += v3_comp(m->v[t->v[k]], axis);
    return s;
}

/* Partially order tri[lo..hi) so the element of rank k (by centroid on
 * axis) is at k, smaller before, larger after. */
static void select_k(const Mesh *m, MeshTri *tri, int lo, int hi, int k, int axis)
{
    int32_t(*uvi)[3] = m->uv.idx; /* moved with the triangles */
    while (hi - lo > 1) {
        double piv = centroid(m, &tri[lo + (hi - lo) / 2], axis);
        int i = lo, j = hi - 1;
        while (i <= j) {
            while (centroid(m, &tri[i], axis) < piv)
                i++;
            while (centroid(m, &tri[j], axis) > piv)
                j--;
            if (i <= j) {
                MeshTri s = tri[i];
                tri[i] = tri[j];
                tri[j] = s;
                if (uvi)
                    for (int c = 0; c < 3; c++) {
                        int32_t q = uvi[i][c];
                        uvi[i][c] = uvi[j][c];
                        uvi[j][c] = q;
                    }
                i++;
                j--;
            }
        }
        if (k <= j)
            hi = j + 1;
        else if (k >= i)
            lo = i;
        else
            return;
    }
}

typedef struct Build {
    Mesh *m;
    MeshNode *nodes;
    int n;
} Build;

static void build(Build *b, int node, int lo, int hi)
{
    const Mesh *m = b->m;
    Vec3 blo = v3(INFINITY, INFINITY, INFINITY), bhi = v3(-INFINITY, -INFINITY, -INFINITY);
    Vec3 clo = blo, chi = bhi;
    for (int i = lo; i < hi; i++) {
        Vec3 c = v3(0, 0, 0);
        for (int k = 0; k < 3; k++) {
            Vec3 p = m->v[m->tri[i].v[k]];
            blo = v3_min(blo, p);
            bhi = v3_max(bhi, p);
            c = v3_add(c, p);
        }
        clo = v3_min(clo, c);
        chi = v3_max(chi, c);
    }
    MeshNode *nd = &b->nodes[node];
    Vec3 pad = v3_scale(v3_sub(bhi, blo), MESH_BOX_PAD);
    blo = v3_sub(blo, pad);
    bhi = v3_add(bhi, pad);
    nd->lo[0] = down(blo.x);
    nd->lo[1] = down(blo.y);
    nd->lo[2] = down(blo.z);
    nd->hi[0] = up(bhi.x);
    nd->hi[1] = up(bhi.y);
    nd->hi[2] = up(bhi.z);
    Vec3 ext = v3_sub(chi, clo);
    if (hi - lo <= MESH_BVH_LEAF || (ext.x == 0 && ext.y == 0 && ext.z == 0)) {
        nd->first = (uint32_t)lo;
        nd->count = (uint32_t)(hi - lo);
        return;
    }
    int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    int mid = lo + (hi - lo) / 2;
    select_k(m, m->tri, lo, hi, mid, axis);
    int c = b->n;
    b->n += 2;
    nd->first = (uint32_t)c;
    nd->count = 0;
    build(b, c, lo, mid);
    build(b, c + 1, mid, hi);
}

bool mesh_bvh_build(Arena *a, Mesh *m)
{
    m->bvh.nodes = NULL;
    m->bvh.n_nodes = 0;
    if (m->ntri == 0)
        return true;
    /* A binary tree with leaves of >= 1 triangle has < 2 ntri nodes. */
    size_t cap = 2 * (size_t)m->ntri;
    MeshNode *nodes = arena_alloc(a, cap * sizeof *nodes);
    if (!nodes)
        return false;
    Build b = {m, nodes, 1};
    build(&b, 0, 0, m->ntri);
    m->bvh.nodes = nodes;
    m->bvh.n_nodes = b.n;
    return true;
}

/* A mesh this small (triangles, vertices) is intersected without its
 * boxes below the root, each vertex sheared once per ray: coincident_faces'
 * 12-triangle cubes had 11.3 of their 12 triangles tested per ray through
 * the boxes. */
#define MESH_SMALL_TRIS 16
#define MESH_SMALL_VERTS 48

/* triangle_ray_shear of vertices v[0..n) with the axes kx, ky, kz as
 * constants (inlined for each of the six orders): the same operations,
 * without indexing a vertex's coordinates through memory. */
static inline void shear_axes(const Vec3 *v, int n, const TriRay *tq, int kx, int ky, int kz,
                              double *X, double *Y, double *Z)
{
    const Vec3 o = tq->o;
    const double sx = tq->sx, sy = tq->sy, sz = tq->sz;
    for (int i = 0; i < n; i++) {
        Vec3 d = v3_sub(v[i], o);
        double dz = v3_comp(d, kz);
        X[i] = v3_comp(d, kx) - sx * dz;
        Y[i] = v3_comp(d, ky) - sy * dz;
        Z[i] = sz * dz;
    }
}

/* Every vertex of mesh m sheared for ray tq. */
static void shear_all(const Mesh *m, const TriRay *tq, double *X, double *Y, double *Z)
{
    const Vec3 *v = m->v;
    int n = m->nv;
    switch (tq->kz * 3 + tq->kx) {
    case 0 * 3 + 1:
        shear_axes(v, n, tq, 1, 2, 0, X, Y, Z);
        break;
    case 0 * 3 + 2:
        shear_axes(v, n, tq, 2, 1, 0, X, Y, Z);
        break;
    case 1 * 3 + 2:
        shear_axes(v, n, tq, 2, 0, 1, X, Y, Z);
        break;
    case 1 * 3 + 0:
        shear_axes(v, n, tq, 0, 2, 1, X, Y, Z);
        break;
    case 2 * 3 + 0:
        shear_axes(v, n, tq, 0, 1, 2, X, Y, Z);
        break;
    default: /* kz 2, kx 1 */
        shear_axes(v, n, tq, 1, 0, 2, X, Y, Z);
        break;
    }
}

/* Do a triangle's three sheared vertices lie strictly on one side of the
 * ray (the sheared origin) along x or y?  The ray is then outside the
 * triangle's box in the sheared plane, so its edge functions, whose signs
 * are exact (triangle.c), cannot agree: triangle_ray_hit_sheared would
 * say no, after more work. */
static inline bool off_side(const double x[3], const double y[3])
{
    return (x[0] > 0.0 && x[1] > 0.0 && x[2] > 0.0) || (x[0] < 0.0 && x[1] < 0.0 && x[2] < 0.0) ||
           (y[0] > 0.0 && y[1] > 0.0 && y[2] > 0.0) || (y[0] < 0.0 && y[1] < 0.0 && y[2] < 0.0);
}

/* mesh_bvh_intersect on a small mesh: every triangle in the order the
 * box traversal visits them (so the hits come in the same order; a
 * triangle the traversal skips has its box missed by the segment, so no
 * hit). */
static int small_intersect(const Mesh *m, const TriRay *tq, double tmin, double tmax, HitList *out)
{
    double X[MESH_SMALL_VERTS], Y[MESH_SMALL_VERTS], Z[MESH_SMALL_VERTS];
    shear_all(m, tq, X, Y, Z);
    uint32_t stack[MESH_STACK];
    int sp = 0, n = 0;
    stack[sp++] = 0;
    while (sp) {
        const MeshNode *nd = &m->bvh.nodes[stack[--sp]];
        if (nd->count == 0) {
            stack[sp++] = nd->first;
            stack[sp++] = nd->first + 1;
            continue;
        }
        for (uint32_t i = nd->first; i < nd->first + nd->count; i++) {
            const int32_t *vi = m->tri[i].v;
            const double x[3] = {X[vi[0]], X[vi[1]], X[vi[2]]};
            const double y[3] = {Y[vi[0]], Y[vi[1]], Y[vi[2]]};
            if (off_side(x, y))
                continue;
            const double z[3] = {Z[vi[0]], Z[vi[1]], Z[vi[2]]};
            double t, w[3];
            if (!triangle_ray_hit_sheared(x, y, z, tmin, tmax, &t, w))
                continue;
            Hit h = {t, &m->base, (int)i, w[1], w[2]};
            if (hitlist_push(out, h))
                n++;
            if (out->stop_opaque && (m->base.flags & OBJ_OPAQUE))
                return n; /* the caller stops at this one */
        }
    }
    return n;
}

/* The box traversal of mesh_bvh_intersect, every triangle sheared on its
 * own, for the axes kx, ky, kz as constants (see shear_axes). */
static inline int tree_axes(const Mesh *m, const TriRay *tq, const RayBox *rb, double tmin,
                            double tmax, HitList *out, int kx, int ky, int kz)
{
    uint32_t stack[MESH_STACK];
    int sp = 0, n = 0;
    stack[sp++] = 0;
    while (sp) {
        const MeshNode *nd = &m->bvh.nodes[stack[--sp]];
        if (!raybox_hit_f(rb, nd->b6, tmin, tmax))
            continue;
        if (nd->count == 0) {
            stack[sp++] = nd->first;
            stack[sp++] = nd->first + 1;
            continue;
        }
        for (uint32_t i = nd->first; i < nd->first + nd->count; i++) {
            const MeshTri *tr = &m->tri[i];
            const Vec3 p[3] = {m->v[tr->v[0]], m->v[tr->v[1]], m->v[tr->v[2]]};
            double x[3], y[3], z[3], t, w[3];
            shear_axes(p, 3, tq, kx, ky, kz, x, y, z);
            if (off_side(x, y) || !triangle_ray_hit_sheared(x, y, z, tmin, tmax, &t, w))
                continue;
            Hit h = {t, &m->base, (int)i, w[1], w[2]};
            if (hitlist_push(out, h))
                n++;
            if (out->stop_opaque && (m->base.flags & OBJ_OPAQUE))
                return n; /* the caller stops at this one */
        }
    }
    return n;
}

/* tree_axes for the ray's order of axes. */
static int tree_intersect(const Mesh *m, const TriRay *tq, const RayBox *rb, double tmin,
                          double tmax, HitList *out)
{
    switch (tq->kz * 3 + tq->kx) {
    case 0 * 3 + 1:
        return tree_axes(m, tq, rb, tmin, tmax, out, 1, 2, 0);
    case 0 * 3 + 2:
        return tree_axes(m, tq, rb, tmin, tmax, out, 2, 1, 0);
    case 1 * 3 + 2:
        return tree_axes(m, tq, rb, tmin, tmax, out, 2, 0, 1);
    case 1 * 3 + 0:
        return tree_axes(m, tq, rb, tmin, tmax, out, 0, 2, 1);
    case 2 * 3 + 0:
        return tree_axes(m, tq, rb, tmin, tmax, out, 0, 1, 2);
    default: /* kz 2, kx 1 */
        return tree_axes(m, tq, rb, tmin, tmax, out, 1, 0, 2);
    }
}

int mesh_bvh_intersect(const Mesh *m, const Ray *r, double tmin, double tmax, HitList *out)
{
    if (!m->bvh.n_nodes)
        return 0;
    TriRay tq;
    if (!triangle_ray_pre(r, &tq))
        return 0;
    RayBox rb = raybox_pre(r->o, r->d);
    if (m->ntri <= MESH_SMALL_TRIS && m->nv <= MESH_SMALL_VERTS)
        return raybox_hit_f(&rb, m->bvh.nodes[0].b6, tmin, tmax)
                   ? small_intersect(m, &tq, tmin, tmax, out)
                   : 0;
    return tree_intersect(m, &tq, &rb, tmin, tmax, out);
}
