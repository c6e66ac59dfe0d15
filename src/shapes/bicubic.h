/* bicubic.h — shapes stage: bicubic_patch, a Bezier patch of 16 control
 * points rendered as POV-Ray 3.7 renders it: sub-patches from halving the
 * patch up to u_steps / v_steps times, adaptively when flatness > 0
 * (bicubic_tess.c), each two smooth triangles whose vertex normals are the
 * true surface normals at the sub-patch corners. */
#ifndef PT_SHAPES_BICUBIC_H
#define PT_SHAPES_BICUBIC_H

#include "scene/scene.h"

/* Largest u_steps / v_steps kept (4^10 sub-patches); larger is clamped. */
#define BICUBIC_MAX_STEPS 10

/* One sub-patch of the tessellation: parameters [u0, u0+du] x [v0, v0+dv],
 * corner vertices in the order (u0,v0) (u1,v0) (u1,v1) (u0,v1). */
typedef struct BicubicPiece {
    BBox box;
    double u0, v0, du, dv;
    int vtx[4];
} BicubicPiece;

/* Pieces per box of the coarse level (consecutive pieces of the halving
 * order, so each block is a compact part of the patch). */
#define BICUBIC_BLOCK 64

typedef struct Bicubic {
    Object base;
    Vec3 cp[16];      /* control points, row-major: cp[4*i + j]; u runs along i */
    int type;         /* 0 or 1 (same geometry here) */
    double flatness;  /* > 0: adaptive subdivision (bicubic_tess.c); <= 0: full */
    int nu, nv;       /* finest sub-patch counts 2^u_steps, 2^v_steps */
    int npts;         /* distinct piece corners */
    Vec3 *pts;        /* the corner points */
    Vec3 *nrm;        /* unit surface normals there (0: degenerate) */
    int npiece;       /* sub-patches */
    BicubicPiece *piece;
    int nblock;       /* ceil(npiece / BICUBIC_BLOCK) */
    BBox *block;      /* box of pieces [k*BICUBIC_BLOCK, (k+1)*BICUBIC_BLOCK) */
    BBox box;
    /* flatness > 0 is judged on the world-space control points (POV-Ray
     * does: a scaled patch is cut differently), so prepare() cuts the
     * patch again under its transform, in this arena. */
    Arena *arena;
    const Transform *tess_trans; /* the transform the pieces were cut under */
    bool exact;       /* povtrace extension `accuracy exact`: the true surface */
    /* uv_vectors: the (u, v) of uv_mapping at the corners cp[0], cp[3],
     * cp[15], cp[12] (default (0,0) (1,0) (1,1) (0,1)), blended bilinearly
     * over the parameters: POV-Ray's u runs along the second index (Hit.v
     * here), its v along the first (measured). */
    double uvc[4][2];
} Bicubic;

extern const ObjectClass bicubic_class;

/* The cubic Bernstein basis at t in [0, 1] and its derivative. */
void bicubic_bernstein(double t, double b[4], double db[4]);
/* The Bezier surface point and its partial derivatives at (u, v) in
 * [0,1]^2 (du, dv may be NULL). */
Vec3 bicubic_eval(const Vec3 cp[16], double u, double v, Vec3 *du, Vec3 *dv);

/* A patch; NULL if out of memory.  Steps are clamped to
 * [0, BICUBIC_MAX_STEPS]; flatness > 0 subdivides adaptively
 * (bicubic_tess.c), flatness <= 0 fully. */
Object *bicubic_new(Arena *a, const Vec3 cp[16], int type, double flatness, int u_steps,
                    int v_steps);

/* The unit surface normal at (u, v); a degenerate one is sampled nudged
 * toward the centre; zero if the patch is degenerate there as well.
 * size2: the squared size of the patch (scale of the degeneracy test). */
Vec3 bicubic_normal_at(const Vec3 cp[16], double u, double v, double size2);

/* bicubic_tess.c: POV-Ray 3.7's flatness measure of a (sub-)patch's
 * control net q (row-major, q[4*i+j]): the largest distance of its 16
 * points from the plane through q[0], q[3], q[12] (or, when those are
 * collinear, through q[0], q[15], q[12]); INFINITY when both planes are
 * degenerate (such a piece is never flat). */
double bicubic_flat_distance(const Vec3 q[16], double size2);

/* bicubic_tess.c: cut b (cp, flatness, nu, nv set) into its pieces,
 * judging flatness on the control points under transform t (object ->
 * world; NULL = identity), and fill npts, pts, nrm, npiece, piece, nblock,
 * block and box (object space, arena memory).  false if out of memory (b
 * is then unchanged). */
bool bicubic_tessellate(Bicubic *b, Arena *a, const Transform *t);

/* Set the patch's uv_vectors (the four corners, in POV-Ray's order). */
void bicubic_set_uv(Object *o, const double uv[4][2]);

/* Switch a patch to exact mode (the true Bezier surface, not the
 * tessellation); its box becomes the control points' box. */
void bicubic_set_exact(Object *o);

/* Exact mode (bicubic_exact.c): append every hit of the true surface with
 * t in (tmin, tmax); Hit.face = BICUBIC_FACE_EXACT, Hit.u/v the
 * parameters. */
#define BICUBIC_FACE_EXACT (-1)
int bicubic_exact_intersect(const Bicubic *b, const Ray *r, double tmin, double tmax,
                            HitList *out);

#endif /* PT_SHAPES_BICUBIC_H */
