/* patch.c — lang stage: the items of bicubic_patch.
 *
 * BICUBIC_PATCH = bicubic_patch '{' { PATCH_ITEM } VECTOR { [','] VECTOR }
 *                 (16 vectors) { MODIFIER } '}'
 * PATCH_ITEM    = type FLOAT | flatness FLOAT | u_steps FLOAT | v_steps FLOAT
 *               | uv_vectors V2 [','] V2 [','] V2 [','] V2
 *               | accuracy exact   (povtrace extension: the true surface;
 *                                   POV-Ray rejects `accuracy` here)
 * As in POV-Ray, `type` is required and must be 0 or 1; steps are
 * truncated to integers.
 *
 * The points may be written without commas (`<1,0,0> <2,0,0>`, as
 * POV-Ray's teapot.inc does), and `u_steps 3 <0,0,0>` is the number 3
 * then a point: outside parentheses '<' is no comparison (expr.c). */
#include "lang/patch.h"

#include <string.h>

#include "shapes/bicubic.h"
#include "shapes/bspline.h"

bool patch_starts(int k) { return k == TOK_BICUBIC_PATCH || k == TOK_BSPLINE_PATCH; }

static int parse_steps(Parser *P)
{
    Token at = P->tok;
    double s = expr_float(P);
    if (s < 0.0)
        lang_error_at(P, &at, PT_ERR_PARSE, "steps must not be negative");
    if (s > BICUBIC_MAX_STEPS)
        s = BICUBIC_MAX_STEPS;
    return (int)s;
}

static Object *parse_bspline(Parser *P, const Token *kw);

Object *patch_parse_args(Parser *P, int kind, const Token *kw)
{
    if (kind == TOK_BSPLINE_PATCH)
        return parse_bspline(P, kw);
    int type = -1, us = 0, vs = 0;
    double flat = 0.0;
    bool exact = false, have_uv = false;
    double uv[4][2];
    for (;;) {
        if (lang_accept(P, TOK_TYPE)) {
            Token at = P->tok;
            double t = expr_float(P);
            if (t != 0.0 && t != 1.0)
                lang_error_at(P, &at, PT_ERR_PARSE, "bicubic_patch type must be 0 or 1");
            type = (int)t;
        } else if (lang_accept(P, TOK_FLATNESS)) {
            flat = expr_float(P);
        } else if (lang_accept(P, TOK_U_STEPS)) {
            us = parse_steps(P);
        } else if (lang_accept(P, TOK_V_STEPS)) {
            vs = parse_steps(P);
        } else if (lang_accept(P, TOK_UV_VECTORS)) {
            for (int k = 0; k < 4; k++) {
                if (k)
                    lang_accept(P, ',');
                Vec3 c = expr_vector(P);
                uv[k][0] = c.x;
                uv[k][1] = c.y;
            }
            have_uv = true;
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
            lang_comma(P);
        cp[k] = expr_vector(P);
    }
    Object *o = bicubic_new(&P->scene->arena, cp, type, flat, us, vs);
    if (!o)
        lang_nomem(P);
    if (exact)
        bicubic_set_exact(o);
    if (have_uv)
        bicubic_set_uv(o, (const double(*)[2])uv);
    return o;
}

/* ---- bspline_patch (povtrace extension) ----------------------------------
 * BSPLINE_PATCH = bspline_patch '{' degree FLOAT ',' FLOAT
 *                 knots_u '{' FLOAT { ',' FLOAT } '}'
 *                 knots_v '{' FLOAT { ',' FLOAT } '}'
 *                 control_points '{' ROWS ',' COLS { [','] VECTOR } '}'
 *                 [u_steps FLOAT] { MODIFIER } '}'
 * degree, knots_u, knots_v and control_points are recognised by their
 * spelling here only (they are not reserved words elsewhere).  Without
 * u_steps the surface is intersected exactly; with it every Bezier piece
 * is tessellated as a bicubic_patch of that many steps (for converged
 * comparisons). */

/* Is the current token the contextual word w? */
static bool word_is(Parser *P, const char *w)
{
    return P->tok.kind == TOK_IDENT && strcmp(P->tok.str, w) == 0;
}

static void expect_word(Parser *P, const char *w)
{
    if (!word_is(P, w)) {
        char b[128];
        lang_error(P, "bspline_patch: '%s' expected, found %s", w, lang_describe(&P->tok, b,
                                                                                  sizeof b));
    }
    lang_advance(P);
}

/* A whole number in [lo, hi]. */
static int whole(Parser *P, int lo, int hi, const char *what)
{
    Token at = P->tok;
    double x = expr_float(P);
    if (x != (double)(int)x || x < lo || x > hi)
        lang_error_at(P, &at, PT_ERR_PARSE, "bspline_patch %s must be a whole number from %d to %d",
                      what, lo, hi);
    return (int)x;
}

/* '{' FLOAT { ',' FLOAT } '}' into the parser's temporary arena. */
static double *knot_list(Parser *P, const char *what, int *n, Token *open)
{
    *open = P->tok;
    lang_expect(P, '{');
    int cap = 16, c = 0;
    double *k = lang_tmp_alloc(P, (size_t)cap * sizeof *k);
    do {
        if (lang_test(P, '}'))
            break;
        if (c == cap) {
            double *nk = lang_tmp_alloc(P, (size_t)(2 * cap) * sizeof *nk);
            memcpy(nk, k, (size_t)c * sizeof *k);
            k = nk;
            cap *= 2;
        }
        k[c++] = expr_float(P);
    } while (lang_accept(P, ','));
    lang_expect_close(P, '}', what, open);
    *n = c;
    return k;
}

static Object *parse_bspline(Parser *P, const Token *kw)
{
    BsplineDef d;
    expect_word(P, "degree");
    d.deg_u = whole(P, 1, BSPLINE_MAX_DEGREE, "degree");
    lang_expect(P, ',');
    d.deg_v = whole(P, 1, BSPLINE_MAX_DEGREE, "degree");
    Token ou, ov;
    int nku, nkv;
    expect_word(P, "knots_u");
    double *ku = knot_list(P, "knots_u", &nku, &ou);
    expect_word(P, "knots_v");
    double *kv = knot_list(P, "knots_v", &nkv, &ov);
    expect_word(P, "control_points");
    Token oc = P->tok;
    lang_expect(P, '{');
    d.rows = whole(P, 1, 100000, "control_points row count");
    lang_expect(P, ',');
    d.cols = whole(P, 1, 100000, "control_points column count");
    size_t np = (size_t)d.rows * (size_t)d.cols;
    Vec3 *cp = lang_tmp_alloc(P, np * sizeof *cp);
    for (size_t i = 0; i < np; i++) {
        lang_accept(P, ',');
        if (lang_test(P, '}'))
            lang_error(P, "control_points has %zu points, %d x %d = %zu expected", i, d.rows,
                       d.cols, np);
        cp[i] = expr_vector(P);
    }
    lang_accept(P, ',');
    if (!lang_test(P, '}'))
        lang_error(P, "control_points has more than %d x %d = %zu points", d.rows, d.cols, np);
    lang_expect_close(P, '}', "control_points", &oc);
    if (nku != d.rows + d.deg_u + 1)
        lang_error_at(P, &ou, PT_ERR_PARSE,
                      "knots_u has %d knots; %d rows of degree %d need %d", nku, d.rows,
                      d.deg_u, d.rows + d.deg_u + 1);
    if (nkv != d.cols + d.deg_v + 1)
        lang_error_at(P, &ov, PT_ERR_PARSE,
                      "knots_v has %d knots; %d columns of degree %d need %d", nkv, d.cols,
                      d.deg_v, d.cols + d.deg_v + 1);
    d.knots_u = ku;
    d.knots_v = kv;
    d.cp = cp;
    char which;
    const char *err = bspline_check(&d, &which);
    if (err)
        lang_error_at(P, which == 'u' ? &ou : which == 'v' ? &ov : kw, PT_ERR_PARSE,
                      "bspline_patch%s%s: %s", which ? " knots_" : "",
                      which == 'u' ? "u" : which == 'v' ? "v" : "", err);
    int steps = -1;
    if (lang_accept(P, TOK_U_STEPS))
        steps = parse_steps(P);
    if (bspline_pieces(&d) > bspline_max_pieces(steps))
        lang_error_at(P, kw, PT_ERR_PARSE, "bspline_patch has too many pieces (%d, at most %d)",
                      bspline_pieces(&d), bspline_max_pieces(steps));
    Object *o = bspline_new(&P->scene->arena, &d, steps);
    if (!o)
        lang_nomem(P);
    return o;
}
