/* trace.c — render stage: the recursive tracer.  Nearest hit through the
 * BVH (src/accel/), POV-Ray 3.7's local lighting (ambient, diffuse with
 * brilliance, phong, specular, metallic highlights), reflection, and
 * transmission with refraction by Snell's law.
 *
 * How a surface colour is put together (each rule measured on POV-Ray 3.7
 * with one-feature scenes, see tests/unit/test_render.c and the report):
 *   colour = (1 - filter - transmit) * (ambient + diffuse)
 *          + highlights + reflection * traced(reflected ray)
 *          + (filter * pigment + transmit) * traced(transmitted ray)
 * Below version 3.70 (a scene without #version included) the first factor
 * is 1 - filter * max(pigment r, g, b) - transmit instead: rgbf <.3,.6,.2,.5>
 * with diffuse 1 lit head-on gives .21 .42 .14 (3.62) against .15 .30 .10
 * (3.7); rgbft <.3,.6,.2,.6,.6> .012 .024 .008.  Highlights are unscaled in
 * both.
 * A secondary ray is spawned only while level < max_trace_level and its
 * weight exceeds adc_bailout; reflected and refracted rays go one level
 * deeper, a ray passing straight through (no change of ior) keeps its level.
 * Under total internal reflection the transmitted term becomes the mirrored
 * ray, unscaled by filter/transmit, and the finish's reflection is not
 * added to it. */
#include "render/render.h"

#include <float.h>
#include <stdint.h>
#include <string.h>

bool render_nearest(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                    unsigned skip_flags, Hit *out)
{
    return bvh_nearest(&ctx->bvh, r, tmin, DBL_MAX, skip_flags, out, &cnt->bvh);
}


static const Interior *object_interior(const Object *o)
{
    return o->interior ? o->interior : &interior_default;
}

static double media_ior(const MediumStack *m)
{
    return m->n ? m->in[m->n - 1]->ior : 1.0;
}

/* Media after the ray crosses a surface of an object with interior `in`.
 * As POV-Ray 3.7 decides it, the ray leaves `in` if it is already in the
 * ray's list and enters it otherwise, whatever the surface's orientation;
 * the children of a CSG share one interior, so a ray leaving a merge
 * through another child than it entered by leaves the medium, and the
 * internal surfaces of a union of glass toggle it (measured: a glass union
 * of box and cylinder matched POV-Ray only with this rule, 2750 channel
 * values off with a per-object nesting model, 9 (3 pixels) with this one).  Returns
 * whether the crossing enters. */
static bool media_cross(MediumStack *m, const Interior *in)
{
    for (int i = m->n - 1; i >= 0; i--) {
        if (m->in[i] == in) {
            for (int j = i; j + 1 < m->n; j++)
                m->in[j] = m->in[j + 1];
            m->n--;
            return false;
        }
    }
    if (m->n < RENDER_MAX_MEDIA)
        m->in[m->n++] = in;
    return true;
}

/* A number in [0, 1) that looks random from one surface point (and light)
 * to the next but is the same on every run: crand's noise.  POV-Ray draws
 * a new random number each time (its renders with crand differ from run to
 * run); a hash of the point keeps povtrace deterministic.  splitmix64's
 * finaliser (S. Vigna) over the bits of the coordinates. */
static double crand_unit(Vec3 p, int light)
{
    const double c[3] = {p.x, p.y, p.z};
    uint64_t h = (uint64_t)(light + 1) * 0x9e3779b97f4a7c15u;
    for (int i = 0; i < 3; i++) {
        uint64_t b;
        memcpy(&b, &c[i], sizeof b);
        h ^= b + 0x9e3779b97f4a7c15u + (h << 6) + (h >> 2);
        h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9u;
        h = (h ^ (h >> 27)) * 0x94d049bb133111ebu;
        h ^= h >> 31;
    }
    return (double)(h >> 11) * (1.0 / 9007199254740992.0);
}

/* Local illumination at a point: ambient/diffuse part (scaled later by the
 * opacity) and highlight part, separately. */
static void shade_local(const RenderCtx *ctx, RenderCounters *cnt, const Finish *fn, Colour pc,
                        Vec3 p, Vec3 n, Vec3 d, double tmin, int level, Rgb *diff_out,
                        Rgb *high_out)
{
    const Scene *s = ctx->scene;
    Rgb prgb = colour_rgb(pc);
    /* (ambient * ambient_light + emission) * pigment (measured: emission .4 on
     * rgb .5 gives .2; ambient_light scales only ambient).  With radiosity
     * the ambient term is diffuse * the light gathered (radiosity.c). */
    Rgb amb;
    if (s->globals.radiosity)
        amb = fn->diffuse != 0.0
                  ? rgb_scale(radiosity_irradiance(ctx, cnt, p, n, tmin, level), fn->diffuse)
                  : rgb(0, 0, 0);
    else
        amb = rgb_mul(fn->ambient, s->globals.ambient_light);
    Rgb diff = rgb_mul(rgb_add(amb, fn->emission), prgb);
    Rgb high = rgb(0, 0, 0);
    bool want_high = fn->phong > 0.0 || fn->specular > 0.0;
    for (int i = 0; i < s->n_lights; i++) {
        const Light *l = &s->lights[i];
        Vec3 ld;
        double dist;
        render_light_vector(l, p, &ld, &dist);
        double nl = v3_dot(n, ld);
        if (nl <= 0.0)
            continue;
        if (fn->diffuse == 0.0 && (!want_high || l->shadowless))
            continue;
        Rgb lc = render_light_arriving(ctx, cnt, l, &p, &ld, dist, tmin);
        if (lc.r == 0.0 && lc.g == 0.0 && lc.b == 0.0)
            continue;
        if (fn->diffuse != 0.0) {
            double k = fn->diffuse * (fn->brilliance == 1.0 ? nl : pow(nl, fn->brilliance));
            /* crand (measured, one parallel light, 10,000 pixels): the
             * diffuse factor loses crand * U, U uniform in [0, 1), not
             * scaled by the angle and not clamped (crand .5 on diffuse .9
             * at 60 degrees goes below the ambient level). */
            if (fn->crand != 0.0)
                k -= fn->crand * crand_unit(p, i);
            diff = rgb_add(diff, rgb_scale(rgb_mul(lc, prgb), k));
        }
        /* Shadowless lights cause no highlights (manual 3.4.4.1.6; measured:
         * a shadowless light's specular spot on glass is absent). */
        if (!want_high || l->shadowless)
            continue;
        Rgb hc = lc;
        if (fn->metallic) {
            /* Highlight colour moves toward the pigment: 1 + m (1 - F) (P - 1). */
            double m = fn->metallic_amount * (1.0 - render_metallic_fresnel(nl));
            hc = rgb_mul(lc, rgb(1.0 + m * (prgb.r - 1.0), 1.0 + m * (prgb.g - 1.0),
                                 1.0 + m * (prgb.b - 1.0)));
        }
        if (fn->phong > 0.0) {
            /* Phong: (R.L)^phong_size, R the mirrored view direction. */
            Vec3 rv = v3_madd(d, n, -2.0 * v3_dot(d, n));
            double rl = v3_dot(rv, ld);
            if (rl > 0.0)
                high = rgb_add(high, rgb_scale(hc, fn->phong * pow(rl, fn->phong_size)));
        }
        if (fn->specular > 0.0) {
            /* Blinn: (N.H)^(1/roughness), H halfway between L and -D. */
            Vec3 h = v3_norm(v3_sub(ld, d));
            double nh = v3_dot(n, h);
            if (nh > 0.0)
                high = rgb_add(high,
                               rgb_scale(hc, fn->specular * pow(nh, 1.0 / fn->roughness)));
        }
    }
    *diff_out = diff;
    *high_out = high;
}

/* Reflection colour for this view: plain, variable (min..max with falloff)
 * and metallic (tinted by the pigment). */
/* Unpolarised Fresnel reflectance of a dielectric boundary for a ray
 * arriving at cosine cosi, eta = n_from / n_to (1 under total internal
 * reflection); the mean of the s and p Fresnel equations (Born & Wolf,
 * Principles of Optics, 1.5.2). */
static double fresnel_dielectric(double cosi, double eta)
{
    double sin2t = eta * eta * (1.0 - cosi * cosi);
    if (sin2t >= 1.0)
        return 1.0;
    double cost = sqrt(1.0 - sin2t);
    double rs = (eta * cosi - cost) / (eta * cosi + cost);
    double rp = (cosi - eta * cost) / (cosi + eta * cost);
    return 0.5 * (rs * rs + rp * rp);
}

/* eta: n_from / n_to across this surface, for `fresnel`.  Variable
 * reflection is min + (max - min) * k with k = (1 - cos)^falloff, or the
 * Fresnel reflectance with `fresnel` (measured on POV-Ray 3.7: reflection
 * {.1, .8 fresnel} on ior 1.5 at cos .8645 gives .1291 = .1 + .7 * .04156). */
static Rgb reflection_amount(const Finish *fn, Rgb prgb, double cosv, double eta)
{
    Rgb r = fn->reflection;
    Rgb mn = fn->reflection_min;
    if (fn->fresnel || mn.r != r.r || mn.g != r.g || mn.b != r.b) {
        double k = fn->fresnel ? fresnel_dielectric(cosv, eta)
                               : pow(1.0 - cosv, fn->reflection_falloff);
        r = rgb(mn.r + (r.r - mn.r) * k, mn.g + (r.g - mn.g) * k, mn.b + (r.b - mn.b) * k);
    }
    if (fn->reflect_metallic) {
        double m = 1.0 - render_metallic_fresnel(cosv);
        r = rgb_mul(r, rgb(1.0 + m * (prgb.r - 1.0), 1.0 + m * (prgb.g - 1.0),
                           1.0 + m * (prgb.b - 1.0)));
    }
    return r;
}

/* Start of a ray leaving point p, reached by a parent ray of length
 * tparent (see RENDER_TMIN_REL). */
double render_ray_tmin(Vec3 p, double tparent)
{
    double s = pt_fmax(fabs(p.x), pt_fmax(fabs(p.y), fabs(p.z))) + fabs(tparent);
    return RENDER_TMIN_REL * s;
}

/* The colour of one texture at a surface point: local lighting, then the
 * reflected and transmitted rays (see the top of the file).  r is the
 * arriving ray, o the object hit at *pp with normal *np (towards the
 * viewer), tx and *pcp its texture and pigment colour there; *trans as
 * render_trace.  The vectors and the colour by address: a call passes
 * them through the stack by value (80 bytes, once per shaded point). */
static Rgb trace_surface(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, const Object *o,
                         const Vec3 *pp, const Vec3 *np, double cosv, double tnext,
                         const Texture *tx, const Colour *pcp, int level, double weight,
                         const MediumStack *media, unsigned skip_flags, double *trans)
{
    const Vec3 p = *pp, n = *np;
    const Colour pc = *pcp;
    const Scene *s = ctx->scene;
    *trans = 0.0;
    const Finish *fn = texture_finish(tx);
    Rgb prgb = colour_rgb(pc);
    double opacity = s->globals.legacy_opacity ? 1.0 - pc.f * rgb_max(prgb) - pc.t
                                               : 1.0 - pc.f - pc.t;

    Rgb diff, high;
    shade_local(ctx, cnt, fn, pc, p, n, r->d, tnext, level, &diff, &high);
    Rgb col = rgb_add(rgb_scale(diff, opacity), high);

    int mtl = s->globals.max_trace_level;
    double adc = s->globals.adc_bailout;
    if (level >= mtl)
        return col;

    /* The transmitted ray is worked out first: under total internal
     * reflection it replaces the finish's own reflection. */
    bool transmit = false, tir = false;
    Rgb tf = rgb(0, 0, 0);
    double tw = 0.0;
    Ray tr = {p, r->d};
    int tlevel = level;
    MediumStack next;
    if (pc.f > 0.0 || pc.t > 0.0) {
        tf = rgb(pc.f * prgb.r + pc.t, pc.f * prgb.g + pc.t, pc.f * prgb.b + pc.t);
        tw = weight * rgb_max(tf);
        transmit = render_grey(tf) > adc && tw > adc;
    }
    if (transmit) {
        next = *media;
        double n1 = media_ior(media);
        media_cross(&next, object_interior(o));
        double n2 = media_ior(&next);
        if (n1 != n2) {
            /* Snell's law, vector form: t = eta d + (eta cos_i - cos_t) n. */
            double eta = n1 / n2;
            double k = 1.0 - eta * eta * (1.0 - cosv * cosv);
            tlevel = level + 1;
            if (k < 0.0) {
                /* Total internal reflection: the ray is mirrored, stays
                 * in the current medium, one level deeper, and is NOT
                 * scaled by filter/transmit (measured: POV-Ray's glass
                 * block of rgbt .95 shows TIR paths 1/.95 brighter than
                 * with the scaling; without it 3843 channel values
                 * differed, with it 3). */
                tr.d = v3_norm(v3_madd(r->d, n, 2.0 * cosv));
                next = *media;
                tir = true;
                tf = rgb(1, 1, 1);
                tw = weight;
            } else {
                tr.d = v3_norm(v3_add(v3_scale(r->d, eta), v3_scale(n, eta * cosv - sqrt(k))));
            }
        }
        /* conserve_energy: what is filtered and transmitted is scaled by
         * what the reflection leaves over, 1 - reflection per channel
         * (measured on POV-Ray 3.7: boxes of reflection .3 and of
         * reflection { .1, .6 } seen head on pass .7^2 and .9^2 of what
         * they pass without it, one factor per surface; fresnel slabs
         * match at 0, 30 and 60 degrees, but a fresnel glass sphere with
         * conserve_energy is 3.2 % of pixels off, cause not found). */
        if (fn->conserve_energy && !tir) {
            double eta = n1 / n2;
            Rgb ra = reflection_amount(fn, prgb, cosv, eta);
            tf = rgb(tf.r * (1.0 - ra.r), tf.g * (1.0 - ra.g), tf.b * (1.0 - ra.b));
            tw = weight * rgb_max(tf);
            transmit = render_grey(tf) > adc && tw > adc;
        }
    }

    /* Reflection, except under total internal reflection, where the
     * mirrored transmitted ray is all POV-Ray 3.7 adds (measured: a glass
     * box with reflection .3 is 20.6 % of pixels off POV-Ray at
     * max_trace_level 3 when both are added, identical without; this was
     * bench/scenes/glass_deep.pov's whole difference). */
    if (!tir && (rgb_max(fn->reflection) > 0.0 || rgb_max(fn->reflection_min) > 0.0)) {
        double eta = 1.0;
        if (fn->fresnel) {
            MediumStack after = *media;
            media_cross(&after, object_interior(o));
            eta = media_ior(media) / media_ior(&after);
        }
        Rgb ra = reflection_amount(fn, prgb, cosv, eta);
        double w = weight * rgb_max(ra);
        if (w > adc) {
            Ray rr = {p, v3_norm(v3_madd(r->d, n, 2.0 * cosv))};
            double trr;
            Rgb rc = render_trace(ctx, cnt, &rr, tnext, level + 1, w, media, OBJ_NO_REFLECTION, &trr);
            col = rgb_add(col, rgb_mul(ra, rc));
        }
    }

    /* Transmission. */
    if (transmit) {
        double tt;
        Rgb tc = render_trace(ctx, cnt, &tr, tnext, tlevel, tw, &next, skip_flags, &tt);
        col = rgb_add(col, rgb_mul(tf, tc));
        *trans = render_grey(tf) * tt;
    }
    return col;
}

/* Two surface textures shade alike when only their solid colour
 * differs: every term is then linear in the pigment's rgb, so one shading
 * of the weighted colour equals the weighted sum of the shadings. */
static bool surface_blendable(const SurfaceTex *st, int n)
{
    for (int i = 1; i < n; i++) {
        const Finish *a = texture_finish(st[0].tx);
        const Finish *b = texture_finish(st[i].tx);
        if (a != b && memcmp(a, b, sizeof *a) != 0)
            return false;
        if (st[i].pc.f != st[0].pc.f || st[i].pc.t != st[0].pc.t)
            return false;
    }
    return true;
}

/* fade_power at and above which the attenuation is exponential (POV-Ray
 * 3.7's manual; measured: fade_distance 2, fade_power 1000 gives exp(-1/2)
 * through a slab of 1). */
#define FADE_POWER_EXPONENTIAL 1000.0

/* Colour `col` seen through `dist` of interior `in`, x = dist / fade_distance, f = fade_colour (measured on POV-Ray 3.7
 * with slabs 1..3 units thick, to 1e-6):
 *  - below FADE_POWER_EXPONENTIAL each channel keeps f + a (1 - f) with
 *    a = 1 / (1 + x^fade_power) (a = .5, .2, .366 for the slabs; f = <1,
 *    .5, 0> gives 1, .75, .5 at a = .5);
 *  - from it on, exp(-x (1 - f)) (fade_distance 2 through 1: exp(-1/2),
 *    and exp(-1/4) for a channel of f = .5).
 * Off unless both fade_distance and fade_power are positive. */
Rgb render_interior_fade(const Interior *in, double dist, Rgb col)
{
    if (!(in->fade_distance > 0.0 && in->fade_power > 0.0))
        return col;
    double x = dist / in->fade_distance;
    Rgb f = in->fade_colour;
    if (in->fade_power >= FADE_POWER_EXPONENTIAL)
        return rgb(col.r * exp(-x * (1.0 - f.r)), col.g * exp(-x * (1.0 - f.g)),
                   col.b * exp(-x * (1.0 - f.b)));
    double a = 1.0 / (1.0 + pow(x, in->fade_power));
    return rgb(col.r * (f.r + a * (1.0 - f.r)), col.g * (f.g + a * (1.0 - f.g)),
               col.b * (f.b + a * (1.0 - f.b)));
}

static Rgb trace_hit(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                     int level, double weight, const MediumStack *media, unsigned skip_flags,
                     double *trans, double *thit);

Rgb render_trace_hit(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                     int level, double weight, const MediumStack *media, unsigned skip_flags,
                     double *trans, double *thit)
{
    double t;
    Rgb col = trace_hit(ctx, cnt, r, tmin, level, weight, media, skip_flags, trans, &t);
    if (thit)
        *thit = t;
    if (!media->n)
        return col;
    double dist = t < INFINITY ? t * v3_len(r->d) : INFINITY;
    return render_interior_fade(media->in[media->n - 1], dist, col);
}

Rgb render_trace(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                 int level, double weight, const MediumStack *media, unsigned skip_flags,
                 double *trans)
{
    return render_trace_hit(ctx, cnt, r, tmin, level, weight, media, skip_flags, trans, NULL);
}

/* render_trace without the interior's fade; *thit: the ray parameter t of
 * its first hit (infinite when it met nothing). */
static Rgb trace_hit(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                     int level, double weight, const MediumStack *media, unsigned skip_flags,
                     double *trans, double *thit)
{
    const Scene *s = ctx->scene;
    cnt->rays++;
    Hit h;
    /* Fog lies over segments through the air only (not inside objects). */
    bool fog = s->n_fogs > 0 && media->n == 0 && !ctx->fog_off;
    *thit = INFINITY;
    if (!render_nearest(ctx, cnt, r, tmin, skip_flags, &h)) {
        /* Premultiplied by alpha, as pt_render's buffer is (povtrace.h). */
        Rgb bg = atmos_background(s, r->d, trans);
        return fog ? atmos_fog(s, r, INFINITY, bg, trans) : bg;
    }
    const Object *o = h.obj;
    *thit = h.t;
    Vec3 p = v3_madd(r->o, r->d, h.t);
    Vec3 n = object_normal(&h, p);
    bool entering = v3_dot(n, r->d) < 0.0;
    if (!entering)
        n = v3_neg(n);
    double cosv = -v3_dot(n, r->d);
    double tnext = render_ray_tmin(p, h.t);

    SurfaceTex st[OBJ_HIT_TEXTURES];
    int ns = render_hit_surface(&h, p, st);
    if (ns == 1 || surface_blendable(st, ns)) {
        Colour pc = st[0].pc;
        if (ns > 1) {
            pc.r = pc.g = pc.b = 0.0;
            for (int i = 0; i < ns; i++) {
                pc.r += st[i].w * st[i].pc.r;
                pc.g += st[i].w * st[i].pc.g;
                pc.b += st[i].w * st[i].pc.b;
            }
        }
        Rgb col = trace_surface(ctx, cnt, r, o, &p, &n, cosv, tnext, st[0].tx, &pc, level, weight,
                                media, skip_flags, trans);
        return fog ? atmos_fog(s, r, h.t, col, trans) : col;
    }
    /* Textures that differ in more than colour: each is shaded on its own
     * and the results are weighted (measured on POV-Ray 3.7: per-vertex
     * textures of diffuse 1, diffuse .2 and ambient .5 give at weights
     * (.1, .05, .85) exactly .1, .01 and .425 of their three colours). */
    Rgb col = rgb(0, 0, 0);
    *trans = 0.0;
    for (int i = 0; i < ns; i++) {
        double ti;
        Rgb ci = trace_surface(ctx, cnt, r, o, &p, &n, cosv, tnext, st[i].tx, &st[i].pc, level,
                               weight * st[i].w, media, skip_flags, &ti);
        col = rgb_add(col, rgb_scale(ci, st[i].w));
        *trans += st[i].w * ti;
    }
    return fog ? atmos_fog(s, r, h.t, col, trans) : col;
}
