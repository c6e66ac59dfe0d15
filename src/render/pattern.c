/* pattern.c — render stage: evaluation of pigments: solid colours, the
 * checker, and the patterns of PIG_PATTERN looked up in colour and pigment
 * maps.  The pattern definitions are POV-Ray 3.7's as its manual states
 * them, with details measured on POV-Ray renders (noted at each). */
#include "render/pattern.h"

#include <math.h>

/* A pattern coordinate this close to an integer, relative to its size, is
 * taken to be on it: surfaces lying on a checker boundary (the plane y = -1)
 * then show one colour instead of rounding noise, the side POV-Ray shows. */
#define CHECKER_SNAP_REL 1e-9

/* agate (measured with agate_turb 0 on a line along z, 16-bit linear, then
 * through function { pattern { agate } }: within 5e-16):
 * ((1 + sin(2 pi u)) / 2) ^ AGATE_POWER, u = AGATE_FREQ z, bands across z.
 * agate_turb T adds AGATE_TURB_SCALE T A(p) to u, A agate's own turbulence
 * (noise.c); T is taken at single precision, as POV-Ray keeps it (fitted
 * through agate_turb .001 the scale came out 2.6 (1 + 4.75e-8), the
 * rounding of .001 to float; through agate_turb 1, 2.6 to 1e-13). */
#define AGATE_FREQ 1.1
#define AGATE_POWER 0.77
#define AGATE_TURB_SCALE 2.6

/* granite's 1/f noise sum (measured): its octaves, the frequency of the
 * first, and the cap on each octave's |2 n - 1|. */
#define GRANITE_OCTAVES 6
#define GRANITE_FREQ 4.0
#define GRANITE_CAP 0.5

static inline double checker_floor(double v)
{
    double r = pattern_round(v);
    double a = fabs(v);
    if (fabs(v - r) <= CHECKER_SNAP_REL * (a > 1.0 ? a : 1.0))
        return r;
    return pattern_floor(v);
}

/* Is the integer s odd?  (fmod(|s|, 2) == 1: false for NaN and infinities.) */
static inline bool checker_odd(double s)
{
    if (fabs(s) < PATTERN_INT_MIN)
        return (long long)s % 2 != 0;
    return fmod(fabs(s), 2.0) == 1.0;
}

static double wrap01(double v)
{
    return v - pattern_floor(v);
}

double pattern_raw(const Pigment *pg, Vec3 p)
{
    switch (pg->pattern) {
    case PAT_GRADIENT: {
        /* Measured (frequency 2.5 phase .3 over x in [-4, 4]): values above
         * 1 are wrapped into [0, 1) here, others are passed on unwrapped to
         * the frequency/phase step; exactly 1 stays 1 (the top face of a box
         * ending at the pattern's period shows the last map entry). */
        double d = v3_dot(p, pg->axis);
        return d > 1.0 ? wrap01(d) : d; /* fmod(d, 1): exact for d > 0 */
    }
    case PAT_MARBLE: return p.x; /* triangle wave by default */
    case PAT_WOOD: return sqrt(p.x * p.x + p.y * p.y); /* cylinders about z */
    case PAT_ONION: return fmod(v3_len(p), 1.0);
    case PAT_RADIAL:
        /* 0 at +x, .25 at -z, .5 at -x, .75 at +z (the manual; measured). */
        return wrap01(atan2(-p.z, p.x) / (2.0 * M_PI));
    case PAT_LEOPARD: {
        double s = (sin(p.x) + sin(p.y) + sin(p.z)) / 3.0;
        return s * s;
    }
    case PAT_SPIRAL1: {
        /* Fitted to a POV-Ray render (3 arms, plane z = .3, max error
         * 1e-4): distance from the z axis plus arms times the turn,
         * measured from -y, plus z (the screw). */
        double r = sqrt(p.x * p.x + p.y * p.y);
        double turn = (atan2(p.y, p.x) + 0.5 * M_PI) / (2.0 * M_PI);
        return r + pg->arms * turn + p.z;
    }
    case PAT_BOZO: return pattern_noise(p);
    case PAT_GRANITE: {
        /* Measured (3000 points, max difference 1.6e-15): the sum over
         * GRANITE_OCTAVES octaves of min(|2 n - 1|, 1/2) / 2^i, n the noise
         * at GRANITE_FREQ 2^i p (the cap at 1/2 is POV-Ray's: without it
         * a quarter of the points are off by up to .05). */
        double sum = 0.0, f = GRANITE_FREQ, w = 1.0;
        for (int i = 0; i < GRANITE_OCTAVES; i++) {
            sum += w * fmin(fabs(2.0 * pattern_noise(v3_scale(p, f)) - 1.0), GRANITE_CAP);
            f *= 2.0;
            w *= 0.5;
        }
        return sum;
    }
    case PAT_AGATE: {
        /* agate_turb 0 adds a zero: the turbulence is not worked out (the
         * noise is finite, so the sum is 1.1 z but for the sign of a
         * zero, which neither sin(0) + 1 nor pow sees). */
        double turb = (double)(float)pg->agate_turb;
        double u = AGATE_FREQ * p.z;
        if (turb != 0.0)
            u += AGATE_TURB_SCALE * turb * pattern_agate_turbulence(p);
        return pow(0.5 * (1.0 + sin(2.0 * M_PI * u)), AGATE_POWER);
    }
    }
    return 0.0;
}

double pattern_wave(WaveKind w, double v)
{
    switch (w) {
    case WAVE_TRIANGLE: return v < 0.5 ? 2.0 * v : 2.0 * (1.0 - v);
    case WAVE_SINE: return 0.5 * (sin(2.0 * M_PI * v) + 1.0);
    case WAVE_RAMP: break;
    }
    return v;
}

double pattern_value(const Pigment *pg, Vec3 p)
{
    const Turbulence *t = &pg->turb;
    /* wood and spiral1 are not warped either (measured), but neither do
     * they add the scalar turbulence: their rule is not known yet and they
     * are warped here, as before. */
    bool scalar = pg->pattern == PAT_MARBLE;
    bool turbulent = t->amount.x != 0.0 || t->amount.y != 0.0 || t->amount.z != 0.0;
    double v;
    if (turbulent && scalar) {
        /* Measured: marble adds the scalar turbulence times the amount's x
         * to its value (2000 points, 4e-14); the others tried are warped
         * (noise.c). */
        v = pattern_raw(pg, p) + t->amount.x * pattern_turbulence_scalar(t, p);
    } else {
        if (turbulent)
            p = v3_add(p, pattern_turbulence(t, p));
        v = pattern_raw(pg, p);
    }
    if (pg->frequency != 1.0 || pg->phase != 0.0)
        v = wrap01(v * pg->frequency + pg->phase); /* the manual: fmod(v * f + p, 1) */
    else if (v < 0.0 || v > 1.0)
        v = wrap01(v);
    return pattern_wave(pg->wave, v);
}

static Colour colour_lerp(Colour a, Colour b, double f)
{
    return colour(a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f,
                  a.f + (b.f - a.f) * f, a.t + (b.t - a.t) * f);
}

static Colour entry_colour(const MapEntry *e, Vec3 p)
{
    return e->pigment ? pattern_pigment_eval(e->pigment, p) : e->colour;
}

/* Below the first entry: the first; at or above the last: the last;
 * otherwise the blend of entries i-1 and i for the first i whose value is
 * above v.  Equal values make a step: the later entry wins at the value
 * itself.  POV-Ray accepts entries out of order (woods.inc has .95 before
 * .90) and looks them up by these rules, in this order (measured:
 * scenes/colour_map_unordered.pov); all earlier entries are then <= v, so
 * the blend fraction lies in [0, 1). */
Colour pattern_map_colour(const BlendMap *m, double v, Vec3 p)
{
    const MapEntry *e = m->e;
    if (m->n == 1 || v < e[0].at)
        return entry_colour(&e[0], p);
    if (v >= e[m->n - 1].at)
        return entry_colour(&e[m->n - 1], p);
    for (int i = 1; i < m->n; i++) {
        if (v < e[i].at) {
            double f = (v - e[i - 1].at) / (e[i].at - e[i - 1].at);
            Colour a = entry_colour(&e[i - 1], p);
            if (f <= 0.0)
                return a;
            return colour_lerp(a, entry_colour(&e[i], p), f);
        }
    }
    return entry_colour(&e[m->n - 1], p);
}

/* The built-in maps, measured on POV-Ray renders of each pattern with
 * ramp_wave and no map (value against colour over [0, 1], 16-bit linear):
 * gradient (and the patterns the manual gives no map for) grey = value. */
static const MapEntry grey_ramp[] = {
    {0.0, {0, 0, 0, 0, 0}, NULL},
    {1.0, {1, 1, 1, 0, 0}, NULL},
};
static const BlendMap grey_map = {2, false, grey_ramp};

/* marble: <.9,.8,.8> falling to <.9,.08,.08> at .9, then black. */
static const MapEntry marble_entries[] = {
    {0.0, {0.9, 0.8, 0.8, 0, 0}, NULL},
    {0.9, {0.9, 0.08, 0.08, 0, 0}, NULL},
    {0.9, {0, 0, 0, 0, 0}, NULL},
    {1.0, {0, 0, 0, 0, 0}, NULL},
};
static const BlendMap marble_map = {4, false, marble_entries};

/* wood: light brown <.666,.312,.2> below .6, dark <.4,.1333,.066> from .6. */
static const MapEntry wood_entries[] = {
    {0.6, {0.666, 0.312, 0.2, 0, 0}, NULL},
    {0.6, {0.4, 0.1333, 0.066, 0, 0}, NULL},
};
static const BlendMap wood_map = {2, false, wood_entries};

/* radial: cyan at 0 and 1, yellow at .333, magenta at .666 (not 1/3, 2/3:
 * the colours at v = .3333 and .6667 are already past them), linear. */
static const MapEntry radial_entries[] = {
    {0.0, {0, 1, 1, 0, 0}, NULL},
    {0.333, {1, 1, 0, 0, 0}, NULL},
    {0.666, {1, 0, 1, 0, 0}, NULL},
    {1.0, {0, 1, 1, 0, 0}, NULL},
};
static const BlendMap radial_map = {4, false, radial_entries};

/* agate: white to <.95,.75,.5> at .5, <.9,.7,.5> to <.9,.7,.4> at .6, then
 * <1,.7,.4> down to <.6,.3,0> at 1 (steps at .5 and .6; measured along z,
 * every entry within 1e-4 of a straight piece). */
static const MapEntry agate_entries[] = {
    {0.0, {1, 1, 1, 0, 0}, NULL},
    {0.5, {0.95, 0.75, 0.5, 0, 0}, NULL},
    {0.5, {0.9, 0.7, 0.5, 0, 0}, NULL},
    {0.6, {0.9, 0.7, 0.4, 0, 0}, NULL},
    {0.6, {1.0, 0.7, 0.4, 0, 0}, NULL},
    {1.0, {0.6, 0.3, 0.0, 0, 0}, NULL},
};
static const BlendMap agate_map = {6, false, agate_entries};

const BlendMap *pattern_default_map(PatternKind k)
{
    switch (k) {
    case PAT_AGATE: return &agate_map;
    case PAT_MARBLE: return &marble_map;
    case PAT_WOOD: return &wood_map;
    case PAT_RADIAL: return &radial_map;
    default: return &grey_map;
    }
}

Colour pattern_pigment_eval(const Pigment *pg, Vec3 p)
{
    for (;;) {
        if (pg->trans)
            p = matrix_point(&pg->trans->inv, p);
        if (pg->kind == PIG_PATTERN) {
            const BlendMap *m = pg->map ? pg->map : pattern_default_map(pg->pattern);
            return pattern_map_colour(m, pattern_value(pg, p), p);
        }
        if (pg->kind == PIG_IMAGE)
            return pattern_image_colour(pg->image, p);
        if (pg->kind != PIG_CHECKER)
            return pg->colour;
        /* Unit cubes alternate: sub[0] where floor(x)+floor(y)+floor(z) is
         * even; turbulence (POV-Ray accepts it on a checker) moves the point
         * first, the sub-pigments see the unmoved one. */
        Vec3 q = p;
        const Turbulence *t = &pg->turb;
        if (t->amount.x != 0.0 || t->amount.y != 0.0 || t->amount.z != 0.0)
            q = v3_add(p, pattern_turbulence(t, p));
        double s = checker_floor(q.x) + checker_floor(q.y) + checker_floor(q.z);
        int odd = checker_odd(s);
        const Pigment *next = pg->sub[odd];
        if (!next)
            return pigment_default.colour;
        pg = next;
    }
}
