/* objects.c — lang stage: object statements (sphere, plane, box, object;
 * the other primitives and CSG through shapes.c) and the object modifiers,
 * applied in order: a transform moves the texture given before it with the
 * object (object_transform), a texture given after a transform is not moved
 * by it. */
#include <string.h>

#include "lang/lang.h"
#include "lang/mesh.h"
#include "lang/patch.h"
#include "lang/shapes.h"

bool obj_starts(Parser *P)
{
    int k = P->tok.kind;
    return k == TOK_SPHERE || k == TOK_PLANE || k == TOK_BOX || k == TOK_OBJECT ||
           shape_starts(k) || patch_starts(k) || mesh_starts(k);
}

Object *obj_copy(Parser *P, const Object *o, const Token *where)
{
    Object *n = object_copy(&P->scene->arena, o);
    if (!n) {
        if (o->cls->size == 0)
            lang_error_at(P, where, PT_ERR_PARSE, "copying a '%s' object is not supported yet",
                          o->cls->name);
        lang_nomem(P);
    }
    return n;
}

static Object *checked(Parser *P, Object *o)
{
    if (!o)
        lang_nomem(P);
    return o;
}

/* The object's texture, ready for its finish to be replaced: a fresh
 * copy (compact if it was) with any transform folded into its pigment. */
static Texture *own_texture(Parser *P, Object *o)
{
    Texture *t = lang_alloc(P, sizeof *t);
    *t = o->texture ? *o->texture : texture_default;
    if (texture_trans(t)) {
        t->pigment = tex_transform_pigment(P, t->pigment, t->trans);
        t->trans = NULL;
    }
    o->texture = t;
    return t;
}

/* PIGMENT as an object modifier: the object gets a fresh texture with the
 * new pigment (not moved by the transforms given so far, which are folded
 * into the old one, now dropped) and its finish; compact when the pigment
 * is a solid rgb colour. */
static void set_pigment(Parser *P, Object *o)
{
    Pigment w;
    tex_parse_pigment_into(P, &w);
    const Finish *f = texture_finish(o->texture ? o->texture : &texture_default);
    Texture *t = lang_alloc(P, sizeof *t);
    if (tex_pigment_is_rgb(&w))
        *t = tex_compact(P, f, w.colour);
    else
        *t = (Texture){.pigment = tex_copy_pigment(P, &w), .finish = f};
    o->texture = t;
}

/* An interior put on an object (at `at`) with what is not rendered yet:
 * warned about there, not where it is declared (glass.inc declares
 * interiors with caustics and dispersion that a scene may never use). */
static void warn_interior(Parser *P, const Interior *in, const Token *at)
{
    if (in->caustics != 0.0)
        lang_warn_unrendered(P, at, "'caustics'");
    if (in->dispersion != 1.0)
        lang_warn_unrendered(P, at, "'dispersion'");
}

/* MODIFIER = PIGMENT | FINISH | TEXTURE | INTERIOR | MATERIAL | TRANSFORM_ITEM
 *          | no_shadow | no_image | no_reflection | no_radiosity | double_illuminate
 *          | hollow [BOOL] | inverse
 *          | open | sturm | clipped_by {...} | bounded_by {...}  (shapes.c) */
static bool parse_modifier(Parser *P, Object **op)
{
    Transform t;
    /* Texture, interior and inverse go to the clipped/bounded object. */
    Object *o = shape_texture_target(*op);
    if (shape_parse_modifier(P, op))
        return true;
    switch (P->tok.kind) {
    case TOK_PIGMENT: set_pigment(P, o); return true;
    case TOK_FINISH: {
        Finish *f = tex_parse_finish(P);
        tex_set_finish(P, own_texture(P, o), f);
        return true;
    }
    case TOK_TEXTURE: {
        /* A texture given to an object that has one already is layered
         * over it in POV-Ray 3.7 (measured: object { S texture { T } }
         * with T of filter .5 over S's red equals texture { R } texture
         * { T }).  An opaque top layer hides the rest, so replacing is
         * then the same picture; a layer that may show through is
         * refused rather than drawn without what lies under it. */
        Token at = P->tok;
        Texture *t = tex_parse_texture(P);
        if (o->texture && !texture_opaque(t))
            lang_error_at(P, &at, PT_ERR_UNSUPPORTED,
                          "a texture with filter or transmit layered over the object's own "
                          "texture (layered textures) is not supported yet");
        o->texture = t;
        return true;
    }
    case TOK_MATERIAL: {
        Token use = P->tok;
        Material *m = tex_parse_material(P);
        if (m->tex) {
            tex_check_usable(P, m->tex, &use);
            o->texture = m->tex;
        }
        if (m->inr) {
            o->interior = m->inr;
            warn_interior(P, m->inr, &use);
        }
        return true;
    }
    case TOK_NORMAL: lang_error(P, "'normal' is not supported yet");
    case TOK_INTERIOR: {
        Token at = P->tok;
        o->interior = tex_parse_interior(P);
        warn_interior(P, o->interior, &at);
        return true;
    }
    case TOK_NO_SHADOW: (*op)->flags |= OBJ_NO_SHADOW; break;
    case TOK_NO_IMAGE: (*op)->flags |= OBJ_NO_IMAGE; break;
    case TOK_NO_REFLECTION: (*op)->flags |= OBJ_NO_REFLECTION; break;
    case TOK_NO_RADIOSITY: (*op)->flags |= OBJ_NO_RADIOSITY; break;
    case TOK_DOUBLE_ILLUMINATE:
        lang_warn_unrendered(P, &P->tok, "'double_illuminate'");
        (*op)->flags |= OBJ_DOUBLE_ILLUMINATE;
        break;
    case TOK_INVERSE: o->flags ^= OBJ_INVERSE; break;
    case TOK_HOLLOW:
        lang_advance(P);
        if (expr_starts(P) && expr_float(P) == 0.0)
            o->flags &= ~(unsigned)OBJ_HOLLOW;
        else
            o->flags |= OBJ_HOLLOW;
        return true;
    default:
        if (xform_parse_item(P, &t)) {
            object_transform(&P->scene->arena, *op, &t);
            return true;
        }
        return false;
    }
    lang_advance(P);
    return true;
}

static void parse_modifiers(Parser *P, Object **o, const char *what, const Token *open)
{
    while (parse_modifier(P, o))
        ;
    if (P->tok.kind != '}') {
        lang_reject_unsupported(P);
        if (P->tok.kind == TOK_IDENT && !sym_lookup(&P->tok))
            lang_error(P, "unknown keyword '%s' in %s", P->tok.str, what);
        if (P->tok.kind != TOK_EOF && P->tok.kind != TOK_IDENT && P->tok.kind <= TOK_UNSUPPORTED &&
            P->tok.kind != '{') {
            char b[128];
            lang_error(P, "unexpected %s in %s", lang_describe(&P->tok, b, sizeof b), what);
        }
    }
    lang_expect_close(P, '}', what, open);
}

/* SPHERE = sphere '{' VECTOR ',' FLOAT { MODIFIER } '}'
 * PLANE  = plane '{' VECTOR ',' FLOAT { MODIFIER } '}'
 * BOX    = box '{' VECTOR ',' VECTOR { MODIFIER } '}'
 * OBJECT = object '{' ( OBJECT_IDENT | any object statement ) { MODIFIER } '}'
 * and the statements of shapes.c (cylinder ... merge), then { MODIFIER }. */
Object *obj_parse(Parser *P)
{
    Token kw = P->tok;
    const char *what = lang_kind_name(kw.kind);
    lang_advance(P);
    Token open = P->tok;
    lang_expect(P, '{');
    lang_enter(P);
    Object *o = NULL;
    Arena *a = &P->scene->arena;
    switch (kw.kind) {
    case TOK_SPHERE: {
        Vec3 c = expr_vector(P);
        lang_comma(P);
        Token rt = P->tok;
        double r = expr_float(P);
        (void)rt;
        o = checked(P, sphere_new(a, c, r));
        break;
    }
    case TOK_PLANE: {
        Token nt = P->tok;
        Vec3 n = expr_vector(P);
        if (v3_len(n) == 0.0)
            lang_error_at(P, &nt, PT_ERR_PARSE, "the normal of a plane must not be zero");
        lang_comma(P);
        double d = expr_float(P);
        /* POV-Ray normalises the normal and keeps the distance as given. */
        o = checked(P, plane_new(a, v3_norm(n), d));
        break;
    }
    case TOK_BOX: {
        Vec3 c1 = expr_vector(P);
        lang_comma(P);
        Vec3 c2 = expr_vector(P);
        o = checked(P, box_new(a, c1, c2));
        break;
    }
    case TOK_OBJECT:
        if (obj_starts(P)) {
            o = obj_parse(P);
        } else if (P->tok.kind == TOK_IDENT) {
            Binding *b = sym_lookup(&P->tok);
            if (!b)
                lang_error(P, "undeclared identifier '%s'", P->tok.str);
            if (b->val.kind == VAL_ARRAY) { /* object { A[i] } */
                o = array_object_ref(P);
                break;
            }
            if (b->val.kind != VAL_OBJECT)
                lang_error(P, "object expected but found %s identifier '%s'",
                           sym_kind_name(b->val.kind), P->tok.str);
            o = obj_copy(P, b->val.p.obj, &P->tok);
            lang_advance(P);
        } else {
            char b[128];
            lang_reject_unsupported(P);
            lang_error(P, "object identifier expected but found %s",
                       lang_describe(&P->tok, b, sizeof b));
        }
        break;
    default: /* shapes.c's primitives and CSG, patch.c, mesh.c */
        o = patch_starts(kw.kind)  ? patch_parse_args(P, kw.kind, &kw)
            : mesh_starts(kw.kind) ? mesh_parse_args(P, kw.kind, &kw)
                                   : shape_parse_args(P, kw.kind, &kw);
        break;
    }
    parse_modifiers(P, &o, what, &open);
    lang_leave(P);
    return o;
}
