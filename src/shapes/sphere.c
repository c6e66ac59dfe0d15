/* sphere.c — shapes stage: the sphere primitive (intersection, inside test,
 * normal, bounds).
 *
 * Intersection solves |o + t d - c|^2 = r^2 for a direction d of any length.
 * Two sources of cancellation are avoided:
 *  - the discriminant is formed from the perpendicular distance of the
 *    centre to the ray line (r^2 - |f|^2, f = l - (l.d/d.d) d), not from
 *    b^2 - a c, which loses every digit when the sphere is small and far away
 *    (Haines, Günther, Akenine-Möller, "Precision Improvements for Ray/Sphere
 *    Intersection", Ray Tracing Gems, 2019, ch. 7);
 *  - the two roots are q/a and c/q with q = -(b + sign(b) sqrt(disc)), so the
 *    smaller root is never the difference of two nearly equal numbers
 *    (Press et al., Numerical Recipes, 3rd ed., §5.6). */
#include "shapes/shapes.h"

#include "scene/arena.h"

static int sphere_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                            HitList *out)
{
    const Sphere *s = (const Sphere *)o;
    Vec3 l = v3_sub(r->o, s->centre);
    double a = v3_dot(r->d, r->d);
    if (!(a > 0.0))
        return 0;
    double b = v3_dot(l, r->d);                 /* half the linear coefficient */
    double c = v3_dot(l, l) - s->radius * s->radius;
    Vec3 f = v3_madd(l, r->d, -b / a);          /* foot of the perpendicular, relative to c */
    double rr = s->radius * s->radius;
    double disc = a * (rr - v3_dot(f, f));      /* = b^2 - a c, without the cancellation */
    if (disc < 0.0)
        return 0;
    double q = -(b + copysign(sqrt(disc), b));
    double t0, t1;
    if (q == 0.0) {
        /* b == 0 and disc == 0: the ray starts at the tangent point. */
        t0 = t1 = 0.0;
    } else {
        t0 = q / a;
        t1 = c / q;
    }
    if (t0 > t1) {
        double t = t0;
        t0 = t1;
        t1 = t;
    }
    int n = 0;
    Hit h = {.obj = o, .face = 0};
    if (t0 > tmin && t0 < tmax) {
        h.t = t0;
        n += hitlist_push(out, h);
    }
    if (t1 > tmin && t1 < tmax) {
        h.t = t1;
        h.face = 1;
        n += hitlist_push(out, h);
    }
    return n;
}

static bool sphere_inside(const Object *o, Vec3 p)
{
    const Sphere *s = (const Sphere *)o;
    Vec3 l = v3_sub(p, s->centre);
    return v3_dot(l, l) < s->radius * s->radius;
}

static Vec3 sphere_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)h;
    const Sphere *s = (const Sphere *)o;
    return v3_sub(p, s->centre);
}

/* uv_mapping: u the longitude, 0 at +x and rising towards +z (so .75 at
 * -z, the side facing a default camera), v the latitude, 0 at -y, .5 at
 * the equator, 1 at +y (measured on POV-Ray 3.7 renders of gradient x and
 * gradient y uv-mapped on a sphere: 18 points agree to 1e-3, the pixel
 * position's rounding). */
static void sphere_uv(const Object *o, Vec3 p, const Hit *h, double uv[2])
{
    (void)h;
    const Sphere *s = (const Sphere *)o;
    Vec3 d = v3_sub(p, s->centre);
    double len = v3_len(d);
    if (!(len > 0.0)) {
        uv[0] = uv[1] = 0.0;
        return;
    }
    double u = atan2(d.z, d.x) / (2.0 * M_PI);
    double y = d.y / len;
    uv[0] = u < 0.0 ? u + 1.0 : u;
    uv[1] = acos(y < -1.0 ? -1.0 : y > 1.0 ? 1.0 : -y) / M_PI;
}

static BBox sphere_bounds(const Object *o)
{
    const Sphere *s = (const Sphere *)o;
    double r = fabs(s->radius);
    BBox b = {v3_sub(s->centre, v3(r, r, r)), v3_add(s->centre, v3(r, r, r))};
    return b;
}

/* The exact world box of the ellipsoid a transform makes of the sphere:
 * along world axis i the image of c + r u (|u| = 1) reaches M c + t ±
 * r |row i of M|.  For a rotated sphere this is POV-Ray 3.7's box too
 * (measured with min_extent: sphere { 0, 1 rotate 45*z } gives -1..1);
 * after a non-uniform scale and a rotation POV-Ray transforms the corners
 * of the sphere's box instead, which is looser. */
static BBox sphere_world_bounds(const Object *o, const Transform *t)
{
    const Sphere *s = (const Sphere *)o;
    double r = fabs(s->radius);
    Vec3 c = matrix_point(&t->fwd, s->centre);
    double h[3];
    for (int i = 0; i < 3; i++) {
        const double *m = t->fwd.m[i];
        h[i] = r * sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    }
    BBox b = {v3(c.x - h[0], c.y - h[1], c.z - h[2]), v3(c.x + h[0], c.y + h[1], c.z + h[2])};
    return b;
}

const ObjectClass sphere_class = {
    .name = "sphere",
    .csg = false,
    .intersect = sphere_intersect,
    .inside = sphere_inside,
    .normal = sphere_normal,
    .bounds = sphere_bounds,
    .world_bounds = sphere_world_bounds,
    .size = sizeof(Sphere),
    .uv = sphere_uv,
};

Object *sphere_new(Arena *a, Vec3 centre, double radius)
{
    Sphere *s = arena_alloc(a, sizeof *s);
    if (!s)
        return NULL;
    s->base.cls = &sphere_class;
    s->centre = centre;
    s->radius = radius;
    return &s->base;
}
