/* radiosity.h — render stage: POV-Ray 3.7's radiosity (diffuse
 * interreflection) as an irradiance cache, internal to the renderer.
 * The driver (render.c) creates the cache, runs the pretrace passes and
 * brackets every job with radiosity_job_begin/end; the shading (trace.c)
 * asks radiosity_irradiance for the light arriving at a point. */
#ifndef PT_RENDER_RADIOSITY_H
#define PT_RENDER_RADIOSITY_H

#include "scene/scene.h"

struct RenderCtx;
struct RenderCounters;

/* One cached irradiance value: position, unit normal, the irradiance (the
 * mean of the sample rays' colours), its validity radius (the harmonic
 * mean distance of the sample rays' hits, clamped by minimum_reuse and
 * maximum_reuse) and the bounce it was taken at (0: seen from the camera
 * path). */
typedef struct RadEntry {
    Vec3 p, n;
    Rgb e;
    double r;
    int depth;
} RadEntry;

typedef struct RadCache RadCache;
/* Entries a job took, visible to that job only until the pass ends. */
typedef struct RadLocal RadLocal;

/* i-th of n cosine-weighted directions over the hemisphere around +z
 * (unit; z > 0): Malley's method (uniform points on the unit disc lifted
 * to the hemisphere) on a golden-angle spiral, so that any n gives an
 * evenly spread, deterministic set. */
Vec3 radiosity_direction(int i, int n);

/* Ward's reuse weight of entry e at point p, unit normal n, under error
 * bound a (Ward, Rubinstein & Clear, "A Ray Tracing Solution for Diffuse
 * Interreflection", SIGGRAPH 1988): with the error estimate
 *   eps = |p - e.p| / e.r + sqrt(1 - n.e.n)
 * the weight is 1/eps - 1/a for eps < a (falling to 0 at the bound), 0
 * otherwise, and 0 when e lies in front of p (Ward's test: e's sample
 * hemisphere does not see what p's sees). */
double radiosity_weight(const RadEntry *e, Vec3 p, Vec3 n, double a);

/* An empty cache for scene s (its radiosity settings and camera); NULL if
 * the scene has no radiosity or memory ran out (*nomem says which). */
RadCache *radiosity_new(const Scene *s, bool *nomem);
void radiosity_free(RadCache *c);
/* Per-thread job storage (NULL: out of memory). */
RadLocal *radiosity_local_new(void);
void radiosity_local_free(RadLocal *l);
/* Appends e to the job's entries (radiosity_irradiance does this for each
 * value it traces; tests fill caches with it).  False if memory ran out
 * (then also remembered for radiosity_job_end) or e->depth < 0. */
bool radiosity_local_add(RadLocal *l, const RadEntry *e);

/* Pretrace mosaic steps in pixels for an image w wide: fills step[] (at
 * most max of them, largest first) and returns the count. */
int radiosity_pretrace_steps(const Radiosity *r, int w, double *step, int max);

/* Start a pass of `jobs` jobs (pretrace: lookups use the reduced error
 * bound and need nearest_count values; final: any value within the bound
 * is used), rebuilding the lookup grids for the entries and the bound.
 * False on out-of-memory. */
bool radiosity_pass_begin(RadCache *c, int jobs, bool pretrace);
/* Per job, on the thread running it: forget the local entries, and at
 * its end hand them to job slot j (pretrace) or drop them (final).
 * False only if memory ran out (the job's new entries are then lost, the
 * image stays deterministic only if this never happens). */
void radiosity_job_begin(RadLocal *l);
bool radiosity_job_end(RadCache *c, RadLocal *l, int j);
/* End a pass: the jobs' entries are added in job order, so the cache
 * never depends on the thread count.  False on out-of-memory. */
bool radiosity_pass_end(RadCache *c);
/* Entries in the cache (statistics, tests). */
int radiosity_count(const RadCache *c);

/* Adds to *sum and *wsum weight * irradiance and the weight of every
 * entry of bounce `depth` with a positive weight at (p, n) under bound a
 * (radiosity_weight): first the cache's, in the order of its lookup grid
 * (level, then the 2 x 2 x 2 cells nearest p, then cache order: the
 * rounding of the sums, and so the images, are those of that order),
 * then the job's own in the order taken.  Returns their number.  l's
 * scratch may grow (out of memory: l->nomem, some entries missed).  Any a
 * is served; the bound of the pass under way is the fast one. */
int radiosity_lookup(const RadCache *c, RadLocal *l, Vec3 p, Vec3 n, int depth, double a, Rgb *sum,
                     double *wsum);

/* The irradiance arriving at world point p with unit normal n (facing the
 * side the ray came from): interpolated from the cache, or a new value
 * traced from there.  tmin: start of rays leaving p; level: the trace
 * level of the ray that hit p. */
Rgb radiosity_irradiance(const struct RenderCtx *ctx, struct RenderCounters *cnt, Vec3 p,
                         Vec3 n, double tmin, int level);

#endif /* PT_RENDER_RADIOSITY_H */
