/* compact.c — lang stage: the compact form of textures (scene.h, Texture):
 * the shared marker of each finish that compact textures point to, and
 * finishes shared between identical `finish { ... }` blocks, so that a loop
 * giving every object `texture { pigment { rgb V } finish { F } }` builds
 * one finish and one marker, and per object only the 32-byte texture. */
#include <string.h>

#include "lang/lang.h"

/* The marker table is an open-addressing hash on the finish pointer,
 * kept at most half full. */
#define MARK_MIN_CAP 16

static size_t mark_slot(const Finish *f, size_t cap)
{
    size_t h = (size_t)(uintptr_t)f;
    h ^= h >> 17;
    h *= (size_t)0x9E3779B97F4A7C15ull;
    return (h >> 7) & (cap - 1);
}

/* Contract: the one marker (kind PIG_INLINE_RGB, rgb_finish f) of finish
 * f, made in the scene arena on first use.  Never NULL (errors unwind). */
const Pigment *tex_rgb_marker(Parser *P, const Finish *f)
{
    if (!f)
        f = &finish_default;
    if (P->nmarks && P->last_mark->rgb_finish == f)
        return P->last_mark;
    if (2 * (P->nmarks + 1) > P->capmarks) {
        size_t cap = P->capmarks ? 2 * P->capmarks : MARK_MIN_CAP;
        const Pigment **t = lang_tmp_alloc(P, cap * sizeof *t); /* zeroed */
        for (size_t i = 0; i < P->capmarks; i++) {
            const Pigment *m = P->marks[i];
            if (!m)
                continue;
            size_t k = mark_slot(m->rgb_finish, cap);
            while (t[k])
                k = (k + 1) & (cap - 1);
            t[k] = m;
        }
        P->marks = t; /* the old table stays in the parse arena */
        P->capmarks = cap;
    }
    size_t k = mark_slot(f, P->capmarks);
    while (P->marks[k] && P->marks[k]->rgb_finish != f)
        k = (k + 1) & (P->capmarks - 1);
    if (!P->marks[k]) {
        Pigment *m = lang_alloc(P, sizeof *m);
        m->kind = PIG_INLINE_RGB;
        m->rgb_finish = f;
        P->marks[k] = m;
        P->nmarks++;
    }
    P->last_mark = P->marks[k];
    return P->last_mark;
}

Texture tex_compact(Parser *P, const Finish *f, Colour c)
{
    return texture_rgb(tex_rgb_marker(P, f), colour_rgb(c));
}

void tex_set_finish(Parser *P, Texture *t, const Finish *f)
{
    if (texture_is_rgb(t))
        t->pigment = tex_rgb_marker(P, f);
    else
        t->finish = f;
}

Texture tex_general(Parser *P, const Texture *t)
{
    if (!texture_is_rgb(t))
        return *t;
    Pigment *p = lang_alloc(P, PIGMENT_SOLID_BYTES);
    p->kind = PIG_SOLID;
    p->colour = colour(t->rgb.r, t->rgb.g, t->rgb.b, 0.0, 0.0);
    return (Texture){.pigment = p, .finish = texture_finish(t)};
}

/* Contract: *w (every byte defined, padding included: built by memcpy and
 * field stores into zeroed storage) stored in the scene arena, or the
 * finish stored last if that one is byte for byte the same.  Finishes are
 * never changed once parsed, so sharing one is safe. */
Finish *tex_store_finish(Parser *P, const Finish *w)
{
    if (P->last_finish && memcmp(P->last_finish, w, sizeof *w) == 0)
        return P->last_finish;
    Finish *f = lang_alloc(P, sizeof *f);
    memcpy(f, w, sizeof *f);
    P->last_finish = f;
    return f;
}
