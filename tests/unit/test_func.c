/* test_func.c — lang tests: the user-function compiler (funcparse.c) and
 * its bytecode evaluator (func.c).  Each case declares functions in a
 * small scene, then evaluates one at chosen arguments; the expected values
 * are worked out by hand from POV-Ray's documented operator rules
 * (precedence, comparisons giving 0/1, select, n-ary min/max, constants
 * captured at declaration).  A few scenes must fail with a given message. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lang/func.h"
#include "lang/lang.h"
#include "util/alloc.h"

static int failures, checks;

/* A parsed scene kept alive while its functions are evaluated. */
typedef struct Ctx {
    Parser *P;
    Scene *s;
    PtError err;
    bool ok;
} Ctx;

/* Parse `src` (directives only) into a fresh parser; ctx->ok tells. */
static void ctx_parse(Ctx *c, const char *src)
{
    memset(c, 0, sizeof *c);
    c->P = pt_calloc(1, sizeof *c->P);
    c->s = scene_new();
    if (!c->P || !c->s) {
        printf("FAIL: out of memory\n");
        failures++;
        return;
    }
    Parser *P = c->P;
    P->err = &c->err;
    P->scene = c->s;
    arena_init(&P->tmp);
    if (setjmp(P->on_error) == 0) {
        lang_intern_keywords(P);
        int f = lang_lex_file(P, "f.pov", src, strlen(src), NULL);
        lang_stream_push(P, f);
        lang_advance(P); /* runs every directive up to the end */
        if (P->tok.kind == TOK_EOF)
            c->ok = true;
        else
            snprintf(c->err.text, sizeof c->err.text, "trailing tokens");
    }
}

static void ctx_free(Ctx *c)
{
    if (c->P) {
        lang_free_files(c->P);
        arena_free(&c->P->tmp);
    }
    scene_free(c->s);
    pt_free(c->P);
}

/* The value bound to `name` (NULL if undeclared). */
static const Value *ctx_value(Ctx *c, const char *name)
{
    Intern *in = lang_intern(c->P, name, strlen(name));
    return in->binding ? &in->binding->val : NULL;
}

#define TOL 1e-12 /* hand values are exact, or given to 15 digits */

static bool close_to(double got, double want)
{
    if (isinf(want))
        return got == want;
    return fabs(got - want) <= TOL * (1.0 + fabs(want));
}

/* Declare with `src`, then check F(args) == want for each argument row. */
static void fn(const char *src, int nargs, int nrows, const double *args, const double *want)
{
    Ctx c;
    ctx_parse(&c, src);
    checks++;
    if (!c.ok) {
        printf("FAIL %s: error %s\n", src, c.err.text);
        failures++;
        ctx_free(&c);
        return;
    }
    const Value *v = ctx_value(&c, "F");
    if (!v || v->kind != VAL_FUNCTION) {
        printf("FAIL %s: F is not a function\n", src);
        failures++;
    } else {
        for (int r = 0; r < nrows; r++) {
            double got = func_eval(v->p.fn, args + r * nargs);
            if (!close_to(got, want[r])) {
                printf("FAIL %s: row %d gives %.17g, expected %.17g\n", src, r, got, want[r]);
                failures++;
            }
        }
        printf("ok   %s (%d rows)\n", src, nrows);
    }
    ctx_free(&c);
}

/* Declare with `src`, then check that float V == want. */
static void val(const char *src, double want)
{
    Ctx c;
    ctx_parse(&c, src);
    checks++;
    const Value *v = c.ok ? ctx_value(&c, "V") : NULL;
    if (!c.ok) {
        printf("FAIL %s: error %s\n", src, c.err.text);
        failures++;
    } else if (!v || v->kind != VAL_FLOAT || !close_to(v->num.v[0], want)) {
        printf("FAIL %s: V is %.17g, expected %.17g\n", src, v ? v->num.v[0] : NAN, want);
        failures++;
    } else {
        printf("ok   %s = %g\n", src, want);
    }
    ctx_free(&c);
}

/* The scene must fail with a message containing `msg`. */
static void bad(const char *src, const char *msg)
{
    Ctx c;
    ctx_parse(&c, src);
    checks++;
    if (c.ok || !strstr(c.err.text, msg)) {
        printf("FAIL %s: expected an error with '%s', got '%s'\n", src, msg,
               c.ok ? "(none)" : c.err.text);
        failures++;
    } else {
        printf("ok   %s -> error '%s'\n", src, msg);
    }
    ctx_free(&c);
}

#define ROWS(...) (const double[]){__VA_ARGS__}
#define N(a) ((int)(sizeof(a) / sizeof(a)[0]))

int main(void)
{
    /* Arithmetic and precedence: 3*2 + 4 = 10; 1 + 9 - 8/4 = 8. */
    fn("#declare F = function(x, y) { x * 2 + y }", 2, 2, ROWS(3, 4, -1, 0.5),
       ROWS(10, -1.5));
    fn("#declare F = function(x) { 1 + x * x - 8 / 4 }", 1, 2, ROWS(3, 0), ROWS(8, -1));
    /* Unary minus and not: -0 + !0 = 1; -2 + !2 = -2; -(-(x)) = x. */
    fn("#declare F = function(x) { -x + !x }", 1, 2, ROWS(0, 2), ROWS(1, -2));
    fn("#declare F = function(x) { - -x * 3 }", 1, 1, ROWS(2), ROWS(6));
    /* Comparisons weigh 1 2 4 8 16 32 for < <= = != >= >:
     * (1,2): 1+2+8 = 11; (2,2): 2+4+16 = 22; (3,2): 8+16+32 = 56. */
    fn("#declare F = function(x, y) { (x < y) + (x <= y) * 2 + (x = y) * 4 + (x != y) * 8"
       " + (x >= y) * 16 + (x > y) * 32 }",
       2, 3, ROWS(1, 2, 2, 2, 3, 2), ROWS(11, 22, 56));
    /* & and |: (1,0): 0 + 2*1 = 2; (1,1): 1 + 2 = 3; (0,0): 0; (0.5,-3): 1 + 2 = 3. */
    fn("#declare F = function(x, y) { (x & y) + 2 * (x | y) }", 2, 4,
       ROWS(1, 0, 1, 1, 0, 0, 0.5, -3), ROWS(2, 3, 0, 3));
    /* ?: (the jumps): 2 -> 20; -3 -> 3; nested chain gives the sign. */
    fn("#declare F = function(x) { x > 0 ? x * 10 : -x }", 1, 2, ROWS(2, -3), ROWS(20, 3));
    fn("#declare F = function(x) { x < 0 ? -1 : (x = 0 ? 0 : 1) }", 1, 3, ROWS(-5, 0, 7),
       ROWS(-1, 0, 1));
    /* One-argument maths at 16: 4 + 16 + 2 + 3 + (-2) = 23. */
    fn("#declare F = function(x) { sqrt(x) + abs(-x) + floor(2.5) + ceil(2.5) + int(-2.5) }", 1,
       1, ROWS(16), ROWS(23));
    /* Two-argument maths: 2^10 + 7 mod 3 + atan2(0, 1) = 1024 + 1 + 0. */
    fn("#declare F = function(x, y) { pow(x, y) + mod(7, 3) + atan2(0, 1) }", 2, 1,
       ROWS(2, 10), ROWS(1025));
    /* degrees(pi) + radians(180) = 180 + pi. */
    fn("#declare F = function(x) { degrees(pi) + radians(180) + x }", 1, 1, ROWS(0),
       ROWS(180 + 3.14159265358979324));
    /* n-ary min and max: x=5: 3 + 5; x=0: 0 + 2. */
    fn("#declare F = function(x) { min(3, x, 7) + max(1, x, 2) }", 1, 2, ROWS(5, 0),
       ROWS(8, 2));
    /* select with 4 arguments: negative / zero / positive; with 3: negative / not. */
    fn("#declare F = function(x) { select(x, 10, 20, 30) }", 1, 3, ROWS(-1, 0, 1),
       ROWS(10, 20, 30));
    fn("#declare F = function(x) { select(x, 1, 2) }", 1, 3, ROWS(-1, 0, 4), ROWS(1, 2, 2));
    /* A declared float is a constant taken at the declaration: 1 + 5. */
    fn("#declare K = 5; #declare F = function(x) { x + K } #declare K = 100;", 1, 1, ROWS(1),
       ROWS(6));
    /* Calls of other functions: 2*2 + 3*3 + 1 = 14; a call in a call: (2+1)^2 = 9. */
    fn("#declare G = function(a) { a * a } #declare F = function(x, y) { G(x) + G(y) + 1 }", 2,
       1, ROWS(2, 3), ROWS(14));
    fn("#declare G = function(a) { a * a } #declare H = function(b) { b + 1 }"
       " #declare F = function(x) { G(H(x)) }", 1, 1, ROWS(2), ROWS(9));
    /* No parameter list: x, y, z.  1 + 10*2 + 100*3 = 321. */
    fn("#declare F = function { x + 10 * y + 100 * z }", 3, 1, ROWS(1, 2, 3), ROWS(321));
    /* Division by zero at evaluation time is the C result, not an error. */
    fn("#declare F = function(x) { 1 / x }", 1, 1, ROWS(0), ROWS(INFINITY));
    {
        Ctx c;
        ctx_parse(&c, "#declare F = function { x + 10 * y + 100 * z }");
        const Value *v = c.ok ? ctx_value(&c, "F") : NULL;
        checks++;
        double got = v && v->kind == VAL_FUNCTION ? func_eval3(v->p.fn, 4, 5, 6) : NAN;
        if (got != 654) {
            printf("FAIL func_eval3(4, 5, 6) = %g, expected 654\n", got);
            failures++;
        } else {
            printf("ok   func_eval3(4, 5, 6) = 654\n");
        }
        ctx_free(&c);
    }
    /* Called from ordinary expressions (func_call_expr). */
    val("#declare F = function(x, y) { x * y + 1 } #declare V = F(2, 3) * 2;", 14);
    val("#declare F = function(x) { x * x } #declare V = F(F(3)) - F(-1);", 80);
    /* Errors. */
    bad("#declare F = function(x) { x } #declare V = F(1, 2);", "takes 1 argument");
    bad("#declare F = function(x) { x + Q }", "undeclared identifier 'Q' in function");
    bad("#declare S = \"a\"; #declare F = function(x) { x + S }", "string identifier");
    bad("#declare G = function(a, b) { a } #declare F = function(x) { G(x) }", "takes 2");
    bad("#declare F = function(x, x1 { x }", "expected");
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
