/* test_vec.c — unit tests of the math stage (src/math): vectors, matrices,
 * POV-Ray's rotation convention, inverses and composition order.  Expected
 * values are worked out by hand in the comments. */
#include <math.h>
#include <stdio.h>

#include "math/matrix.h"
#include "math/vec.h"

#include "check.h"

static int veq_exact(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

static int veq(Vec3 a, Vec3 b, double tol)
{
    return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

static void test_vectors(void)
{
    Vec3 a = v3(1, 2, 3), b = v3(4, -5, 6);
    check(v3_dot(a, b) == 4 - 10 + 18, "dot <1,2,3>.<4,-5,6> = 12");
    /* (2*6 - 3*-5, 3*4 - 1*6, 1*-5 - 2*4) = (27, 6, -13) */
    check(veq_exact(v3_cross(a, b), v3(27, 6, -13)), "cross product");
    check(v3_len(v3(3, 4, 12)) == 13.0, "|<3,4,12>| = 13");
    check(veq_exact(v3_norm(v3(0, 0, 0)), v3(0, 0, 0)), "norm of zero stays zero");
    check(veq(v3_norm(v3(0, 3, 4)), v3(0, 0.6, 0.8), 1e-15), "norm <0,3,4> = <0,.6,.8>");
    check(veq_exact(v3_madd(a, b, 2), v3(9, -8, 15)), "madd a + 2b");
}

static void test_rotate(void)
{
    Transform t;
    /* Left-handed, POV-Ray: about +y, z turns into x and x into -z. */
    transform_rotate(&t, v3(0, 90, 0));
    check(veq_exact(matrix_point(&t.fwd, v3(1, 0, 0)), v3(0, 0, -1)), "rotate y*90: x -> -z exactly");
    check(veq_exact(matrix_point(&t.fwd, v3(0, 0, 1)), v3(1, 0, 0)), "rotate y*90: z -> x exactly");
    transform_rotate(&t, v3(90, 0, 0));
    check(veq_exact(matrix_point(&t.fwd, v3(0, 1, 0)), v3(0, 0, 1)), "rotate x*90: y -> z exactly");
    transform_rotate(&t, v3(0, 0, 90));
    check(veq_exact(matrix_point(&t.fwd, v3(1, 0, 0)), v3(0, 1, 0)), "rotate z*90: x -> y exactly");
    /* <90,90,0>: x first (y -> z), then y (z -> x): y ends on x. */
    transform_rotate(&t, v3(90, 90, 0));
    check(veq_exact(matrix_point(&t.fwd, v3(0, 1, 0)), v3(1, 0, 0)), "rotate <90,90,0>: x then y");
    transform_rotate(&t, v3(0, 180, 0));
    check(veq_exact(matrix_point(&t.fwd, v3(1, 2, 3)), v3(-1, 2, -3)), "rotate y*180 exact");
    transform_rotate(&t, v3(0, -270, 0));
    check(veq_exact(matrix_point(&t.fwd, v3(1, 0, 0)), v3(0, 0, -1)), "rotate y*-270 = y*90");
    /* 30 degrees about z: x -> (cos 30, sin 30, 0). */
    transform_rotate(&t, v3(0, 0, 30));
    check(veq(matrix_point(&t.fwd, v3(1, 0, 0)), v3(sqrt(3) / 2, 0.5, 0), 1e-15), "rotate z*30");
    Vec3 p = v3(0.3, -1.7, 2.9);
    check(veq(matrix_point(&t.inv, matrix_point(&t.fwd, p)), p, 1e-15), "rotation inverse");
}

static void test_inverse_and_order(void)
{
    Transform a, b, c;
    transform_translate(&a, v3(1, 2, 3));
    transform_scale(&b, v3(2, 3, 4));
    /* translate then scale: (p + v) * s.  <1,1,1> -> <2,3,4> -> <4,9,16>. */
    c = a;
    transform_compose(&c, &b);
    check(veq(matrix_point(&c.fwd, v3(1, 1, 1)), v3(4, 9, 16), 0), "translate then scale");
    /* scale then translate: p*s + v.  <1,1,1> -> <2,3,4> -> <3,5,7>. */
    c = b;
    transform_compose(&c, &a);
    check(veq(matrix_point(&c.fwd, v3(1, 1, 1)), v3(3, 5, 7), 0), "scale then translate");
    check(veq(matrix_point(&c.inv, v3(3, 5, 7)), v3(1, 1, 1), 1e-15), "inverse of composition");

    /* A general composition inverted by matrix_invert agrees with the
     * composed inverse. */
    Transform r;
    transform_rotate(&r, v3(17, -41, 73));
    transform_compose(&c, &r);
    Matrix inv, prod;
    check(matrix_invert(&inv, &c.fwd), "invertible");
    matrix_mul(&prod, &inv, &c.fwd);
    Matrix id;
    matrix_identity(&id);
    double worst = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            worst = fmax(worst, fabs(prod.m[i][j] - id.m[i][j]));
    check(worst < 1e-14, "inv * fwd = identity");
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            worst = fmax(worst, fabs(inv.m[i][j] - c.inv.m[i][j]));
    check(worst < 1e-14, "matrix_invert agrees with the composed inverse");
    /* Singular matrix. */
    Matrix z;
    matrix_identity(&z);
    z.m[1][1] = 0;
    check(!matrix_invert(&inv, &z), "singular matrix refused");
    /* Normals use the inverse transpose: scale <1,2,1> of the plane y=x
     * (normal <1,-1,0>) gives the plane y = 2x, normal prop. to <2,-1,0>. */
    transform_scale(&b, v3(1, 2, 1));
    Vec3 n = v3_norm(matrix_normal(&b.inv, v3(1, -1, 0)));
    check(veq(n, v3_norm(v3(2, -1, 0)), 1e-15), "normal transform");
}

int main(void)
{
    test_vectors();
    test_rotate();
    test_inverse_and_order();
    printf("test_vec: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
