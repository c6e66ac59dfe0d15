/* mesh.h — shapes stage: mesh and mesh2 (mesh.c), triangles indexing
 * shared vertex, normal and uv arrays, under their own compact BVH
 * (mesh_bvh.c) so that a mesh of millions of triangles renders. */
#ifndef PT_SHAPES_MESH_H
#define PT_SHAPES_MESH_H

#include <stdint.h>

#include "scene/scene.h"

/* One triangle: vertex indices, normal indices (n[0] < 0: flat), texture
 * set index into MeshTextures.set (-1: the mesh's own texture). */
typedef struct MeshTri {
    int32_t v[3];
    int32_t n[3];
    int32_t tex;
} MeshTri;

/* A BVH node: float box rounded outward; inner (count 0): children at
 * first and first + 1; leaf: tris [first, first + count). */
typedef struct MeshNode {
    union {
        struct {
            float lo[3], hi[3];
        };
        float b6[6]; /* lo then hi, as math/raybox.h reads a box */
    };
    uint32_t first;
    uint32_t count;
} MeshNode;

typedef struct MeshBvh {
    MeshNode *nodes;
    int n_nodes;
} MeshBvh;

/* Largest triangles per BVH leaf. */
#define MESH_BVH_LEAF 4

/* The triangles' own textures, defined in the mesh's object space: a
 * triangle's texture set is one texture (set[1] < 0) or one per vertex,
 * blended by the hit's barycentric weights; entries index tex[]. */
typedef struct MeshTextures {
    const Texture **tex;
    int ntex;
    const int32_t (*set)[3];
    int nset;
} MeshTextures;

/* The triangles' uv vectors (uv_mapping): triangle i's corners have
 * uv[idx[i][k]], the hit's (u, v) is their barycentric blend.  idx NULL:
 * the mesh gave none, and every point has (u, v) = (0, 0) (measured on
 * POV-Ray 3.7).  idx is reordered with the triangles. */
typedef struct MeshUv {
    const double (*uv)[2];
    int nuv;
    int32_t (*idx)[3];
} MeshUv;

typedef struct Mesh {
    Object base;
    int nv, nn, ntri;
    const Vec3 *v;        /* vertices */
    const Vec3 *n;        /* unit normals */
    MeshTri *tri;         /* in BVH leaf order */
    MeshTextures tex;     /* triangles' own textures (none: tex.nset 0) */
    MeshUv uv;            /* uv vectors (none: uv.idx NULL) */
    bool has_inside;
    Vec3 inside_vector;
    MeshBvh bvh;
    BBox box;
} Mesh;

extern const ObjectClass mesh_class;

/* Build the mesh (arrays are kept by pointer, tex copied, tri reordered;
 * tex NULL: no triangle textures). NULL if out of memory.  Triangles with
 * an index out of range (vertex, normal, texture set, and the sets'
 * texture indices) must have been rejected by the caller.  Degenerate
 * triangles are never hit. */
Object *mesh_new(Arena *a, const Vec3 *v, int nv, const Vec3 *n, int nn, MeshTri *tri,
                 int ntri, const MeshTextures *tex);
/* The same with uv vectors (uv NULL or uv->idx NULL: none; uv->idx has
 * ntri entries, each index below uv->nuv, and is reordered with tri). */
Object *mesh_new_uv(Arena *a, const Vec3 *v, int nv, const Vec3 *n, int nn, MeshTri *tri,
                    int ntri, const MeshTextures *tex, const MeshUv *uv);

/* BVH over the triangles (mesh_bvh.c); reorders m->tri.  False if out of
 * memory. */
bool mesh_bvh_build(Arena *a, Mesh *m);
/* Append every hit with t in (tmin, tmax). */
int mesh_bvh_intersect(const Mesh *m, const Ray *r, double tmin, double tmax, HitList *out);

#endif /* PT_SHAPES_MESH_H */
