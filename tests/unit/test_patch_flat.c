/* test_patch_flat.c — unit tests of bicubic_patch's adaptive subdivision
 * (src/shapes/bicubic_tess.c): the flatness measure of known control nets
 * against the thresholds measured with POV-Ray 3.7, and the number and
 * depth of the pieces cut for known nets at several flatness values.  The
 * expected counts were read off POV-Ray's own orthographic height-coded
 * renders of the same patches (each sub-patch found by matching the
 * render's height field, two planar triangles per piece; doc/patch.md),
 * not from this implementation. */
#include <math.h>
#include <stdio.h>

#include "scene/arena.h"
#include "scene/scene.h"
#include "shapes/bicubic.h"
#include "check.h"

/* 0 1 1 0: the bump profile of the measured patches. */
static const double bump[4] = {0, 1, 1, 0};

typedef enum { NET_ONE, NET_DOUBLE, NET_TWIST, NET_APEX_ROW, NET_APEX_COLUMN, NET_PLANAR } NetKind;

/* The measured control nets; point (i, j) lies over x = j, z = i. */
static void make_net(NetKind k, Vec3 cp[16])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            Vec3 p = v3(j, 0, i);
            switch (k) {
            case NET_ONE: /* bent along v only */
                p.y = 0.8 * bump[j];
                break;
            case NET_DOUBLE: /* bent both ways */
                p.y = 0.8 * bump[i] * bump[j];
                break;
            case NET_TWIST: /* no corner plane: the corners are not coplanar */
                p.y = 0.3 * i * j / 3.0 + 0.5 * bump[i] * bump[j] - (i == 1 && j == 2 ? 0.2 : 0.0);
                break;
            case NET_APEX_ROW: /* row 0 collapsed: cp[0] = cp[3] */
                p = i == 0 ? v3(1.5, 0.6, 0) : v3(j, 0.6 * bump[j] + 0.1 * i, i);
                break;
            case NET_APEX_COLUMN: /* column 0 collapsed: cp[0] = cp[12] */
                p = j == 0 ? v3(1.5, 0.6, 0) : v3(j, 0.6 * bump[i] + 0.2 * j / 3.0, i);
                break;
            case NET_PLANAR: { /* the plane y = 0.3 x with a curved outline */
                double bulge = (i == 1 || i == 2) ? (j == 0 ? -0.4 : j == 3 ? 0.4 : 0.0) : 0.0;
                p = v3(j + bulge, 0.3 * (j + bulge), i);
                break;
            }
            }
            cp[4 * i + j] = p;
        }
}

static int pieces(NetKind k, double flatness, int us, int vs)
{
    Arena a;
    arena_init(&a);
    Vec3 cp[16];
    make_net(k, cp);
    Object *o = bicubic_new(&a, cp, 1, flatness, us, vs);
    int n = o ? ((Bicubic *)o)->npiece : -1;
    arena_free(&a);
    return n;
}

/* The sub-net of cp for u in [0, 1/2^du], v in [0, 1/2^dv] (repeated
 * halving by de Casteljau, written out here independently). */
static void corner_subnet(const Vec3 cp[16], int du, int dv, Vec3 out[16])
{
    Vec3 q[16];
    for (int k = 0; k < 16; k++)
        q[k] = cp[k];
    for (int pass = 0; pass < du + dv; pass++) {
        int along_u = pass < du;
        for (int line = 0; line < 4; line++) {
            Vec3 c[4];
            for (int m = 0; m < 4; m++)
                c[m] = q[along_u ? 4 * m + line : 4 * line + m];
            Vec3 a0 = v3_scale(v3_add(c[0], c[1]), 0.5), a1 = v3_scale(v3_add(c[1], c[2]), 0.5),
                 a2 = v3_scale(v3_add(c[2], c[3]), 0.5);
            Vec3 b0 = v3_scale(v3_add(a0, a1), 0.5), b1 = v3_scale(v3_add(a1, a2), 0.5);
            Vec3 l[4] = {c[0], a0, b0, v3_scale(v3_add(b0, b1), 0.5)};
            for (int m = 0; m < 4; m++)
                q[along_u ? 4 * m + line : 4 * line + m] = l[m];
        }
    }
    for (int k = 0; k < 16; k++)
        out[k] = q[k];
}

int main(void)
{
    /* 1. The flatness measure against POV-Ray's thresholds.  The patch bent
     * one way (rows 0 .8 .8 0) is one piece at flatness .8001 and two at
     * .7999; its halves split again at .1856 but not at .1858, their
     * halves at .0428 (measured).  By hand: the half's control polygon
     * (0,0) (.5,.4) (1,.6) (1.5,.6) lies .3/sqrt(2.61) from its chord. */
    Vec3 cp[16], q[16];
    make_net(NET_ONE, cp);
    double d0 = bicubic_flat_distance(cp, 100.0);
    corner_subnet(cp, 1, 1, q);
    double d1 = bicubic_flat_distance(q, 100.0);
    corner_subnet(cp, 2, 2, q);
    double d2 = bicubic_flat_distance(q, 100.0);
    printf("bent one way: flatness measure %.6f %.6f %.6f at depths 0 1 2\n", d0, d1, d2);
    check(fabs(d0 - 0.8) < 1e-12, "depth 0: the bump height");
    check(fabs(d1 - 0.3 / sqrt(2.61)) < 1e-12, "depth 1: the half's polygon from its chord");
    check(d1 > 0.1856 && d1 < 0.1858, "depth 1 within POV-Ray's measured bracket");
    check(d2 > 0.0426 && d2 < 0.0430, "depth 2 within POV-Ray's measured bracket");
    /* The doubly bent patch's quarter: corners 0 0 0 .45 are not coplanar;
     * the plane through cp[0], cp[3], cp[12] is y = 0, the far corner .45
     * above it: POV-Ray splits it at .3 and keeps it at .5. */
    make_net(NET_DOUBLE, cp);
    corner_subnet(cp, 1, 1, q);
    double dq = bicubic_flat_distance(q, 100.0);
    check(fabs(dq - 0.45) < 1e-12, "doubly bent quarter: .45 from the plane of three corners");
    /* Collapsed corners: the first plane is degenerate. */
    make_net(NET_APEX_COLUMN, cp);
    check(isinf(bicubic_flat_distance(cp, 100.0)), "cp[0] = cp[12]: never flat");
    make_net(NET_APEX_ROW, cp);
    check(isfinite(bicubic_flat_distance(cp, 100.0)), "cp[0] = cp[3]: the second plane");

    /* 2. Piece counts read off POV-Ray's renders. */
    static const struct {
        NetKind k;
        double f;
        int us, vs, n;
        const char *what;
    } cases[] = {
        {NET_DOUBLE, 0.9, 4, 4, 1, "doubly bent, flatness .9: one piece"},
        {NET_DOUBLE, 0.79, 4, 4, 4, "doubly bent, .79: 2 x 2"},
        {NET_DOUBLE, 0.5, 4, 4, 4, "doubly bent, .5: 2 x 2"},
        {NET_DOUBLE, 0.3, 4, 4, 16, "doubly bent, .3: 4 x 4"},
        {NET_DOUBLE, 0.1, 4, 4, 28, "doubly bent, .1: 12 at depth 2, 16 at 3"},
        {NET_DOUBLE, 0.05, 4, 4, 100, "doubly bent, .05: 52 at depth 3, 48 at 4"},
        {NET_DOUBLE, 0.05, 2, 4, 45, "doubly bent, .05, u_steps 2: 19 (2,3), 26 (2,4)"},
        {NET_TWIST, 0.3, 4, 4, 10, "twisted, .3: 2 at depth 1, 8 at 2"},
        {NET_TWIST, 0.1, 4, 4, 28, "twisted, .1"},
        {NET_TWIST, 0.05, 3, 1, 16, "twisted, .05, steps 3 1: all 8 x 2"},
        {NET_APEX_ROW, 1.0, 4, 4, 1, "row 0 collapsed, 1.0: one piece"},
        {NET_APEX_ROW, 0.3, 3, 3, 4, "row 0 collapsed, .3"},
        {NET_APEX_ROW, 0.08, 2, 3, 16, "row 0 collapsed, .08"},
        {NET_APEX_COLUMN, 1.0, 4, 4, 46, "column 0 collapsed, 1.0: split down to the apex"},
        {NET_APEX_COLUMN, 0.3, 3, 3, 22, "column 0 collapsed, .3"},
        {NET_APEX_COLUMN, 0.08, 2, 3, 21, "column 0 collapsed, .08"},
        {NET_PLANAR, 0.001, 3, 3, 1, "plane with curved outline, .001: one piece"},
        {NET_PLANAR, 0.0, 3, 3, 64, "flatness 0: full subdivision"},
        {NET_DOUBLE, 0.0, 2, 1, 8, "flatness 0, steps 2 1: 4 x 2"},
    };
    int bad = 0;
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        int n = pieces(cases[c].k, cases[c].f, cases[c].us, cases[c].vs);
        check(n == cases[c].n, cases[c].what);
        if (n != cases[c].n) {
            printf("  got %d pieces, POV-Ray %d\n", n, cases[c].n);
            bad++;
        }
    }
    printf("piece counts: %d of %zu cases differ from POV-Ray's\n", bad,
           sizeof cases / sizeof cases[0]);

    /* 3. Corner normals at a collapsed corner: POV-Ray's shading normals
     * over a one-piece quarter dome fit a blend of the corners' normals in
     * which the apex's is the world +x axis, also after `rotate y*90`
     * (fitted to 1e-7).  Hit at the apex corner of triangle 0 (weight 1). */
    {
        Arena a;
        arena_init(&a);
        make_net(NET_APEX_ROW, cp);
        Object *o = bicubic_new(&a, cp, 1, 0.0, 0, 0);
        Transform *t = arena_alloc(&a, sizeof *t);
        check(o && t, "allocation");
        if (o && t) {
            Hit h = {1.0, o, 0, 0.0, 0.0};
            Vec3 n = object_normal(&h, cp[0]);
            check(v3_len(v3_sub(n, v3(1, 0, 0))) < 1e-12, "collapsed corner: world +x");
            transform_identity(t);
            transform_rotate(t, v3(0, 90, 0));
            object_transform(&a, o, t);
            object_prepare(o);
            Vec3 nr = object_normal(&h, matrix_point(&o->trans->fwd, cp[0]));
            check(v3_len(v3_sub(nr, v3(1, 0, 0))) < 1e-12, "rotated: still world +x");
            /* A regular corner turns with the patch: (u, v) = (1, 0). */
            Hit h1 = {1.0, o, 0, 1.0, 0.0};
            Vec3 du, dv;
            bicubic_eval(cp, 1.0, 0.0, &du, &dv);
            Vec3 want = v3_norm(matrix_normal(&o->trans->inv, v3_cross(du, dv)));
            Vec3 got = object_normal(&h1, matrix_point(&o->trans->fwd, cp[12]));
            check(v3_len(v3_sub(got, want)) < 1e-9, "rotated: regular corners turn");
            printf("collapsed corner normal (%.3f %.3f %.3f), rotated (%.3f %.3f %.3f)\n", n.x, n.y,
                   n.z, nr.x, nr.y, nr.z);
        }
        arena_free(&a);
    }
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
