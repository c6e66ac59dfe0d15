// exact_mesh_watertight.cpp — exact check that rays through the shared
// edges and vertices of a closed mesh never slip through it (src/shapes/
// mesh_bvh.c with triangle.c's watertight ray-triangle test).
//
// The mesh: an octahedron subdivided 4 times (2048 triangles, shared
// vertices), pushed to the unit sphere, its vertices perturbed and rounded
// to multiples of 2^-24.  Rays: origin o (inside the mesh or outside it,
// also multiples of 2^-24) and direction d = T - o for a target T that is
// a mesh vertex or the point a + (k/16)(b - a) of an edge ab.  Every one of
// these coordinates is exact in double, so the ray passes EXACTLY through
// the vertex or the edge point at t = 1, which CGAL's exact predicates
// confirm (collinear, between).  Whether the ray crosses the surface there
// is also decided exactly: CGAL's Side_of_triangle_mesh (exact predicates)
// classifies the exact points T - e d and T + e d (e = 2^-20, still exact
// doubles); opposite sides (neither on the surface) means a crossing at T.
// A slip is a crossing at which povtrace reports no hit with
// |t - 1| <= 2e; there must be none.  Rays that only touch the surface at T
// (both points on one side) are counted and not judged.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

extern "C" {
#include "scene/arena.h"
#include "scene/scene.h"
#include "shapes/mesh.h"
}

typedef CGAL::Epick K;
typedef K::Point_3 P3;
typedef CGAL::Surface_mesh<P3> SM;

static const int LEVELS = 4;       // octahedron subdivisions: 8 * 4^4 triangles
static const double GRID = 0x1p24; // coordinates are multiples of 2^-24
static const double E = 0x1p-20;   // the side test's step along the ray
static const int RAYS = 120000;

static unsigned long long rng = 0x853c49e6748fea9bull;
static double rnd()
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static double snap(double x) { return std::nearbyint(x * GRID) / GRID; }
static Vec3 snapv(Vec3 p) { return v3(snap(p.x), snap(p.y), snap(p.z)); }
static P3 pt(Vec3 p) { return P3(p.x, p.y, p.z); }

int main()
{
    clock_t c0 = clock();
    // Subdivided octahedron with shared vertices (edge midpoints by map).
    std::vector<Vec3> v = {v3(1, 0, 0), v3(-1, 0, 0), v3(0, 1, 0),
                           v3(0, -1, 0), v3(0, 0, 1), v3(0, 0, -1)};
    std::vector<std::array<int, 3>> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                         {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (int l = 0; l < LEVELS; l++) {
        std::vector<std::array<int, 3>> g;
        std::vector<std::pair<std::pair<int, int>, int>> mid;
        auto midpoint = [&](int a, int b) {
            std::pair<int, int> key(std::min(a, b), std::max(a, b));
            for (auto &m : mid)
                if (m.first == key)
                    return m.second;
            v.push_back(v3_scale(v3_add(v[a], v[b]), 0.5));
            mid.push_back({key, (int)v.size() - 1});
            return (int)v.size() - 1;
        };
        for (auto &t : f) {
            int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
            g.push_back({t[0], ab, ca});
            g.push_back({ab, t[1], bc});
            g.push_back({ca, bc, t[2]});
            g.push_back({ab, bc, ca});
        }
        f.swap(g);
    }
    for (auto &p : v)
        p = snapv(v3_scale(v3_norm(p), 1.0 + 0.02 * (rnd() - 0.5)));

    SM sm;
    std::vector<SM::Vertex_index> vi;
    for (auto &p : v)
        vi.push_back(sm.add_vertex(pt(p)));
    for (auto &t : f)
        sm.add_face(vi[t[0]], vi[t[1]], vi[t[2]]);
    if (!CGAL::is_closed(sm) || sm.number_of_faces() != f.size()) {
        std::printf("exact_mesh_watertight: the test mesh is not closed\n");
        return 1;
    }
    CGAL::Side_of_triangle_mesh<SM, K> side(sm);

    Arena a;
    arena_init(&a);
    std::vector<MeshTri> tri(f.size());
    for (size_t i = 0; i < f.size(); i++)
        tri[i] = MeshTri{{f[i][0], f[i][1], f[i][2]}, {-1, -1, -1}, -1};
    Object *o = mesh_new(&a, v.data(), (int)v.size(), NULL, 0, tri.data(), (int)tri.size(), NULL);
    object_prepare(o);

    enum { VERTEX_IN, VERTEX_OUT, EDGE_IN, EDGE_OUT, NF };
    const char *fname[NF] = {"vertex, o inside", "vertex, o outside", "edge, o inside",
                             "edge, o outside"};
    long rays[NF] = {0}, cross[NF] = {0}, touch[NF] = {0}, slips[NF] = {0}, notexact = 0;
    for (int k = 0; k < RAYS; k++) {
        int fam = k % NF;
        bool at_vertex = fam == VERTEX_IN || fam == VERTEX_OUT;
        bool inside = fam == VERTEX_IN || fam == EDGE_IN;
        const std::array<int, 3> &t = f[(size_t)(rnd() * f.size()) % f.size()];
        int e = (int)(rnd() * 3) % 3;
        Vec3 A = v[t[e]], B = v[t[(e + 1) % 3]], T = A;
        if (!at_vertex)
            T = v3_add(A, v3_scale(v3_sub(B, A), (1 + (int)(rnd() * 15)) / 16.0));
        Vec3 org;
        if (inside) {
            org = snapv(v3(rnd() * 0.8 - 0.4, rnd() * 0.8 - 0.4, rnd() * 0.8 - 0.4));
        } else {
            Vec3 dirn = v3_norm(v3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5));
            org = snapv(v3_scale(dirn, 1.5 + 3 * rnd()));
        }
        Vec3 d = v3_sub(T, org);
        // Exactness of the construction, by exact predicates.
        P3 pA = pt(A), pB = pt(B), pT = pt(T), pO = pt(org), pD = pt(v3_add(org, d));
        bool exact_on = at_vertex ? pT == pA
                                  : CGAL::collinear(pA, pB, pT) &&
                                        CGAL::collinear_are_strictly_ordered_along_line(pA, pT, pB);
        if (!exact_on || !CGAL::collinear(pO, pD, pT) || pD != pT) {
            notexact++;
            continue;
        }
        rays[fam]++;
        CGAL::Bounded_side before = side(pt(v3_sub(T, v3_scale(d, E))));
        CGAL::Bounded_side after = side(pt(v3_add(T, v3_scale(d, E))));
        if (before == CGAL::ON_BOUNDARY || after == CGAL::ON_BOUNDARY || before == after) {
            touch[fam]++;
            continue;
        }
        cross[fam]++;
        Ray r = {org, d};
        Hit buf[32];
        HitList hl;
        hitlist_init(&hl, buf, 32);
        int n = object_intersect(o, &r, 0.0, 1e30, &hl);
        bool found = false;
        for (int i = 0; i < n; i++)
            if (std::fabs(hl.hits[i].t - 1.0) <= 2 * E)
                found = true;
        hitlist_free(&hl);
        if (!found) {
            slips[fam]++;
            if (slips[fam] <= 3)
                std::printf("  slip: %s o=<%.17g,%.17g,%.17g> T=<%.17g,%.17g,%.17g>\n",
                            fname[fam], org.x, org.y, org.z, T.x, T.y, T.z);
        }
    }
    arena_free(&a);
    std::printf("exact_mesh_watertight: closed mesh of %zu triangles, %zu vertices; rays "
                "exactly through a vertex or an edge point (CGAL exact predicates)\n",
                f.size(), v.size());
    std::printf("  %-18s %7s %8s %7s %6s\n", "family", "rays", "crossing", "touch", "slips");
    long total = 0, crossings = 0, slipped = 0;
    for (int i = 0; i < NF; i++) {
        std::printf("  %-18s %7ld %8ld %7ld %6ld\n", fname[i], rays[i], cross[i], touch[i],
                    slips[i]);
        total += rays[i];
        crossings += cross[i];
        slipped += slips[i];
    }
    std::printf("  %ld rays (%ld constructions not exact, skipped), %ld exact crossings, "
                "%ld slips; %.1f s\n",
                total, notexact, crossings, slipped, (double)(clock() - c0) / CLOCKS_PER_SEC);
    return slipped == 0 && crossings >= 100000 && notexact == 0 ? 0 : 1;
}
