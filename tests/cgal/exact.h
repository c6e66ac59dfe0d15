// exact.h — tests stage (CGAL exact check): what the three parts share.
// exact_ref.cpp computes exact answers, exact_rays.cpp makes the ray
// families, exact_check.cpp compares povtrace with the exact answers and
// prints the table.  The method and the epsilon band, for all three:
//
// Exactness.  Every input (ray origin and direction, the primitive's stored
// fields read back from the object) is a double, hence a rational number.
// With CGAL::Gmpq (GMP rationals, CGAL's exact number type) we compute:
//  - plane and box: the intersection parameters themselves, exactly
//    (t = (dist - n.o)/(n.d), slab parameters (lo_i - o_i)/d_i and their
//    exact max/min);
//  - sphere: the exact coefficients of a t^2 + 2 b t + c = 0 and the exact
//    sign of the discriminant D = b^2 - a c (so "does the ray hit" is decided
//    exactly); the irrational roots (-b +- sqrt(D))/a are then evaluated with
//    MPFR at 256 bits from the exact D, whose error (~2^-250 relative) is far
//    below anything measured here.
// Exact parameters are kept as double-double (hi + lo) so that
// |t_povtrace - t_exact| is formed without a rounding of the size measured.
//
// The epsilon band.  Some configurations cannot be decided from double
// inputs by any double-precision method, so a disagreement there is not
// counted as a missed or a false hit (it is counted in the "band" column):
//  - BAND_D: a sphere ray whose exact |D| <= BAND_D * (b^2 + |a c|).  The
//    renderer forms D from rounded products; each carries an error of a few
//    ulps of the larger term, so the sign of a smaller D is noise.
//    64 ulps covers the ~6 roundings of either the textbook b^2 - a c or the
//    perpendicular-foot form.  A ray at relative distance e from tangency
//    has |D|/(b^2+|ac|) ~ 2e r^2/|o-c|^2: the "grazing" family (e from 1e-12
//    to 1e-9, |o-c| up to 20 r) is mostly outside the band, so checked.
//  - BAND_T: an exact root with |t| <= BAND_T * L / |d| * k (L = the size of
//    the coordinates involved, k >= 1 the conditioning of a root near 0:
//    L|d|/|b| for the sphere, |d|/|n.d| for the plane, |d|/min|d_i| for the
//    box, capped at TBAND_CAP) lies within ~1000 of its own rounding errors
//    of the ray origin; it may land on either side of tmin = 0 (a ray
//    starting on the surface).  Such roots are left out on both sides.
//  - BAND_PAR: a plane ray with 0 < |n.d| <= BAND_PAR |n||d|: the sign of
//    n.d, hence hit or miss, is within the rounding of the dot product (an
//    exactly parallel ray must miss; one lying in the plane is in the band).
//  - BAND_BOX: a box ray whose exact entry and exit differ by at most
//    BAND_BOX (|tn|+|tf|): it only grazes an edge or a corner; each slab
//    parameter is computed with ~2 ulps relative error.
// Outside the band, missed and false hits must be 0.  Rays in the band are
// counted ("band"), with how many of them povtrace still got the exact
// number of hits for ("b_agr"), and no criterion applies to them.
//
// The 1e-9 bound on |dt|/t applies to the ordinary families.  It is not
// applied to "grazing" and "tangent": near a double root a perturbation e of
// the data moves the root by O(sqrt(e)), so no method working from double
// inputs can promise it there (their errors are reported all the same).
#ifndef PT_TESTS_CGAL_EXACT_H
#define PT_TESTS_CGAL_EXACT_H

#include <CGAL/Gmpq.h>
#include <mpfr.h>

#include <cmath>
#include <vector>

// arena.h and matrix.h have no extern "C" of their own; include them as C
// first (their guards then make scene.h's includes of them no-ops).
extern "C" {
#include "math/matrix.h"
#include "scene/arena.h"
}
#include "scene/scene.h"

typedef CGAL::Gmpq Q;

static const double EPS = 2.220446049250313e-16; // 2^-52
static const double BAND_D = 64 * EPS;            // see the file comment
static const double BAND_T = 1024 * EPS;
static const double BAND_PAR = 64 * EPS;
static const double BAND_BOX = 64 * EPS;
// Cap on the conditioning factor that widens BAND_T for a root near t = 0
// on a ray almost parallel to the surface there (tband <= 1e6 BAND_T L/|d|).
static const double TBAND_CAP = 1e6;
static const mpfr_prec_t PREC = 256;

// One exact root: parameter as double-double, the exact outward normal
// (rounded), and for a box the faces that attain it (ties at edges).
struct Root {
    double hi, lo;
    Vec3 n;
    unsigned faces; // box: bit per face; 0 = use n
};

// The exact answer for one ray.
struct Ref {
    std::vector<Root> roots; // t > 0 side or near 0, in increasing order
    bool band = false;       // hit/miss undecidable from doubles (see above)
    double tband = 0;        // roots with |t| <= tband are ambiguous
};

struct QRay {
    Q o[3], d[3];
    Vec3 od, dd;
};


// Exact answers (exact_ref.cpp).  The object's stored fields are passed, so
// the reference is the primitive exactly as povtrace holds it.
QRay qray_make(Vec3 o, Vec3 d, const Transform *T);
Ref sphere_ref(const QRay &qr, Vec3 c, double r);
Ref plane_ref(const QRay &qr, Vec3 n, double dist);
Ref box_ref(const QRay &qr, Vec3 lo, Vec3 hi);
extern const Vec3 BOX_N[6]; // box face normals, numbered 2*axis + (hi side)

// Ray families (exact_rays.cpp): case i of a family, from one fixed-seed
// generator (so the run is the same every time).
struct SphereCase { Vec3 c; double r; Vec3 o, d; };
typedef SphereCase (*SphereGen)(long i);
struct PlaneCase { Vec3 n; double dist; Vec3 o, d; };
typedef PlaneCase (*PlaneGen)(long i);
struct BoxCase { Vec3 lo, hi, o, d; };
typedef BoxCase (*BoxGen)(long i);

SphereCase sph_random(long i);
SphereCase sph_tiny(long i);
SphereCase sph_huge(long i);
SphereCase sph_grazing(long i);
SphereCase sph_tangent(long i);
SphereCase sph_surface(long i);
SphereCase sph_far(long i);
SphereCase sph_axis(long i);
PlaneCase pl_random(long i);
PlaneCase pl_tiny(long i);
PlaneCase pl_huge(long i);
PlaneCase pl_grazing(long i);
PlaneCase pl_parallel(long i);
PlaneCase pl_surface(long i);
PlaneCase pl_far(long i);
PlaneCase pl_axis(long i);
BoxCase bx_random(long i);
BoxCase bx_tiny(long i);
BoxCase bx_huge(long i);
BoxCase bx_far(long i);
BoxCase bx_axis(long i);
BoxCase bx_parallel(long i);
BoxCase bx_edge(long i);
BoxCase bx_corner(long i);
BoxCase bx_surface(long i);
Transform rand_xform(double s);
void world_ray(const Object *obj, Vec3 *o, Vec3 *d);

#endif
