/* matrix.c — math stage: affine matrices and transforms (see matrix.h). */
#include "math/matrix.h"

#include <string.h>

void matrix_identity(Matrix *m)
{
    memset(m, 0, sizeof *m);
    m->m[0][0] = m->m[1][1] = m->m[2][2] = 1.0;
}

void matrix_mul(Matrix *r, const Matrix *a, const Matrix *b)
{
    Matrix t;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 4; j++) {
            double s = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] +
                       a->m[i][2] * b->m[2][j];
            if (j == 3)
                s += a->m[i][3];
            t.m[i][j] = s;
        }
    }
    *r = t;
}

/* Inverse of the 3x3 part by cofactors, then the translation. */
bool matrix_invert(Matrix *r, const Matrix *a)
{
    const double(*m)[4] = a->m;
    double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    if (det == 0.0 || !isfinite(det))
        return false;
    double id = 1.0 / det;
    Matrix t;
    t.m[0][0] = c00 * id;
    t.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * id;
    t.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * id;
    t.m[1][0] = c01 * id;
    t.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * id;
    t.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * id;
    t.m[2][0] = c02 * id;
    t.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * id;
    t.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * id;
    for (int i = 0; i < 3; i++)
        t.m[i][3] = -(t.m[i][0] * m[0][3] + t.m[i][1] * m[1][3] + t.m[i][2] * m[2][3]);
    *r = t;
    return true;
}

void transform_identity(Transform *t)
{
    matrix_identity(&t->fwd);
    matrix_identity(&t->inv);
}

void transform_translate(Transform *t, Vec3 v)
{
    transform_identity(t);
    t->fwd.m[0][3] = v.x;
    t->fwd.m[1][3] = v.y;
    t->fwd.m[2][3] = v.z;
    t->inv.m[0][3] = -v.x;
    t->inv.m[1][3] = -v.y;
    t->inv.m[2][3] = -v.z;
}

void transform_scale(Transform *t, Vec3 s)
{
    transform_identity(t);
    t->fwd.m[0][0] = s.x;
    t->fwd.m[1][1] = s.y;
    t->fwd.m[2][2] = s.z;
    t->inv.m[0][0] = 1.0 / s.x;
    t->inv.m[1][1] = 1.0 / s.y;
    t->inv.m[2][2] = 1.0 / s.z;
}

/* Rotation about one axis by `deg` degrees; the inverse is the transpose.
 * Exact values at multiples of 90 degrees so that axis-aligned scenes stay
 * exactly axis-aligned. */
static void axis_rotation(Matrix *m, int axis, double deg)
{
    double s, c;
    double q = deg / 90.0;
    if (q == floor(q)) {
        static const double S[4] = {0, 1, 0, -1}, C[4] = {1, 0, -1, 0};
        long k = ((long)fmod(q, 4.0) + 4) % 4;
        s = S[k];
        c = C[k];
    } else {
        double r = deg * (M_PI / 180.0);
        s = sin(r);
        c = cos(r);
    }
    matrix_identity(m);
    int a = (axis + 1) % 3, b = (axis + 2) % 3;
    m->m[a][a] = c;
    m->m[a][b] = -s;
    m->m[b][a] = s;
    m->m[b][b] = c;
}

void transform_rotate(Transform *t, Vec3 deg)
{
    Matrix r;
    matrix_identity(&t->fwd);
    double d[3] = {deg.x, deg.y, deg.z};
    for (int axis = 0; axis < 3; axis++) {
        if (d[axis] == 0.0)
            continue;
        axis_rotation(&r, axis, d[axis]);
        matrix_mul(&t->fwd, &r, &t->fwd);
    }
    /* Pure rotation: the inverse is the transpose. */
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            t->inv.m[i][j] = t->fwd.m[j][i];
        t->inv.m[i][3] = 0.0;
    }
}

bool transform_from_pov_matrix(Transform *t, const double v[12])
{
    /* POV-Ray's matrix applies to row vectors: p' = p * M, rows v[0..2],
     * v[3..5], v[6..8], translation v[9..11].  Ours is its transpose. */
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            t->fwd.m[i][j] = v[j * 3 + i];
        t->fwd.m[i][3] = v[9 + i];
    }
    return matrix_invert(&t->inv, &t->fwd);
}

void transform_compose(Transform *t, const Transform *then)
{
    matrix_mul(&t->fwd, &then->fwd, &t->fwd);
    matrix_mul(&t->inv, &t->inv, &then->inv);
}

bool transform_is_identity(const Transform *t)
{
    Matrix id;
    matrix_identity(&id);
    return memcmp(&id, &t->fwd, sizeof id) == 0;
}
