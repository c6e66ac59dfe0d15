/* matrix.h — math stage: affine transforms as POV-Ray composes them.
 * A Matrix maps column vectors: p' = M p, with M[row][col] and the
 * translation in column 3 (row 3 is implicitly 0 0 0 1).  A Transform keeps
 * the matrix and its inverse so rays go into object space without
 * re-inverting. */
#ifndef PT_MATRIX_H
#define PT_MATRIX_H

#include <stdbool.h>
#include "math/vec.h"

typedef struct Matrix { double m[3][4]; } Matrix;

typedef struct Transform {
    Matrix fwd; /* object -> world */
    Matrix inv; /* world -> object */
} Transform;

void matrix_identity(Matrix *m);
/* r = a * b (apply b first, then a).  r may alias a or b. */
void matrix_mul(Matrix *r, const Matrix *a, const Matrix *b);
/* Inverse of an affine matrix; returns false if singular. */
bool matrix_invert(Matrix *r, const Matrix *a);

/* The three products below are inline: every transformed object's
 * intersection, inside test and normal goes through them (as calls they
 * were 4-10 % of a CSG render, much of it call and return overhead). */

/* M p, with translation. */
static inline Vec3 matrix_point(const Matrix *m, Vec3 p)
{
    return v3(m->m[0][0] * p.x + m->m[0][1] * p.y + m->m[0][2] * p.z + m->m[0][3],
              m->m[1][0] * p.x + m->m[1][1] * p.y + m->m[1][2] * p.z + m->m[1][3],
              m->m[2][0] * p.x + m->m[2][1] * p.y + m->m[2][2] * p.z + m->m[2][3]);
}

/* M d, no translation. */
static inline Vec3 matrix_dir(const Matrix *m, Vec3 d)
{
    return v3(m->m[0][0] * d.x + m->m[0][1] * d.y + m->m[0][2] * d.z,
              m->m[1][0] * d.x + m->m[1][1] * d.y + m->m[1][2] * d.z,
              m->m[2][0] * d.x + m->m[2][1] * d.y + m->m[2][2] * d.z);
}

/* inv^T n (not normalised). */
static inline Vec3 matrix_normal(const Matrix *inv, Vec3 n)
{
    return v3(inv->m[0][0] * n.x + inv->m[1][0] * n.y + inv->m[2][0] * n.z,
              inv->m[0][1] * n.x + inv->m[1][1] * n.y + inv->m[2][1] * n.z,
              inv->m[0][2] * n.x + inv->m[1][2] * n.y + inv->m[2][2] * n.z);
}

void transform_identity(Transform *t);
/* The elementary transforms; each builds fwd and inv exactly. */
void transform_translate(Transform *t, Vec3 v);
void transform_scale(Transform *t, Vec3 s);    /* components must be non-zero */
/* POV-Ray's rotate <a,b,c>: about x by a degrees, then y by b, then z by c
 * (left-handed: positive angles turn clockwise looking along +axis). */
void transform_rotate(Transform *t, Vec3 degrees);
/* POV-Ray's matrix <v00,v01,v02, v10,v11,v12, v20,v21,v22, v30,v31,v32>
 * (rows of a 4x3 matrix applied to row vectors).  False if singular. */
bool transform_from_pov_matrix(Transform *t, const double v[12]);
/* t = then o t: apply t first, then `then`. */
void transform_compose(Transform *t, const Transform *then);
bool transform_is_identity(const Transform *t);

#endif /* PT_MATRIX_H */
