// exact_patch.cpp — exact check of bicubic_patch's exact mode
// (src/shapes/bicubic_exact.c) with GMP rationals (CGAL::Gmpq): for 100000
// rays (random, aimed at the surface, grazing the folds, from near and far)
// each returned hit's surface point S(u,v), evaluated exactly from the
// double control points at the returned (u, v), lies within the stated
// bound of the ray point o + t d, also computed exactly:
//   |S(u,v) - (o + t d)|^2 <= (1e-9 * scale)^2,  scale = patch size + |o|.
// The bound is the Newton tolerance (1e-12 relative) with room for the
// parameter clamping at the patch edges.
#include <CGAL/Gmpq.h>

#include <cmath>
#include <cstdio>

extern "C" {
#include "scene/arena.h"
#include "scene/scene.h"
#include "shapes/bicubic.h"
}

typedef CGAL::Gmpq Q;

static unsigned long long rng = 0x9e3779b97f4a7c15ull;
static double rnd()
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

// Exact Bernstein weights of a double parameter.
static void bern(const Q &t, Q b[4])
{
    Q s = Q(1) - t;
    b[0] = s * s * s;
    b[1] = Q(3) * t * s * s;
    b[2] = Q(3) * t * t * s;
    b[3] = t * t * t;
}

int main()
{
    Arena a;
    arena_init(&a);
    Vec3 cp[16];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            cp[4 * i + j] = v3(j, ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 2.5 : 0.3 * i * j - 0.4 * j,
                               i * 1.1);
    Object *o = bicubic_new(&a, cp, 1, 0.0, 0, 0);
    bicubic_set_exact(o);
    object_prepare(o);
    long rays = 0, hits = 0, bad = 0;
    double worst = 0;
    for (int k = 0; k < 100000; k++) {
        Vec3 target = v3(rnd() * 3.4 - 0.2, rnd() * 2.5 - 0.5, rnd() * 3.6 - 0.1);
        double far = (k % 5 == 0) ? 1e3 : 1.0;
        Vec3 org = v3((rnd() * 12 - 4.5) * far, (6 + rnd() * 3) * far, (rnd() * 12 - 4.5) * far);
        if (k % 3 == 0)
            org.y = rnd() * 3 - 1; // low rays: grazing the folds
        Ray r = {org, v3_norm(v3_sub(target, org))};
        Hit buf[32];
        HitList hl;
        hitlist_init(&hl, buf, 32);
        int n = object_intersect(o, &r, 1e-9, 1e30, &hl);
        rays++;
        double scale = 4.0 + v3_len(org);
        Q bound = Q(1e-9 * scale) * Q(1e-9 * scale);
        for (int i = 0; i < n; i++) {
            const Hit &h = hl.hits[i];
            Q bu[4], bv[4];
            bern(Q(h.u), bu);
            bern(Q(h.v), bv);
            Q s[3] = {0, 0, 0};
            for (int p = 0; p < 4; p++)
                for (int q = 0; q < 4; q++) {
                    Q w = bu[p] * bv[q];
                    s[0] += w * Q(cp[4 * p + q].x);
                    s[1] += w * Q(cp[4 * p + q].y);
                    s[2] += w * Q(cp[4 * p + q].z);
                }
            Q t(h.t);
            Q d2 = 0;
            double ov[3] = {org.x, org.y, org.z}, dv[3] = {r.d.x, r.d.y, r.d.z};
            for (int c = 0; c < 3; c++) {
                Q e = s[c] - (Q(ov[c]) + t * Q(dv[c]));
                d2 += e * e;
            }
            hits++;
            double dd = std::sqrt(CGAL::to_double(d2)) / scale;
            if (dd > worst)
                worst = dd;
            if (d2 > bound)
                bad++;
        }
        hitlist_free(&hl);
    }
    arena_free(&a);
    std::printf("exact_patch: %ld rays, %ld hits, worst |S(u,v) - ray(t)| / scale = %.3g, "
                "%ld beyond 1e-9\n", rays, hits, worst, bad);
    return bad == 0 && hits > 1000 ? 0 : 1;
}
