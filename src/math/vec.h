/* vec.h — math stage: 3-vectors and 5-component colours, all inline.
 * Geometry is double everywhere (POV-Ray does the same).  Colours are linear
 * light, with POV-Ray's filter and transmit channels. */
#ifndef PT_VEC_H
#define PT_VEC_H

#include <math.h>

typedef struct Vec3 { double x, y, z; } Vec3;

static inline Vec3 v3(double x, double y, double z) { Vec3 r = {x, y, z}; return r; }
static inline Vec3 v3_add(Vec3 a, Vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline Vec3 v3_sub(Vec3 a, Vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline Vec3 v3_mul(Vec3 a, Vec3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline Vec3 v3_scale(Vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline Vec3 v3_neg(Vec3 a) { return v3(-a.x, -a.y, -a.z); }
static inline double v3_dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline Vec3 v3_cross(Vec3 a, Vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double v3_len(Vec3 a) { return sqrt(v3_dot(a, a)); }
/* Unit vector along a; the zero vector stays zero. */
static inline Vec3 v3_norm(Vec3 a)
{
    double l = v3_len(a);
    return l > 0 ? v3_scale(a, 1.0 / l) : a;
}
/* a + b*s */
static inline Vec3 v3_madd(Vec3 a, Vec3 b, double s)
{
    return v3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}
static inline double v3_comp(Vec3 a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }
/* fmin/fmax with the same results (a NaN argument yields the other one),
 * inline: on x86-64 GCC calls libm for fmin/fmax unless -ffast-math, and
 * in ray-box loops the call was 5% of a render. */
static inline double pt_fmin(double a, double b) { return (a <= b || b != b) ? a : b; }
static inline double pt_fmax(double a, double b) { return (a >= b || b != b) ? a : b; }
static inline Vec3 v3_min(Vec3 a, Vec3 b) { return v3(pt_fmin(a.x, b.x), pt_fmin(a.y, b.y), pt_fmin(a.z, b.z)); }
static inline Vec3 v3_max(Vec3 a, Vec3 b) { return v3(pt_fmax(a.x, b.x), pt_fmax(a.y, b.y), pt_fmax(a.z, b.z)); }

/* Linear RGB. */
typedef struct Rgb { double r, g, b; } Rgb;

static inline Rgb rgb(double r, double g, double b) { Rgb c = {r, g, b}; return c; }
static inline Rgb rgb_add(Rgb a, Rgb b) { return rgb(a.r + b.r, a.g + b.g, a.b + b.b); }
static inline Rgb rgb_mul(Rgb a, Rgb b) { return rgb(a.r * b.r, a.g * b.g, a.b * b.b); }
static inline Rgb rgb_scale(Rgb a, double s) { return rgb(a.r * s, a.g * s, a.b * s); }
/* a + b*s */
static inline Rgb rgb_madd(Rgb a, Rgb b, double s) { return rgb(a.r + b.r * s, a.g + b.g * s, a.b + b.b * s); }
static inline double rgb_max(Rgb a) { return pt_fmax(a.r, pt_fmax(a.g, a.b)); }

/* POV-Ray colour: rgb plus filter and transmit. */
typedef struct Colour { double r, g, b, f, t; } Colour;

static inline Colour colour(double r, double g, double b, double f, double t)
{
    Colour c = {r, g, b, f, t};
    return c;
}
static inline Rgb colour_rgb(Colour c) { return rgb(c.r, c.g, c.b); }

#endif /* PT_VEC_H */
