/* test_expr.c — lang tests: the expression evaluator.  Each case is an
 * expression and the value worked out by hand from POV-Ray's documented
 * rules (precedence, promotion, functions, colour keywords); a few are
 * errors that must be reported. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lang/lang.h"
#include "util/alloc.h"

static int failures, checks;

/* Evaluate `src` with `kind` 0 = expr_parse, 1 = expr_colour.  Returns
 * false (with the error text in err) if it failed to parse. */
static bool eval(const char *src, int kind, Num *out, Colour *col, PtError *err)
{
    Parser *P = pt_calloc(1, sizeof *P);
    Scene *s = scene_new();
    bool ok = false;
    P->err = err;
    P->scene = s;
    arena_init(&P->tmp);
    if (setjmp(P->on_error) == 0) {
        lang_intern_keywords(P);
        int f = lang_lex_file(P, "t.pov", src, strlen(src), NULL);
        lang_stream_push(P, f);
        lang_advance(P);
        if (kind == 0)
            *out = expr_parse(P);
        else
            *col = expr_colour(P);
        if (P->tok.kind != TOK_EOF) {
            snprintf(err->text, sizeof err->text, "trailing tokens");
        } else {
            ok = true;
        }
    }
    lang_free_files(P);
    arena_free(&P->tmp);
    scene_free(s);
    pt_free(P);
    return ok;
}

#define TOL 1e-9 /* hand-derived values are exact or given to 1e-12 */

static void num(const char *src, int dim, double a, double b, double c, double d, double e)
{
    Num n;
    PtError err;
    double want[5] = {a, b, c, d, e};
    checks++;
    if (!eval(src, 0, &n, NULL, &err)) {
        printf("FAIL %s: error %s\n", src, err.text);
        failures++;
        return;
    }
    bool ok = n.dim == dim;
    for (int i = 0; ok && i < dim; i++)
        ok = fabs(n.v[i] - want[i]) <= TOL * (1 + fabs(want[i]));
    if (!ok) {
        printf("FAIL %s: got dim %d <%g,%g,%g,%g,%g>\n", src, n.dim, n.v[0], n.v[1], n.v[2],
               n.v[3], n.v[4]);
        failures++;
    } else {
        printf("ok   %s\n", src);
    }
}

static void flt(const char *src, double v) { num(src, 1, v, 0, 0, 0, 0); }

static void col(const char *src, double r, double g, double b, double f, double t)
{
    Colour c;
    PtError err;
    checks++;
    if (!eval(src, 1, NULL, &c, &err)) {
        printf("FAIL colour %s: error %s\n", src, err.text);
        failures++;
        return;
    }
    double got[5] = {c.r, c.g, c.b, c.f, c.t}, want[5] = {r, g, b, f, t};
    for (int i = 0; i < 5; i++) {
        if (fabs(got[i] - want[i]) > 1e-6) {
            printf("FAIL colour %s: got <%g,%g,%g,%g,%g>\n", src, c.r, c.g, c.b, c.f, c.t);
            failures++;
            return;
        }
    }
    printf("ok   colour %s\n", src);
}

static void bad(const char *src, const char *msg)
{
    Num n;
    PtError err;
    checks++;
    if (eval(src, 0, &n, NULL, &err) || !strstr(err.text, msg)) {
        printf("FAIL %s: expected error containing '%s', got '%s'\n", src, msg, err.text);
        failures++;
    } else {
        printf("ok   error %s\n", src);
    }
}

int main(void)
{
    /* precedence: unary > * / > + - > comparisons > & > | > ?:, the last
     * three only inside parentheses (POV-Ray 3.7, measured) */
    flt("1+2*3", 7);
    flt("(1+2)*3", 9);
    flt("-2*3", -6);
    flt("2*3-4/2", 4);
    flt("10-4-3", 3);
    flt("16/4/2", 2);
    flt("- -3", 3);
    flt("!0", 1);
    flt("!2", 0);
    flt("(1 | 0 & 0)", 1);
    flt("((1 | 0) & 0)", 0);
    flt("(1 < 2)", 1);
    flt("(2 <= 2)", 1);
    flt("(3 = 3)", 1);
    flt("(3 != 3)", 0);
    flt("(1 + 1 > 1)", 1);
    flt("(2 >= 3)", 0);
    flt("(1 < 2 & 3 < 2)", 0);
    flt("(0 ? 5 : 6)", 6);
    flt("(1 ? 5 : 6)", 5);
    flt("(1 ? 0 ? 7 : 8 : 9)", 8);
    flt("1.5e2 + .5 + 2.", 152.5);
    /* comparisons only inside parentheses; POV-Ray 3.7 printed these */
    flt("sin(1 < 2)", sin(1.0));    /* a one-argument call is parenthesised */
    flt("(0 ? 2 : 1 < 2)", 1);
    flt("<(1 < 2), 2>.x", 1);
    flt("-(1 < 2)", -1);
    /* optional commas in vectors; a sign after a component is binary */
    num("<0.95 0.95 0.95>", 3, 0.95, 0.95, 0.95, 0, 0);
    num("<1 -1 0>", 2, 0, 0, 0, 0, 0);
    num("<1, -1 0>", 3, 1, -1, 0, 0, 0);
    num("<1 +1 0>", 2, 2, 0, 0, 0, 0);
    num("<1 (2) 3>", 3, 1, 2, 3, 0, 0);
    num("<1 -(2) 3>", 2, -1, 3, 0, 0, 0);
    num("<1 2*3 4>", 3, 1, 6, 4, 0, 0);
    num("<1, 2 3, 4>", 4, 1, 2, 3, 4, 0);
    col("rgbf <1, 1, 1 0.5>", 1, 1, 1, 0.5, 0);
    /* constants */
    flt("pi", 3.14159265358979323846);
    flt("true + yes + on + false + no + off", 3);
    /* vectors and promotion */
    num("<1,2,3>", 3, 1, 2, 3, 0, 0);
    num("<1,2,3> + 1", 3, 2, 3, 4, 0, 0);
    num("2*x", 3, 2, 0, 0, 0, 0);
    num("x + y*2 - z", 3, 1, 2, -1, 0, 0);
    num("<1,2,3> * <2,2,2>", 3, 2, 4, 6, 0, 0);
    num("-<1,2,3>", 3, -1, -2, -3, 0, 0);
    num("u + v", 2, 1, 1, 0, 0, 0);
    num("<1,2> + <1,2,3>", 3, 2, 4, 3, 0, 0);
    num("<1,2,3,4,5>/2", 5, 0.5, 1, 1.5, 2, 2.5);
    num("t", 4, 0, 0, 0, 1, 0);
    num("<(1 > 0), 2>", 2, 1, 2, 0, 0, 0);
    flt("<1,2,3>.y", 2);
    flt("<1,2,3>.z + <4,5>.x", 7);
    flt("<1,2,3,4,5>.t", 4);
    /* functions */
    flt("sin(pi/2)", 1);
    flt("cos(0)", 1);
    flt("tan(0)", 0);
    flt("asin(1)", 3.14159265358979323846 / 2);
    flt("acos(1)", 0);
    flt("atan(0)", 0);
    flt("atan2(1,1)*4", 3.14159265358979323846);
    flt("sqrt(16)", 4);
    flt("pow(2,10)", 1024);
    flt("exp(0)", 1);
    flt("log(1000)", 3);
    flt("ln(1)", 0);
    flt("abs(-3)", 3);
    flt("min(3,1,2)", 1);
    flt("max(3,1,2)", 3);
    flt("floor(-2.5)", -3);
    flt("ceil(1.2)", 2);
    flt("int(-2.5)", -2);
    flt("int(2.7)", 2);
    flt("mod(7,3)", 1);
    flt("mod(-7,3)", -1);
    flt("degrees(pi)", 180);
    flt("radians(180)", 3.14159265358979323846);
    flt("vlength(<3,4,0>)", 5);
    num("vnormalize(<0,3,4>)", 3, 0, 0.6, 0.8, 0, 0);
    flt("vdot(<1,2,3>,<4,5,6>)", 32);
    num("vcross(x,y)", 3, 0, 0, 1, 0, 0);
    num("vcross(y,z)", 3, 1, 0, 0, 0, 0);
    /* POV-Ray's rotate: left-handed, about +y by 90 takes x to -z */
    num("vrotate(x, <0,90,0>)", 3, 0, 0, -1, 0, 0);
    /* colours: every colour is a 5-vector in expressions */
    num("rgb <1,0.5,0>", 5, 1, 0.5, 0, 0, 0);
    num("rgb 0.3", 5, 0.3, 0.3, 0.3, 0, 0);
    num("rgbf <1,1,1,0.5>", 5, 1, 1, 1, 0.5, 0);
    num("rgbt <1,1,1,0.5>", 5, 1, 1, 1, 0, 0.5);
    num("rgbft <1,2,3,4,5>", 5, 1, 2, 3, 4, 5);
    num("rgb <1,0.5,0.2>*0.9", 5, 0.9, 0.45, 0.18, 0, 0);
    num("red 0.5", 5, 0.5, 0, 0, 0, 0);
    col("color red 1.0 green 0.5", 1, 0.5, 0, 0, 0);
    col("colour rgb <0.2,0.4,0.6>", 0.2, 0.4, 0.6, 0, 0);
    col("rgb 1 red 0.5", 0.5, 1, 1, 0, 0);      /* component keyword replaces */
    col("rgb 1 * red 0.5", 0.5, 0, 0, 0, 0);    /* the manual's pitfall */
    col("rgb 1 + red 0.5", 1.5, 1, 1, 0, 0);
    col("0.4", 0.4, 0.4, 0.4, 0.4, 0.4);        /* a float fills all five */
    col("<1,0,0>", 1, 0, 0, 0, 0);              /* 3 terms: rgb */
    col("<1,0,0,0.5,0.25>", 1, 0, 0, 0.5, 0.25);/* 5 terms: rgbft */
    col("color transmit 1", 0, 0, 0, 0, 1);
    /* srgb 0.5: ((0.5+0.055)/1.055)^2.4 = 0.2140411... (POV-Ray's manual: ~21.4%) */
    col("srgb 0.5", 0.2140411, 0.2140411, 0.2140411, 0, 0);
    col("srgbt <1,0,0.5,0.5>", 1, 0, 0.2140411, 0, 0.5);
    col("srgb 0.02", 0.02 / 12.92, 0.02 / 12.92, 0.02 / 12.92, 0, 0);
    /* errors */
    bad("1/0", "division by zero");
    bad("<1,2,3>/<1,0,1>", "division by zero");
    bad("mod(1,0)", "division by zero");
    bad("sqrt(-1)", "domain error");
    bad("Foo + 1", "undeclared identifier 'Foo'");
    bad("(<1,2,3> < 2)", "float expected");
    bad("(<1 < 2, 3>)", "float expected"); /* inside a vector '<' starts one */
    bad("1 < 2", "trailing tokens");         /* top level: the expression is 1 */
    bad("1 & 0", "trailing tokens");
    bad("1 ? 2 : 3", "trailing tokens");
    bad("max(1 < 2, 0)", "')' expected");   /* arguments: top-level rules */
    bad("<1 x 3>", "float expected");
    bad("(1+2", "')' expected (to close '(' at line 1)");
    bad("<1,2", "'>' expected (to close '<' at line 1)");
    bad("<1>", "at least 2 components");
    bad("<1,2,3,4,5,6>", "at most 5 components");
    bad("(1).x", "no component");
    bad("<1,2>.z", "no component");
    bad("1 +", "expected but found end of file");
    bad("sin(1,2)", "too many arguments");
    bad("concat(\"a\")", "expression expected but found 'concat'");
    /* vturbulence: POV-Ray printed these (str(V.x, 0, 17) ...); octaves
     * truncated and kept in [1, 10] (2.7 gives 2, 0 gives 1, 12 gives 10). */
    num("vturbulence(2, 0.5, 3, <0.3, 0.7, 1.1>)", 3, 0.36879472884474335, -0.26346686914614026,
        -0.1315386044124247, 0, 0);
    num("vturbulence(2, 0.5, 2.7, <0.3, 0.7, 1.1>)", 3, 0.335731766578895, -0.10700595417497608,
        -0.05606675193628018, 0, 0);
    num("vturbulence(2, 0.5, 0, <0.3, 0.7, 1.1>)", 3, 0.35531098758775814, 0.18898704544893438,
        -0.1143831439353186, 0, 0);
    num("vturbulence(2, 0.5, 12, <0.3, 0.7, 1.1>)", 3, 0.33944591128878315, -0.2633092322530928,
        -0.08426423912345249, 0, 0);
    bad("vturbulence(2, 0.5, 3)", "',' expected");
    {
        /* the depth guard: 10000 nested parentheses must fail cleanly */
        static char deep[20002];
        for (int i = 0; i < 10000; i++) {
            deep[i] = '(';
            deep[10000 + i] = ')';
        }
        deep[10000] = '1';
        deep[20001] = '\0';
        bad(deep, "nesting too deep");
    }
    printf("%d/%d expression checks passed\n", checks - failures, checks);
    return failures ? 1 : 0;
}
