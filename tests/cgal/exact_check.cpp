// exact_check.cpp — tests stage (CGAL exact check): the sphere, plane and box
// intersections of libpovtrace (object_intersect / object_normal from
// scene.h) against the exact answer computed from the same double inputs
// (method and epsilon band: exact.h).  Prints one table row per primitive
// and ray family; exit 0 iff every family passes.
#include "exact.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

static const double T_BOUND = 1e-9;      // |dt|/t on ordinary rays
static const double NORMAL_BOUND = 1e-7; // radians, ordinary rays

struct Stats {
    std::string prim, fam;
    bool ordinary;
    bool needs_hits; // a family with no compared hit proves nothing
    long rays = 0, compared = 0, missed = 0, falsehits = 0, band = 0, band_agree = 0;
    double max_dt = 0, max_ang = 0;
};

// ---- comparison ---------------------------------------------------------------

static double angle_between(Vec3 a, Vec3 b)
{
    a = v3_norm(a);
    b = v3_norm(b);
    return std::atan2(v3_len(v3_cross(a, b)), v3_dot(a, b));
}

// Intersect with povtrace and compare with the exact answer; update st.
static Vec3 world_normal(const Transform *T, Vec3 n)
{
    return T ? v3_norm(matrix_normal(&T->inv, n)) : n;
}

static void check_ray(const Object *obj, Vec3 o, Vec3 d, const Ref &R, Stats &st)
{
    st.rays++;
    Hit buf[8];
    HitList hl;
    hitlist_init(&hl, buf, 8);
    Ray ray = {o, d};
    object_intersect(obj, &ray, 0.0, INFINITY, &hl);
    std::vector<Hit> hits(hl.hits, hl.hits + hl.n);
    hitlist_free(&hl);
    std::sort(hits.begin(), hits.end(), [](const Hit &x, const Hit &y) { return x.t < y.t; });
    // Drop ambiguous roots (|t| <= tband) on both sides.
    std::vector<Root> want;
    for (const Root &r : R.roots)
        if (std::fabs(r.hi + r.lo) > R.tband)
            want.push_back(r);
    std::vector<Hit> got;
    for (const Hit &h : hits)
        if (std::fabs(h.t) > R.tband)
            got.push_back(h);
    if (R.band) {
        st.band++; // undecidable from double data: no criterion applies
        st.band_agree += got.size() == want.size();
        return;
    }
    if (got.size() != want.size()) {
        if (got.size() < want.size())
            st.missed += want.size() - got.size();
        else
            st.falsehits += got.size() - want.size();
        return;
    }
    for (size_t k = 0; k < got.size(); k++) {
        const Root &r = want[k];
        double texact = r.hi + r.lo;
        double dt = std::fabs((got[k].t - r.hi) - r.lo) / std::fabs(texact);
        Vec3 p = v3_madd(o, d, got[k].t);
        Vec3 n = object_normal(&got[k], p);
        double ang;
        if (r.faces) {
            ang = M_PI;
            for (int f = 0; f < 6; f++)
                if (r.faces & (1u << f))
                    ang = std::min(ang, angle_between(n, world_normal(obj->trans, BOX_N[f])));
        } else {
            ang = angle_between(n, world_normal(obj->trans, r.n));
        }
        if (getenv("EXACT_DEBUG") && dt > 1e-9)
            fprintf(stderr, "%s/%s o=(%.17g,%.17g,%.17g) d=(%.17g,%.17g,%.17g) k=%zu t=%.17g exact=%.17g tband=%g nroots=%zu\n",
                    st.prim.c_str(), st.fam.c_str(), o.x, o.y, o.z, d.x, d.y, d.z, k, got[k].t, texact, R.tband, R.roots.size());
        st.compared++;
        st.max_dt = std::max(st.max_dt, dt);
        st.max_ang = std::max(st.max_ang, ang);
    }
}

// ---- driver -------------------------------------------------------------------

template <class G> struct Family { const char *name; bool ordinary, needs_hits; long n; G gen; };

int main()
{
    auto t_start = std::chrono::steady_clock::now();
    Arena arena;
    arena_init(&arena);
    std::vector<Stats> all;

    const Family<SphereGen> sph_f[] = {
        {"random", true, true, 100000, sph_random}, {"grazing", false, true, 20000, sph_grazing},
        {"tangent", false, false, 4000, sph_tangent}, {"surface", true, true, 20000, sph_surface},
        {"far_1e6", true, true, 20000, sph_far},     {"tiny_1e-4", true, true, 20000, sph_tiny},
        {"huge_1e4", true, true, 20000, sph_huge},   {"axis", true, true, 12000, sph_axis},
    };
    for (const auto &f : sph_f) {
        Stats st{"sphere", f.name, f.ordinary, f.needs_hits};
        for (long i = 0; i < f.n; i++) {
            SphereCase k = f.gen(i);
            Object *obj = sphere_new(&arena, k.c, k.r);
            if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
            const Sphere *s = (const Sphere *)obj; // exact data as stored
            check_ray(obj, k.o, k.d, sphere_ref(qray_make(k.o, k.d, NULL), s->centre, s->radius), st);
        }
        all.push_back(st);
        arena_free(&arena);
        arena_init(&arena);
    }
    const Family<PlaneGen> pl_f[] = {
        {"random", true, true, 100000, pl_random}, {"grazing", false, true, 20000, pl_grazing},
        {"parallel", true, false, 12000, pl_parallel}, {"surface", true, false, 20000, pl_surface},
        {"far_1e6", true, true, 20000, pl_far},     {"tiny_1e-4", true, true, 20000, pl_tiny},
        {"huge_1e4", true, true, 20000, pl_huge},   {"axis", true, true, 3600, pl_axis},
    };
    for (const auto &f : pl_f) {
        Stats st{"plane", f.name, f.ordinary, f.needs_hits};
        for (long i = 0; i < f.n; i++) {
            PlaneCase k = f.gen(i);
            Object *obj = plane_new(&arena, k.n, k.dist);
            if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
            const Plane *p = (const Plane *)obj;
            check_ray(obj, k.o, k.d, plane_ref(qray_make(k.o, k.d, NULL), p->normal, p->dist), st);
        }
        all.push_back(st);
        arena_free(&arena);
        arena_init(&arena);
    }
    const Family<BoxGen> bx_f[] = {
        {"random", true, true, 100000, bx_random}, {"parallel", true, true, 24000, bx_parallel},
        {"edges", true, true, 24000, bx_edge},     {"corners", true, true, 24000, bx_corner},
        {"surface", true, true, 20000, bx_surface}, {"far_1e6", true, true, 20000, bx_far},
        {"tiny_1e-4", true, true, 20000, bx_tiny}, {"huge_1e4", true, true, 20000, bx_huge},
        {"axis", true, true, 12000, bx_axis},
    };
    for (const auto &f : bx_f) {
        Stats st{"box", f.name, f.ordinary, f.needs_hits};
        for (long i = 0; i < f.n; i++) {
            BoxCase k = f.gen(i);
            Object *obj = box_new(&arena, k.lo, k.hi);
            if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
            const Box *b = (const Box *)obj;
            check_ray(obj, k.o, k.d, box_ref(qray_make(k.o, k.d, NULL), b->lo, b->hi), st);
        }
        all.push_back(st);
        arena_free(&arena);
        arena_init(&arena);
    }
    // Transformed primitives: object_intersect maps the world ray by the
    // stored inverse; the exact reference maps it by the same matrix exactly.
    const double xs[3] = {1, 1e-4, 1e4};
    const char *xname[3] = {"xform", "xform_1e-4", "xform_1e4"};
    for (int prim = 0; prim < 3; prim++) {
        for (int si = 0; si < 3; si++) {
            Stats st{prim == 0 ? "sphere" : prim == 1 ? "plane" : "box", xname[si], true, true};
            for (long i = 0; i < 20000; i++) {
                Transform T = rand_xform(xs[si]);
                Object *obj;
                Vec3 o, d;
                if (prim == 0) {
                    SphereCase k = sph_random(i);
                    obj = sphere_new(&arena, k.c, k.r);
                    o = k.o, d = k.d;
                } else if (prim == 1) {
                    PlaneCase k = pl_random(i);
                    obj = plane_new(&arena, k.n, k.dist);
                    o = k.o, d = k.d;
                } else {
                    BoxCase k = bx_random(i);
                    obj = box_new(&arena, k.lo, k.hi);
                    o = k.o, d = k.d;
                }
                if (!obj) { fprintf(stderr, "out of memory\n"); return 99; }
                object_transform(&arena, obj, &T);
                if (!obj->trans) { fprintf(stderr, "object_transform set no transform\n"); return 99; }
                world_ray(obj, &o, &d);
                QRay q = qray_make(o, d, obj->trans);
                Ref R = prim == 0   ? sphere_ref(q, ((const Sphere *)obj)->centre, ((const Sphere *)obj)->radius)
                        : prim == 1 ? plane_ref(q, ((const Plane *)obj)->normal, ((const Plane *)obj)->dist)
                                    : box_ref(q, ((const Box *)obj)->lo, ((const Box *)obj)->hi);
                check_ray(obj, o, d, R, st);
            }
            all.push_back(st);
            arena_free(&arena);
            arena_init(&arena);
        }
    }
    arena_free(&arena);

    printf("exact check: povtrace intersections vs exact arithmetic (CGAL::Gmpq, MPFR %d bits)\n",
           (int)PREC);
    printf("pass: no missed/false hits outside the band; on ordinary families |dt|/t <= %.0e "
           "and normal angle <= %.0e rad\n", T_BOUND, NORMAL_BOUND);
    printf("%-7s %-10s %7s %8s %11s %11s %6s %6s %6s %6s  %s\n", "prim", "family", "rays", "hits",
           "max|dt|/t", "max_angle", "missed", "false", "band", "b_agr", "verdict");
    int failures = 0;
    long total = 0;
    for (const Stats &s : all) {
        bool ok = s.missed == 0 && s.falsehits == 0;
        if (s.ordinary)
            ok = ok && s.max_dt <= T_BOUND && s.max_ang <= NORMAL_BOUND;
        if (s.compared == 0 && s.needs_hits)
            ok = false; // a family that compared nothing proves nothing
        failures += !ok;
        total += s.rays;
        printf("%-7s %-10s %7ld %8ld %11.3e %11.3e %6ld %6ld %6ld %6ld  %s%s\n", s.prim.c_str(),
               s.fam.c_str(), s.rays, s.compared, s.max_dt, s.max_ang, s.missed, s.falsehits,
               s.band, s.band_agree, ok ? "PASS" : "FAIL", s.ordinary ? "" : " (t, angle reported only)");
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    printf("%ld rays in %.1f s; %d famil%s failed\n", total, secs, failures,
           failures == 1 ? "y" : "ies");
    return failures ? 1 : 0;
}
