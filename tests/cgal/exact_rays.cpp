// exact_rays.cpp — tests stage (CGAL exact check): the ray families (random,
// grazing, tangent, starting on the surface, far, tiny and huge scales,
// axes, parallel to faces, through edges and corners, transformed).
#include "exact.h"

#include <random>

// ---- ray families ---------------------------------------------------------------

static std::mt19937_64 rng(20260613); // fixed seed: the same rays every run

static double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
static Vec3 rand_unit()
{
    for (;;) {
        Vec3 v = v3(U(-1, 1), U(-1, 1), U(-1, 1));
        double l = v3_dot(v, v);
        if (l > 1e-4 && l <= 1)
            return v3_norm(v);
    }
}
static Vec3 rand_in(Vec3 lo, Vec3 hi) { return v3(U(lo.x, hi.x), U(lo.y, hi.y), U(lo.z, hi.z)); }
static Vec3 perp_unit(Vec3 u)
{
    Vec3 a = std::fabs(u.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0);
    return v3_norm(v3_cross(u, a));
}
static Vec3 axis_dir(int k) // 0..5 -> +-x, +-y, +-z
{
    Vec3 v = v3(0, 0, 0);
    double s = (k & 1) ? -1 : 1;
    if (k / 2 == 0) v.x = s;
    else if (k / 2 == 1) v.y = s;
    else v.z = s;
    return v;
}


static SphereCase sph_random_scaled(double s)
{
    SphereCase k;
    k.c = v3_scale(rand_in(v3(-2, -2, -2), v3(2, 2, 2)), s);
    k.r = U(0.3, 3) * s;
    k.o = v3_madd(k.c, rand_unit(), k.r * U(1.2, 20));
    Vec3 target = v3_madd(k.c, rand_unit(), k.r * 1.5 * std::cbrt(U(0, 1)));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
SphereCase sph_random(long) { return sph_random_scaled(1); }
SphereCase sph_tiny(long) { return sph_random_scaled(1e-4); }
SphereCase sph_huge(long) { return sph_random_scaled(1e4); }
SphereCase sph_grazing(long)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.3, 3);
    Vec3 u = rand_unit(), w = perp_unit(u);
    double e = std::pow(10.0, U(-12, -9)) * (U(0, 1) < 0.5 ? -1 : 1);
    Vec3 foot = v3_madd(k.c, w, k.r * (1 + e));
    k.o = v3_madd(foot, u, -k.r * U(2, 20));
    k.d = u;
    return k;
}
SphereCase sph_tangent(long i)
{
    // Dyadic data: centre, radius, origin and axis direction exact, so the
    // ray touches the sphere exactly (D = 0).
    SphereCase k;
    k.c = v3(std::ldexp((double)(i % 17) - 8, -2), std::ldexp((double)(i % 13) - 6, -3), 1.5);
    k.r = std::ldexp((double)(1 + i % 31), -3);
    int ax = i % 3, off = (ax + 1 + (i / 3) % 2) % 3;
    k.d = axis_dir((2 * ax) + (i / 6) % 2);
    double oc[3] = {k.c.x, k.c.y, k.c.z};
    double dd[3] = {k.d.x, k.d.y, k.d.z};
    for (int j = 0; j < 3; j++)
        oc[j] -= 8 * dd[j];
    oc[off] += ((i / 12) % 2 ? -1 : 1) * k.r;
    k.o = v3(oc[0], oc[1], oc[2]);
    return k;
}
SphereCase sph_surface(long i)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.3, 3);
    Vec3 u = rand_unit();
    k.o = v3_madd(k.c, u, k.r);
    Vec3 d;
    do // |cos| >= 0.1: shallower starts are the ill-conditioned grazing case
        d = rand_unit();
    while (std::fabs(v3_dot(d, u)) < 0.1);
    if ((i % 2 == 0) == (v3_dot(d, u) > 0))
        d = v3_neg(d); // even: inward, odd: outward
    k.d = d;
    return k;
}
SphereCase sph_far(long i)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.5, 2);
    k.o = v3_madd(k.c, rand_unit(), 1e6);
    double rr = (i % 4 == 3) ? U(1.05, 1.5) : U(0, 0.95);
    Vec3 target = v3_madd(k.c, rand_unit(), k.r * rr);
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
SphereCase sph_axis(long i)
{
    SphereCase k;
    k.c = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    k.r = U(0.3, 3);
    k.d = axis_dir(i % 6);
    Vec3 side = v3_scale(rand_in(v3(-1, -1, -1), v3(1, 1, 1)), 1.3 * k.r);
    k.o = v3_madd(v3_add(k.c, side), k.d, -k.r * U(2, 10));
    return k;
}


static PlaneCase pl_random_scaled(double s)
{
    PlaneCase k;
    k.n = rand_unit();
    k.dist = U(-5, 5) * s;
    k.o = v3_scale(rand_in(v3(-10, -10, -10), v3(10, 10, 10)), s);
    k.d = rand_unit();
    return k;
}
PlaneCase pl_random(long) { return pl_random_scaled(1); }
PlaneCase pl_tiny(long) { return pl_random_scaled(1e-4); }
PlaneCase pl_huge(long) { return pl_random_scaled(1e4); }
PlaneCase pl_grazing(long)
{
    PlaneCase k = pl_random_scaled(1);
    Vec3 in = perp_unit(k.n);
    double e = std::pow(10.0, U(-12, -6)) * (U(0, 1) < 0.5 ? -1 : 1);
    k.d = v3_norm(v3_madd(in, k.n, e));
    return k;
}
PlaneCase pl_parallel(long i)
{
    PlaneCase k = pl_random_scaled(1);
    if (i % 2 == 0) {
        // axis normal, direction exactly in the plane's directions
        int ax = (i / 2) % 3;
        k.n = axis_dir(2 * ax + (i / 6) % 2);
        Vec3 d = rand_unit();
        if (ax == 0) d.x = 0;
        else if (ax == 1) d.y = 0;
        else d.z = 0;
        k.d = v3_norm(d);
    } else {
        k.d = perp_unit(k.n); // n.d ~ 1e-17: in the band
    }
    return k;
}
PlaneCase pl_surface(long)
{
    PlaneCase k = pl_random_scaled(1);
    Vec3 p = rand_in(v3(-10, -10, -10), v3(10, 10, 10));
    k.o = v3_madd(p, k.n, k.dist - v3_dot(k.n, p)); // on the plane, rounded
    return k;
}
PlaneCase pl_far(long)
{
    PlaneCase k = pl_random_scaled(1);
    k.o = v3_madd(v3_scale(k.n, k.dist), rand_unit(), 1e6);
    Vec3 target = v3_madd(v3_scale(k.n, k.dist), perp_unit(k.n), U(-10, 10));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
PlaneCase pl_axis(long i)
{
    PlaneCase k = pl_random_scaled(1);
    k.n = axis_dir(i % 6);
    k.d = axis_dir((i / 6) % 6);
    return k;
}


static void box_rand(BoxCase &k, double s)
{
    Vec3 a = rand_in(v3(-2, -2, -2), v3(2, 2, 2));
    Vec3 e = rand_in(v3(0.1, 0.1, 0.1), v3(3, 3, 3));
    k.lo = v3_scale(a, s);
    k.hi = v3_scale(v3_add(a, e), s);
}
static Vec3 box_centre(const BoxCase &k) { return v3_scale(v3_add(k.lo, k.hi), 0.5); }
static double box_size(const BoxCase &k) { return v3_len(v3_sub(k.hi, k.lo)); }

static BoxCase bx_random_scaled(double s)
{
    BoxCase k;
    box_rand(k, s);
    Vec3 c = box_centre(k), h = v3_scale(v3_sub(k.hi, k.lo), 0.75);
    k.o = v3_madd(c, rand_unit(), box_size(k) * U(1, 10));
    Vec3 target = rand_in(v3_sub(c, h), v3_add(c, h));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
BoxCase bx_random(long) { return bx_random_scaled(1); }
BoxCase bx_tiny(long) { return bx_random_scaled(1e-4); }
BoxCase bx_huge(long) { return bx_random_scaled(1e4); }
BoxCase bx_far(long)
{
    BoxCase k;
    box_rand(k, 1);
    Vec3 c = box_centre(k), h = v3_scale(v3_sub(k.hi, k.lo), 0.75);
    k.o = v3_madd(c, rand_unit(), 1e6);
    k.d = v3_norm(v3_sub(rand_in(v3_sub(c, h), v3_add(c, h)), k.o));
    return k;
}
BoxCase bx_axis(long i)
{
    BoxCase k;
    box_rand(k, 1);
    k.d = axis_dir(i % 6);
    Vec3 c = box_centre(k), h = v3_scale(v3_sub(k.hi, k.lo), 0.7);
    k.o = v3_madd(rand_in(v3_sub(c, h), v3_add(c, h)), k.d, -box_size(k) * U(1, 5));
    return k;
}
// Parallel to faces: one or two direction components exactly zero; the
// origin's coordinate on such an axis inside, outside or exactly on a face.
BoxCase bx_parallel(long i)
{
    BoxCase k = bx_random_scaled(1);
    double d3[3] = {k.d.x, k.d.y, k.d.z}, o3[3] = {k.o.x, k.o.y, k.o.z};
    double lo3[3] = {k.lo.x, k.lo.y, k.lo.z}, hi3[3] = {k.hi.x, k.hi.y, k.hi.z};
    int nz = 1 + i % 2;
    for (int j = 0; j < nz; j++) {
        int ax = (i / 2 + j) % 3;
        d3[ax] = 0;
        switch ((i / 6) % 4) {
        case 0: o3[ax] = U(lo3[ax], hi3[ax]); break;
        case 1: o3[ax] = lo3[ax]; break;
        case 2: o3[ax] = hi3[ax]; break;
        default: o3[ax] = hi3[ax] + U(0.001, 1); break;
        }
    }
    k.o = v3(o3[0], o3[1], o3[2]);
    k.d = v3_norm(v3(d3[0], d3[1], d3[2]));
    if (v3_len(k.d) == 0)
        k.d = axis_dir(0);
    return k;
}
// Aimed at a point of an edge (rounded: hits, misses and grazes).
BoxCase bx_edge(long i)
{
    BoxCase k;
    box_rand(k, 1);
    double lo3[3] = {k.lo.x, k.lo.y, k.lo.z}, hi3[3] = {k.hi.x, k.hi.y, k.hi.z}, p[3];
    int free_ax = i % 3;
    for (int j = 0; j < 3; j++)
        p[j] = (j == free_ax) ? U(lo3[j], hi3[j]) : (((i / 3 + j) % 2) ? hi3[j] : lo3[j]);
    Vec3 target = v3(p[0], p[1], p[2]);
    k.o = v3_madd(target, rand_unit(), box_size(k) * U(1, 10));
    k.d = v3_norm(v3_sub(target, k.o));
    return k;
}
// Through a corner: odd i exactly (dyadic box, origin and direction),
// even i aimed at a corner with rounding.
BoxCase bx_corner(long i)
{
    BoxCase k;
    if (i % 2) {
        double s = std::ldexp(1.0, -(int)(i % 7));
        k.lo = v3(-1 * s, -0.5 * s, -2 * s);
        k.hi = v3(1.5 * s, 0.75 * s, 0.25 * s);
        Vec3 corner = v3(((i / 2) & 1) ? k.hi.x : k.lo.x, ((i / 4) & 1) ? k.hi.y : k.lo.y,
                         ((i / 8) & 1) ? k.hi.z : k.lo.z);
        Vec3 d = v3((double)(1 + i % 5), (double)(1 + i % 3), (double)(2 + i % 4));
        d = v3_mul(d, v3(corner.x > 0 ? -1 : 1, corner.y > 0 ? -1 : 1, corner.z > 0 ? -1 : 1));
        if ((i / 16) % 2)
            d = v3_neg(d); // leaving through the corner instead
        k.d = d;           // not unit length: exact data matters more here
        k.o = v3_madd(corner, d, -4 * s);
    } else {
        box_rand(k, 1);
        Vec3 corner = v3(((i / 2) & 1) ? k.hi.x : k.lo.x, ((i / 4) & 1) ? k.hi.y : k.lo.y,
                         ((i / 8) & 1) ? k.hi.z : k.lo.z);
        k.o = v3_madd(corner, rand_unit(), box_size(k) * U(1, 10));
        k.d = v3_norm(v3_sub(corner, k.o));
    }
    return k;
}
BoxCase bx_surface(long i)
{
    BoxCase k;
    box_rand(k, 1);
    double lo3[3] = {k.lo.x, k.lo.y, k.lo.z}, hi3[3] = {k.hi.x, k.hi.y, k.hi.z}, p[3];
    int ax = i % 3;
    for (int j = 0; j < 3; j++)
        p[j] = (j == ax) ? (((i / 3) % 2) ? hi3[j] : lo3[j]) : U(lo3[j], hi3[j]);
    k.o = v3(p[0], p[1], p[2]);
    k.d = rand_unit();
    return k;
}

// ---- transformed objects ----------------------------------------------------------

// A random affine transform as a scene writes it: scale (non-uniform, s times
// 0.2..5 per axis), then rotate (any angles), then translate (s times -3..3).
Transform rand_xform(double s)
{
    Transform a, b, c;
    transform_scale(&a, v3(s * U(0.2, 5), s * U(0.2, 5), s * U(0.2, 5)));
    transform_rotate(&b, v3(U(-180, 180), U(-180, 180), U(-180, 180)));
    transform_compose(&a, &b);
    transform_translate(&c, v3_scale(rand_in(v3(-3, -3, -3), v3(3, 3, 3)), s));
    transform_compose(&a, &c);
    return a;
}

// The object-space ray (o, d) carried to world space through obj's forward
// matrix (rounded, as a scene's camera ray would be), direction unit length.
void world_ray(const Object *obj, Vec3 *o, Vec3 *d)
{
    *o = matrix_point(&obj->trans->fwd, *o);
    *d = v3_norm(matrix_dir(&obj->trans->fwd, *d));
}
