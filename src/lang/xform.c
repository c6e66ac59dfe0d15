/* xform.c — lang stage: transformation items (translate, rotate, scale,
 * matrix, transform) parsed into Transforms. */
#include "lang/lang.h"

/* matrix '<' F x12 '>' : POV-Ray's 4x3 row-vector matrix. */
static void parse_matrix(Parser *P, Transform *t)
{
    Token kw = P->prev;
    Token open = P->tok;
    lang_expect(P, '<');
    double v[12];
    bool save = P->rel;
    P->rel = false;
    for (int i = 0; i < 12; i++) {
        if (i)
            lang_comma(P);
        v[i] = expr_float(P);
    }
    P->rel = save;
    lang_expect_close(P, '>', "matrix", &open);
    if (!transform_from_pov_matrix(t, v))
        lang_error_at(P, &kw, PT_ERR_PARSE, "singular matrix");
}

Transform xform_parse_body(Parser *P)
{
    Transform acc;
    transform_identity(&acc);
    if (P->tok.kind == TOK_IDENT) { /* transform Ident */
        Binding *b = sym_lookup(&P->tok);
        if (!b)
            lang_error(P, "undeclared identifier '%s'", P->tok.str);
        if (b->val.kind != VAL_TRANSFORM)
            lang_error(P, "transform expected but found %s identifier '%s'",
                       sym_kind_name(b->val.kind), P->tok.str);
        acc = *b->val.p.tr;
        lang_advance(P);
        return acc;
    }
    Token open = P->tok;
    lang_expect(P, '{');
    for (;;) {
        Transform t;
        if (P->tok.kind == TOK_IDENT) {
            Transform inner = xform_parse_body(P);
            transform_compose(&acc, &inner);
        } else if (lang_accept(P, TOK_INVERSE)) {
            Transform inv = {acc.inv, acc.fwd};
            acc = inv;
        } else if (xform_parse_item(P, &t)) {
            transform_compose(&acc, &t);
        } else {
            break;
        }
    }
    lang_expect_close(P, '}', "transform", &open);
    return acc;
}

/* TRANSFORM_ITEM = translate VECTOR | rotate VECTOR | scale VECTOR
 *                | matrix MATRIX | transform ( IDENT | '{' ... '}' ) */
bool xform_parse_item(Parser *P, Transform *t)
{
    switch (P->tok.kind) {
    case TOK_TRANSLATE:
        lang_advance(P);
        transform_translate(t, expr_vector(P));
        return true;
    case TOK_ROTATE:
        lang_advance(P);
        transform_rotate(t, expr_vector(P));
        return true;
    case TOK_SCALE: {
        lang_advance(P);
        Vec3 s = expr_vector(P);
        /* POV-Ray turns a zero scale factor into 1 (with a warning). */
        if (s.x == 0.0) s.x = 1.0;
        if (s.y == 0.0) s.y = 1.0;
        if (s.z == 0.0) s.z = 1.0;
        transform_scale(t, s);
        return true;
    }
    case TOK_MATRIX:
        lang_advance(P);
        parse_matrix(P, t);
        return true;
    case TOK_TRANSFORM:
        lang_advance(P);
        *t = xform_parse_body(P);
        return true;
    default:
        return false;
    }
}
