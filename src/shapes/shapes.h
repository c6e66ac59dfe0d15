/* shapes.h — shapes stage: the method tables of the primitives, for code
 * that needs to recognise a kind (tests, the renderer's statistics).  The
 * constructors are declared in scene/scene.h. */
#ifndef PT_SHAPES_H
#define PT_SHAPES_H

#include "scene/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

extern const ObjectClass sphere_class;
extern const ObjectClass plane_class;
extern const ObjectClass box_class;

/* Box face numbering stored in Hit.face: 2*axis + (0 for the lo side, 1 for
 * the hi side), axis 0 = x, 1 = y, 2 = z. */
enum { BOX_FACE_XLO, BOX_FACE_XHI, BOX_FACE_YLO, BOX_FACE_YHI, BOX_FACE_ZLO, BOX_FACE_ZHI };

/* ---- quadric and quartic primitives (cylinder.c, cone.c, torus.c, disc.c) */

extern const ObjectClass cylinder_class;
extern const ObjectClass cone_class;
extern const ObjectClass torus_class;
extern const ObjectClass disc_class;

/* Hit.face of a cylinder or cone: the side wall or one of the end caps. */
enum { CYL_FACE_WALL, CYL_FACE_BASE, CYL_FACE_CAP };

/* An orthonormal frame along a segment: unit axis u from `from` toward the
 * other end, e1 and e2 perpendicular to it; the segment has `length`. */
typedef struct ShapeAxis {
    Vec3 from, u, e1, e2;
    double length;
} ShapeAxis;

/* cylinder { base, cap, radius [open] }: caps are discs unless open; the
 * inside (for CSG) is the solid either way, as POV-Ray 3.7 renders it. */
typedef struct Cylinder {
    Object base;
    Vec3 base_pt, cap_pt;
    double radius;
    bool open;
    ShapeAxis ax; /* derived: base_pt -> cap_pt */
} Cylinder;

/* cone { base, r_base, cap, r_cap [open] }; either radius may be 0. */
typedef struct Cone {
    Object base;
    Vec3 base_pt, cap_pt;
    double r_base, r_cap;
    bool open;
    ShapeAxis ax;
} Cone;

/* torus { major, minor [sturm] }: in the x-z plane around the y axis. */
typedef struct Torus {
    Object base;
    double major, minor;
    bool sturm; /* Sturm-sequence quartic solver instead of the closed form */
} Torus;

/* disc { centre, normal, radius [, hole] }: inside = the half-space behind
 * the normal (the plane's inside, not limited by the radius). */
typedef struct Disc {
    Object base;
    Vec3 centre, normal; /* normal stored unit length */
    double radius, hole;
} Disc;

/* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J } (quadric.c): the surface
 * A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0,
 * inside where it is negative; unbounded. */
extern const ObjectClass quadric_class;
typedef struct Quadric {
    Object base;
    double a, b, c, d, e, f, g, h, i, j;
} Quadric;
Object *quadric_new(Arena *a, Vec3 abc, Vec3 def, Vec3 ghi, double j);
/* The polynomial's value at object-space point p. */
double quadric_eval(const Quadric *q, Vec3 p);

/* Constructors: allocate in the arena, NULL only when it is out of memory.
 * A degenerate cylinder or cone (base == cap) and a zero disc normal give an
 * object that is never hit (the parser decides whether to warn). */
Object *cylinder_new(Arena *a, Vec3 base_pt, Vec3 cap_pt, double radius, bool open);
Object *cone_new(Arena *a, Vec3 base_pt, double r_base, Vec3 cap_pt, double r_cap, bool open);
Object *torus_new(Arena *a, double major, double minor, bool sturm);
Object *disc_new(Arena *a, Vec3 centre, Vec3 normal, double radius, double hole);

/* Shared helpers of the axis-symmetric shapes (cylinder.c). */
/* Frame from p0 to p1 (length 0: u = y, never hit). */
ShapeAxis shape_axis_make(Vec3 p0, Vec3 p1);
/* Coordinates of world-space-of-the-object point p in the frame
 * (x along e1, y along e2, z along u from `from`). */
Vec3 shape_axis_point(const ShapeAxis *ax, Vec3 p);
Vec3 shape_axis_dir(const ShapeAxis *ax, Vec3 d);
/* Tight box of a disc of radius r centred at c, perpendicular to unit u. */
BBox shape_disc_bounds(Vec3 c, Vec3 u, double r);
/* Tight box of the solid between two such discs (cylinder, cone). */
BBox shape_frustum_bounds(Vec3 c0, double r0, Vec3 c1, double r1, Vec3 u);
/* Parameter of the point of the ray o + t d nearest to c (d != 0). */
double shape_ray_nearest(Vec3 o, Vec3 d, Vec3 c);

#ifdef __cplusplus
}
#endif
#endif /* PT_SHAPES_H */
