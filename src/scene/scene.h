/* scene.h — scene stage: the scene model the parser builds and the renderer
 * reads.  Everything a scene owns lives in its arena and is freed at once;
 * pigments, finishes, textures and interiors are shared by pointer (the
 * parser copies one only when a later modifier changes it).
 *
 * Conventions: POV-Ray's left-handed coordinates, y up.  Transforms applied
 * to a CSG node at parse time are pushed down into its children, so every
 * primitive carries its complete object->world transform (NULL = identity)
 * and the renderer never walks transform stacks. */
#ifndef PT_SCENE_H
#define PT_SCENE_H

#include <stdbool.h>
#include <stddef.h>

#include "math/matrix.h"
#include "math/vec.h"
#include "scene/arena.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- rays and hits --------------------------------------------------- */

typedef struct Ray {
    Vec3 o, d; /* origin, direction (unit length for world rays) */
} Ray;

struct Object;

/* One intersection.  `t` is the ray parameter in the ray the caller passed
 * (transforms do not renormalise the direction, so t is the same in object
 * and world space).  `obj` is the primitive hit; `face` and `u`,`v` are
 * primitive-private detail for computing the normal of the winning hit. */
typedef struct Hit {
    double t;
    const struct Object *obj;
    int face;
    double u, v;
} Hit;

/* A growable list of hits; starts on the caller's stack buffer.  `skip`
 * holds the ray's visibility flags (OBJ_NO_IMAGE, OBJ_NO_REFLECTION,
 * OBJ_NO_SHADOW): union and merge leave out children that carry one, as
 * POV-Ray 3.7 does (0 after hitlist_init). */
typedef struct HitList {
    Hit *hits;
    int n, cap;
    bool heap; /* hits was malloc'd by hitlist_push */
    unsigned skip;
    /* The caller reads the hits in list order and stops at the first
     * whose leaf is OBJ_OPAQUE (a shadow feeler), so an object may end its
     * list there (false after hitlist_init). */
    bool stop_opaque;
    /* The caller uses only the hit of least t (the first listed of equal
     * ones: bvh_nearest), so an object may leave out hits that are no
     * nearer than one it listed before them (false after hitlist_init). */
    bool nearest_only;
} HitList;

/* Inline, as push and free: every ray and every object test uses them
 * (2.5 % of a small scene's instructions were their calls). */
static inline void hitlist_init(HitList *l, Hit *buf, int cap)
{
    l->hits = buf;
    l->n = 0;
    l->cap = cap;
    l->heap = false;
    l->skip = 0;
    l->stop_opaque = false;
    l->nearest_only = false;
}
/* The slow paths of push and free (scene.c): a full list grows (onto the
 * heap), a heap list is freed. */
bool hitlist_grow_push(HitList *l, Hit h);
void hitlist_free_heap(HitList *l);
/* Append; false only if memory ran out (the hit is dropped). */
static inline bool hitlist_push(HitList *l, Hit h)
{
    if (l->n == l->cap)
        return hitlist_grow_push(l, h);
    l->hits[l->n++] = h;
    return true;
}
static inline void hitlist_free(HitList *l)
{
    if (l->heap) {
        hitlist_free_heap(l);
        return;
    }
    l->hits = NULL;
    l->n = l->cap = 0;
}

/* ---- bounding boxes ---------------------------------------------------- */

typedef struct BBox { Vec3 lo, hi; } BBox;

/* A box that contains everything (unbounded objects: plane, inverse). */
BBox bbox_infinite(void);
bool bbox_is_infinite(const BBox *b);
/* World box of an object-space box under transform t (NULL = identity). */
BBox bbox_transform(const BBox *b, const Transform *t);

/* ---- textures ----------------------------------------------------------- */

typedef enum PigmentKind {
    PIG_SOLID,   /* colour */
    PIG_CHECKER, /* sub[0], sub[1] alternate on the unit cube lattice */
    PIG_PATTERN, /* a pattern value in [0,1] looked up in a colour or pigment map */
    PIG_INLINE_RGB, /* not a pigment: the marker of compact textures (Texture) */
    PIG_IMAGE       /* image_map: the colour of an image (Pigment.image) */
} PigmentKind;

/* An image_map's image and how it is applied (src/render/imagemap.c).
 * px holds width*height*5 floats per pixel r g b filter transmit, linear
 * (the file's gamma decoded at parse time), row 0 the top of the image.
 * map_type 0 (planar): the image fills x, y in [0, 1]^2, repeated over the
 * plane unless `once` (outside it: transmit 1), looked up along -z;
 * 1 (spherical), 2 (cylindrical), 5 (torus) wrap it around the origin's
 * y axis first (imagemap.c).
 * interpolate 0: the nearest pixel, 2: bilinear between pixel centres,
 * 4: the 4 nearest pixel centres weighted by inverse squared distance
 * (both measured on POV-Ray 3.7, see imagemap.c).  Immutable; shared. */
enum {
    IMAGE_MAP_PLANAR = 0,
    IMAGE_MAP_SPHERICAL = 1,
    IMAGE_MAP_CYLINDRICAL = 2,
    IMAGE_MAP_TORUS = 5
};
typedef struct ImageMap {
    int width, height;
    const float *px;
    int map_type;
    int interpolate;
    bool once;
} ImageMap;

/* The pattern functions of PIG_PATTERN (src/render/pattern.c gives each
 * one's definition). */
typedef enum PatternKind {
    PAT_GRADIENT, PAT_MARBLE, PAT_WOOD, PAT_ONION, PAT_RADIAL, PAT_LEOPARD,
    PAT_SPIRAL1, PAT_BOZO, PAT_GRANITE, PAT_AGATE
} PatternKind;

/* How the pattern value is shaped before the map lookup. */
typedef enum WaveKind { WAVE_RAMP, WAVE_TRIANGLE, WAVE_SINE } WaveKind;

struct Pigment;

/* One entry of a colour map or pigment map: from value `at` on, the map
 * blends towards the next entry.  `pigment` NULL: a colour map entry. */
typedef struct MapEntry {
    double at;
    Colour colour;
    const struct Pigment *pigment;
} MapEntry;

/* A colour map or a pigment map: 1..BLEND_MAP_MAX entries, in the order
 * given (POV-Ray accepts values out of order; see pattern_map_colour).
 * Immutable once built; shared by pointer. */
#define BLEND_MAP_MAX 256
typedef struct BlendMap {
    int n;
    bool pigments; /* a pigment_map */
    const MapEntry *e;
} BlendMap;

/* Turbulence of a pattern or a fog: the point is moved by `amount` times
 * a sum of `octaves` noise vectors, the i-th at lambda^i times the
 * frequency and omega^i times the weight of the first. */
typedef struct Turbulence {
    Vec3 amount; /* zero: none */
    int octaves; /* default 6 */
    double omega, lambda; /* defaults 0.5, 2 */
} Turbulence;

/* A solid pigment is stored without the fields after `trans` (a scene of
 * a million spheres with a colour each holds a million of them):
 * pigment_bytes() says how much of a Pigment is there, and only those
 * bytes may be read or copied.  The renderer reads kind, colour and trans
 * of a PIG_SOLID only. */
typedef struct Pigment {
    PigmentKind kind;
    Colour colour;            /* PIG_SOLID */
    const Transform *trans;   /* world -> pattern via trans->inv; NULL = identity */
    /* Not allocated for PIG_SOLID: */
    struct Pigment *sub[2];   /* PIG_CHECKER: the two pigments */
    /* PIG_PATTERN: */
    PatternKind pattern;
    Vec3 axis;                /* PAT_GRADIENT: unit direction */
    int arms;                 /* PAT_SPIRAL1 */
    bool uv_mapping;          /* evaluated at the hit's surface (u, v, 0) */
    const ImageMap *image;    /* PIG_IMAGE */
    double agate_turb;        /* PAT_AGATE: weight of its turbulence, default 1 */
    double frequency, phase;  /* value * frequency + phase, wrapped; defaults 1, 0 */
    WaveKind wave;
    const BlendMap *map;      /* NULL: the pattern's built-in map */
    Turbulence turb;
    const struct Finish *rgb_finish; /* PIG_INLINE_RGB: its compact textures' finish */
} Pigment;

#define PIGMENT_SOLID_BYTES offsetof(Pigment, sub)
static inline size_t pigment_bytes(const Pigment *p)
{
    return p->kind == PIG_SOLID ? PIGMENT_SOLID_BYTES : sizeof(Pigment);
}

typedef struct Finish {
    Rgb ambient;        /* default 0.1 */
    Rgb emission;       /* default 0 */
    double diffuse;     /* default 0.6 */
    double brilliance;  /* default 1 */
    double phong;       /* default 0 */
    double phong_size;  /* default 40 */
    double specular;    /* default 0 */
    double roughness;   /* default 0.05 */
    Rgb reflection;     /* reflection_max (the plain `reflection` value); default 0 */
    Rgb reflection_min; /* default = reflection when a single value is given */
    double reflection_falloff; /* default 1 */
    bool fresnel;       /* reflection { fresnel } */
    bool metallic;      /* metallic highlights */
    double metallic_amount;
    bool reflect_metallic;
    bool conserve_energy;
    double crand;       /* graininess: random darkening of diffuse light; default 0 */
} Finish;

typedef struct Interior {
    double ior; /* default 1.0 */
    /* Parsed and kept for the renderer (not used by it yet): */
    double fade_distance; /* default 0 (no fading) */
    double fade_power;    /* default 0 */
    Rgb fade_colour;      /* default black */
    double caustics;      /* default 0 */
    double dispersion;    /* default 1 (none) */
    int dispersion_samples; /* default 7 */
} Interior;

/* A texture, in one of two forms (texture_is_rgb() tells which):
 *  - general: pigment (NULL: pigment_default), finish (NULL: finish_default)
 *    and trans, applied to pigment lookups (NULL = identity);
 *  - compact, for the commonest per-object texture, a solid colour without
 *    filter or transmit (`pigment { rgb V }`, with any finish): the colour
 *    is `rgb`, and pigment points to a marker (kind PIG_INLINE_RGB, one per
 *    finish, shared) holding the finish.  No Pigment record, no transform
 *    (a solid colour is the same everywhere): 32 bytes where the general
 *    form and its solid pigment take 32 + 56, and a million-sphere loop
 *    with a colour each holds a million of them.
 * Read finish and trans only through texture_finish() / texture_trans()
 * (in the compact form their storage holds the colour). */
typedef struct Texture {
    const Pigment *pigment;
    union {
        struct {
            const struct Finish *finish;
            const Transform *trans;
        };      /* general form */
        Rgb rgb; /* compact form */
    };
} Texture;

/* Defaults as POV-Ray 3.7 gives them; shared, never modified. */
extern const Pigment pigment_default;   /* POV-Ray 3.7: solid black */
extern const Finish finish_default;
extern const Interior interior_default;
extern const Texture texture_default;

static inline bool texture_is_rgb(const Texture *t)
{
    return t->pigment && t->pigment->kind == PIG_INLINE_RGB;
}
/* Deepest nesting of pigments (checker in pigment_map in ...) that
 * pigment_opaque looks into; deeper ones count as not opaque (a slower
 * render or a refusal, never a wrong picture). */
#define PIGMENT_OPAQUE_DEPTH 16
/* Is every colour pigment p (NULL: pigment_default, black) can give free
 * of filter and transmit?  Maps blend their entries linearly, so entries
 * of zero filter and transmit give zero everywhere; a pattern without a
 * map uses its built-in one (render/pattern.c), and those are opaque
 * (tests/unit/test_pattern checks each).  Image maps may hold either: not
 * opaque. */
bool pigment_opaque(const Pigment *p);
/* Does texture t (NULL: texture_default) let no light through anywhere? */
bool texture_opaque(const Texture *t);
/* A texture's finish (never NULL). */
static inline const Finish *texture_finish(const Texture *t)
{
    const Finish *f = texture_is_rgb(t) ? t->pigment->rgb_finish : t->finish;
    return f ? f : &finish_default;
}
/* A texture's pigment transform (NULL in the compact form). */
static inline const Transform *texture_trans(const Texture *t)
{
    return texture_is_rgb(t) ? NULL : t->trans;
}
/* The compact texture of solid colour c whose finish is marker->rgb_finish. */
static inline Texture texture_rgb(const Pigment *marker, Rgb c)
{
    Texture t;
    t.pigment = marker;
    t.rgb = c;
    return t;
}

/* ---- objects ------------------------------------------------------------ */

struct Object;

/* The one object interface.  Each primitive kind and each CSG kind fills a
 * const ObjectClass.  The ray passed in is already in object space (the
 * generic layer in object.c applies obj->trans). */
typedef struct ObjectClass {
    const char *name;
    bool csg; /* a Csg node: transforms are pushed into its children */
    /* Append every intersection with t in (tmin, tmax) to `out`, any order.
     * Returns the number appended. */
    int (*intersect)(const struct Object *o, const Ray *r, double tmin,
                     double tmax, HitList *out);
    /* Is object-space point p inside (POV-Ray's inside test, used by CSG)? */
    bool (*inside)(const struct Object *o, Vec3 p);
    /* Unit-or-not outward normal at object-space point p of hit h. */
    Vec3 (*normal)(const struct Object *o, Vec3 p, const Hit *h);
    /* Object-space bounding box (bbox_infinite() if unbounded). */
    BBox (*bounds)(const struct Object *o);
    /* Optional (NULL: the box of bounds() under the transform's corners).
     * The world box under the object's transform t (non-NULL), when the
     * kind knows a tighter one (a sphere under any affine map is an
     * ellipsoid with an exact box). */
    BBox (*world_bounds)(const struct Object *o, const Transform *t);
    /* Optional (NULL for most kinds): once per render, before any bounds()
     * or intersect() call, finish what depends on the whole tree (CSG:
     * inherited textures, its children's world boxes). */
    void (*prepare)(struct Object *o);
    /* Bytes of the kind's struct (Object header first), for object_copy().
     * 0: the kind cannot be copied.  Data a kind points to must be
     * immutable after construction (it is shared between copies). */
    size_t size;
    /* Optional (NULL: o->texture everywhere).  For surfaces whose texture
     * varies over them (mesh triangles with their own textures): fill
     * tx[0..k) and weights w[0..k) summing to 1 for hit h, k at most
     * OBJ_HIT_TEXTURES, and return k; 0 means o->texture.  A returned
     * texture is defined in object space (the caller evaluates it at the
     * object-space point); a NULL entry stands for o->texture. */
    int (*hit_textures)(const struct Object *o, const Hit *h, const struct Texture **tx,
                        double *w);
    /* Optional (NULL: the kind has no surface coordinates, and uv_mapping
     * sees the world point's x and y, as POV-Ray 3.7 does for plane,
     * cylinder, cone, disc, triangle...: measured).  The surface (u, v) of
     * hit h at object-space point p, as POV-Ray 3.7 defines them for the
     * kind; called only for a hit whose texture uses uv_mapping. */
    void (*uv)(const struct Object *o, Vec3 p, const Hit *h, double uv[2]);
    /* Optional, with hit_textures (NULL: not known, and the object counts
     * as one that may let light through): every texture hit_textures can
     * return, n of them in *tx (NULL entries stand for o->texture); returns
     * n.  For the renderer's opacity test (render_mark_opaque). */
    int (*all_textures)(const struct Object *o, const struct Texture *const **tx);
} ObjectClass;

/* Most textures one hit blends (a mesh triangle with one per vertex). */
#define OBJ_HIT_TEXTURES 3

enum {
    OBJ_NO_SHADOW = 1u << 0,
    OBJ_INVERSE = 1u << 1, /* inside test inverted (CSG `inverse`, difference) */
    OBJ_HOLLOW = 1u << 2,
    OBJ_NO_IMAGE = 1u << 3,
    OBJ_NO_REFLECTION = 1u << 4,
    OBJ_DOUBLE_ILLUMINATE = 1u << 5,
    OBJ_NO_RADIOSITY = 1u << 6, /* invisible to radiosity sample rays */
    /* Set by the renderer before tracing (render_mark_opaque): no point
     * of the surface lets light through (zero filter and transmit).  Only
     * on primitives (a CSG node's crossings are its leaves'). */
    OBJ_OPAQUE = 1u << 7
};

/* Common header of every object; kinds embed it first.  40 bytes on LP64:
 * it is paid once per primitive (a million-sphere scene holds a million of
 * them), so it holds only what every object needs.  World boxes are not
 * kept here: object_world_box() computes one when asked (the BVH stores
 * its own float copy; a Csg node keeps its children's). */
typedef struct Object {
    const ObjectClass *cls;
    const Transform *trans;    /* object -> world; NULL = identity */
    const Texture *texture;    /* NULL: inherit / default */
    const Interior *interior;  /* NULL: default (ior 1) */
    unsigned flags;
    /* Set by the renderer before tracing, on the scene's top-level
     * objects: the slot of the object's kind in the per-thread test
     * counters (accel/bvh.h: bvh_count), in the padding after flags. */
    unsigned short stat_kind;
} Object;

/* Primitives (src/shapes/).  Each has a constructor that allocates in the
 * arena and returns the common header. */
typedef struct Sphere { Object base; Vec3 centre; double radius; } Sphere;
typedef struct Plane { Object base; Vec3 normal; double dist; } Plane; /* n.p = dist */
typedef struct Box { Object base; Vec3 lo, hi; } Box;

/* CSG (src/shapes/csg.c, later issue); children own their transforms. */
typedef enum CsgKind {
    CSG_UNION, CSG_INTERSECTION, CSG_DIFFERENCE, CSG_MERGE,
    /* Modifier nodes: children[0] is the object, children[1..n-1] the
     * clipped_by objects (hits kept only inside all of them) or the
     * bounded_by objects (a ray missing one of them skips the object). */
    CSG_CLIP, CSG_BOUND
} CsgKind;

/* What becomes of a bounded_by (a CSG_BOUND node): POV-Ray 3.7's
 * Remove_Bounds and Split_Unions, measured (scenes/bounded_by*.pov).  With
 * Remove_Bounds on (its default), the bounds of intersection, difference,
 * merge and quadric are kept, and those of a union unless Split_Unions is
 * on; on other shapes they are dropped when the object's world box holds
 * no more volume than the bounds' box (a cylinder of box volume 5.12 loses
 * a bounding box of volume 6, one of 6.48 keeps it).  In a scene of fewer
 * objects and lights than Bounding_Threshold (below which POV-Ray builds
 * no bounding tree; 1 unless set, and Debian's povray.ini sets 3) or with
 * Bounding=off, a top-level sphere, box, triangle, smooth_triangle or
 * plane loses its bounds whatever their size.  With Remove_Bounds off
 * every bound is kept. */
typedef enum CsgBoundRule {
    CSG_BOUND_KEEP,          /* a ray missing a bounding object skips the object */
    CSG_BOUND_DROP,          /* the node only passes rays to children[0] */
    CSG_BOUND_VOLUME,        /* decided by object_prepare() from the world boxes */
    CSG_BOUND_VOLUME_SIMPLE  /* the same, on one of the five shapes above */
} CsgBoundRule;
typedef struct Csg {
    Object base;
    CsgKind kind;
    Object **children;
    BBox *boxes; /* children's world boxes (n of them), filled by object_prepare() */
    int n;
    BBox bound; /* the node's world box, filled by object_prepare() */
    /* CSG_BOUND only: the parser's rule, and whether object_prepare()
     * dropped the bounds (then the node is a plain wrapper). */
    unsigned char bound_rule; /* CsgBoundRule */
    bool bound_dropped;
} Csg;

Object *sphere_new(Arena *a, Vec3 centre, double radius);
Object *plane_new(Arena *a, Vec3 normal, double dist);
Object *box_new(Arena *a, Vec3 corner1, Vec3 corner2);
/* A CSG node over n children (the array is copied into the arena). */
Object *csg_new(Arena *a, CsgKind kind, Object *const *children, int n);
/* Deep copy of an object (CSG children copied, primitive data shared);
 * NULL if out of memory or the kind has no ObjectClass.size. */
Object *object_copy(Arena *a, const Object *o);

/* Generic layer (src/scene/object.c; intersect and inside inline here,
 * as they are called for every object test): applies obj->trans around
 * the class methods.  Ray r is in world space. */
static inline int object_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                                   HitList *out)
{
    if (!o->trans)
        return o->cls->intersect(o, r, tmin, tmax, out);
    /* The direction is not renormalised, so t means the same in both spaces. */
    Ray lr = {matrix_point(&o->trans->inv, r->o), matrix_dir(&o->trans->inv, r->d)};
    return o->cls->intersect(o, &lr, tmin, tmax, out);
}
static inline bool object_inside(const Object *o, Vec3 world_p)
{
    if (o->trans)
        world_p = matrix_point(&o->trans->inv, world_p);
    bool in = o->cls->inside(o, world_p);
    return (o->flags & OBJ_INVERSE) ? !in : in;
}
/* World-space unit normal at the hit (not flipped toward the viewer). */
Vec3 object_normal(const Hit *h, Vec3 world_p);
/* Finish an object for rendering (call once after parsing, before any
 * bounds or intersection query): runs the kind's prepare method, which
 * for CSG passes textures down and records the children's boxes. */
void object_prepare(Object *o);
/* World bounds of a prepared object: its kind's box under its transform
 * (bbox_infinite() if unbounded). */
BBox object_world_box(const Object *o);

/* Apply a transform to an object (parser use): composes into o->trans,
 * pushing down into CSG children, and transforms the object's texture so
 * that it stays fixed to the object (copying shared data into arena `a`). */
void object_transform(Arena *a, Object *o, const Transform *t);

/* ---- lights, camera, globals ------------------------------------------- */

typedef enum LightKind { LIGHT_POINT, LIGHT_SPOT, LIGHT_PARALLEL } LightKind;

typedef struct Light {
    LightKind kind;
    Vec3 pos;
    Rgb colour;
    bool shadowless;
    double fade_distance; /* 0 = no fading */
    double fade_power;    /* default 0 (POV-Ray: no fading unless both set) */
    Vec3 point_at;        /* spot / parallel */
    /* LIGHT_SPOT cone, half-angles in degrees (POV-Ray defaults 30, 45, 0;
     * the parser sets them): full intensity inside spot_radius, none
     * beyond spot_falloff, times cos(angle)^spot_tightness. */
    double spot_radius, spot_falloff, spot_tightness;
    /* area_light: a grid of area_n1 x area_n2 point lights spread over
     * pos + s*area_axis1 + t*area_axis2, s, t in [-1/2, 1/2] (n = 1: the
     * centre line); area_n1 == 0 for a point source.  area_adaptive is the
     * level below which the grid is always subdivided (LIGHT_AREA_FULL when
     * `adaptive` is not given: every sample is taken). */
    Vec3 area_axis1, area_axis2;
    int area_n1, area_n2;
    int area_adaptive;
    bool area_jitter, area_circular, area_orient, area_illumination;
    bool media_interaction, media_attenuation; /* parsed; no media yet */
} Light;

/* Light.area_adaptive without `adaptive`: deeper than any grid can split. */
#define LIGHT_AREA_FULL 1000000

typedef enum CameraKind { CAM_PERSPECTIVE, CAM_ORTHOGRAPHIC } CameraKind;

/* The camera after POV-Ray's rules are applied (look_at, angle, sky...):
 * the ray through normalised screen coords (sx, sy) in [-0.5, 0.5], sy up,
 * is  d = direction + sx*right + sy*up  from location. */
typedef struct Camera {
    CameraKind kind;
    Vec3 location, direction, up, right;
} Camera;

/* global_settings { radiosity { } }: POV-Ray 3.7's diffuse interreflection
 * (manual 3.4.4.3; src/render/radiosity.c says how each item is used).
 * The parser fills the manual's defaults, then the items given. */
typedef struct Radiosity {
    int count;            /* sample rays per new value; default 35 */
    int count_pool;       /* directions drawn from (count's 2nd value); = count */
    int nearest_count;    /* values a pretrace lookup needs; default 5, max 20 */
    int recursion_limit;  /* bounces; default 2, max 20 */
    double error_bound;   /* default 1.8 */
    double low_error_factor; /* pretrace error_bound factor; default 0.5 */
    double gray_threshold;   /* default 0 */
    double minimum_reuse, maximum_reuse; /* fractions of the eye distance; .015, .2 */
    double brightness;    /* default 1 */
    double adc_bailout;   /* default 0.01 */
    double pretrace_start, pretrace_end; /* mosaic steps, fractions of the width; .08, .04 */
    double max_sample;    /* <= 0: no limit (default) */
    bool always_sample, normal, media, subsurface; /* default off */
} Radiosity;

typedef struct Globals {
    double assumed_gamma;  /* 0 = not given */
    int max_trace_level;   /* default 5 */
    double adc_bailout;    /* default 1/255 */
    Rgb ambient_light;     /* default 1 1 1 */
    double version;        /* #version in force at the end of parse (3.7 default) */
    /* Pre-3.7 opacity rule: the share of ambient + diffuse a surface keeps
     * is 1 - filter * max(r, g, b) - transmit instead of 1 - filter -
     * transmit.  Set at the end of parse when the scene's language version
     * (the last #version, else +MV, else the 3.62 POV-Ray 3.7 assumes of a
     * file without #version) rounds below 3.70 (measured, see trace.c). */
    bool legacy_opacity;
    const Radiosity *radiosity; /* NULL: no radiosity (ambient as given) */
} Globals;

/* sky_sphere: rays that miss every object see these pigments, evaluated
 * at the ray's direction (moved by trans->inv), layered like textures:
 * layer[n-1] on top, lower ones showing through its filter/transmit. */
typedef struct SkySphere {
    const Pigment **layer;
    int n;
    const Transform *trans; /* NULL = identity */
    Rgb emission;           /* multiplies the colour; default 1 1 1 */
} SkySphere;

/* fog: type 1 constant density; type 2 ground fog, density 1 up to height
 * offset along `up` and 1/(1 + ((h - offset)/alt)^2) above (measured). */
typedef struct Fog {
    int type;
    double distance;        /* the 1/e distance (0: the fog is off) */
    Colour colour;          /* filter and transmit as the manual describes */
    double offset, alt;
    Vec3 up;                /* unit; default y */
    Turbulence turb;
    double turb_depth;      /* default 0.5 */
    const Transform *trans; /* rotates `up` (NULL = identity) */
} Fog;

typedef struct Scene {
    Arena arena;
    Object **objects;
    int n_objects;
    Light *lights;
    int n_lights;
    Camera camera;
    Globals globals;
    Colour background;     /* default rgb 0 (POV-Ray 3.7: black, transmit 1 for alpha) */
    const SkySphere *sky;  /* NULL: none */
    const Fog *fogs;       /* n_fogs layers, applied in order */
    int n_fogs;
} Scene;

Scene *scene_new(void);
void scene_free(Scene *s);
/* Append (arena-backed growth). False on out-of-memory. */
bool scene_add_object(Scene *s, Object *o);
bool scene_add_light(Scene *s, const Light *l);

#ifdef __cplusplus
}
#endif
#endif /* PT_SCENE_H */
