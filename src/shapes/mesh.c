/* mesh.c — shapes stage: the mesh object (mesh and mesh2 of POV-Ray).
 * Triangles index shared vertex and normal arrays; a triangle with normal
 * indices is smooth (its normal the barycentric blend of its unit vertex
 * normals, as smooth_triangle), else flat.  Hit.face is the triangle's
 * index in Mesh.tri, Hit.u and Hit.v its barycentric weights of vertices 1
 * and 2.  A triangle with its own texture set (Mesh.tex) gives the
 * renderer its texture, or its three vertex textures and the hit's
 * barycentric weights (hit_textures).  With an inside_vector a point is
 * inside when the ray from it along that vector crosses the mesh an odd
 * number of times (POV-Ray's rule for closed meshes); without one nothing
 * is inside.  uv_mapping sees the barycentric blend of the triangle's uv
 * vectors (MeshUv). */
#include "shapes/mesh.h"

#include "scene/arena.h"

static int mesh_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          HitList *out)
{
    return mesh_bvh_intersect((const Mesh *)o, r, tmin, tmax, out);
}

static bool mesh_inside(const Object *o, Vec3 p)
{
    const Mesh *m = (const Mesh *)o;
    if (!m->has_inside)
        return false;
    Hit buf[16];
    HitList l;
    hitlist_init(&l, buf, 16);
    Ray r = {p, m->inside_vector};
    int n = mesh_bvh_intersect(m, &r, 0.0, INFINITY, &l);
    hitlist_free(&l);
    return n % 2 == 1;
}

static Vec3 mesh_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)p;
    const Mesh *m = (const Mesh *)o;
    const MeshTri *t = &m->tri[h->face];
    Vec3 a = m->v[t->v[0]], b = m->v[t->v[1]], c = m->v[t->v[2]];
    Vec3 face = v3_cross(v3_sub(b, a), v3_sub(c, a));
    if (t->n[0] < 0)
        return face;
    double w[3] = {1.0 - h->u - h->v, h->u, h->v};
    Vec3 n = v3(0, 0, 0);
    for (int k = 0; k < 3; k++)
        n = v3_madd(n, m->n[t->n[k]], w[k]);
    return v3_dot(n, n) > 0.0 ? n : face;
}

/* The textures of the hit triangle, if it has its own: one, or the three
 * of its vertices weighted by the barycentric weights of the hit. */
static int mesh_hit_textures(const Object *o, const Hit *h, const Texture **tx, double *w)
{
    const Mesh *m = (const Mesh *)o;
    int s = m->tri[h->face].tex;
    if (s < 0)
        return 0;
    const int32_t *set = m->tex.set[s];
    if (set[1] < 0) {
        tx[0] = m->tex.tex[set[0]];
        w[0] = 1.0;
        return 1;
    }
    w[0] = 1.0 - h->u - h->v;
    w[1] = h->u;
    w[2] = h->v;
    for (int k = 0; k < 3; k++)
        tx[k] = m->tex.tex[set[k]];
    return 3;
}

/* uv_mapping: the barycentric blend of the hit triangle's uv vectors. */
static void mesh_uv(const Object *o, Vec3 p, const Hit *h, double uv[2])
{
    (void)p;
    const Mesh *m = (const Mesh *)o;
    uv[0] = uv[1] = 0.0;
    if (!m->uv.idx)
        return;
    const int32_t *ix = m->uv.idx[h->face];
    double w[3] = {1.0 - h->u - h->v, h->u, h->v};
    for (int k = 0; k < 3; k++) {
        uv[0] += w[k] * m->uv.uv[ix[k]][0];
        uv[1] += w[k] * m->uv.uv[ix[k]][1];
    }
}

/* Every texture mesh_hit_textures can return: the triangles' own. */
static int mesh_all_textures(const Object *o, const Texture *const **tx)
{
    const Mesh *m = (const Mesh *)o;
    *tx = m->tex.tex;
    return m->tex.ntex;
}

static BBox mesh_bounds(const Object *o) { return ((const Mesh *)o)->box; }

const ObjectClass mesh_class = {
    .name = "mesh",
    .intersect = mesh_intersect,
    .inside = mesh_inside,
    .normal = mesh_normal,
    .bounds = mesh_bounds,
    .size = sizeof(Mesh),
    .hit_textures = mesh_hit_textures,
    .uv = mesh_uv,
    .all_textures = mesh_all_textures,
};

Object *mesh_new(Arena *a, const Vec3 *v, int nv, const Vec3 *n, int nn, MeshTri *tri,
                 int ntri, const MeshTextures *tex)
{
    return mesh_new_uv(a, v, nv, n, nn, tri, ntri, tex, NULL);
}

Object *mesh_new_uv(Arena *a, const Vec3 *v, int nv, const Vec3 *n, int nn, MeshTri *tri,
                    int ntri, const MeshTextures *tex, const MeshUv *uv)
{
    Mesh *m = arena_alloc(a, sizeof *m);
    if (!m)
        return NULL;
    *m = (Mesh){0};
    m->base.cls = &mesh_class;
    m->v = v;
    m->nv = nv;
    m->n = n;
    m->nn = nn;
    m->tri = tri;
    m->ntri = ntri;
    if (tex)
        m->tex = *tex;
    if (uv && uv->idx)
        m->uv = *uv;
    if (!mesh_bvh_build(a, m))
        return NULL;
    if (m->bvh.n_nodes) {
        const MeshNode *r = &m->bvh.nodes[0];
        m->box.lo = v3(r->lo[0], r->lo[1], r->lo[2]);
        m->box.hi = v3(r->hi[0], r->hi[1], r->hi[2]);
    } else {
        m->box.lo = v3(0, 0, 0);
        m->box.hi = v3(0, 0, 0);
    }
    return &m->base;
}
