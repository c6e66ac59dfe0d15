/* scene.c — scene stage: scene lifetime, hit lists, bounding boxes and the
 * POV-Ray 3.7 defaults for textures. */
#include "scene/scene.h"

#include <float.h>
#include <string.h>

#include "util/alloc.h"

const Pigment pigment_default = {.kind = PIG_SOLID, .colour = {0, 0, 0, 0, 0}};

const Finish finish_default = {
    .ambient = {0.1, 0.1, 0.1},
    .diffuse = 0.6,
    .brilliance = 1.0,
    .phong = 0.0,
    .phong_size = 40.0,
    .specular = 0.0,
    .roughness = 0.05,
    .reflection_falloff = 1.0,
};

const Interior interior_default = {.ior = 1.0};

const Texture texture_default = {.pigment = &pigment_default, .finish = &finish_default};

bool hitlist_grow_push(HitList *l, Hit h)
{
    int ncap = l->cap ? l->cap * 2 : 16;
    Hit *nh;
    if (l->heap) {
        nh = pt_realloc(l->hits, (size_t)ncap * sizeof *nh);
    } else {
        nh = pt_malloc((size_t)ncap * sizeof *nh);
        if (nh && l->n)
            memcpy(nh, l->hits, (size_t)l->n * sizeof *nh);
    }
    if (!nh)
        return false;
    l->hits = nh;
    l->cap = ncap;
    l->heap = true;
    l->hits[l->n++] = h;
    return true;
}

void hitlist_free_heap(HitList *l)
{
    pt_free(l->hits);
    l->hits = NULL;
    l->n = l->cap = 0;
    l->heap = false;
}

BBox bbox_infinite(void)
{
    BBox b = {{-DBL_MAX, -DBL_MAX, -DBL_MAX}, {DBL_MAX, DBL_MAX, DBL_MAX}};
    return b;
}

bool bbox_is_infinite(const BBox *b)
{
    return b->lo.x <= -DBL_MAX || b->lo.y <= -DBL_MAX || b->lo.z <= -DBL_MAX ||
           b->hi.x >= DBL_MAX || b->hi.y >= DBL_MAX || b->hi.z >= DBL_MAX;
}

BBox bbox_transform(const BBox *b, const Transform *t)
{
    if (!t || bbox_is_infinite(b))
        return *b;
    BBox r = {{DBL_MAX, DBL_MAX, DBL_MAX}, {-DBL_MAX, -DBL_MAX, -DBL_MAX}};
    for (int i = 0; i < 8; i++) {
        Vec3 c = v3(i & 1 ? b->hi.x : b->lo.x, i & 2 ? b->hi.y : b->lo.y,
                    i & 4 ? b->hi.z : b->lo.z);
        Vec3 w = matrix_point(&t->fwd, c);
        r.lo = v3_min(r.lo, w);
        r.hi = v3_max(r.hi, w);
    }
    return r;
}

Scene *scene_new(void)
{
    Scene *s = pt_calloc(1, sizeof *s);
    if (!s)
        return NULL;
    arena_init(&s->arena);
    s->globals.assumed_gamma = 0.0;
    s->globals.max_trace_level = 5;
    s->globals.adc_bailout = 1.0 / 255.0;
    s->globals.ambient_light = rgb(1, 1, 1);
    s->globals.version = 3.7;
    s->background = colour(0, 0, 0, 0, 1);
    /* POV-Ray's default camera. */
    s->camera.kind = CAM_PERSPECTIVE;
    s->camera.location = v3(0, 0, 0);
    s->camera.direction = v3(0, 0, 1);
    s->camera.up = v3(0, 1, 0);
    s->camera.right = v3(1.33, 0, 0);
    return s;
}

void scene_free(Scene *s)
{
    if (!s)
        return;
    pt_free(s->objects);
    pt_free(s->lights);
    arena_free(&s->arena);
    pt_free(s);
}

/* Grow a malloc'd array by doubling; capacity is implied by n (powers of 2). */
static bool grow(void **arr, int n, size_t elem)
{
    if (n == 0 || (n & (n - 1)) == 0) {
        int cap = n ? n * 2 : 8;
        if (n && n < 8)
            return true; /* still inside the first 8 */
        void *p = pt_realloc(*arr, (size_t)cap * elem);
        if (!p)
            return false;
        /* The new half is filled next: huge pages for it (the object
         * array of the 1M-sphere loop was half its page faults). */
        pt_advise_huge((char *)p + (size_t)n * elem, (size_t)(cap - n) * elem);
        *arr = p;
    }
    return true;
}

bool scene_add_object(Scene *s, Object *o)
{
    if (!grow((void **)&s->objects, s->n_objects, sizeof *s->objects))
        return false;
    s->objects[s->n_objects++] = o;
    return true;
}

bool scene_add_light(Scene *s, const Light *l)
{
    if (!grow((void **)&s->lights, s->n_lights, sizeof *s->lights))
        return false;
    s->lights[s->n_lights++] = *l;
    return true;
}

static bool pigment_opaque_at(const Pigment *p, int depth)
{
    if (!p)
        return true;
    if (depth > PIGMENT_OPAQUE_DEPTH)
        return false;
    switch (p->kind) {
    case PIG_SOLID:
        return p->colour.f == 0.0 && p->colour.t == 0.0;
    case PIG_INLINE_RGB:
        return true; /* compact textures have neither */
    case PIG_CHECKER:
        return pigment_opaque_at(p->sub[0], depth + 1) && pigment_opaque_at(p->sub[1], depth + 1);
    case PIG_PATTERN:
        if (!p->map)
            return true;
        for (int i = 0; i < p->map->n; i++) {
            const MapEntry *e = &p->map->e[i];
            if (e->pigment ? !pigment_opaque_at(e->pigment, depth + 1)
                           : e->colour.f != 0.0 || e->colour.t != 0.0)
                return false;
        }
        return true;
    case PIG_IMAGE:
        return false;
    }
    return false;
}

bool pigment_opaque(const Pigment *p) { return pigment_opaque_at(p, 0); }

bool texture_opaque(const Texture *t)
{
    if (!t)
        t = &texture_default;
    return texture_is_rgb(t) || pigment_opaque(t->pigment);
}
