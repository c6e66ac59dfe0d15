/* atmos.c — render stage: what lies beyond and between the objects: the
 * sky_sphere over the background for rays that miss everything, and the
 * fogs laid over every ray segment travelling through the air.
 *
 * The compositing rules below were measured on POV-Ray 3.7 renders (4x4
 * images with +UA, 16-bit linear output) and are noted at each formula. */
#include "render/render.h"
#include "render/pattern.h"

#include <math.h>

Rgb atmos_background(const Scene *s, Vec3 d, double *trans)
{
    const Colour bg = s->background;
    Rgb bgc = rgb_scale(colour_rgb(bg), 1.0 - bg.t);
    const SkySphere *sky = s->sky;
    if (!sky) {
        *trans = bg.t;
        return bgc;
    }
    /* Layers from the top down, each over what is beneath it, the
     * background at the bottom: colour (1 - f - t) C, and what shows
     * through scaled by f C + t (measured: sky rgbt .3 over background
     * <.2,.4,.6> gives .7 C + .3 B; rgbf .6 gives .4 C + .6 C B; a top
     * rgbft <1,.5,0,.5,.2> over opaque blue gives .3 C + (.5 C + .2) blue;
     * alpha 1 - .3 * .5 over a background of transmit .5). */
    Vec3 p = sky->trans ? matrix_dir(&sky->trans->inv, d) : d;
    Rgb col = rgb(0, 0, 0);
    Rgb through = rgb(1, 1, 1);
    for (int i = sky->n - 1; i >= 0; i--) {
        Colour c = pattern_pigment_eval(sky->layer[i], p);
        Rgb cr = rgb_mul(colour_rgb(c), sky->emission);
        col = rgb_add(col, rgb_mul(through, rgb_scale(cr, 1.0 - c.f - c.t)));
        through = rgb_mul(through, rgb(c.f * cr.r + c.t, c.f * cr.g + c.t, c.f * cr.b + c.t));
        if (rgb_max(through) <= 0.0)
            break;
    }
    col = rgb_add(col, rgb_mul(through, bgc));
    *trans = render_grey(through) * bg.t;
    return col;
}

/* Ground fog density at height h above the offset, x = (h - offset)/alt:
 * 1 below the offset, 1/(1 + x^2) above.  Measured: horizontal rays at
 * x = 1 and x = 2 see densities .5 and .2 (the manual's 1/(1 + x)^2 would
 * give .25 and .11), and slanted rays the integral of this. */
static double ground_density(const Fog *f, double h)
{
    if (h <= f->offset)
        return 1.0;
    double x = (h - f->offset) / f->alt;
    return 1.0 / (1.0 + x * x);
}

/* Antiderivative of ground_density: h below the offset, offset + alt
 * atan(x) above. */
static double ground_integral(const Fog *f, double h)
{
    if (h <= f->offset)
        return h;
    return f->offset + f->alt * atan((h - f->offset) / f->alt);
}

/* Fog thickness (in units of distance at density 1) along the segment. */
static double fog_depth(const Fog *f, const Ray *r, double t)
{
    if (f->type == 1)
        return t;
    double h0 = v3_dot(r->o, f->up);
    double cosu = v3_dot(r->d, f->up);
    if (!isfinite(t)) {
        if (cosu <= 0.0)
            return INFINITY;
        /* Up to infinity: the density integral converges. */
        return (f->offset + f->alt * 0.5 * M_PI - ground_integral(f, h0)) / cosu;
    }
    double h1 = h0 + cosu * t;
    /* A segment this close to level is taken at one height (the difference
     * quotient below would lose all precision). */
    if (fabs(h1 - h0) <= 1e-9 * (fabs(h0) + 1.0))
        return t * ground_density(f, h0);
    return (ground_integral(f, h1) - ground_integral(f, h0)) / cosu;
}

/* The most turb_depth T takes away: the depth never falls below (1 - b) of
 * itself (measured at turb_depth .7: pixels where it would are (1 - b)). */
#define FOG_TURB_MAX 1.0

static bool fog_turbulent(const Fog *f)
{
    return f->turb.amount.x != 0.0 || f->turb.amount.y != 0.0 || f->turb.amount.z != 0.0;
}

/* The factor turbulence puts on the fog's depth along a segment of length
 * t whose attenuation over that length at density 1 is b = exp(-t / D).
 * Measured (orthographic views of a black plane through a white fog,
 * 16-bit linear, depth recovered as -D ln(1 - pixel), against povtrace's
 * renders pixel by pixel): 1 - b min(turb_depth T, 1), T the scalar
 * turbulence (noise.c; the fog's octaves, omega and lambda) at the
 * segment's midpoint multiplied component by component by the turbulence
 * amount.  Each piece was seen separately: linear in turb_depth (.2 to 3,
 * also -1), b (segments of 1 to 40 units; only t / D counts; for ground
 * fog too, whose depth is not t), T's octave sum (octaves 1, 2, 6; omega
 * .25), the point (an amount <1,0,0> varies along x only, <0,1,0> along y
 * only; the midpoint whatever turb_depth), the cap (pixels past it have
 * depth (1 - b) of their own). */
static double fog_turbulence(const Fog *f, const Ray *r, double t, double b)
{
    Vec3 q = v3_madd(r->o, r->d, 0.5 * t);
    Vec3 a = f->turb.amount;
    q = v3(q.x * a.x, q.y * a.y, q.z * a.z);
    double k = f->turb_depth * pattern_turbulence_scalar(&f->turb, q);
    return 1.0 - b * (k > FOG_TURB_MAX ? FOG_TURB_MAX : k);
}

Rgb atmos_fog(const Scene *s, const Ray *r, double t, Rgb col, double *trans)
{
    /* Measured (object colour C at depth d, fog colour F with filter fl and
     * transmit tr): b = max(exp(-d/D), tr), result C b ((1 - fl) + fl F)
     * + (1 - b) F; a ray that misses has d infinite, so b = tr (transmit .3
     * over no background: alpha .7).  Several fogs do not nest: each one
     * attenuates C and adds its own (1 - b) F (two fogs, either order:
     * C b1 b2 + (1 - b1) F1 + (1 - b2) F2, also with filter; the sum may
     * exceed 1, a sky fogged twice comes out white). */
    Rgb keep = rgb(1, 1, 1), add = rgb(0, 0, 0);
    double tkeep = 1.0;
    for (int i = 0; i < s->n_fogs; i++) {
        const Fog *f = &s->fogs[i];
        if (f->distance <= 0.0) /* the manual: distance 0 means no fog */
            continue;
        double depth = fog_depth(f, r, t);
        if (isfinite(t) && fog_turbulent(f))
            depth *= fog_turbulence(f, r, t, exp(-t / f->distance));
        double b = exp(-depth / f->distance);
        if (b < f->colour.t)
            b = f->colour.t;
        Rgb fc = colour_rgb(f->colour);
        double fl = f->colour.f;
        Rgb filt = rgb(1.0 - fl + fl * fc.r, 1.0 - fl + fl * fc.g, 1.0 - fl + fl * fc.b);
        keep = rgb_mul(keep, rgb_scale(filt, b));
        add = rgb_add(add, rgb_scale(fc, 1.0 - b));
        tkeep *= b * render_grey(filt);
    }
    *trans *= tkeep;
    return rgb_add(rgb_mul(col, keep), add);
}
