/* texture.c — lang stage: pigment, finish, texture and interior blocks.
 * Each block builds a new record in the scene arena (starting from a
 * copy when it names an identifier), so declarations are never changed
 * by later modifiers.  Transforms given inside a texture are baked into
 * its pigment at that point, as POV-Ray applies them only to what the
 * texture holds so far. */
#include <stdio.h>
#include <string.h>

#include "lang/lang.h"

/* If the lookahead is an identifier of kind k, or names an array of such
 * values subscripted to one element (`texture { T[i][j] }`, as POV-Ray
 * 3.7 allows), consume it and return its value; else NULL with nothing
 * consumed.  An undeclared identifier is an error here. */
static const Value *take_ident_of_kind(Parser *P, ValKind k)
{
    if (P->tok.kind != TOK_IDENT)
        return NULL;
    Binding *b = sym_lookup(&P->tok);
    if (!b)
        lang_error(P, "undeclared identifier '%s'", P->tok.str);
    if (b->val.kind == k) {
        lang_advance(P);
        return &b->val;
    }
    if (b->val.kind == VAL_ARRAY && b->val.p.arr->kind == k) {
        const Cursor *c = &P->cur[P->ncur - 1];
        if (c->pos != c->end && P->files[c->file]->toks[c->pos].kind == '[')
            return array_rvalue(P, b->val.p.arr);
    }
    return NULL;
}

/* "unexpected X in pigment" for a token no rule of the block accepts. */
static _Noreturn void unexpected(Parser *P, const char *block)
{
    lang_reject_unsupported(P);
    if (P->tok.kind == TOK_IDENT && !sym_lookup(&P->tok))
        lang_error(P, "unknown keyword '%s' in %s", P->tok.str, block);
    char b[128];
    lang_error(P, "unexpected %s in %s", lang_describe(&P->tok, b, sizeof b), block);
}

/* A copy in the parser's arena, as large as the pigment's kind needs. */
Pigment *tex_copy_pigment(Parser *P, const Pigment *p)
{
    size_t n = pigment_bytes(p);
    Pigment *c = lang_alloc(P, n);
    memcpy(c, p, n);
    return c;
}

/* Load *w, a full-size working pigment, from p (which may be a compact
 * solid: the fields it lacks take pigment_default's values). */
static void pigment_load(Pigment *w, const Pigment *p)
{
    *w = pigment_default;
    memcpy(w, p, pigment_bytes(p));
}

/* Compose t into pigment p's own transform (a new Transform). */
static void pigment_transform(Parser *P, Pigment *p, const Transform *t)
{
    Transform *nt = lang_alloc(P, sizeof *nt);
    if (p->trans) {
        *nt = *p->trans;
        transform_compose(nt, t);
    } else {
        *nt = *t;
    }
    p->trans = nt;
}

Pigment *tex_transform_pigment(Parser *P, const Pigment *p, const Transform *t)
{
    Pigment *n = tex_copy_pigment(P, p);
    pigment_transform(P, n, t);
    return n;
}

static Pigment *solid_pigment(Parser *P, Colour c)
{
    Pigment *p = lang_alloc(P, PIGMENT_SOLID_BYTES);
    p->kind = PIG_SOLID;
    p->colour = c;
    return p;
}

/* LIST_ENTRY = PIGMENT | COLOUR */
static Pigment *list_entry(Parser *P)
{
    if (P->tok.kind == TOK_PIGMENT)
        return tex_parse_pigment(P);
    return solid_pigment(P, expr_colour(P));
}

/* The items of a pigment block up to its closing token, which is '}' in a
 * pigment and ']' in a pigment_map entry (not consumed).
 * PIGMENT_BODY = [ 'uv_mapping' ] [ PIGMENT_IDENT ] [ 'uv_mapping' ]
 *                [ COLOUR | CHECKER | PATTERN | IMAGE_MAP (imagemap.c) ]
 *                { PIGMENT_MODIFIER | 'uv_mapping' }
 * CHECKER = 'checker' [ LIST_ENTRY [ ',' ] [ LIST_ENTRY ] ]
 * PATTERN = 'gradient' VECTOR | 'marble' | 'wood' | 'onion' | 'radial' | 'leopard'
 *         | 'spiral1' F | 'bozo' | 'spotted' | 'granite'
 * PIGMENT_MODIFIER = TRANSFORM_ITEM | COLOUR_MAP | PIGMENT_MAP | 'frequency' F | 'phase' F
 *         | 'ramp_wave' | 'triangle_wave' | 'sine_wave' | 'turbulence' VECTOR
 *         | 'octaves' F | 'omega' F | 'lambda' F */
static void pigment_body(Parser *P, const char *block, Pigment *p)
{
    bool uv = lang_accept(P, TOK_UV_MAPPING); /* may come before the identifier */
    const Value *id = take_ident_of_kind(P, VAL_PIGMENT);
    if (id) {
        pigment_load(p, id->p.pig);
    } else {
        pigment_load(p, &pigment_default);
    }
    if (lang_accept(P, TOK_UV_MAPPING) || uv)
        p->uv_mapping = true;
    if (lang_accept(P, TOK_CHECKER)) {
        p->kind = PIG_CHECKER;
        p->trans = NULL;
        /* POV-Ray's default checker colours: blue, then green. */
        p->sub[0] = solid_pigment(P, colour(0, 0, 1, 0, 0));
        p->sub[1] = solid_pigment(P, colour(0, 1, 0, 0, 0));
        if (P->tok.kind == TOK_PIGMENT || expr_starts(P)) {
            p->sub[0] = list_entry(P);
            lang_accept(P, ',');
            if (P->tok.kind == TOK_PIGMENT || expr_starts(P))
                p->sub[1] = list_entry(P);
        }
    } else if (P->tok.kind == TOK_IMAGE_MAP) {
        imagemap_parse(P, p);
    } else if (pat_parse_kind(P, p)) {
        /* the pattern's defaults are set; modifiers follow */
    } else if (expr_starts(P)) {
        p->kind = PIG_SOLID;
        p->trans = NULL;
        p->colour = expr_colour(P);
    }
    for (;;) {
        Transform t;
        if (xform_parse_item(P, &t))
            pigment_transform(P, p, &t);
        else if (lang_accept(P, TOK_UV_MAPPING))
            p->uv_mapping = true;
        else if (pat_parse_modifier(P, p))
            continue;
        else if (P->tok.kind == '}' || P->tok.kind == ']')
            break;
        else
            unexpected(P, block);
    }
}

Pigment *tex_parse_pigment_body(Parser *P, const char *block)
{
    /* Built in a full-size working copy, stored at its kind's size. */
    Pigment work;
    pigment_body(P, block, &work);
    return tex_copy_pigment(P, &work);
}

/* PIGMENT = 'pigment' '{' PIGMENT_BODY '}' */
void tex_parse_pigment_into(Parser *P, Pigment *work)
{
    lang_expect(P, TOK_PIGMENT);
    Token open = P->tok;
    lang_expect(P, '{');
    lang_enter(P);
    pigment_body(P, "pigment", work);
    lang_expect_close(P, '}', "pigment", &open);
    lang_leave(P);
}

Pigment *tex_parse_pigment(Parser *P)
{
    Pigment work;
    tex_parse_pigment_into(P, &work);
    return tex_copy_pigment(P, &work);
}

bool tex_pigment_is_rgb(const Pigment *p)
{
    return p->kind == PIG_SOLID && p->colour.f == 0.0 && p->colour.t == 0.0;
}

/* REFLECTION = 'reflection' ( COLOUR | '{' COLOUR [ [','] COLOUR ]
 *              { fresnel [BOOL] | falloff F | metallic [F] } '}' ) */
static void parse_reflection(Parser *P, Finish *f)
{
    if (P->tok.kind != '{') {
        f->reflection = colour_rgb(expr_colour(P));
        f->reflection_min = f->reflection;
        return;
    }
    Token open = P->tok;
    lang_advance(P);
    Rgb a = colour_rgb(expr_colour(P));
    f->reflection = f->reflection_min = a;
    lang_accept(P, ',');
    if (expr_starts(P))
        f->reflection = colour_rgb(expr_colour(P)); /* { min, max } */
    for (;;) {
        if (lang_accept(P, TOK_FRESNEL))
            f->fresnel = expr_starts(P) ? expr_float(P) != 0.0 : true;
        else if (lang_accept(P, TOK_FALLOFF))
            f->reflection_falloff = expr_float(P);
        else if (lang_accept(P, TOK_METALLIC))
            f->reflect_metallic = expr_starts(P) ? expr_float(P) != 0.0 : true;
        else
            break;
    }
    lang_expect_close(P, '}', "reflection", &open);
}

/* FINISH = 'finish' '{' [ FINISH_IDENT ] { FINISH_ITEM } '}'
 * FINISH_ITEM = ambient COLOUR | emission COLOUR | diffuse F | brilliance F
 *   | phong F | phong_size F | specular F | roughness F | REFLECTION
 *   | metallic [F] | conserve_energy [BOOL] | crand F */
Finish *tex_parse_finish(Parser *P)
{
    lang_expect(P, TOK_FINISH);
    Token open = P->tok;
    lang_expect(P, '{');
    /* Built in a working copy whose every byte is defined (padding too),
     * for tex_store_finish's comparison. */
    Finish work, *f = &work;
    const Value *id = take_ident_of_kind(P, VAL_FINISH);
    /* A finish block starts from the #default finish (measured on POV-Ray
     * 3.7: under #default { finish { ambient .6 diffuse .2 } } an object's
     * finish { phong .5 } keeps ambient .6 and diffuse .2). */
    const Finish *base = P->def_texture ? texture_finish(P->def_texture) : &finish_default;
    memcpy(f, id ? id->p.fin : base, sizeof *f);
    for (;;) {
        int k = P->tok.kind;
        if (k == '}')
            break;
        lang_advance(P);
        switch (k) {
        case TOK_AMBIENT: f->ambient = colour_rgb(expr_colour(P)); break;
        case TOK_EMISSION: f->emission = colour_rgb(expr_colour(P)); break;
        case TOK_DIFFUSE: f->diffuse = expr_float(P); break;
        case TOK_BRILLIANCE: f->brilliance = expr_float(P); break;
        case TOK_PHONG: f->phong = expr_float(P); break;
        case TOK_PHONG_SIZE: f->phong_size = expr_float(P); break;
        case TOK_SPECULAR: f->specular = expr_float(P); break;
        case TOK_ROUGHNESS:
            f->roughness = expr_float(P);
            if (f->roughness == 0.0)
                lang_error_at(P, &P->prev, PT_ERR_PARSE, "roughness must not be zero");
            break;
        case TOK_REFLECTION: parse_reflection(P, f); break;
        case TOK_METALLIC:
            f->metallic = true;
            f->metallic_amount = expr_starts(P) ? expr_float(P) : 1.0;
            break;
        case TOK_CONSERVE_ENERGY:
            f->conserve_energy = expr_starts(P) ? expr_float(P) != 0.0 : true;
            break;
        case TOK_CRAND: f->crand = expr_float(P); break;
        default:
            P->tok = P->prev; /* report at the offending token */
            unexpected(P, "finish");
        }
    }
    lang_expect_close(P, '}', "finish", &open);
    return tex_store_finish(P, f);
}

/* Fold the texture's own transform into its pigment (so a pigment set
 * later is not moved by it).  A compact texture has none. */
static void bake(Parser *P, Texture *t)
{
    if (texture_trans(t)) {
        t->pigment = tex_transform_pigment(P, t->pigment, t->trans);
        t->trans = NULL;
    }
}

/* TEXTURE = 'texture' '{' [ TEXTURE_IDENT ]
 *           { PIGMENT | FINISH | NORMAL | TRANSFORM_ITEM | 'uv_mapping' } '}'
 * (a NORMAL block is read and noted, material.c; the texture is refused
 * where it is used outside a declaration) */
Texture *tex_parse_texture(Parser *P)
{
    lang_expect(P, TOK_TEXTURE);
    Token open = P->tok;
    lang_expect(P, '{');
    lang_enter(P);
    Texture *t = lang_alloc(P, sizeof *t);
    Token use = P->tok;
    const Value *id = take_ident_of_kind(P, VAL_TEXTURE);
    if (id) {
        *t = *id->p.tex;
        tex_inherit_note(P, t, id->p.tex);
    } else {
        *t = texture_default;
    }
    bake(P, t);
    bool uv = false;
    for (;;) {
        Transform x;
        if (P->tok.kind == TOK_PIGMENT) {
            /* A solid rgb pigment makes the texture compact (no Pigment
             * record); any other one makes it general. */
            Pigment w;
            tex_parse_pigment_into(P, &w);
            const Finish *f = texture_finish(t);
            if (tex_pigment_is_rgb(&w))
                *t = tex_compact(P, f, w.colour);
            else
                *t = (Texture){.pigment = tex_copy_pigment(P, &w), .finish = f};
        } else if (P->tok.kind == TOK_FINISH) {
            tex_set_finish(P, t, tex_parse_finish(P));
        } else if (P->tok.kind == TOK_NORMAL) {
            tex_skip_normal(P, t);
        } else if (xform_parse_item(P, &x)) {
            /* (a compact texture's solid colour is the same everywhere) */
            if (!texture_is_rgb(t))
                t->pigment = tex_transform_pigment(P, t->pigment, &x);
        } else if (lang_accept(P, TOK_UV_MAPPING)) {
            uv = true;
        } else if (P->tok.kind == '}')
            break;
        else
            unexpected(P, "texture");
    }
    lang_expect_close(P, '}', "texture", &open);
    lang_leave(P);
    /* texture { uv_mapping ... } is kept on the texture's pigment (a solid
     * colour is the same at every point, so a compact texture needs
     * nothing). */
    if (uv && !texture_is_rgb(t) && t->pigment && t->pigment->kind != PIG_SOLID &&
        !t->pigment->uv_mapping) {
        Pigment *c = tex_copy_pigment(P, t->pigment);
        c->uv_mapping = true;
        t->pigment = c;
    }
    tex_check_usable(P, t, &use);
    return t;
}

/* INTERIOR = 'interior' '{' [ INTERIOR_IDENT ] { ior F } '}' */
Interior *tex_parse_interior(Parser *P)
{
    lang_expect(P, TOK_INTERIOR);
    Token open = P->tok;
    lang_expect(P, '{');
    Interior *in = lang_alloc(P, sizeof *in);
    const Value *id = take_ident_of_kind(P, VAL_INTERIOR);
    if (id) {
        *in = *id->p.inr;
    } else {
        *in = interior_default;
        /* POV-Ray's defaults for what scene.c leaves zero. */
        if (in->dispersion == 0.0)
            in->dispersion = 1.0;
        if (in->dispersion_samples == 0)
            in->dispersion_samples = 7;
    }
    for (;;) {
        int k = P->tok.kind;
        if (k == '}')
            break;
        if (k != TOK_IOR && k != TOK_FADE_DISTANCE && k != TOK_FADE_POWER && k != TOK_CAUSTICS &&
            k != TOK_DISPERSION && k != TOK_DISPERSION_SAMPLES && k != TOK_FADE_COLOR &&
            k != TOK_FADE_COLOUR)
            unexpected(P, "interior");
        lang_advance(P);
        switch (k) {
        case TOK_IOR: in->ior = expr_float(P); break;
        case TOK_FADE_DISTANCE: in->fade_distance = expr_float(P); break;
        case TOK_FADE_POWER: in->fade_power = expr_float(P); break;
        case TOK_CAUSTICS: in->caustics = expr_float(P); break;
        case TOK_DISPERSION: in->dispersion = expr_float(P); break;
        case TOK_DISPERSION_SAMPLES: in->dispersion_samples = (int)expr_float(P); break;
        default: in->fade_colour = colour_rgb(expr_colour(P)); break;
        }
    }
    lang_expect_close(P, '}', "interior", &open);
    return in;
}
