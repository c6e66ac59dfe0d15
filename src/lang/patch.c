/* patch.c — lang stage: the items of bicubic_patch.
 *
 * BICUBIC_PATCH = bicubic_patch '{' { PATCH_ITEM } VECTOR { [','] VECTOR }
 *                 (16 vectors) { MODIFIER } '}'
 * PATCH_ITEM    = type FLOAT | flatness FLOAT | u_steps FLOAT | v_steps FLOAT
 *               | accuracy exact   (povtrace extension: the true surface;
 *                                   POV-Ray rejects `accuracy` here)
 * As in POV-Ray, `type` is required and must be 0 or 1; steps are
 * truncated to integers.
 *
 * POV-Ray reads `u_steps 3 <0,0,0> ...` as the number 3 then the first
 * point ('<' is no comparison outside parentheses there), while
 * expr_float would read a comparison `3 < 0`: a literal number is
 * therefore taken on its own (item_float).  Likewise the points may be
 * written without commas (`<1,0,0> <2,0,0>`, as POV-Ray's teapot.inc
 * does): a point that starts with '<' is read as a vector literal on its
 * own (parse_point). */
#include "lang/patch.h"

#include "shapes/bicubic.h"

bool patch_starts(int k) { return k == TOK_BICUBIC_PATCH; }

/* The value of a patch item: a literal number alone, else an expression
 * (an identifier or a parenthesised expression). */
static double item_float(Parser *P)
{
    if (P->tok.kind != TOK_NUMBER)
        return expr_float(P);
    double v = P->tok.num;
    lang_advance(P);
    int k = P->tok.kind;
    if (k == '+' || k == '-' || k == '*' || k == '/')
        lang_error(P, "put an expression after a bicubic_patch item in parentheses");
    return v;
}

/* A control point: a vector literal alone, else any vector expression. */
static Vec3 parse_point(Parser *P)
{
    if (P->tok.kind != '<')
        return expr_vector(P);
    Token open = P->tok;
    lang_advance(P);
    int save = P->no_gt;
    P->no_gt = 1;
    double c[3];
    int n = 0;
    do {
        if (n == 3)
            lang_error(P, "a bicubic_patch point has 3 components");
        c[n++] = expr_float(P);
    } while (lang_accept(P, ','));
    P->no_gt = save;
    lang_expect_close(P, '>', "<", &open);
    if (n == 2)
        c[2] = 0.0;
    if (n < 2)
        lang_error_at(P, &open, PT_ERR_PARSE, "a vector needs at least 2 components");
    int k = P->tok.kind;
    if (k == '*' || k == '/' || k == '+')
        lang_error(P, "put a bicubic_patch point expression in parentheses");
    return v3(c[0], c[1], c[2]);
}

static int parse_steps(Parser *P)
{
    Token at = P->tok;
    double s = item_float(P);
    if (s < 0.0)
        lang_error_at(P, &at, PT_ERR_PARSE, "steps must not be negative");
    if (s > BICUBIC_MAX_STEPS)
        s = BICUBIC_MAX_STEPS;
    return (int)s;
}

Object *patch_parse_args(Parser *P, int kind, const Token *kw)
{
    (void)kind;
    int type = -1, us = 0, vs = 0;
    double flat = 0.0;
    bool exact = false;
    for (;;) {
        if (lang_accept(P, TOK_TYPE)) {
            Token at = P->tok;
            double t = item_float(P);
            if (t != 0.0 && t != 1.0)
                lang_error_at(P, &at, PT_ERR_PARSE, "bicubic_patch type must be 0 or 1");
            type = (int)t;
        } else if (lang_accept(P, TOK_FLATNESS)) {
            flat = item_float(P);
        } else if (lang_accept(P, TOK_U_STEPS)) {
            us = parse_steps(P);
        } else if (lang_accept(P, TOK_V_STEPS)) {
            vs = parse_steps(P);
        } else if (lang_accept(P, TOK_ACCURACY)) {
            lang_expect(P, TOK_EXACT);
            exact = true;
        } else {
            break;
        }
    }
    if (type < 0)
        lang_error_at(P, kw, PT_ERR_PARSE, "bicubic_patch needs a 'type' (0 or 1)");
    Vec3 cp[16];
    for (int k = 0; k < 16; k++) {
        if (k)
            lang_accept(P, ',');
        cp[k] = parse_point(P);
    }
    Object *o = bicubic_new(&P->scene->arena, cp, type, flat, us, vs);
    if (!o)
        lang_nomem(P);
    if (exact)
        bicubic_set_exact(o);
    return o;
}
