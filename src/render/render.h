/* render.h — render stage: the tracer's internal interface, shared by the
 * camera, the shading and tracing code, the samplers and the thread driver.
 * Nothing here is public; the public entry point is pt_render(). */
#ifndef PT_RENDER_H
#define PT_RENDER_H

#include "povtrace.h"
#include "scene/scene.h"
#include "accel/bvh.h"
#include "render/radiosity.h"

/* Relative start of every secondary ray (reflected, refracted, shadow):
 * hits closer than RENDER_TMIN_REL * (max |coordinate| of the origin + the
 * length of the parent ray) are taken to be the surface the ray leaves.
 * That sum is the scale of the hit point's rounding error (a few ulps, some
 * 1e-15 of it); dividing by 1e-11 admits incidence angles down to about
 * 1e-4 rad, and the margin stays scale-free (a scene scaled by 10^k, or
 * seen from 1e9 away, renders the same).  1e-9 lost near-contact
 * reflections with the camera 1e9 away; 1e-11 and 1e-12 both match
 * POV-Ray on the conformance scenes. */
#define RENDER_TMIN_REL 1e-11

/* Deepest nesting of interiors tracked for refraction (objects inside
 * objects); deeper nesting is treated as the innermost tracked medium. */
#define RENDER_MAX_MEDIA 16

/* Lights with a shadow cache (the first ones of the scene). */
#define RENDER_SHADOW_CACHE 8

/* Per-thread counters, summed into PtStats at the end, and per-thread
 * caches.  Each thread's copy sits on its own cache lines (see Worker in
 * render.c).  shadow_last[i] is the object that last blocked light i
 * completely: the next feeler tests it first (neighbouring points are
 * usually shadowed by the same object, as POV-Ray's shadow cache finds). */
typedef struct RenderCounters {
    unsigned long long rays, shadow_rays, samples, shadow_cache_hits;
    BvhCounts bvh; /* intersection tests, by kind, and box tests */
    const Object *shadow_last[RENDER_SHADOW_CACHE];
    /* area.c: per light (the first RENDER_SHADOW_CACHE), the colour it
     * last brought unshadowed to a whole point and its grid's value for it
     * (the grid's combination of equal samples depends on the light only). */
    Rgb area_clear_in[RENDER_SHADOW_CACHE], area_clear_out[RENDER_SHADOW_CACHE];
    bool area_clear_have[RENDER_SHADOW_CACHE];
    /* Radiosity (NULL without): the values this thread's current job took,
     * and the bounce the ray being shaded belongs to (0: camera path). */
    RadLocal *rad;
    int rad_depth;
} RenderCounters;

/* The interiors a ray is travelling in, the current one last. */
typedef struct MediumStack {
    const Interior *in[RENDER_MAX_MEDIA];
    int n;
} MediumStack;

/* What the tracer needs, read-only during the render. */
typedef struct RenderCtx {
    const Scene *scene;
    const PtOptions *opt;
    int width, height;
    MediumStack camera_media; /* interiors containing the camera */
    Bvh bvh;                  /* over scene->objects, built by pt_render */
    bool fog_off;             /* the camera is inside a non-hollow object: POV-Ray
                                 then shows no fog (measured) */
    RadCache *rad;            /* radiosity's irradiance cache; NULL: none */
    /* Start of every camera ray (render_ray_tmin of its origin) when all
     * start at the camera's location (perspective); NAN: per ray. */
    double camera_tmin;
} RenderCtx;

/* A sample: linear rgb and alpha. */
typedef struct Sample { double r, g, b, a; } Sample;

/* POV-Ray's grey intensity.  A transmitted ray is traced only if both the
 * grey of the surface's (filter * pigment + transmit) and the ray's weight
 * times its largest channel exceed adc_bailout; the child's weight is the
 * latter.  Measured on a stack of rgbf <.5,.05,.05,.5> planes: the ray
 * behind the first plane stops at adc .0918 = .297*.25 + .589*.025 +
 * .114*.025, the next ones at .0625, .0156, .0039 (= .25^n); with
 * <.05,.5,.05> the first at .1575. */
static inline double render_grey(Rgb c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }

/* Camera ray through normalised screen coordinates (sx, sy), each in
 * [-0.5, 0.5], sy upwards; world direction is unit length. */
Ray render_camera_ray(const Camera *cam, double sx, double sy);

/* Trace the camera ray through image position (px, py) in pixels, (0,0)
 * being the top-left corner of the image and (0.5,0.5) the centre of pixel
 * (0,0); returns its colour (premultiplied) and alpha. */
Sample render_sample_at(const RenderCtx *ctx, RenderCounters *cnt, double px, double py);

/* Trace a ray from tmin on: returns the colour seen along it and sets *trans to the
 * fraction of the background that shows through (alpha = 1 - *trans).
 * `level` starts at 1 for camera rays, `weight` at 1; `media` are the
 * interiors the ray travels in; objects with any of skip_flags are
 * invisible to it (OBJ_NO_IMAGE for camera rays, OBJ_NO_REFLECTION for
 * reflected ones). */
Rgb render_trace(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                 int level, double weight, const MediumStack *media, unsigned skip_flags,
                 double *trans);
/* render_trace that also gives the ray parameter t of the first hit,
 * render_nearest's (infinite when the ray met nothing), saving a second
 * search for it. */
Rgb render_trace_hit(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                     int level, double weight, const MediumStack *media, unsigned skip_flags,
                     double *trans, double *thit);

/* Start (tmin) of a ray leaving point p that was reached by a parent ray of
 * length tparent: RENDER_TMIN_REL * (max |p_i| + tparent). */
double render_ray_tmin(Vec3 p, double tparent);

/* Nearest hit with t in (tmin, +inf) among objects without any of
 * skip_flags; false if none. */
bool render_nearest(const RenderCtx *ctx, RenderCounters *cnt, const Ray *r, double tmin,
                    unsigned skip_flags, Hit *out);

/* atmos.c: what a ray that misses every object sees in direction d (unit):
 * the sky_sphere layered over the background; premultiplied colour, and
 * *trans the fraction of an (alpha) background still showing. */
Rgb atmos_background(const Scene *s, Vec3 d, double *trans);

/* atmos.c: the scene's fogs over a ray segment from r->o of length t
 * (INFINITY for a ray that missed) applied to the colour col seen at its
 * end (*trans as render_trace returns it, updated). */
Rgb atmos_fog(const Scene *s, const Ray *r, double t, Rgb col, double *trans);

/* Colour of the pigment of object o at world point p (filter, transmit). */
Colour render_pigment_at(const Object *o, Vec3 p);
/* Colour of texture tx's pigment at point p (in the texture's space). */
Colour render_texture_pigment(const Texture *tx, Vec3 p);

/* Does texture tx use uv_mapping (texture { uv_mapping } is kept on its
 * pigment by the parser)? */
bool render_texture_uses_uv(const Texture *tx);
/* The surface point (u, v, 0) of hit h at world point p (ObjectClass.uv,
 * or POV-Ray's fallback for kinds without one: (p.x, p.y, 0)). */
Vec3 render_hit_uv(const Hit *h, Vec3 p);

/* One of the textures a hit shows: the texture (never NULL), its pigment
 * colour at the hit and its weight. */
typedef struct SurfaceTex {
    const Texture *tx;
    Colour pc;
    double w;
} SurfaceTex;

/* The textures at hit h, world point p: 1 to OBJ_HIT_TEXTURES entries
 * (more than one where the object blends textures, ObjectClass.hit_textures),
 * weights summing to 1.  Returns the count. */
int render_hit_surface(const Hit *h, Vec3 p, SurfaceTex *out);

/* Light reaching world point *p from light l through the scene, filtered
 * by transparent objects (shadow feeler); zero if blocked.  `*ldir` and
 * `ldist` are the unit direction to the light and the distance (INFINITY
 * for a parallel light).  The vectors by address: once per light and
 * shaded point, and a Vec3 by value is copied through the stack. */
Rgb render_light_arriving(const RenderCtx *ctx, RenderCounters *cnt, const Light *l, const Vec3 *p,
                          const Vec3 *ldir, double ldist, double tmin);

/* Set or clear OBJ_OPAQUE on o and, for CSG, on its children (once per
 * render, after object_prepare; never set on a CSG node itself, whose
 * crossings are its leaves'): set where every pigment the object can
 * show has zero filter and transmit everywhere (solid colours, checkers
 * and maps of such), so a shadow feeler crossing it needs no pigment
 * lookup.  Image maps count as not opaque; so does a kind with textures
 * of its own (hit_textures) unless it lists them all (all_textures) and
 * every one is opaque. */
void render_mark_opaque(Object *o);

/* Light lc after the shadow feeler from p along unit dir over distance
 * dist (INFINITY: unbounded) through the objects in the way: those of
 * objs (NULL: the whole scene, ctx->bvh; else a part that holds every
 * object the feeler can cross, as bvh_shaft_list makes). */
Rgb render_shadow_filter(const RenderCtx *ctx, RenderCounters *cnt, const Bvh *objs, const Light *l,
                         Vec3 p, Vec3 dir, double dist, double tmin, Rgb lc);

/* Area light l's share of lc reaching p: POV-Ray's adaptive average of
 * the shadow feelers to its sample grid (area.c). */
Rgb render_area_shadow(const RenderCtx *ctx, RenderCounters *cnt, const Light *l, Vec3 p,
                       double tmin, Rgb lc);

/* POV-Ray's combination of an n1 x n2 grid of samples (see area.c):
 * sample(data, u, v) gives sample (u, v), called at most once per sample
 * (unless memory for the cache runs out). */
typedef Rgb (*RenderAreaSampler)(void *data, int u, int v);
Rgb render_area_combine(int n1, int n2, int adaptive, RenderAreaSampler sample, void *data);

/* Position of sample (u, v) of area light l's grid, u in [0, area_n1),
 * offset by (ju, jv) grid steps (jitter; 0 for the plain grid).  `axis1`
 * and `axis2` are the light's axes as seen from the point lit (the
 * light's own unless it is oriented). */
Vec3 render_area_sample_pos(const Light *l, Vec3 axis1, Vec3 axis2, double u, double v);

/* Direction (unit) and distance from p to light l.  Inline: once per
 * light and shaded point (the call passed p on the stack). */
static inline void render_light_vector(const Light *l, Vec3 p, Vec3 *ldir, double *ldist)
{
    if (l->kind == LIGHT_PARALLEL) {
        /* Light travels from pos towards point_at everywhere. */
        *ldir = v3_norm(v3_sub(l->pos, l->point_at));
        *ldist = INFINITY;
        return;
    }
    Vec3 v = v3_sub(l->pos, p);
    *ldist = v3_len(v);
    *ldir = *ldist > 0 ? v3_scale(v, 1.0 / *ldist) : v3(0, 1, 0);
}

/* POV-Ray's empirical Fresnel-like weight used by metallic highlights and
 * metallic reflection: 0 at normal incidence, 1 at grazing; cosang is the
 * cosine of the angle to the normal. */
double render_metallic_fresnel(double cosang);

/* Sampling passes over one row y, columns [x0, x1) (sample.c). */
double sample_diff(const Sample *a, const Sample *b, double inv_gamma);
/* The same test in two steps, for samples compared more than once: the
 * channels as the threshold test sees them (clipped, ^inv_gamma), then
 * their difference; sample_aa_diff(map(a), map(b)) == sample_diff(a, b). */
void sample_aa_map(const Sample *s, double inv_gamma, double out[3]);
static inline double sample_aa_diff(const double a[3], const double b[3])
{
    return fabs(a[0] - b[0]) + fabs(a[1] - b[1]) + fabs(a[2] - b[2]);
}
void sample_row_plain(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                      float *rgba);
/* Centre samples of row y into row[x0..x1). */
void sample_row_centres(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                        Sample *row);
/* Method 1 supersampled value of pixel (x, y) with centre sample c. */
Sample sample_pixel_grid(const RenderCtx *ctx, RenderCounters *cnt, int x, int y, Sample c);
/* Store s as pixel (x, y) of a w-wide RGBA float buffer. */
void sample_put(float *rgba, int w, int x, int y, Sample s);
/* Corner samples (x, y) for x in [x0, x1] into row[]. */
void sample_row_corners(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                        Sample *row);
/* Method 2 output for row y from the (width+1)-strided corner samples. */
void sample_row_method2(const RenderCtx *ctx, RenderCounters *cnt, int y, int x0, int x1,
                        const Sample *corners, float *rgba);

/* Colour `col` after `dist` through interior `in` (its fade_distance,
 * fade_power and fade_colour; unchanged when fading is off).  trace.c. */
Rgb render_interior_fade(const Interior *in, double dist, Rgb col);

#endif /* PT_RENDER_H */
