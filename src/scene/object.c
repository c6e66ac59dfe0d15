/* object.c — scene stage: the generic object layer.  It moves rays and
 * points between world and object space around the per-kind methods, and
 * applies parse-time transforms (pushing them into CSG children and into
 * textures so a texture stays fixed to its object). */
#include "scene/scene.h"

Vec3 object_normal(const Hit *h, Vec3 p)
{
    const Object *o = h->obj;
    if (!o->trans)
        return v3_norm(o->cls->normal(o, p, h));
    Vec3 lp = matrix_point(&o->trans->inv, p);
    Vec3 n = o->cls->normal(o, lp, h);
    return v3_norm(matrix_normal(&o->trans->inv, n));
}

void object_prepare(Object *o)
{
    if (o->cls->prepare)
        o->cls->prepare(o);
}

BBox object_world_box(const Object *o)
{
    if (o->trans && o->cls->world_bounds)
        return o->cls->world_bounds(o, o->trans);
    BBox b = o->cls->bounds(o);
    return bbox_transform(&b, o->trans);
}

static const Transform *compose_into(Arena *a, const Transform *cur, const Transform *t)
{
    Transform *n = arena_alloc(a, sizeof *n);
    if (!n)
        return cur; /* out of memory is reported by the parser's arena check */
    if (cur) {
        *n = *cur;
        transform_compose(n, t);
    } else {
        *n = *t;
    }
    return n;
}

void object_transform(Arena *a, Object *o, const Transform *t)
{
    if (o->cls->csg) {
        Csg *c = (Csg *)o;
        for (int i = 0; i < c->n; i++)
            object_transform(a, c->children[i], t);
    } else {
        o->trans = compose_into(a, o->trans, t);
    }
    /* A compact texture is a solid colour, which no transform changes. */
    if (o->texture && !texture_is_rgb(o->texture)) {
        Texture *nt = arena_dup(a, o->texture, sizeof *nt);
        if (nt) {
            nt->trans = compose_into(a, nt->trans, t);
            o->texture = nt;
        }
    }
}
