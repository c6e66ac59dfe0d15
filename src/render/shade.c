/* shade.c — render stage: what a surface point receives: pigment lookup,
 * light direction and fading, shadow feelers through transparent objects,
 * and the metallic Fresnel weight. */
#include "render/render.h"
#include "render/pattern.h"

#include <float.h>


Colour render_texture_pigment(const Texture *tx, Vec3 p)
{
    if (texture_is_rgb(tx))
        return colour(tx->rgb.r, tx->rgb.g, tx->rgb.b, 0.0, 0.0);
    const Pigment *pg = tx->pigment ? tx->pigment : &pigment_default;
    if (pg->kind == PIG_SOLID && !pg->trans)
        return pg->colour;
    if (tx->trans)
        p = matrix_point(&tx->trans->inv, p);
    return pattern_pigment_eval(pg, p);
}

Colour render_pigment_at(const Object *o, Vec3 p)
{
    return render_texture_pigment(o->texture ? o->texture : &texture_default, p);
}

bool render_texture_uses_uv(const Texture *tx)
{
    const Pigment *pg = tx->pigment;
    return pg && (pg->kind == PIG_CHECKER || pg->kind == PIG_PATTERN || pg->kind == PIG_IMAGE) &&
           pg->uv_mapping;
}

Vec3 render_hit_uv(const Hit *h, Vec3 p)
{
    const Object *o = h->obj;
    if (!o->cls->uv)
        return v3(p.x, p.y, 0.0); /* POV-Ray 3.7's fallback: the world x, y */
    Vec3 lp = o->trans ? matrix_point(&o->trans->inv, p) : p;
    double uv[2];
    o->cls->uv(o, lp, h, uv);
    return v3(uv[0], uv[1], 0.0);
}

/* The pigment colour of texture t at the hit: at the surface point (u, v,
 * 0) when t uses uv_mapping (computed once per hit, in *uv, *have_uv),
 * else at p. */
static Colour hit_pigment(const Texture *t, const Hit *h, Vec3 world_p, Vec3 p, Vec3 *uv,
                          bool *have_uv)
{
    if (!render_texture_uses_uv(t))
        return render_texture_pigment(t, p);
    if (!*have_uv) {
        *uv = render_hit_uv(h, world_p);
        *have_uv = true;
    }
    return pattern_pigment_eval(t->pigment, *uv);
}

int render_hit_surface(const Hit *h, Vec3 p, SurfaceTex *out)
{
    const Object *o = h->obj;
    const Texture *own = o->texture ? o->texture : &texture_default;
    const Texture *tx[OBJ_HIT_TEXTURES];
    double w[OBJ_HIT_TEXTURES];
    Vec3 uv = v3(0, 0, 0);
    bool have_uv = false;
    int k = o->cls->hit_textures ? o->cls->hit_textures(o, h, tx, w) : 0;
    if (k <= 0) {
        out[0] = (SurfaceTex){own, hit_pigment(own, h, p, p, &uv, &have_uv), 1.0};
        return 1;
    }
    /* Textures of the hook live in object space. */
    Vec3 lp = o->trans ? matrix_point(&o->trans->inv, p) : p;
    for (int i = 0; i < k; i++) {
        const Texture *t = tx[i] ? tx[i] : own;
        out[i] = (SurfaceTex){t, hit_pigment(t, h, p, tx[i] ? lp : p, &uv, &have_uv), w[i]};
    }
    return k;
}

/* Spotlight multiplier for light leaving towards -ldir: with c the cosine
 * of the angle to the axis, t = (c - cos falloff)/(cos radius - cos falloff)
 * clamped to [0,1], the factor is (3t^2 - 2t^3) * c^tightness.  Fitted on
 * POV-Ray 3.7 (radius 10, falloff 40, tightness 0 and 10: ~50 angles from
 * 1 to 50 degrees agree to 1e-4). */
static double spot_factor(const Light *l, Vec3 ldir)
{
    Vec3 axis = v3_norm(v3_sub(l->point_at, l->pos));
    double c = -v3_dot(ldir, axis);
    double cr = cos(l->spot_radius * (M_PI / 180.0));
    double cf = cos(l->spot_falloff * (M_PI / 180.0));
    double k;
    if (c >= cr)
        k = 1.0;
    else if (c <= cf)
        k = 0.0;
    else {
        double t = (c - cf) / (cr - cf);
        k = t * t * (3.0 - 2.0 * t);
    }
    if (k > 0.0 && l->spot_tightness != 0.0)
        k *= pow(c > 0.0 ? c : 0.0, l->spot_tightness);
    return k;
}

void render_mark_opaque(Object *o)
{
    bool opaque = texture_opaque(o->texture);
    if (opaque && o->cls->hit_textures) {
        /* Textures of its own (mesh triangles): all of them opaque. */
        const Texture *const *all = NULL;
        int n = o->cls->all_textures ? o->cls->all_textures(o, &all) : -1;
        opaque = n >= 0;
        for (int i = 0; i < n && opaque; i++)
            opaque = !all[i] || texture_opaque(all[i]);
    }
    /* A CSG node's crossings are its leaves': the flag goes on those. */
    if (opaque && !o->cls->csg)
        o->flags |= OBJ_OPAQUE;
    else
        o->flags &= ~OBJ_OPAQUE;
    if (o->cls->csg) {
        Csg *c = (Csg *)o;
        for (int i = 0; i < c->n; i++)
            render_mark_opaque(c->children[i]);
    }
}

/* State of one shadow feeler while the BVH hands it objects. */
typedef struct Feeler {
    const Ray *r;
    double tmin, tmax;
    Rgb lc;
    HitList hl;
    BvhCounts *counts;
    const Object **blocker; /* the light's shadow cache slot, or NULL */
} Feeler;

/* Most crossings of one object whose inside stretches fade a feeler. */
#define FEELER_FADE_HITS 16

/* The fading of the object's interior over the stretches of the feeler
 * inside it, each stretch on its own, from a crossing that enters to the
 * next: POV-Ray 3.7 fades shadows too (measured: light through 0.5 of an
 * interior of fade_distance .25, fade_power 1 arrives at 1/3), but not
 * along the stretch a feeler starts inside, before its first crossing
 * (scenes/interior_fade: 14.6 % of pixels off POV-Ray with that stretch
 * faded, 0.3 % without).  The light is taken to lie outside: an odd
 * number of crossings means the feeler starts inside. */
static void feeler_fade(Feeler *f)
{
    int n = f->hl.n;
    if (n < 2 || n > FEELER_FADE_HITS)
        return;
    const Object *o = f->hl.hits[0].obj;
    const Interior *in = o->interior;
    if (!in || !(in->fade_distance > 0.0 && in->fade_power > 0.0))
        return;
    double t[FEELER_FADE_HITS];
    for (int k = 0; k < n; k++) {
        double v = f->hl.hits[k].t;
        int j = k;
        while (j > 0 && t[j - 1] > v) {
            t[j] = t[j - 1];
            j--;
        }
        t[j] = v;
    }
    double len = v3_len(f->r->d);
    for (int k = n % 2; k + 1 < n; k += 2)
        f->lc = render_interior_fade(in, (t[k + 1] - t[k]) * len, f->lc);
}

/* BVH visitor: filter the light by every crossing of object o; true (stop)
 * once nothing gets through. */
static bool feeler_visit(void *vf, const Object *o)
{
    Feeler *f = vf;
    f->hl.n = 0;
    bvh_count(f->counts, o, object_intersect(o, f->r, f->tmin, f->tmax, &f->hl));
    for (int k = 0; k < f->hl.n; k++) {
        const Hit *h = &f->hl.hits[k];
        /* An OBJ_OPAQUE surface stops the light whatever its pigment is
         * at the crossing: no lookup. */
        bool opaque = (h->obj->flags & OBJ_OPAQUE) != 0;
        Rgb pass = rgb(0, 0, 0);
        if (!opaque) {
            Vec3 q = v3_madd(f->r->o, f->r->d, h->t);
            SurfaceTex st[OBJ_HIT_TEXTURES];
            int ns = render_hit_surface(h, q, st);
            /* Several textures (a mesh triangle's per-vertex ones): the
             * weighted mean of their filters, as each is shaded on its own. */
            opaque = true;
            for (int i = 0; i < ns; i++) {
                Colour c = st[i].pc;
                if (c.f != 0.0 || c.t != 0.0)
                    opaque = false;
                pass = rgb_add(pass, rgb_scale(rgb(c.f * c.r + c.t, c.f * c.g + c.t,
                                                   c.f * c.b + c.t), st[i].w));
            }
        }
        if (opaque) {
            f->lc = rgb(0, 0, 0);
            if (f->blocker)
                *f->blocker = o;
            return true;
        }
        f->lc = rgb_mul(f->lc, pass);
        if (rgb_max(f->lc) <= 0.0)
            return true;
    }
    feeler_fade(f);
    return false;
}

/* Inlined even where the compiler would rather call: the body of
 * render_shadow_filter in render_light_arriving, so that the one feeler of
 * a point light does not pass its point, direction and colour (72 bytes)
 * through the stack twice more. */
#if defined(__GNUC__)
#define SHADE_INLINE static inline __attribute__((always_inline))
#else
#define SHADE_INLINE static inline
#endif

/* The shadow feeler collects every crossing of the segment (p, p + dist
 * dir) and multiplies the light by (filter * pigment + transmit) of each
 * surface crossed, as POV-Ray 3.7 does (measured: a plane of rgbft
 * <.7,.5,.3,.2,.3> passes .44 .40 .36 of the light).  An opaque crossing
 * ends the search (the BVH's any-hit traversal stops there).
 * render_shadow_filter, with p and dir by address. */
SHADE_INLINE Rgb shadow_feeler(const RenderCtx *ctx, RenderCounters *cnt, const Bvh *objs,
                               const Light *l, const Vec3 *p, const Vec3 *dir, double dist,
                               double tmin, Rgb lc)
{
    cnt->shadow_rays++;
    Ray r = {*p, *dir};
    Hit buf[16];
    Feeler f = {.r = &r, .tmin = tmin, .tmax = isfinite(dist) ? dist : DBL_MAX, .lc = lc,
                .counts = &cnt->bvh};
    hitlist_init(&f.hl, buf, 16);
    f.hl.skip = OBJ_NO_SHADOW; /* union/merge children with no_shadow (csg.c) */
    f.hl.stop_opaque = true;   /* feeler_visit stops at the first opaque crossing */
    ptrdiff_t li = l - ctx->scene->lights;
    if (li >= 0 && li < RENDER_SHADOW_CACHE) {
        /* An opaque crossing of the cached blocker settles it: the product
         * over all crossings is then 0 whatever the others are, so the
         * cache changes only the time, never the result. */
        f.blocker = &cnt->shadow_last[li];
        const Object *o = *f.blocker;
        if (o && !(o->flags & OBJ_NO_SHADOW)) {
            Feeler probe = f;
            if (feeler_visit(&probe, o) && probe.lc.r == 0.0 && probe.lc.g == 0.0 &&
                probe.lc.b == 0.0 && *f.blocker == o) {
                cnt->shadow_cache_hits++;
                f.hl = probe.hl;
                hitlist_free(&f.hl);
                return rgb(0, 0, 0);
            }
            f.hl = probe.hl;
        }
    }
    /* A feeler nothing stopped empties the cache slot: the next point is
     * most likely lit too, and a probe of the old blocker would be wasted
     * (showcase: 237,411 probes for 11,342 cache hits, 9 % of the render,
     * with the slot kept). */
    if (!bvh_segment(objs ? objs : &ctx->bvh, &r, f.tmin, f.tmax, OBJ_NO_SHADOW, feeler_visit, &f,
                     &cnt->bvh) &&
        f.blocker)
        *f.blocker = NULL;
    hitlist_free(&f.hl);
    return f.lc;
}

Rgb render_shadow_filter(const RenderCtx *ctx, RenderCounters *cnt, const Bvh *objs, const Light *l,
                         Vec3 p, Vec3 dir, double dist, double tmin, Rgb lc)
{
    return shadow_feeler(ctx, cnt, objs, l, &p, &dir, dist, tmin, lc);
}

/* Fading and the spotlight cone are taken once, towards the light's
 * centre; an area light then averages its samples' feelers
 * (render_area_shadow), any other light sends one feeler. */
Rgb render_light_arriving(const RenderCtx *ctx, RenderCounters *cnt, const Light *l, const Vec3 *pp,
                          const Vec3 *ldirp, double ldist, double tmin)
{
    Vec3 p = *pp, ldir = *ldirp;
    Rgb lc = l->colour;
    if (l->fade_distance > 0.0) {
        /* POV-Ray: attenuation 2 / (1 + (d / fade_distance)^fade_power);
         * for a parallel light d is the distance to the plane through the
         * location perpendicular to the light (measured: scenes/
         * light_parallel.pov matches to 2e-5, the distance to the location
         * puts 55 % of its pixels off). */
        double d = isfinite(ldist) ? ldist : fabs(v3_dot(v3_sub(l->pos, p), ldir));
        lc = rgb_scale(lc, 2.0 / (1.0 + pow(d / l->fade_distance, l->fade_power)));
    }
    if (l->kind == LIGHT_SPOT) {
        double k = spot_factor(l, ldir);
        if (k <= 0.0)
            return rgb(0, 0, 0);
        lc = rgb_scale(lc, k);
    }
    if (l->shadowless)
        return lc;
    if (l->area_n1 > 0 && (l->area_n1 > 1 || l->area_n2 > 1))
        return render_area_shadow(ctx, cnt, l, p, tmin, lc);
    return shadow_feeler(ctx, cnt, NULL, l, pp, ldirp, ldist, tmin, lc);
}

/* Empirical Fresnel-like curve F(x) = A/(x - B)^2 - C of the normalised
 * angle x = angle/(pi/2).  A and C follow from F(0) = 0 and F(1) = 1; the
 * pole B = 1.12 was fitted to POV-Ray 3.7's metallic highlights, whose colour
 * is light * (1 + metallic (1 - F(N.L)) (pigment - 1)): seven pixels of a
 * lit plane (F from .0039 to .079) agree to 1e-3. */
#define METALLIC_POLE 1.12

double render_metallic_fresnel(double cosang)
{
    if (cosang > 1.0)
        cosang = 1.0;
    if (cosang < -1.0)
        cosang = -1.0;
    double x = fabs(acos(cosang)) / (M_PI / 2.0);
    const double b = METALLIC_POLE;
    const double a = 1.0 / (1.0 / ((1.0 - b) * (1.0 - b)) - 1.0 / (b * b));
    const double c = a / (b * b);
    double f = a / ((x - b) * (x - b)) - c;
    return f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
}
