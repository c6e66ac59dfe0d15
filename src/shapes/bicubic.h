/* bicubic.h — shapes stage: bicubic_patch, a Bezier patch of 16 control
 * points rendered as POV-Ray 3.7 renders it: a grid of 2^u_steps x
 * 2^v_steps sub-patches, each two smooth triangles whose vertex normals are
 * the true surface normals at the sub-patch corners. */
#ifndef PT_SHAPES_BICUBIC_H
#define PT_SHAPES_BICUBIC_H

#include "scene/scene.h"

/* Largest u_steps / v_steps kept (4^10 sub-patches); larger is clamped. */
#define BICUBIC_MAX_STEPS 10

typedef struct Bicubic {
    Object base;
    Vec3 cp[16];      /* control points, row-major: cp[4*i + j]; u runs along i */
    int type;         /* 0 or 1 (same geometry here) */
    double flatness;  /* parsed; subdivision is always full (flatness 0) */
    int nu, nv;       /* sub-patch counts 2^u_steps, 2^v_steps */
    Vec3 *pts;        /* (nu+1)*(nv+1) grid points, index i*(nv+1)+j */
    Vec3 *nrm;        /* unit surface normals at the grid points (0: degenerate) */
    BBox *cell;       /* nu*nv sub-patch boxes, index i*nv+j */
    int bs;           /* block size of the coarse level (cells per side) */
    int nbu, nbv;     /* coarse block counts */
    BBox *block;      /* nbu*nbv boxes over bs x bs cells */
    BBox box;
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
 * [0, BICUBIC_MAX_STEPS]. */
Object *bicubic_new(Arena *a, const Vec3 cp[16], int type, double flatness, int u_steps,
                    int v_steps);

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
