/* expr.c — lang stage: numeric expressions, evaluated while parsing.
 * Floats, 2- to 5-component vectors and colours (5 components) share one
 * value type (Num) and one precedence-climbing evaluator with POV-Ray's
 * operators: unary + - !, then * /, + -, comparisons, &, |, and ?:.
 * As in POV-Ray (measured with 3.7), comparisons, & | and ?: exist only
 * inside parentheses (P->rel): at top level, in a vector literal and in
 * an argument list, '<' starts a vector and '>' closes one, so
 * `<0,0,0> <1,0,0>` is two vectors and `1 < 2` ends after the 1.  The
 * argument of a one-argument function (`sin(1 < 2)`) is parenthesised
 * and so allows them.
 * A float meeting a vector is promoted to every component; a shorter
 * vector meeting a longer one is padded with zeros. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lang/lang.h"

/* sRGB transfer function constants (IEC 61966-2-1). */
#define SRGB_LINEAR_LIMIT 0.04045 /* encoded values below this are linear */
#define SRGB_LINEAR_SLOPE 12.92

static void ternary(Parser *P, Num *out);

static Num num_float(double f)
{
    Num n = {1, false, {f, 0, 0, 0, 0}};
    return n;
}

static Num num_vec(int dim, double a, double b, double c, double d)
{
    Num n = {dim, false, {a, b, c, d, 0}};
    return n;
}

double expr_srgb_decode(double c)
{
    if (c <= SRGB_LINEAR_LIMIT)
        return c / SRGB_LINEAR_SLOPE;
    return pow((c + 0.055) / 1.055, 2.4);
}

static const char *num_what(const Num *n)
{
    return n->colour ? "colour" : n->dim == 1 ? "float" : "vector";
}

/* Widen a and b to a common size (float -> all components). */
static void promote(Num *a, Num *b)
{
    bool colour = a->colour || b->colour;
    int dim = colour ? 5 : (a->dim > b->dim ? a->dim : b->dim);
    Num *both[2] = {a, b};
    for (int k = 0; k < 2; k++) {
        Num *n = both[k];
        if (n->dim == 1)
            for (int i = 1; i < dim; i++)
                n->v[i] = n->v[0];
        else
            for (int i = n->dim; i < dim; i++)
                n->v[i] = 0.0;
        n->dim = dim;
        n->colour = colour;
    }
}

static void need_float(Parser *P, const Num *n, const Token *at, const char *what)
{
    if (n->dim != 1)
        lang_error_at(P, at, PT_ERR_PARSE, "float expected for %s but found %s expression", what,
                      num_what(n));
}

/* Binary operator levels, lowest first; 0 = not a binary operator here. */
static int binary_level(const Parser *P, int kind)
{
    switch (kind) {
    case '|': return P->rel ? 1 : 0;
    case '&': return P->rel ? 2 : 0;
    case '<': case TOK_LE: case '=': case TOK_NE: case TOK_GE: case '>': return P->rel ? 3 : 0;
    case '+': case '-': return 4;
    case '*': case '/': return 5;
    default: return 0;
    }
}

/* Contract: *a = a OP b for the operator token op (a's level already
 * checked by the caller); a logical or comparison operator needs floats
 * and gives 0 or 1; + - * / promote and work per component; division by
 * a zero component is an error at op. */
static void apply_binary(Parser *P, const Token *op, Num *a, Num *b)
{
    int k = op->kind;
    if (binary_level(P, k) <= 3) {
        if (a->dim != 1 || b->dim != 1) {
            char what[32];
            snprintf(what, sizeof what, "operator %s", lang_kind_name(k));
            need_float(P, a, op, what);
            need_float(P, b, op, what);
        }
        double x = a->v[0], y = b->v[0], r = 0;
        switch (k) {
        case '|': r = (x != 0.0 || y != 0.0); break;
        case '&': r = (x != 0.0 && y != 0.0); break;
        case '<': r = x < y; break;
        case TOK_LE: r = x <= y; break;
        case '=': r = x == y; break;
        case TOK_NE: r = x != y; break;
        case TOK_GE: r = x >= y; break;
        case '>': r = x > y; break;
        default: break;
        }
        a->v[0] = r;
        return;
    }
    if (a->dim != b->dim || a->colour != b->colour)
        promote(a, b);
    for (int i = 0; i < a->dim; i++) {
        switch (k) {
        case '+': a->v[i] += b->v[i]; break;
        case '-': a->v[i] -= b->v[i]; break;
        case '*': a->v[i] *= b->v[i]; break;
        case '/':
            if (b->v[i] == 0.0)
                lang_error_at(P, op, PT_ERR_PARSE, "division by zero");
            a->v[i] /= b->v[i];
            break;
        default: break;
        }
    }
}

/* ---- colours ------------------------------------------------------------ */

Colour expr_num_to_colour(const Num *n)
{
    const double *v = n->v;
    if (n->colour)
        return colour(v[0], v[1], v[2], v[3], v[4]);
    switch (n->dim) {
    case 1: return colour(v[0], v[0], v[0], v[0], v[0]);
    case 2: return colour(v[0], v[1], 0, 0, 0);
    case 3: return colour(v[0], v[1], v[2], 0, 0);
    case 4: return colour(v[0], v[1], v[2], v[3], 0);
    default: return colour(v[0], v[1], v[2], v[3], v[4]);
    }
}

static Num num_from_colour(Colour c)
{
    Num n = {5, true, {c.r, c.g, c.b, c.f, c.t}};
    return n;
}

/* rgb/rgbf/rgbt/rgbft/srgb... VECTOR: which components go where. */
static Num colour_keyword(Parser *P)
{
    int kw = P->tok.kind;
    lang_advance(P);
    Num a = expr_parse(P);
    double v[5] = {0, 0, 0, 0, 0};
    for (int i = 0; i < 5; i++)
        v[i] = a.dim == 1 ? a.v[0] : (i < a.dim ? a.v[i] : 0.0);
    Colour c;
    switch (kw) {
    case TOK_RGB: case TOK_SRGB: c = colour(v[0], v[1], v[2], 0, 0); break;
    case TOK_RGBF: case TOK_SRGBF: c = colour(v[0], v[1], v[2], v[3], 0); break;
    case TOK_RGBT: case TOK_SRGBT: c = colour(v[0], v[1], v[2], 0, v[3]); break;
    default: c = colour(v[0], v[1], v[2], v[3], v[4]); break;
    }
    if (kw == TOK_SRGB || kw == TOK_SRGBF || kw == TOK_SRGBT || kw == TOK_SRGBFT) {
        /* To the working gamma space (linear unless assumed_gamma says not). */
        double g = P->scene->globals.assumed_gamma > 0 ? P->scene->globals.assumed_gamma : 1.0;
        c.r = pow(expr_srgb_decode(c.r), 1.0 / g);
        c.g = pow(expr_srgb_decode(c.g), 1.0 / g);
        c.b = pow(expr_srgb_decode(c.b), 1.0 / g);
    }
    return num_from_colour(c);
}

static bool is_component_keyword(int k)
{
    return k == TOK_RED || k == TOK_GREEN || k == TOK_BLUE || k == TOK_FILTER || k == TOK_TRANSMIT;
}

static int component_index(int k)
{
    switch (k) {
    case TOK_RED: return 0;
    case TOK_GREEN: return 1;
    case TOK_BLUE: return 2;
    case TOK_FILTER: return 3;
    default: return 4;
    }
}

/* { red F | green F | blue F | filter F | transmit F } applied to *c. */
static void colour_modifiers(Parser *P, Colour *c)
{
    while (is_component_keyword(P->tok.kind)) {
        int i = component_index(P->tok.kind);
        lang_advance(P);
        double f = expr_float(P);
        double *comp[5] = {&c->r, &c->g, &c->b, &c->f, &c->t};
        *comp[i] = f;
    }
}

Colour expr_colour(Parser *P)
{
    const char *old = P->expect;
    P->expect = "colour";
    Num n = expr_parse(P);
    Colour c = expr_num_to_colour(&n);
    colour_modifiers(P, &c);
    P->expect = old;
    return c;
}

/* ---- functions ------------------------------------------------------------ */

/* Float argument list "( F {, F} )" of at least min and at most max. */
static int float_args(Parser *P, const Token *fn, double *out, int min, int max)
{
    Token open = P->tok;
    lang_expect(P, '(');
    int n = 0;
    bool save = P->rel;
    P->rel = max == 1;
    do {
        if (n == max)
            lang_error(P, "too many arguments to '%s'", lang_kind_name(fn->kind));
        out[n++] = expr_float(P);
    } while (lang_accept(P, ','));
    P->rel = save;
    if (n < min)
        lang_error(P, "'%s' needs %d arguments", lang_kind_name(fn->kind), min);
    lang_expect_close(P, ')', lang_kind_name(fn->kind), &open);
    return n;
}

static void vector_args(Parser *P, const Token *fn, Vec3 *out, int n)
{
    Token open = P->tok;
    lang_expect(P, '(');
    bool save = P->rel;
    P->rel = false;
    for (int i = 0; i < n; i++) {
        if (i)
            lang_expect(P, ',');
        out[i] = expr_vector(P);
    }
    P->rel = save;
    lang_expect_close(P, ')', lang_kind_name(fn->kind), &open);
}

static _Noreturn void domain_error(Parser *P, const Token *fn, double x)
{
    lang_error_at(P, fn, PT_ERR_PARSE, "domain error: %s(%g) is undefined", lang_kind_name(fn->kind),
                  x);
}

static Num call_function(Parser *P)
{
    Token fn = P->tok;
    lang_advance(P);
    double a[64];
    Vec3 w[2];
    switch (fn.kind) {
    case TOK_ATAN2: float_args(P, &fn, a, 2, 2); return num_float(atan2(a[0], a[1]));
    case TOK_POW:
        float_args(P, &fn, a, 2, 2);
        if ((a[0] < 0 && a[1] != floor(a[1])) || (a[0] == 0 && a[1] < 0))
            domain_error(P, &fn, a[0]);
        return num_float(pow(a[0], a[1]));
    case TOK_MOD:
        float_args(P, &fn, a, 2, 2);
        if (a[1] == 0.0)
            lang_error_at(P, &fn, PT_ERR_PARSE, "division by zero in 'mod'");
        return num_float(fmod(a[0], a[1]));
    case TOK_MIN: case TOK_MAX: {
        int n = float_args(P, &fn, a, 1, 64);
        double r = a[0];
        for (int i = 1; i < n; i++)
            r = fn.kind == TOK_MIN ? fmin(r, a[i]) : fmax(r, a[i]);
        return num_float(r);
    }
    case TOK_VLENGTH: vector_args(P, &fn, w, 1); return num_float(v3_len(w[0]));
    case TOK_VNORMALIZE:
        vector_args(P, &fn, w, 1);
        if (v3_len(w[0]) == 0.0)
            lang_error_at(P, &fn, PT_ERR_PARSE, "vnormalize of a zero-length vector");
        w[0] = v3_norm(w[0]);
        return num_vec(3, w[0].x, w[0].y, w[0].z, 0);
    case TOK_VDOT: vector_args(P, &fn, w, 2); return num_float(v3_dot(w[0], w[1]));
    case TOK_VCROSS:
        vector_args(P, &fn, w, 2);
        w[0] = v3_cross(w[0], w[1]);
        return num_vec(3, w[0].x, w[0].y, w[0].z, 0);
    case TOK_VROTATE: {
        vector_args(P, &fn, w, 2);
        Transform t;
        transform_rotate(&t, w[1]);
        w[0] = matrix_point(&t.fwd, w[0]);
        return num_vec(3, w[0].x, w[0].y, w[0].z, 0);
    }
    default: break;
    }
    float_args(P, &fn, a, 1, 1);
    double x = a[0];
    switch (fn.kind) {
    case TOK_SIN: return num_float(sin(x));
    case TOK_COS: return num_float(cos(x));
    case TOK_TAN: return num_float(tan(x));
    case TOK_ASIN: if (x < -1 || x > 1) domain_error(P, &fn, x); return num_float(asin(x));
    case TOK_ACOS: if (x < -1 || x > 1) domain_error(P, &fn, x); return num_float(acos(x));
    case TOK_ATAN: return num_float(atan(x));
    case TOK_SQRT: if (x < 0) domain_error(P, &fn, x); return num_float(sqrt(x));
    case TOK_EXP: return num_float(exp(x));
    case TOK_LOG: if (x <= 0) domain_error(P, &fn, x); return num_float(log10(x));
    case TOK_LN: if (x <= 0) domain_error(P, &fn, x); return num_float(log(x));
    case TOK_ABS: return num_float(fabs(x));
    case TOK_FLOOR: return num_float(floor(x));
    case TOK_CEIL: return num_float(ceil(x));
    case TOK_INT: return num_float(trunc(x));
    case TOK_DEGREES: return num_float(x * 180.0 / M_PI);
    case TOK_SINH: return num_float(sinh(x));
    case TOK_COSH: return num_float(cosh(x));
    case TOK_TANH: return num_float(tanh(x));
    case TOK_ASINH: return num_float(asinh(x));
    case TOK_ACOSH: if (x < 1) domain_error(P, &fn, x); return num_float(acosh(x));
    case TOK_ATANH: if (x <= -1 || x >= 1) domain_error(P, &fn, x); return num_float(atanh(x));
    default: return num_float(x * M_PI / 180.0); /* radians */
    }
}

static bool is_function(int k)
{
    switch (k) {
    case TOK_SIN: case TOK_COS: case TOK_TAN: case TOK_ASIN: case TOK_ACOS: case TOK_ATAN:
    case TOK_ATAN2: case TOK_SQRT: case TOK_POW: case TOK_EXP: case TOK_LOG: case TOK_LN:
    case TOK_ABS: case TOK_MIN: case TOK_MAX: case TOK_FLOOR: case TOK_CEIL: case TOK_INT:
    case TOK_MOD: case TOK_DEGREES: case TOK_RADIANS: case TOK_VLENGTH: case TOK_VNORMALIZE:
    case TOK_VDOT: case TOK_VCROSS: case TOK_VROTATE: case TOK_SINH: case TOK_COSH:
    case TOK_TANH: case TOK_ASINH: case TOK_ACOSH: case TOK_ATANH:
        return true;
    default:
        return false;
    }
}

/* ---- primaries ----------------------------------------------------------------- */

/* Values are passed by pointer through the levels below (a Num is 48
 * bytes); each level writes its result into *out. */

static void set_float(Num *out, double f)
{
    out->dim = 1;
    out->colour = false;
    out->v[0] = f;
}

static void set_vec(Num *out, int dim, double a, double b, double c, double d)
{
    out->dim = dim;
    out->colour = false;
    out->v[0] = a;
    out->v[1] = b;
    out->v[2] = c;
    out->v[3] = d;
    out->v[4] = 0.0;
}

/* '<' EXPR { [','] EXPR } '>'   (2 to 5 float components)
 * Commas are optional, as in POV-Ray: `<0.95 0.95 0.95>`.  A sign after
 * a component is the binary operator, so `<1 -1 0>` is <0, 0> (POV-Ray
 * 3.7 gives the same). */
static void vector_literal(Parser *P, Num *out)
{
    Token open = P->tok;
    lang_advance(P);
    Num n = {0, false, {0}};
    bool save = P->rel;
    P->rel = false;
    for (;;) {
        if (n.dim == 5)
            lang_error(P, "a vector has at most 5 components");
        Token at = P->tok;
        Num c;
        ternary(P, &c);
        if (c.dim != 1)
            need_float(P, &c, &at, "a vector component");
        n.v[n.dim++] = c.v[0];
        if (!lang_accept(P, ',') && (P->tok.kind == '>' || !expr_starts(P)))
            break;
    }
    P->rel = save;
    if (n.dim < 2)
        lang_error(P, "a vector needs at least 2 components ('<' at line %d)", open.line);
    lang_expect_close(P, '>', "<", &open);
    *out = n;
}

static void primary(Parser *P, Num *out);

static void identifier_value(Parser *P, Num *out)
{
    if (P->decl_held) {
        lang_release_held(P);
        primary(P, out);
        return;
    }
    Binding *b = sym_lookup(&P->tok);
    if (!b)
        lang_error(P, "undeclared identifier '%s'", P->tok.str);
    const Value *v = &b->val;
    if (v->kind == VAL_FLOAT) {
        set_float(out, v->num.v[0]);
        lang_advance(P);
        return;
    }
    if (v->kind == VAL_VECTOR || v->kind == VAL_COLOUR) {
        *out = v->num;
        lang_advance(P);
        return;
    }
    if (v->kind == VAL_ARRAY) {
        Token name = P->tok;
        const Value *e = array_rvalue(P, v->p.arr);
        if (e->kind == VAL_FLOAT || e->kind == VAL_VECTOR || e->kind == VAL_COLOUR) {
            *out = e->num;
            return;
        }
        lang_error_at(P, &name, PT_ERR_PARSE, "%s expected but found %s element of array '%s'",
                      P->expect ? P->expect : "expression", sym_kind_name(e->kind), name.str);
    }
    if (v->kind == VAL_FUNCTION) {
        *out = func_call_expr(P, v->p.fn);
        return;
    }
    lang_error(P, "%s expected but found %s identifier '%s'", P->expect ? P->expect : "expression",
               sym_kind_name(v->kind), P->tok.str);
}

/* STRING_COMPARISON = STRING ('<' | '<=' | '=' | '!=' | '>=' | '>') STRING,
 * inside parentheses only, as the other comparisons: 1 or 0 by byte order
 * (measured on POV-Ray 3.7: ("B" < "a") is 1, ("ab" >= "a") is 1, and
 * (S = "xy") works in #if). */
static void string_comparison(Parser *P, Num *out)
{
    const char *a = str_parse(P);
    Token op = P->tok;
    int k = op.kind;
    if (k != '<' && k != TOK_LE && k != '=' && k != TOK_NE && k != TOK_GE && k != '>')
        lang_error(P, "comparison operator expected after a string in an expression");
    lang_advance(P);
    if (!str_starts(P))
        lang_error(P, "string expected after operator %s", lang_kind_name(k));
    const char *b = str_parse(P);
    int c = strcmp(a, b);
    bool r = k == '<' ? c < 0 : k == TOK_LE ? c <= 0 : k == '=' ? c == 0
           : k == TOK_NE ? c != 0 : k == TOK_GE ? c >= 0 : c > 0;
    set_float(out, r ? 1.0 : 0.0);
}

/* PRIMARY = NUMBER | '(' EXPR ')' | VECTOR_LITERAL | IDENT | CONSTANT
 *         | FUNCTION '(' ARGS ')' | COLOUR_KEYWORD EXPR | (color|colour) COLOUR
 *         | (red|green|blue|filter|transmit) FLOAT */
static void primary(Parser *P, Num *out)
{
    if (P->have_pending) {
        P->have_pending = false;
        *out = P->pending;
        return;
    }
    if (P->rel && str_starts(P)) {
        string_comparison(P, out);
        return;
    }
    int kind = P->tok.kind;
    switch (kind) {
    case TOK_NUMBER:
        set_float(out, P->tok.num);
        lang_advance(P);
        return;
    case '(': {
        Token open = P->tok;
        lang_enter(P);
        lang_advance(P);
        bool save = P->rel;
        P->rel = true;
        ternary(P, out);
        P->rel = save;
        lang_expect_close(P, ')', "(", &open);
        lang_leave(P);
        return;
    }
    case '<':
        lang_enter(P);
        vector_literal(P, out);
        lang_leave(P);
        return;
    case TOK_IDENT: identifier_value(P, out); return;
    case TOK_X: lang_advance(P); set_vec(out, 3, 1, 0, 0, 0); return;
    case TOK_Y: lang_advance(P); set_vec(out, 3, 0, 1, 0, 0); return;
    case TOK_Z: lang_advance(P); set_vec(out, 3, 0, 0, 1, 0); return;
    case TOK_T: lang_advance(P); set_vec(out, 4, 0, 0, 0, 1); return;
    case TOK_U: lang_advance(P); set_vec(out, 2, 1, 0, 0, 0); return;
    case TOK_V: lang_advance(P); set_vec(out, 2, 0, 1, 0, 0); return;
    case TOK_PI: lang_advance(P); set_float(out, M_PI); return;
    case TOK_TRUE: case TOK_YES: case TOK_ON: lang_advance(P); set_float(out, 1.0); return;
    case TOK_FALSE: case TOK_NO: case TOK_OFF: lang_advance(P); set_float(out, 0.0); return;
    case TOK_VERSION: lang_advance(P); set_float(out, P->scene->globals.version); return;
    case TOK_CLOCK: lang_advance(P); set_float(out, P->opt ? P->opt->clock : 0.0); return;
    case TOK_IMAGE_WIDTH: lang_advance(P); set_float(out, P->opt ? P->opt->width : 320); return;
    case TOK_IMAGE_HEIGHT:
        lang_advance(P);
        set_float(out, P->opt ? P->opt->height : 240);
        return;
    case TOK_RGB: case TOK_RGBF: case TOK_RGBT: case TOK_RGBFT:
    case TOK_SRGB: case TOK_SRGBF: case TOK_SRGBT: case TOK_SRGBFT:
        lang_enter(P);
        *out = colour_keyword(P);
        lang_leave(P);
        return;
    case TOK_COLOR: case TOK_COLOUR:
        lang_enter(P);
        lang_advance(P);
        /* POV-Ray refuses a second colour keyword here (measured: in a
         * pigment, a background, a light and a #declare); fog's own
         * 'color' item takes one before its colour (src/lang/atmos.c). */
        if (P->tok.kind == TOK_COLOR || P->tok.kind == TOK_COLOUR)
            lang_error_at(P, &P->tok, PT_ERR_PARSE,
                          "'%s' twice: POV-Ray accepts 'color color' only in fog", P->tok.str);
        *out = num_from_colour(expr_colour(P));
        lang_leave(P);
        return;
    case TOK_RED: case TOK_GREEN: case TOK_BLUE: case TOK_FILTER: case TOK_TRANSMIT: {
        Colour c = colour(0, 0, 0, 0, 0);
        colour_modifiers(P, &c);
        *out = num_from_colour(c);
        return;
    }
    default: break;
    }
    if (is_function(kind)) {
        lang_enter(P);
        *out = call_function(P);
        lang_leave(P);
        return;
    }
    if (builtin_is_float(kind)) {
        lang_enter(P);
        *out = builtin_call(P);
        lang_leave(P);
        return;
    }
    lang_reject_unsupported(P);
    char b[128];
    lang_error(P, "%s expected but found %s", P->expect ? P->expect : "expression",
               lang_describe(&P->tok, b, sizeof b));
}

/* POSTFIX = PRIMARY { '.' COMPONENT } */
static void postfix(Parser *P, Num *n)
{
    primary(P, n);
    while (P->tok.kind == '.') {
        lang_advance(P);
        Token c = P->tok;
        int i;
        switch (c.kind) {
        case TOK_X: case TOK_U: case TOK_RED: i = 0; break;
        case TOK_Y: case TOK_V: case TOK_GREEN: i = 1; break;
        case TOK_Z: case TOK_BLUE: i = 2; break;
        case TOK_T: case TOK_FILTER: i = 3; break;
        case TOK_TRANSMIT: i = 4; break;
        case TOK_GRAY: i = 5; break;
        default: lang_error(P, "component name (x, y, z, t, u, v, red, ...) expected after '.'");
        }
        if (n->dim == 1)
            lang_error(P, "a float has no component '.%s'", lang_kind_name(c.kind));
        if (i == 5) {
            /* POV-Ray's grey value of a colour: luminance weights .297 .589 .114 */
            set_float(n, 0.297 * n->v[0] + 0.589 * n->v[1] + 0.114 * n->v[2]);
        } else {
            if (i >= n->dim)
                lang_error(P, "a %d-component vector has no component '.%s'", n->dim,
                           lang_kind_name(c.kind));
            set_float(n, n->v[i]);
        }
        lang_advance(P);
    }
}

/* UNARY = ( '-' | '+' | '!' ) UNARY | POSTFIX */
static void unary(Parser *P, Num *n)
{
    int kind = P->tok.kind;
    if (kind != '-' && kind != '+' && kind != '!') {
        postfix(P, n);
        return;
    }
    Token t = P->tok;
    lang_enter(P);
    lang_advance(P);
    unary(P, n);
    lang_leave(P);
    if (kind == '-') {
        for (int i = 0; i < n->dim; i++)
            n->v[i] = -n->v[i];
    } else if (kind == '!') {
        need_float(P, n, &t, "operator !");
        n->v[0] = n->v[0] == 0.0;
    }
}

/* BINARY(k) = UNARY { OP(level >= k) BINARY(level + 1) }  — precedence
 * climbing.  The recursion is bounded by the five levels; nesting through
 * parentheses, vectors and calls is guarded in primary().  Two floats
 * under + - * / take a fast path. */
static void binary(Parser *P, int min_level, Num *a)
{
    unary(P, a);
    for (;;) {
        int level = binary_level(P, P->tok.kind);
        if (level == 0 || level < min_level)
            return;
        Token op = P->tok;
        lang_advance(P);
        Num b;
        binary(P, level + 1, &b);
        if (a->dim == 1 && b.dim == 1) {
            switch (op.kind) {
            case '+': a->v[0] += b.v[0]; continue;
            case '-': a->v[0] -= b.v[0]; continue;
            case '*': a->v[0] *= b.v[0]; continue;
            case '/':
                if (b.v[0] != 0.0) {
                    a->v[0] /= b.v[0];
                    continue;
                }
                break;
            default: break;
            }
        }
        apply_binary(P, &op, a, &b);
    }
}

/* EXPR = BINARY [ '?' EXPR ':' EXPR ] */
static void ternary(Parser *P, Num *c)
{
    Token at = P->tok;
    binary(P, 1, c);
    if (P->tok.kind == '?' && P->rel) {
        need_float(P, c, &at, "the condition of '?:'");
        lang_enter(P);
        lang_advance(P);
        Num a, b;
        ternary(P, &a);
        lang_expect(P, ':');
        ternary(P, &b);
        *c = c->v[0] != 0.0 ? a : b;
        lang_leave(P);
    }
}

bool expr_starts(Parser *P)
{
    int k = P->tok.kind;
    if (k == TOK_NUMBER || k == '(' || k == '<' || k == '-' || k == '+' || k == '!')
        return true;
    if (k == TOK_IDENT && P->decl_held) {
        lang_release_held(P);
        return expr_starts(P);
    }
    if (k == TOK_IDENT) {
        Binding *b = sym_lookup(&P->tok);
        return !b || b->val.kind == VAL_FLOAT || b->val.kind == VAL_VECTOR ||
               b->val.kind == VAL_COLOUR || b->val.kind == VAL_ARRAY ||
               b->val.kind == VAL_FUNCTION;
    }
    switch (k) {
    case TOK_X: case TOK_Y: case TOK_Z: case TOK_T: case TOK_U: case TOK_V: case TOK_PI:
    case TOK_TRUE: case TOK_YES: case TOK_ON: case TOK_FALSE: case TOK_NO: case TOK_OFF:
    case TOK_VERSION: case TOK_CLOCK: case TOK_IMAGE_WIDTH: case TOK_IMAGE_HEIGHT:
    case TOK_RGB: case TOK_RGBF: case TOK_RGBT: case TOK_RGBFT: case TOK_SRGB: case TOK_SRGBF:
    case TOK_SRGBT: case TOK_SRGBFT: case TOK_COLOR: case TOK_COLOUR: case TOK_RED:
    case TOK_GREEN: case TOK_BLUE: case TOK_FILTER: case TOK_TRANSMIT:
        return true;
    default:
        return is_function(k) || builtin_is_float(k);
    }
}

Num expr_parse(Parser *P)
{
    Num n;
    lang_enter(P);
    ternary(P, &n);
    lang_leave(P);
    return n;
}

double expr_float(Parser *P)
{
    const char *old = P->expect;
    P->expect = "float";
    Token at = P->tok;
    Num n;
    lang_enter(P);
    ternary(P, &n);
    lang_leave(P);
    if (n.dim != 1)
        lang_error_at(P, &at, PT_ERR_PARSE, "float expected but found %s expression", num_what(&n));
    P->expect = old;
    return n.v[0];
}

Vec3 expr_vector(Parser *P)
{
    const char *old = P->expect;
    P->expect = "vector";
    Num n;
    lang_enter(P);
    ternary(P, &n);
    lang_leave(P);
    P->expect = old;
    if (n.dim == 1)
        return v3(n.v[0], n.v[0], n.v[0]);
    return v3(n.v[0], n.v[1], n.dim > 2 ? n.v[2] : 0.0);
}
