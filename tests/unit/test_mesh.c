/* test_mesh.c — unit tests of mesh (src/shapes/mesh.c, mesh_bvh.c): the
 * BVH finds exactly the hits a brute-force loop over every triangle finds
 * (random soup, random rays), rays through the shared vertices and edges
 * of a closed subdivided octahedron never slip through, smooth normals
 * blend the vertex normals, and the inside_vector parity test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene/scene.h"
#include "shapes/mesh.h"
#include "shapes/polytri.h"

#include "check.h"

static unsigned long long rng = 2463534242ull;
static double rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static int count_hits(const Object *o, Ray r, double *tnear)
{
    Hit buf[32];
    HitList hl;
    hitlist_init(&hl, buf, 32);
    int n = object_intersect(o, &r, 0, 1e30, &hl);
    *tnear = INFINITY;
    for (int i = 0; i < n; i++)
        *tnear = fmin(*tnear, hl.hits[i].t);
    hitlist_free(&hl);
    return n;
}

/* Octahedron subdivided `lev` times, projected on the unit sphere. */
static int octa(Vec3 *v, MeshTri *t, int lev)
{
    Vec3 base[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    int faces[8][3] = {{0, 2, 4}, {4, 2, 1}, {1, 2, 5}, {5, 2, 0},
                       {0, 4, 3}, {4, 1, 3}, {1, 5, 3}, {5, 0, 3}};
    int nv = 0, nt = 0, s = 1 << lev;
    for (int f = 0; f < 8; f++) {
        Vec3 a = base[faces[f][0]], b = base[faces[f][1]], c = base[faces[f][2]];
        for (int i = 0; i < s; i++)
            for (int j = 0; j < s - i; j++)
                for (int k = 0; k < 2; k++) {
                    if (k == 1 && j == s - i - 1)
                        continue;
                    double q[3][2];
                    if (k == 0) {
                        double qq[3][2] = {{i, j}, {i + 1, j}, {i, j + 1}};
                        for (int m = 0; m < 3; m++)
                            q[m][0] = qq[m][0], q[m][1] = qq[m][1];
                    } else {
                        double qq[3][2] = {{i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
                        for (int m = 0; m < 3; m++)
                            q[m][0] = qq[m][0], q[m][1] = qq[m][1];
                    }
                    for (int m = 0; m < 3; m++) {
                        /* Integer weights of axis vectors: exact, so a
                         * vertex shared by faces is the same double. */
                        double x = q[m][0], y = q[m][1];
                        Vec3 p = v3_add(v3_add(v3_scale(a, s - x - y), v3_scale(b, x)),
                                        v3_scale(c, y));
                        v[nv] = v3_norm(p);
                        t[nt].v[m] = nv++;
                        t[nt].n[m] = -1;
                    }
                    t[nt++].tex = -1;
                }
    }
    return nt;
}

int main(void)
{
    Arena a;
    arena_init(&a);
    /* 1. BVH against brute force on a random soup */
    int nt = 20000;
    Vec3 *v = malloc(3 * (size_t)nt * sizeof *v);
    MeshTri *t = malloc((size_t)nt * sizeof *t);
    for (int i = 0; i < nt; i++) {
        Vec3 c = v3(rnd() * 10 - 5, rnd() * 10 - 5, rnd() * 10 - 5);
        for (int k = 0; k < 3; k++) {
            v[3 * i + k] = v3_add(c, v3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5));
            t[i].v[k] = 3 * i + k;
            t[i].n[k] = -1;
        }
        t[i].tex = -1;
    }
    MeshTri *t0 = malloc((size_t)nt * sizeof *t0);
    for (int i = 0; i < nt; i++)
        t0[i] = t[i];
    Object *m = mesh_new(&a, v, 3 * nt, NULL, 0, t, nt, NULL);
    check(m != NULL, "mesh_new");
    object_prepare(m);
    int bad = 0, total = 0;
    for (int k = 0; k < 2000; k++) {
        Ray r = {v3(rnd() * 14 - 7, rnd() * 14 - 7, -8),
                 v3_norm(v3(rnd() - 0.5, rnd() - 0.5, 1))};
        double tn;
        int n = count_hits(m, r, &tn);
        int nb = 0;
        double tb = INFINITY;
        for (int i = 0; i < nt; i++) {
            Vec3 p[3] = {v[t0[i].v[0]], v[t0[i].v[1]], v[t0[i].v[2]]};
            double th, w[3];
            if (triangle_ray(p, &r, 0, 1e30, &th, w)) {
                nb++;
                tb = fmin(tb, th);
            }
        }
        total += nb;
        if (n != nb || (nb && tn != tb))
            bad++;
    }
    check(bad == 0, "BVH hits equal brute-force hits");
    printf("bvh: 2000 rays, %d hits in all, %d rays differing from brute force\n", total, bad);

    /* 2. watertight closed mesh */
    int lev = 4, cap = 8 * (1 << lev) * (1 << lev);
    Vec3 *ov = malloc(3 * (size_t)cap * sizeof *ov);
    MeshTri *ot = malloc((size_t)cap * sizeof *ot);
    int ont = octa(ov, ot, lev);
    Object *om = mesh_new(&a, ov, 3 * ont, NULL, 0, ot, ont, NULL);
    object_prepare(om);
    int rays = 0, slips = 0;
    for (int i = 0; i < ont; i++)
        for (int e = 0; e < 4; e++) {
            const MeshTri *tr = &((const Mesh *)om)->tri[i];
            Vec3 p0 = ov[tr->v[0]], p1 = ov[tr->v[1]], p2 = ov[tr->v[2]];
            Vec3 target = e == 0 ? p0 : e == 1 ? v3_scale(v3_add(p0, p1), 0.5)
                        : e == 2 ? v3_scale(v3_add(p1, p2), 0.5) : v3_scale(v3_add(p2, p0), 0.5);
            for (int k = 0; k < 4; k++) {
                Vec3 org = v3(rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4);
                if (v3_len(org) < 2)
                    continue;
                Ray r = {org, v3_norm(v3_sub(target, org))};
                /* A ray that only touches the convex surface along an edge
                 * (both faces on one side) may rightly miss: keep rays that
                 * enter it. */
                if (v3_dot(r.d, v3_norm(target)) > -0.1)
                    continue;
                double tn;
                rays++;
                /* A ray from outside through the surface crosses it at least
                 * twice (in and out) unless it only grazes. */
                if (count_hits(om, r, &tn) == 0) {
                    if (slips < 3)
                        printf("slip: e=%d target %.17g %.17g %.17g org %g %g %g\n", e,
                               target.x, target.y, target.z, org.x, org.y, org.z);
                    slips++;
                }
            }
        }
    check(slips == 0, "no ray through shared vertices/edges slips through");
    printf("watertight: %d rays at shared vertices and edges of %d triangles, %d slipped\n",
           rays, ont, slips);

    /* 2b. small meshes (at most 16 triangles: every triangle tested, the
     * vertices sheared once per ray) against brute force, in full and in a
     * shadow feeler's list (one hit when there is any if the mesh is
     * opaque, all of them if not); and the level-0 octahedron
     * (8 triangles) watertight through its vertices and edge midpoints. */
    {
        int sbad = 0, sany = 0, shits = 0;
        for (int mi = 0; mi < 300; mi++) {
            int snt = 1 + mi % 16;
            Vec3 sv[48];
            MeshTri stri[16], st0[16];
            for (int i = 0; i < snt; i++) {
                Vec3 c = v3(rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1);
                for (int k = 0; k < 3; k++) {
                    /* Every other triangle reuses its predecessor's edge. */
                    int shared = i > 0 && i % 2 && k < 2;
                    sv[3 * i + k] = shared ? sv[3 * (i - 1) + k + 1]
                                           : v3_add(c, v3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5));
                    stri[i].v[k] = 3 * i + k;
                    stri[i].n[k] = -1;
                }
                stri[i].tex = -1;
                st0[i] = stri[i];
            }
            Object *smesh = mesh_new(&a, sv, 3 * snt, NULL, 0, stri, snt, NULL);
            object_prepare(smesh);
            for (int k = 0; k < 100; k++) {
                Ray r = {v3(rnd() * 4 - 2, rnd() * 4 - 2, -4),
                         v3_norm(v3(rnd() - 0.5, rnd() - 0.5, 1))};
                double tn;
                int n = count_hits(smesh, r, &tn), nb = 0;
                double tb = INFINITY;
                for (int i = 0; i < snt; i++) {
                    Vec3 p[3] = {sv[st0[i].v[0]], sv[st0[i].v[1]], sv[st0[i].v[2]]};
                    double th, w[3];
                    if (triangle_ray(p, &r, 0, 1e30, &th, w)) {
                        nb++;
                        tb = fmin(tb, th);
                    }
                }
                shits += nb;
                sbad += n != nb || (nb && tn != tb);
                /* A shadow feeler's list (stop_opaque): an OBJ_OPAQUE mesh
                 * may end it at its first hit; a mesh that lets light
                 * through lists every hit. */
                Hit buf[16];
                HitList hl;
                hitlist_init(&hl, buf, 16);
                hl.stop_opaque = true;
                smesh->flags |= OBJ_OPAQUE;
                int na = object_intersect(smesh, &r, 0, 1e30, &hl);
                hl.n = 0;
                smesh->flags &= ~OBJ_OPAQUE;
                int nall = object_intersect(smesh, &r, 0, 1e30, &hl);
                hitlist_free(&hl);
                sany += na != (nb > 0) || nall != nb;
            }
        }
        check(sbad == 0, "small meshes: hits equal brute-force hits");
        check(sany == 0, "small meshes: a feeler's list has one hit of an opaque mesh, all of another");
        printf("small meshes: 30000 rays, %d hits, %d differ, %d wrong in a feeler's list\n", shits, sbad,
               sany);
        Vec3 o0v[24];
        MeshTri o0t[8];
        int o0n = octa(o0v, o0t, 0);
        Object *o0 = mesh_new(&a, o0v, 3 * o0n, NULL, 0, o0t, o0n, NULL);
        object_prepare(o0);
        int orays = 0, oslips = 0;
        for (int i = 0; i < o0n; i++)
            for (int e = 0; e < 4; e++) {
                const MeshTri *tr = &((const Mesh *)o0)->tri[i];
                Vec3 p0 = o0v[tr->v[0]], p1 = o0v[tr->v[1]], p2 = o0v[tr->v[2]];
                Vec3 target = e == 0   ? p0
                              : e == 1 ? v3_scale(v3_add(p0, p1), 0.5)
                              : e == 2 ? v3_scale(v3_add(p1, p2), 0.5)
                                       : v3_scale(v3_add(p2, p0), 0.5);
                for (int k = 0; k < 100; k++) {
                    Vec3 org = v3(rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4);
                    if (v3_len(org) < 2)
                        continue;
                    Ray r = {org, v3_norm(v3_sub(target, org))};
                    /* Keep the rays that enter the solid |x|+|y|+|z| <= 1
                     * there (not those that only touch its apex or edge). */
                    Vec3 q = v3_madd(target, r.d, 1e-3);
                    if (!(fabs(q.x) + fabs(q.y) + fabs(q.z) < 1.0 - 1e-9))
                        continue;
                    double tn;
                    orays++;
                    oslips += count_hits(o0, r, &tn) == 0;
                }
            }
        check(oslips == 0, "small mesh: no ray through shared vertices/edges slips through");
        printf("small watertight: %d rays at the vertices and edges of 8 triangles, %d slipped\n",
               orays, oslips);
    }

    /* 3. inside_vector parity */
    Mesh *mm = (Mesh *)om;
    mm->has_inside = true;
    mm->inside_vector = v3_norm(v3(0.3, 1, 0.2));
    int in_bad = 0;
    for (int k = 0; k < 2000; k++) {
        Vec3 p = v3(rnd() * 3 - 1.5, rnd() * 3 - 1.5, rnd() * 3 - 1.5);
        double rr = v3_len(p);
        if (fabs(rr - 1) < 0.05)
            continue; /* the flat facets sit inside the unit sphere */
        if (object_inside(om, p) != (rr < 1))
            in_bad++;
    }
    check(in_bad == 0, "inside_vector parity");
    printf("inside: %d wrong of up to 2000 points\n", in_bad);

    /* 4. smooth normals */
    Vec3 sv[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    Vec3 sn[3] = {v3_norm(v3(0, 0, -1)), v3_norm(v3(1, 0, -1)), v3_norm(v3(0, 1, -1))};
    MeshTri st = {{0, 1, 2}, {0, 1, 2}, -1};
    Object *sm = mesh_new(&a, sv, 3, sn, 3, &st, 1, NULL);
    object_prepare(sm);
    Hit h = {1, sm, 0, 0.25, 0.5};
    Vec3 got = object_normal(&h, v3(0.25, 0.5, 0));
    Vec3 want = v3_norm(v3_add(v3_add(v3_scale(sn[0], 0.25), v3_scale(sn[1], 0.25)),
                               v3_scale(sn[2], 0.5)));
    check(v3_len(v3_sub(got, want)) < 1e-12, "smooth normal is the barycentric blend");

    /* 5. triangle textures: one per face, or three blended by the weights
     * of the hit, which must be the ratios of the sub-triangle areas
     * opposite each vertex (computed here independently). */
    {
        Vec3 qv[4] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
        MeshTri qt[2] = {{{0, 1, 2}, {-1, -1, -1}, 0}, {{0, 2, 3}, {-1, -1, -1}, 1}};
        static const Texture tA, tB, tC;
        const Texture *tl[3] = {&tA, &tB, &tC};
        const int32_t sets[2][3] = {{2, -1, -1}, {0, 1, 2}};
        MeshTextures mt = {tl, 3, sets, 2};
        Object *qm = mesh_new(&a, qv, 4, NULL, 0, qt, 2, &mt);
        object_prepare(qm);
        check(qm->cls->hit_textures != NULL, "mesh has a hit_textures method");
        int bad_one = 0, bad_three = 0, bad_w = 0, cases = 0;
        for (int i = 0; i < 500; i++) {
            double x = 2 * rnd(), y = rnd();
            if (fabs(y - x / 2) < 1e-3)
                continue;
            Hit hb[4];
            HitList hl;
            hitlist_init(&hl, hb, 4);
            Ray r = {v3(x, y, -1), v3(0, 0, 1)};
            int nh = object_intersect(qm, &r, 0, 10, &hl);
            if (nh != 1) {
                bad_one++;
                continue;
            }
            cases++;
            const Texture *tx[OBJ_HIT_TEXTURES];
            double w[OBJ_HIT_TEXTURES];
            int k = qm->cls->hit_textures(qm, &hl.hits[0], tx, w);
            if (y < x / 2) { /* triangle <0,1,2>: one texture, tC */
                if (k != 1 || tx[0] != &tC || w[0] != 1.0)
                    bad_one++;
                continue;
            }
            /* triangle <0,2,3>, per-vertex tA, tB, tC: weight of a vertex =
             * area of the opposite sub-triangle / area of the triangle. */
            Vec3 p = v3(x, y, 0), A = qv[0], B = qv[2], C = qv[3];
            double area = v3_len(v3_cross(v3_sub(B, A), v3_sub(C, A)));
            double wa = v3_len(v3_cross(v3_sub(B, p), v3_sub(C, p))) / area;
            double wb = v3_len(v3_cross(v3_sub(C, p), v3_sub(A, p))) / area;
            double wc = v3_len(v3_cross(v3_sub(A, p), v3_sub(B, p))) / area;
            if (k != 3 || tx[0] != &tA || tx[1] != &tB || tx[2] != &tC)
                bad_three++;
            else if (fabs(w[0] - wa) > 1e-9 || fabs(w[1] - wb) > 1e-9 || fabs(w[2] - wc) > 1e-9)
                bad_w++;
        }
        check(bad_one == 0, "per-face texture and single hits");
        check(bad_three == 0, "per-vertex textures in vertex order");
        check(bad_w == 0, "per-vertex weights are the barycentric area ratios");
        check(cases > 400, "enough texture cases");
        printf("textures: %d hits, %d/%d/%d wrong\n", cases, bad_one, bad_three, bad_w);
        /* A mesh without triangle textures leaves the choice to the object. */
        Hit h0 = {1, sm, 0, 0.2, 0.2};
        const Texture *tx[OBJ_HIT_TEXTURES];
        double w[OBJ_HIT_TEXTURES];
        check(sm->cls->hit_textures(sm, &h0, tx, w) == 0, "untextured triangle: object texture");
    }

    free(v);
    free(t);
    free(t0);
    free(ov);
    free(ot);
    arena_free(&a);
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
