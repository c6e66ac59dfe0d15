// exact_patch_aabb.cpp — exact check that bicubic_patch's exact mode
// (src/shapes/bicubic_exact.c) misses no hit: a dense triangulation of the
// patch, whose vertices are the surface points S(i/N, j/N) computed exactly
// with GMP rationals, is put in CGAL's AABB tree over an exact kernel
// (Epeck: filtered predicates, exact rational constructions), and every
// ray that the tree says meets the triangulation must be hit by povtrace.
//
// The band.  The triangulation is not the surface: each triangle lies
// within CHORD of it, CHORD = M / N^2 with M = 6 max|d2u P| + 18 max|du dv
// P| + 6 max|d2v P| (second differences of the control net bound the second
// derivatives of S; the linear interpolant on a triangle of parameter
// diameter sqrt(2)/N is then within M/N^2 of S).  A ray is "in the band" when
// one of its 8 neighbours, moved 2 CHORD across the ray (N, NE, E, ... at
// 45 degrees), misses the triangulation: it passes within CHORD of the
// triangulation's silhouette or border, where the true surface may lie on
// either side.  A triangulation hit that povtrace misses must be in the
// band (missed = 0; band_miss reports those in it).  s_only counts povtrace
// hits the triangulation has not (the surface beyond the chords; that they
// lie on the surface is exact_patch's check).
// Rays: aimed at random surface points, from near and 1e3 away; grazing
// rays low over the folds; and silhouette rays: through surface points
// where the view is within 3 degrees of tangent, pushed off the surface
// along its normal by 1e-7 to 1e-2 (half of them outward, i.e. missing
// and half just hitting).
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <list>
#include <vector>

extern "C" {
#include "scene/arena.h"
#include "scene/scene.h"
#include "shapes/bicubic.h"
}

typedef CGAL::Epeck K;
typedef K::FT FT;
typedef K::Point_3 P3;
typedef K::Ray_3 R3;
typedef K::Triangle_3 T3;
typedef std::vector<T3>::iterator TIt;
typedef CGAL::AABB_triangle_primitive<K, TIt> Prim;
typedef CGAL::AABB_traits<K, Prim> Traits;
typedef CGAL::AABB_tree<Traits> Tree;
typedef FT::ET Q; // the kernel's exact rational (GMP)

// Triangulation density: N x N cells, two triangles each.
static const int GRID = 192;
static const int RAYS = 100000;

static unsigned long long rng = 0x2545f4914f6cdd1dull;
static double rnd()
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

// Exact S(u, v) for rational u, v.
static P3 surface_exact(const Vec3 cp[16], const Q &u, const Q &v)
{
    Q bu[4], bv[4], su = Q(1) - u, sv = Q(1) - v;
    bu[0] = su * su * su, bu[1] = Q(3) * u * su * su, bu[2] = Q(3) * u * u * su,
    bu[3] = u * u * u;
    bv[0] = sv * sv * sv, bv[1] = Q(3) * v * sv * sv, bv[2] = Q(3) * v * v * sv,
    bv[3] = v * v * v;
    Q s[3] = {0, 0, 0};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            Q w = bu[i] * bv[j];
            s[0] += w * Q(cp[4 * i + j].x);
            s[1] += w * Q(cp[4 * i + j].y);
            s[2] += w * Q(cp[4 * i + j].z);
        }
    return P3(FT(s[0]), FT(s[1]), FT(s[2]));
}

static double chord_bound(const Vec3 cp[16])
{
    double muu = 0, muv = 0, mvv = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            Vec3 p = cp[4 * i + j];
            if (i < 2)
                muu = fmax(muu, v3_len(v3_add(v3_sub(p, v3_scale(cp[4 * (i + 1) + j], 2)),
                                              cp[4 * (i + 2) + j])));
            if (j < 2)
                mvv = fmax(mvv, v3_len(v3_add(v3_sub(p, v3_scale(cp[4 * i + j + 1], 2)),
                                              cp[4 * i + j + 2])));
            if (i < 3 && j < 3)
                muv = fmax(muv, v3_len(v3_sub(v3_add(p, cp[4 * (i + 1) + j + 1]),
                                              v3_add(cp[4 * (i + 1) + j], cp[4 * i + j + 1]))));
        }
    double m = 6 * muu + 18 * muv + 6 * mvv;
    return 1.01 * m / ((double)GRID * GRID); // 1 % for the rounding of this sum
}

static bool tree_hits(const Tree &t, Vec3 o, Vec3 d)
{
    R3 r(P3(o.x, o.y, o.z), K::Vector_3(d.x, d.y, d.z));
    return t.do_intersect(r);
}

int main()
{
    clock_t c0 = clock();
    Arena a;
    arena_init(&a);
    Vec3 cp[16];
    // The folded patch of exact_patch.cpp: a raised centre, a sheared rim.
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            cp[4 * i + j] = v3(j, ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 2.5 : 0.3 * i * j - 0.4 * j,
                               i * 1.1);
    Object *o = bicubic_new(&a, cp, 1, 0.0, 0, 0);
    bicubic_set_exact(o);
    object_prepare(o);

    std::vector<P3> grid;
    grid.reserve((GRID + 1) * (GRID + 1));
    for (int i = 0; i <= GRID; i++)
        for (int j = 0; j <= GRID; j++)
            grid.push_back(surface_exact(cp, Q(i) / Q(GRID), Q(j) / Q(GRID)));
    std::vector<T3> tris;
    for (int i = 0; i < GRID; i++)
        for (int j = 0; j < GRID; j++) {
            const P3 &p00 = grid[i * (GRID + 1) + j], &p01 = grid[i * (GRID + 1) + j + 1];
            const P3 &p10 = grid[(i + 1) * (GRID + 1) + j],
                     &p11 = grid[(i + 1) * (GRID + 1) + j + 1];
            tris.push_back(T3(p00, p10, p11));
            tris.push_back(T3(p00, p11, p01));
        }
    Tree tree(tris.begin(), tris.end());
    tree.build();
    std::printf("  triangulation and tree: %.1f s\n", (double)(clock() - c0) / CLOCKS_PER_SEC);
    double chord = chord_bound(cp);

    enum { F_AIM, F_FAR, F_GRAZE, F_SIL, NF };
    const char *fname[NF] = {"aimed", "far", "grazing", "silhouette"};
    long rays[NF] = {0}, thit[NF] = {0}, missed[NF] = {0}, band[NF] = {0}, extra[NF] = {0};
    for (int k = 0; k < RAYS; k++) {
        int fam = k % 4;
        Vec3 org, dir;
        double u = rnd(), v = rnd();
        Vec3 su, sv, s = bicubic_eval(cp, u, v, &su, &sv);
        if (fam == F_SIL) {
            // A surface point seen within 3 degrees of tangent.
            Vec3 n = v3_norm(v3_cross(su, sv));
            int tries = 0;
            do {
                org = v3(rnd() * 14 - 5.5, rnd() * 10 - 3, rnd() * 14 - 5.5);
                dir = v3_norm(v3_sub(s, org));
            } while (fabs(v3_dot(dir, n)) > 0.052 && ++tries < 400);
            double off = 1e-7 * pow(1e5, rnd()) * (k % 8 < 4 ? 1 : -1);
            Vec3 target = v3_madd(s, n, off);
            dir = v3_norm(v3_sub(target, org));
        } else {
            double far = fam == F_FAR ? 1e3 : 1.0;
            org = v3((rnd() * 12 - 4.5) * far, (6 + rnd() * 3) * far, (rnd() * 12 - 4.5) * far);
            if (fam == F_GRAZE)
                org.y = rnd() * 3 - 1;
            dir = v3_norm(v3_sub(s, org));
        }
        rays[fam]++;
        Hit buf[32];
        HitList hl;
        hitlist_init(&hl, buf, 32);
        Ray r = {org, dir};
        int n = object_intersect(o, &r, 0.0, 1e30, &hl);
        hitlist_free(&hl);
        bool th = tree_hits(tree, org, dir);
        if (!th) {
            if (n > 0)
                extra[fam]++; // hits the surface between triangulation and border
            continue;
        }
        thit[fam]++;
        if (n > 0)
            continue;
        // A miss: is it in the band?  The 8 neighbours 2 CHORD across the ray.
        Vec3 e1 = v3_norm(v3_cross(dir, fabs(dir.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0)));
        Vec3 e2 = v3_cross(dir, e1);
        bool in_band = false;
        for (int q = 0; q < 8 && !in_band; q++) {
            double ang = q * M_PI / 4;
            Vec3 off = v3_add(v3_scale(e1, 2 * chord * cos(ang)), v3_scale(e2, 2 * chord * sin(ang)));
            if (!tree_hits(tree, v3_add(org, off), dir))
                in_band = true;
        }
        if (in_band) {
            band[fam]++;
        } else {
            missed[fam]++;
            if (missed[fam] <= 3)
                std::printf("  missed: %s ray o=<%.17g,%.17g,%.17g> d=<%.17g,%.17g,%.17g>\n",
                            fname[fam], org.x, org.y, org.z, dir.x, dir.y, dir.z);
        }
    }
    arena_free(&a);
    std::printf("exact_patch_aabb: %d x %d x 2 exact triangles, chord bound %.3g "
                "(band: a neighbour ray 2 chords across misses)\n",
                GRID, GRID, chord);
    std::printf("  %-11s %7s %9s %9s %7s %8s\n", "family", "rays", "tri_hits", "band_miss",
                "missed", "s_only");
    long tot = 0, totmiss = 0, totband = 0;
    for (int f = 0; f < NF; f++) {
        std::printf("  %-11s %7ld %9ld %9ld %7ld %8ld\n", fname[f], rays[f], thit[f], band[f],
                    missed[f], extra[f]);
        tot += thit[f];
        totmiss += missed[f];
        totband += band[f];
    }
    std::printf("  %ld triangulation hits; exact mode missed %ld in the band, %ld outside; "
                "%.1f s\n",
                tot, totband, totmiss, (double)(clock() - c0) / CLOCKS_PER_SEC);
    return totmiss == 0 && tot > 50000 ? 0 : 1;
}
