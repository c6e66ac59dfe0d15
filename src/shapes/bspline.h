/* bspline.h — shapes stage: bspline_patch, povtrace's tensor-product
 * B-spline surface (POV-Ray has none).  Each knot span pair with a
 * non-empty domain becomes one bicubic Bezier piece (Bezier extraction by
 * blossoming, then degree elevation to 3), intersected exactly by the
 * exact bicubic machinery (bicubic_exact.c), or tessellated as a
 * bicubic_patch when steps are given. */
#ifndef PT_SHAPES_BSPLINE_H
#define PT_SHAPES_BSPLINE_H

#include "scene/scene.h"
#include "shapes/bicubic.h"

/* Degrees accepted in each direction. */
#define BSPLINE_MAX_DEGREE 3

/* A B-spline surface: rows x cols control points cp[r * cols + c], rows
 * along u; knots_u has rows + deg_u + 1 entries, knots_v cols + deg_v + 1. */
typedef struct BsplineDef {
    int deg_u, deg_v;
    const double *knots_u, *knots_v;
    int rows, cols;
    const Vec3 *cp;
} BsplineDef;

typedef struct Bspline {
    Object base;
    int npu, npv;         /* pieces along u and v */
    Bicubic **piece;      /* npu * npv, index i * npv + j (not in the scene) */
    double *pu, *pv;      /* piece boundaries in the knot parameters: npu+1, npv+1 */
    int per;              /* face codes per piece (see bspline.c) */
    BBox box;
} Bspline;

extern const ObjectClass bspline_class;

/* NULL if def is valid, else what is wrong (a static English message,
 * with *which = 'u' or 'v' for a knot-vector fault, 0 otherwise). */
const char *bspline_check(const BsplineDef *def, char *which);

/* The surface point of a valid def at knot parameters (u, v) by
 * Cox-de Boor recursion (independent of the Bezier pieces; for tests). */
Vec3 bspline_eval(const BsplineDef *def, double u, double v);

/* The Bezier control points (degree deg_u x deg_v, elevated to 3 x 3) of
 * knot spans (su, sv) of a valid def, written to out[16]; the spans are
 * the ones with knots[s] < knots[s + 1] inside the domain. */
void bspline_bezier_piece(const BsplineDef *def, int su, int sv, Vec3 out[16]);

/* The object (def's arrays are not kept).  steps < 0: exact pieces; else
 * each piece tessellated as a bicubic_patch of u_steps = v_steps = steps.
 * NULL if out of memory; def must be valid (bspline_check) and have at
 * most bspline_max_pieces(steps) pieces. */
int bspline_max_pieces(int steps);
Object *bspline_new(Arena *a, const BsplineDef *def, int steps);
/* Number of pieces of a valid def. */
int bspline_pieces(const BsplineDef *def);

#endif /* PT_SHAPES_BSPLINE_H */
