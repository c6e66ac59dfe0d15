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

Vec3 matrix_point(const Matrix *m, Vec3 p);     /* M p, with translation  */
Vec3 matrix_dir(const Matrix *m, Vec3 d);       /* M d, no translation    */
Vec3 matrix_normal(const Matrix *inv, Vec3 n);  /* inv^T n (not normalised) */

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
