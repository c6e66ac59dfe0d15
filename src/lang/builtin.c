/* builtin.c — lang stage: the built-in functions beyond arithmetic: string
 * expressions (concat str chr substr strupr strlwr vstr), float functions
 * of strings and identifiers (strlen strcmp val asc file_exists defined
 * dimensions dimension_size), random streams (seed rand), select, div,
 * bitwise_and/or/xor, vaxis_rotate, and the read-only values clock_delta
 * and frame_number.  Behaviour checked against POV-Ray 3.7 with #debug. */
#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lang/lang.h"
#include "render/pattern.h" /* vturbulence: the noise is a pure function */
#include "util/alloc.h"

/* POV-Ray 3.7's random streams: a 32-bit linear congruential generator,
 * state' = state * 1812433253 + 12345 (mod 2^32), value = state' / (2^32 - 1);
 * seed(F) starts a stream at (unsigned)(int)F.  Found by comparing long
 * sequences printed by povray (tests/unit/test_builtin.c). */
#define RNG_MUL 1812433253u
#define RNG_ADD 12345u
#define RNG_DIV 4294967295.0

/* ---- strings --------------------------------------------------------------- */

static const char *str_arg(Parser *P);

static char *tmp_strdup(Parser *P, const char *s, size_t n)
{
    char *d = lang_tmp_alloc(P, n + 1);
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

bool str_starts(Parser *P)
{
    switch (P->tok.kind) {
    case TOK_STRING: case TOK_CONCAT: case TOK_STR: case TOK_CHR: case TOK_SUBSTR:
    case TOK_STRUPR: case TOK_STRLWR: case TOK_VSTR:
        return true;
    case TOK_IDENT: {
        Binding *b = sym_lookup(&P->tok);
        return b && b->val.kind == VAL_STRING;
    }
    default:
        return false;
    }
}

static void open_paren(Parser *P, Token *open)
{
    *open = P->tok;
    lang_expect(P, '(');
}

static void close_paren(Parser *P, const Token *fn, const Token *open)
{
    lang_expect_close(P, ')', lang_kind_name(fn->kind), open);
}

/* POV-Ray's str(V, L, P): printf("%*.*f") with width |L| (zero padded
 * when L < 0) and P decimals (6 when P < 0). */
static const char *format_float(Parser *P, double v, int len, int prec)
{
    char buf[512];
    if (prec < 0)
        prec = 6;
    if (prec > 60)
        prec = 60;
    int w = abs(len) > 100 ? 100 : abs(len);
    if (fabs(v) >= 1e300)
        snprintf(buf, sizeof buf, "%g", v);
    else if (len < 0)
        snprintf(buf, sizeof buf, "%0*.*f", w, prec, v);
    else
        snprintf(buf, sizeof buf, "%*.*f", w, prec, v);
    return tmp_strdup(P, buf, strlen(buf));
}

/* STRING_EXPR = STRING | STRING_IDENT | concat '(' S {',' S} ')'
 *   | str '(' F ',' F ',' F ')' | chr '(' F ')' | substr '(' S ',' F ',' F ')'
 *   | strupr '(' S ')' | strlwr '(' S ')' | vstr '(' F ',' V ',' S ',' F ',' F ')' */
const char *str_parse(Parser *P)
{
    Token t = P->tok, open;
    switch (t.kind) {
    case TOK_STRING: lang_advance(P); return t.str;
    case TOK_IDENT: {
        Binding *b = sym_lookup(&t);
        if (b && b->val.kind == VAL_STRING) {
            lang_advance(P);
            return b->val.str;
        }
        if (b && b->val.kind == VAL_ARRAY) {
            const Value *v = array_rvalue(P, b->val.p.arr);
            if (v->kind != VAL_STRING)
                lang_error_at(P, &t, PT_ERR_PARSE, "string expected but found %s array element",
                              sym_kind_name(v->kind));
            return v->str;
        }
        if (!b)
            lang_error(P, "undeclared identifier '%s'", t.str);
        lang_error(P, "string expected but found %s identifier '%s'", sym_kind_name(b->val.kind),
                   t.str);
    }
    case TOK_CONCAT: {
        lang_advance(P);
        open_paren(P, &open);
        size_t n = 0, cap = 64;
        char *acc = lang_tmp_alloc(P, cap);
        do {
            const char *s = str_arg(P);
            size_t k = strlen(s);
            if (n + k + 1 > cap) {
                while (n + k + 1 > cap)
                    cap *= 2;
                char *na = lang_tmp_alloc(P, cap);
                memcpy(na, acc, n);
                acc = na;
            }
            memcpy(acc + n, s, k);
            n += k;
        } while (lang_accept(P, ','));
        acc[n] = '\0';
        close_paren(P, &t, &open);
        return acc;
    }
    case TOK_STR: {
        lang_advance(P);
        open_paren(P, &open);
        double v = expr_float(P);
        lang_expect(P, ',');
        double len = expr_float(P);
        lang_expect(P, ',');
        double prec = expr_float(P);
        close_paren(P, &t, &open);
        return format_float(P, v, (int)len, (int)prec);
    }
    case TOK_CHR: {
        lang_advance(P);
        open_paren(P, &open);
        Token at = P->tok;
        double v = expr_float(P);
        close_paren(P, &t, &open);
        if (v < 1 || v > 255)
            lang_error_at(P, &at, PT_ERR_PARSE, "chr(%g): character code out of range 1..255", v);
        char c = (char)(int)v;
        return tmp_strdup(P, &c, 1);
    }
    case TOK_SUBSTR: {
        lang_advance(P);
        open_paren(P, &open);
        const char *s = str_arg(P);
        lang_expect(P, ',');
        Token at = P->tok;
        int start = (int)expr_float(P);
        lang_expect(P, ',');
        int len = (int)expr_float(P);
        close_paren(P, &t, &open);
        int n = (int)strlen(s);
        if (start < 1 || len < 0 || start - 1 + len > n)
            lang_error_at(P, &at, PT_ERR_PARSE,
                          "substr(\"%.40s\", %d, %d) is outside the string (length %d)", s, start,
                          len, n);
        return tmp_strdup(P, s + start - 1, (size_t)len);
    }
    case TOK_STRUPR: case TOK_STRLWR: {
        lang_advance(P);
        open_paren(P, &open);
        const char *s = str_arg(P);
        close_paren(P, &t, &open);
        char *d = tmp_strdup(P, s, strlen(s));
        for (char *q = d; *q; q++)
            *q = (char)(t.kind == TOK_STRUPR ? toupper((unsigned char)*q)
                                             : tolower((unsigned char)*q));
        return d;
    }
    case TOK_VSTR: {
        lang_advance(P);
        open_paren(P, &open);
        int n = (int)expr_float(P);
        lang_expect(P, ',');
        Num v = expr_parse(P);
        lang_expect(P, ',');
        const char *sep = str_arg(P);
        lang_expect(P, ',');
        int len = (int)expr_float(P);
        lang_expect(P, ',');
        int prec = (int)expr_float(P);
        close_paren(P, &t, &open);
        if (n < 1) n = 1;
        if (n > 5) n = 5;
        char buf[1024] = "";
        for (int i = 0; i < n; i++) {
            double c = v.dim == 1 ? v.v[0] : (i < v.dim ? v.v[i] : 0.0);
            size_t u = strlen(buf);
            snprintf(buf + u, sizeof buf - u, "%s%s", i ? sep : "", format_float(P, c, len, prec));
        }
        return tmp_strdup(P, buf, strlen(buf));
    }
    default: break;
    }
    lang_reject_unsupported(P);
    char b[128];
    lang_error(P, "string expected but found %s", lang_describe(&t, b, sizeof b));
}

/* A string argument inside a call: top-level rules (no comparisons). */
static const char *str_arg(Parser *P)
{
    bool save = P->rel;
    P->rel = false;
    const char *s = str_parse(P);
    P->rel = save;
    return s;
}

/* ---- float functions -------------------------------------------------------- */

bool builtin_is_float(int kind)
{
    switch (kind) {
    case TOK_STRLEN: case TOK_STRCMP: case TOK_VAL: case TOK_ASC: case TOK_FILE_EXISTS:
    case TOK_DEFINED: case TOK_DIMENSIONS: case TOK_DIMENSION_SIZE: case TOK_SEED:
    case TOK_RAND: case TOK_SELECT: case TOK_DIV: case TOK_BITWISE_AND: case TOK_BITWISE_OR:
    case TOK_BITWISE_XOR: case TOK_VAXIS_ROTATE: case TOK_CLOCK_DELTA: case TOK_CLOCK_ON: case TOK_FRAME_NUMBER:
    case TOK_VTURBULENCE: case TOK_MIN_EXTENT: case TOK_MAX_EXTENT:
        return true;
    default:
        return false;
    }
}

static Num num1(double f)
{
    Num n = {1, false, {f, 0, 0, 0, 0}};
    return n;
}

/* A new random stream starting at `start`; its number is returned. */
static double new_stream(Parser *P, double start)
{
    if (P->nrng == P->caprng) {
        int ncap = P->caprng ? P->caprng * 2 : 16;
        unsigned *nr = pt_realloc(P->rng, (size_t)ncap * sizeof *nr);
        if (!nr)
            lang_nomem(P);
        P->rng = nr;
        P->caprng = ncap;
    }
    /* As x86's truncating conversion does in povray: out of int range
     * (or NaN) gives INT_MIN. */
    int i = (start > -2147483649.0 && start < 2147483648.0) ? (int)start : INT_MIN;
    P->rng[P->nrng] = (unsigned)i;
    return P->nrng++;
}

double builtin_rand_next(unsigned *state)
{
    *state = *state * RNG_MUL + RNG_ADD;
    return *state / RNG_DIV;
}

/* An array identifier argument (for dimensions / dimension_size). */
static const Array *array_arg(Parser *P)
{
    Binding *b = sym_lookup(&P->tok);
    if (!b || b->val.kind != VAL_ARRAY)
        lang_error(P, "array identifier expected");
    lang_advance(P);
    return b->val.p.arr;
}

static bool file_found(Parser *P, const char *name)
{
    char buf[4096];
    if (name[0] == '/')
        return access(name, R_OK) == 0;
    const char *main_name = P->files[0]->name;
    const char *slash = strrchr(main_name, '/');
    if (slash)
        snprintf(buf, sizeof buf, "%.*s/%s", (int)(slash - main_name), main_name, name);
    else
        snprintf(buf, sizeof buf, "%s", name);
    if (access(buf, R_OK) == 0)
        return true;
    for (int i = 0; P->opt && i < P->opt->n_library_paths; i++) {
        snprintf(buf, sizeof buf, "%s/%s", P->opt->library_paths[i], name);
        if (access(buf, R_OK) == 0)
            return true;
    }
    return false;
}

/* Float arguments "( F {, F} )": between min and max of them. */
static int floats(Parser *P, const Token *fn, double *a, int min, int max)
{
    Token open;
    open_paren(P, &open);
    bool save = P->rel;
    P->rel = false;
    int n = 0;
    do {
        if (n == max)
            lang_error(P, "too many arguments to '%s'", lang_kind_name(fn->kind));
        a[n++] = expr_float(P);
    } while (lang_accept(P, ','));
    P->rel = save;
    if (n < min)
        lang_error(P, "'%s' needs at least %d arguments", lang_kind_name(fn->kind), min);
    close_paren(P, fn, &open);
    return n;
}

Num builtin_call(Parser *P)
{
    Token fn = P->tok, open;
    lang_advance(P);
    double a[16];
    switch (fn.kind) {
    case TOK_CLOCK_DELTA: return num1(0.0);  /* a single frame, as povray without +KFI/+KFF */
    case TOK_CLOCK_ON: return num1(0.0);     /* no animation loop (measured: 0 in POV-Ray 3.7 without one) */
    case TOK_FRAME_NUMBER: return num1(0.0);
    case TOK_VTURBULENCE: {
        /* vturbulence(Lambda, Omega, Octaves, Point): the displacement a
         * pattern's turbulence 1 gives at Point (measured: the same values
         * as a gradient pattern's turbulence, to 1e-15; octaves taken as
         * an integer, below 1 none). */
        open_paren(P, &open);
        bool save = P->rel;
        P->rel = false;
        Turbulence t = {{1, 1, 1}, 0, 0, 0};
        t.lambda = expr_float(P);
        lang_expect(P, ',');
        t.omega = expr_float(P);
        lang_expect(P, ',');
        double oct = expr_float(P);
        lang_expect(P, ',');
        Vec3 at = expr_vector(P);
        P->rel = save;
        close_paren(P, &fn, &open);
        t.octaves = oct < 1.0 ? 1 : oct > 10.0 ? 10 : (int)oct;
        Vec3 d = pattern_turbulence(&t, at);
        Num n = {3, false, {d.x, d.y, d.z, 0, 0}};
        return n;
    }
    case TOK_SEED: floats(P, &fn, a, 1, 1); return num1(new_stream(P, a[0]));
    case TOK_RAND: {
        open_paren(P, &open);
        Binding *b = sym_lookup(&P->tok);
        if (!b || b->val.kind != VAL_FLOAT)
            lang_error(P, "random stream identifier (from seed()) expected in 'rand'");
        double id = b->val.num.v[0];
        if (id < 0 || id >= P->nrng || id != floor(id))
            lang_error(P, "'%s' is not a random stream made by seed()", P->tok.str);
        lang_advance(P);
        close_paren(P, &fn, &open);
        return num1(builtin_rand_next(&P->rng[(int)id]));
    }
    case TOK_SELECT: {
        int n = floats(P, &fn, a, 3, 4);
        if (n == 3)
            return num1(a[0] < 0 ? a[1] : a[2]);
        return num1(a[0] < 0 ? a[1] : a[0] == 0 ? a[2] : a[3]);
    }
    case TOK_DIV:
        floats(P, &fn, a, 2, 2);
        if (a[1] == 0.0)
            lang_error_at(P, &fn, PT_ERR_PARSE, "division by zero in 'div'");
        return num1(trunc(a[0] / a[1]));
    case TOK_BITWISE_AND: case TOK_BITWISE_OR: case TOK_BITWISE_XOR: {
        int n = floats(P, &fn, a, 2, 16);
        long long r = (long long)a[0];
        for (int i = 1; i < n; i++) {
            long long x = (long long)a[i];
            r = fn.kind == TOK_BITWISE_AND ? (r & x) : fn.kind == TOK_BITWISE_OR ? (r | x) : (r ^ x);
        }
        return num1((double)r);
    }
    case TOK_VAXIS_ROTATE: {
        open_paren(P, &open);
        bool save = P->rel;
        P->rel = false;
        Vec3 v = expr_vector(P);
        lang_expect(P, ',');
        Token at = P->tok;
        Vec3 ax = expr_vector(P);
        lang_expect(P, ',');
        double ang = expr_float(P);
        P->rel = save;
        close_paren(P, &fn, &open);
        if (v3_len(ax) == 0.0)
            lang_error_at(P, &at, PT_ERR_PARSE, "vaxis_rotate about a zero-length axis");
        /* Rodrigues' rotation; the same sense as POV-Ray's `rotate` about
         * x, y or z (checked against vrotate). */
        Vec3 k = v3_norm(ax);
        double th = ang * M_PI / 180.0, c = cos(th), s = sin(th);
        Vec3 r = v3_add(v3_add(v3_scale(v, c), v3_scale(v3_cross(k, v), s)),
                        v3_scale(k, v3_dot(k, v) * (1 - c)));
        Num n = {3, false, {r.x, r.y, r.z, 0, 0}};
        return n;
    }
    case TOK_MIN_EXTENT:
    case TOK_MAX_EXTENT: {
        /* The corners of the object's world bounding box.  An unbounded
         * object (plane, inverse...) gives -/+1e10 on every axis, as in
         * POV-Ray 3.7 (measured: min_extent(plane { y, 0 })). */
        open_paren(P, &open);
        if (P->tok.kind != TOK_IDENT)
            lang_error(P, "object identifier expected in %s()",
                       fn.kind == TOK_MIN_EXTENT ? "min_extent" : "max_extent");
        Object *o = array_object_ref(P);
        close_paren(P, &fn, &open);
        object_prepare(o);
        BBox b = object_world_box(o);
        double lim = LANG_EXTENT_INFINITE;
        Vec3 c = fn.kind == TOK_MIN_EXTENT ? b.lo : b.hi;
        if (bbox_is_infinite(&b))
            c = fn.kind == TOK_MIN_EXTENT ? v3(-lim, -lim, -lim) : v3(lim, lim, lim);
        c.x = fmax(-lim, fmin(lim, c.x));
        c.y = fmax(-lim, fmin(lim, c.y));
        c.z = fmax(-lim, fmin(lim, c.z));
        Num n = {3, false, {c.x, c.y, c.z, 0, 0}};
        return n;
    }
    case TOK_DIMENSIONS: {
        open_paren(P, &open);
        const Array *arr = array_arg(P);
        close_paren(P, &fn, &open);
        return num1(arr->ndims);
    }
    case TOK_DIMENSION_SIZE: {
        open_paren(P, &open);
        const Array *arr = array_arg(P);
        lang_expect(P, ',');
        Token at = P->tok;
        int d = (int)expr_float(P);
        close_paren(P, &fn, &open);
        if (d < 1 || d > arr->ndims)
            return num1(0.0);
        (void)at;
        return num1(arr->dims[d - 1]);
    }
    case TOK_DEFINED: {
        Token o = P->tok;
        lang_protect_after_parens(P);
        P->no_macro = true;
        lang_expect(P, '(');
        P->no_macro = false;
        bool def = P->tok.kind == TOK_IDENT && sym_lookup(&P->tok) != NULL;
        if (P->tok.kind != TOK_IDENT && P->tok.kind <= TOK_UNSUPPORTED)
            lang_error(P, "identifier expected in 'defined'");
        lang_advance(P);
        lang_expect_close(P, ')', "defined", &o);
        P->nomac_cur = 0;
        return num1(def);
    }
    default: break;
    }
    /* Functions of strings. */
    open_paren(P, &open);
    const char *s = str_arg(P);
    double r = 0;
    switch (fn.kind) {
    case TOK_STRLEN: r = (double)strlen(s); break;
    case TOK_STRCMP: {
        lang_expect(P, ',');
        const char *s2 = str_arg(P);
        r = strcmp(s, s2); /* the C library's value, as povray prints it */
        break;
    }
    case TOK_VAL: r = strtod(s, NULL); break;
    case TOK_ASC: r = (unsigned char)s[0]; break;
    default: r = file_found(P, s); break; /* file_exists */
    }
    close_paren(P, &fn, &open);
    return num1(r);
}
