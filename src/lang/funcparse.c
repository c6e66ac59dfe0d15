/* funcparse.c — lang stage: compiles POV-Ray's `function` bodies into the
 * bytecode of func.h, once, at the declaration: parameters become slots,
 * declared floats become constants (their value at that time, as in
 * POV-Ray), calls of other functions are resolved to their PtFunc.  Also
 * the call of a function from an ordinary expression: F(1, 2, 3). */
#include <stdio.h>
#include <string.h>

#include "lang/func.h"
#include "lang/lang.h"

typedef struct FC {
    Parser *P;
    int *code;
    int n, cap;
    double *k;
    int nk, capk;
    const PtFunc **calls;
    int ncalls, capcalls;
    Intern *params[FUNC_MAX_PARAMS];
    int nparams;
    int sp, maxsp;
    const char *poison; /* calls an unsupported function (PtFunc.unsupported) */
} FC;

static void fc_expr(FC *c);

/* Grow *buf (elements of `size` bytes, *cap of them) in the parse arena. */
static void *grow(Parser *P, void *buf, int *cap, size_t size)
{
    int ncap = *cap ? *cap * 2 : 32;
    void *nb = lang_tmp_alloc(P, (size_t)ncap * size);
    if (*cap)
        memcpy(nb, buf, (size_t)*cap * size);
    *cap = ncap;
    return nb;
}

static void emit(FC *c, int op)
{
    if (c->n == c->cap)
        c->code = grow(c->P, c->code, &c->cap, sizeof *c->code);
    c->code[c->n++] = op;
}

/* Account for `delta` values pushed (negative: popped). */
static void stack(FC *c, int delta)
{
    c->sp += delta;
    if (c->sp > c->maxsp)
        c->maxsp = c->sp;
    if (c->maxsp >= FUNC_MAX_STACK)
        lang_error(c->P, "function expression too complex (more than %d values pending)",
                   FUNC_MAX_STACK);
}

static void emit_const(FC *c, double v)
{
    if (c->nk == c->capk)
        c->k = grow(c->P, c->k, &c->capk, sizeof *c->k);
    c->k[c->nk] = v;
    emit(c, FOP_CONST);
    emit(c, c->nk++);
    stack(c, 1);
}

/* '(' EXPR { ',' EXPR } ')' : returns the count. */
static int fc_args(FC *c, const char *what)
{
    Parser *P = c->P;
    Token open = P->tok;
    lang_expect(P, '(');
    int n = 0;
    if (P->tok.kind != ')') {
        do {
            fc_expr(c);
            n++;
        } while (lang_accept(P, ','));
    }
    lang_expect_close(P, ')', what, &open);
    return n;
}

static int math_op(int kind, int *nargs)
{
    *nargs = 1;
    switch (kind) {
    case TOK_SIN: return FM_SIN;
    case TOK_COS: return FM_COS;
    case TOK_TAN: return FM_TAN;
    case TOK_ASIN: return FM_ASIN;
    case TOK_ACOS: return FM_ACOS;
    case TOK_ATAN: return FM_ATAN;
    case TOK_SINH: return FM_SINH;
    case TOK_COSH: return FM_COSH;
    case TOK_TANH: return FM_TANH;
    case TOK_ASINH: return FM_ASINH;
    case TOK_ACOSH: return FM_ACOSH;
    case TOK_ATANH: return FM_ATANH;
    case TOK_SQRT: return FM_SQRT;
    case TOK_EXP: return FM_EXP;
    case TOK_LOG: return FM_LOG;
    case TOK_LN: return FM_LN;
    case TOK_ABS: return FM_ABS;
    case TOK_FLOOR: return FM_FLOOR;
    case TOK_CEIL: return FM_CEIL;
    case TOK_INT: return FM_INT;
    case TOK_DEGREES: return FM_DEGREES;
    case TOK_RADIANS: return FM_RADIANS;
    default: break;
    }
    *nargs = 2;
    switch (kind) {
    case TOK_ATAN2: return FM_ATAN2;
    case TOK_POW: return FM_POW;
    case TOK_MOD: return FM_MOD;
    case TOK_DIV: return FM_DIV;
    default: *nargs = 0; return -1;
    }
}

/* A call of another function: F '(' args ')'. */
static _Noreturn void internal_error(Parser *P, const Token *name, const PtFunc *g)
{
    lang_error_at(P, name, PT_ERR_UNSUPPORTED, "function '%s' is not supported yet: it uses %s",
                  name->str, g->unsupported);
}

static void fc_call(FC *c, const PtFunc *g, const Token *name)
{
    Parser *P = c->P;
    if (g->unsupported && !c->poison)
        c->poison = g->unsupported; /* compiles; calling the result is the error */
    lang_advance(P);
    int n = fc_args(c, name->str);
    if (n != g->nparams && !g->unsupported)
        lang_error_at(P, name, PT_ERR_PARSE, "function '%s' takes %d argument%s, not %d",
                      name->str, g->nparams, g->nparams == 1 ? "" : "s", n);
    if (c->ncalls == c->capcalls)
        c->calls = grow(P, (void *)c->calls, &c->capcalls, sizeof *c->calls);
    c->calls[c->ncalls] = g;
    if (g->unsupported) { /* never run: keep the stack shape */
        for (int i = 0; i < n; i++)
            emit(c, FOP_NEG);
        stack(c, 1 - n);
        return;
    }
    emit(c, FOP_CALL);
    emit(c, c->ncalls++);
    stack(c, 1 - n);
    if (c->sp + g->max_stack >= FUNC_MAX_STACK)
        lang_error_at(P, name, PT_ERR_PARSE, "function calls nested too deep");
    stack(c, g->max_stack);
    stack(c, -g->max_stack);
}

/* F_PRIMARY = NUMBER | '(' F_EXPR ')' | PARAM | FLOAT_IDENT | FUNCTION_IDENT ARGS
 *   | pi | true | false | yes | no | on | off | clock | MATH_FN ARGS
 *   | min ARGS | max ARGS | select ARGS */
static void fc_primary(FC *c)
{
    Parser *P = c->P;
    Token t = P->tok;
    for (int i = 0; i < c->nparams; i++) {
        if (t.kind != TOK_NUMBER && t.id && t.id == c->params[i]) {
            lang_advance(P);
            emit(c, FOP_ARG);
            emit(c, i);
            stack(c, 1);
            return;
        }
    }
    switch (t.kind) {
    case TOK_NUMBER: lang_advance(P); emit_const(c, t.num); return;
    case '(': {
        lang_advance(P);
        fc_expr(c);
        lang_expect_close(P, ')', "(", &t);
        return;
    }
    case TOK_PI: lang_advance(P); emit_const(c, M_PI); return;
    case TOK_TRUE: case TOK_YES: case TOK_ON: lang_advance(P); emit_const(c, 1); return;
    case TOK_FALSE: case TOK_NO: case TOK_OFF: lang_advance(P); emit_const(c, 0); return;
    case TOK_CLOCK: lang_advance(P); emit_const(c, P->opt ? P->opt->clock : 0.0); return;
    case TOK_MIN: case TOK_MAX: {
        lang_advance(P);
        int n = fc_args(c, t.kind == TOK_MIN ? "min" : "max");
        if (n < 1)
            lang_error_at(P, &t, PT_ERR_PARSE, "'%s' needs at least 1 argument",
                          lang_kind_name(t.kind));
        emit(c, t.kind == TOK_MIN ? FOP_MINN : FOP_MAXN);
        emit(c, n);
        stack(c, 1 - n);
        return;
    }
    case TOK_SELECT: {
        lang_advance(P);
        int n = fc_args(c, "select");
        if (n != 3 && n != 4)
            lang_error_at(P, &t, PT_ERR_PARSE, "'select' takes 3 or 4 arguments, not %d", n);
        emit(c, n == 3 ? FOP_SELECT3 : FOP_SELECT4);
        stack(c, 1 - n);
        return;
    }
    case TOK_IDENT: {
        Binding *b = sym_lookup(&t);
        if (!b)
            lang_error(P, "undeclared identifier '%s' in function", t.str);
        if (b->val.kind == VAL_FLOAT) {
            lang_advance(P);
            emit_const(c, b->val.num.v[0]);
            return;
        }
        if (b->val.kind == VAL_FUNCTION) {
            fc_call(c, b->val.p.fn, &t);
            return;
        }
        lang_error(P, "a %s identifier cannot be used in a function ('%s')",
                   sym_kind_name(b->val.kind), t.str);
    }
    default: break;
    }
    int nargs;
    int op = math_op(t.kind, &nargs);
    if (op >= 0) {
        lang_advance(P);
        int n = fc_args(c, lang_kind_name(t.kind));
        if (n != nargs)
            lang_error_at(P, &t, PT_ERR_PARSE, "'%s' takes %d argument%s, not %d",
                          lang_kind_name(t.kind), nargs, nargs == 1 ? "" : "s", n);
        emit(c, nargs == 1 ? FOP_MATH1 : FOP_MATH2);
        emit(c, op);
        stack(c, 1 - n);
        return;
    }
    lang_reject_unsupported(P);
    char b[128];
    if (t.kind > TOK_UNSUPPORTED)
        lang_error(P, "'%s' is not supported in functions yet", lang_kind_name(t.kind));
    lang_error(P, "function expression expected but found %s", lang_describe(&t, b, sizeof b));
}

/* F_UNARY = ( '-' | '+' | '!' ) F_UNARY | F_PRIMARY */
static void fc_unary(FC *c)
{
    Parser *P = c->P;
    int k = P->tok.kind;
    if (k == '-' || k == '+' || k == '!') {
        lang_enter(P);
        lang_advance(P);
        fc_unary(c);
        lang_leave(P);
        if (k == '-')
            emit(c, FOP_NEG);
        else if (k == '!')
            emit(c, FOP_NOT);
        return;
    }
    fc_primary(c);
}

static int level_of(int k)
{
    switch (k) {
    case '|': return 1;
    case '&': return 2;
    case '<': case TOK_LE: case '=': case TOK_NE: case TOK_GE: case '>': return 3;
    case '+': case '-': return 4;
    case '*': case '/': return 5;
    default: return 0;
    }
}

static int binary_op(int k)
{
    switch (k) {
    case '|': return FOP_OR;
    case '&': return FOP_AND;
    case '<': return FOP_LT;
    case TOK_LE: return FOP_LE;
    case '=': return FOP_EQ;
    case TOK_NE: return FOP_NE;
    case TOK_GE: return FOP_GE;
    case '>': return FOP_GT;
    case '+': return FOP_ADD;
    case '-': return FOP_SUB;
    case '*': return FOP_MUL;
    default: return FOP_DIV;
    }
}

/* F_BINARY(k) = F_UNARY { OP(level >= k) F_BINARY(level + 1) } */
static void fc_binary(FC *c, int min_level)
{
    Parser *P = c->P;
    lang_enter(P);
    fc_unary(c);
    for (;;) {
        int k = P->tok.kind, level = level_of(k);
        if (level == 0 || level < min_level)
            break;
        lang_advance(P);
        fc_binary(c, level + 1);
        emit(c, binary_op(k));
        stack(c, -1);
    }
    lang_leave(P);
}

/* F_EXPR = F_BINARY [ '?' F_EXPR ':' F_EXPR ] */
static void fc_expr(FC *c)
{
    Parser *P = c->P;
    lang_enter(P);
    fc_binary(c, 1);
    if (lang_accept(P, '?')) {
        emit(c, FOP_JZ);
        int jz = c->n;
        emit(c, 0);
        stack(c, -1);
        fc_expr(c);
        emit(c, FOP_JMP);
        int jmp = c->n;
        emit(c, 0);
        stack(c, -1);
        lang_expect(P, ':');
        c->code[jz] = c->n;
        fc_expr(c);
        c->code[jmp] = c->n;
    }
    lang_leave(P);
}

/* A body povtrace cannot compile yet: `internal(N)` (functions.inc) or a
 * pattern/pigment function.  Skips it up to the function's '}' and says
 * what it is; NULL for an ordinary expression. */
static const char *unsupported_body(Parser *P)
{
    char buf[96];
    if (P->tok.kind == TOK_IDENT && strcmp(P->tok.str, "internal") == 0) {
        const Cursor *cu = &P->cur[P->ncur - 1];
        const Token *t = &P->files[cu->file]->toks[cu->pos];
        snprintf(buf, sizeof buf, "POV-Ray's internal function %g",
                 t[0].kind == '(' && t[1].kind == TOK_NUMBER ? t[1].num : -1.0);
    } else if (P->tok.kind == TOK_PIGMENT || P->tok.kind == TOK_TRANSFORM ||
               (P->tok.kind == TOK_IDENT && strcmp(P->tok.str, "pattern") == 0)) {
        snprintf(buf, sizeof buf, "a '%s' function", P->tok.str);
    } else {
        return NULL;
    }
    lang_unread(P);
    Cursor *cu = &P->cur[P->ncur - 1];
    const Token *t = P->files[cu->file]->toks;
    for (int level = 0; t[cu->pos].kind != TOK_EOF && cu->pos != cu->end; cu->pos++) {
        if (t[cu->pos].kind == '{')
            level++;
        else if (t[cu->pos].kind == '}' && level-- == 0)
            break;
    }
    lang_advance(P);
    return arena_strdup(&P->scene->arena, buf);
}

/* FUNCTION = function [ '(' IDENT { ',' IDENT } ')' ] '{' F_EXPR '}' */
Value func_parse(Parser *P)
{
    FC c;
    memset(&c, 0, sizeof c);
    c.P = P;
    lang_expect(P, TOK_FUNCTION);
    if (P->tok.kind == '(') {
        Token open = P->tok;
        lang_advance(P);
        while (P->tok.kind != ')') {
            if (c.nparams && !lang_accept(P, ','))
                lang_error(P, "',' or ')' expected in the parameters of a function");
            if (P->tok.kind == TOK_NUMBER || P->tok.kind == TOK_STRING || !P->tok.id)
                lang_error(P, "parameter name expected");
            if (c.nparams == FUNC_MAX_PARAMS)
                lang_error(P, "a function has at most %d parameters", FUNC_MAX_PARAMS);
            c.params[c.nparams++] = P->tok.id;
            lang_advance(P);
        }
        lang_expect_close(P, ')', "function", &open);
    } else {
        c.params[0] = lang_intern(P, "x", 1);
        c.params[1] = lang_intern(P, "y", 1);
        c.params[2] = lang_intern(P, "z", 1);
        c.nparams = 3;
    }
    Token open = P->tok;
    lang_expect(P, '{');
    const char *why = unsupported_body(P);
    if (why) {
        lang_expect_close(P, '}', "function", &open);
        PtFunc *f = lang_alloc(P, sizeof *f);
        f->unsupported = why;
        f->nparams = c.nparams;
        Value v = {.kind = VAL_FUNCTION};
        v.p.fn = f;
        return v;
    }
    fc_expr(&c);
    emit(&c, FOP_RET);
    lang_expect_close(P, '}', "function", &open);
    PtFunc *f = lang_alloc(P, sizeof *f);
    f->unsupported = c.poison;
    f->nparams = c.nparams;
    f->ncode = c.n;
    f->max_stack = c.maxsp;
    f->code = arena_dup(&P->scene->arena, c.code, (size_t)c.n * sizeof *c.code);
    f->consts = c.nk ? arena_dup(&P->scene->arena, c.k, (size_t)c.nk * sizeof *c.k) : NULL;
    f->calls = c.ncalls ? arena_dup(&P->scene->arena, c.calls, (size_t)c.ncalls * sizeof *c.calls)
                        : NULL;
    if (!f->code || (c.nk && !f->consts) || (c.ncalls && !f->calls))
        lang_nomem(P);
    Value v = {.kind = VAL_FUNCTION};
    v.p.fn = f;
    return v;
}

Num func_call_expr(Parser *P, const PtFunc *f)
{
    Token name = P->tok;
    if (f->unsupported)
        internal_error(P, &name, f);
    lang_advance(P);
    Token open = P->tok;
    lang_expect(P, '(');
    double a[FUNC_MAX_PARAMS];
    int n = 0;
    bool save = P->rel;
    P->rel = false;
    if (P->tok.kind != ')') {
        do {
            if (n == FUNC_MAX_PARAMS)
                lang_error(P, "too many arguments");
            a[n++] = expr_float(P);
        } while (lang_accept(P, ','));
    }
    P->rel = save;
    lang_expect_close(P, ')', name.str, &open);
    if (n != f->nparams)
        lang_error_at(P, &name, PT_ERR_PARSE, "function '%s' takes %d argument%s, not %d",
                      name.str, f->nparams, f->nparams == 1 ? "" : "s", n);
    Num r = {1, false, {func_eval(f, a), 0, 0, 0, 0}};
    return r;
}
