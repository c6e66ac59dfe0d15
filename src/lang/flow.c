/* flow.c — lang stage: the block directives, executed as the token stream
 * is read: #if #ifdef #ifndef #elseif #else, #while, #for, #switch #case
 * #range #break, and the #end that closes each.  Every open block is a
 * frame (Parser.conds); loops jump back within the token array of the
 * cursor they were opened in, skipped branches are walked over. */
#include <string.h>

#include "lang/lang.h"

#define BIT(d) (1u << (d))

static CondFrame *push_frame(Parser *P, const Token *at, int kind)
{
    if (P->nconds == LANG_MAX_COND)
        lang_error_at(P, at, PT_ERR_PARSE, "too many nested blocks (more than %d)", LANG_MAX_COND);
    CondFrame *f = &P->conds[P->nconds++];
    memset(f, 0, sizeof *f);
    f->at = *at;
    f->kind = kind;
    return f;
}

/* Is a frame of the current cursor open? */
static bool frame_open(Parser *P)
{
    return P->nconds > P->cur[P->ncur - 1].nconds_at_entry;
}

/* The lookahead was read without macro expansion (it follows a condition
 * that might have been false); now that it is to be used, expand it. */
static void expand_lookahead(Parser *P)
{
    if (P->tok.kind != TOK_IDENT)
        return;
    Binding *b = sym_lookup(&P->tok);
    if (b && b->val.kind == VAL_MACRO) {
        Token prev = P->prev;
        macro_invoke(P, b->val.p.mac);
        P->prev = prev;
    }
}

/* A float condition after #if/#elseif/#while/#case; the token after its
 * closing parenthesis is read without expanding a macro there. */
static double parse_value(Parser *P)
{
    lang_protect_after_parens(P);
    const char *old = P->expect;
    P->expect = "float";
    double v = expr_float(P);
    P->expect = old;
    P->nomac_cur = 0;
    return v;
}

/* Run an #if-style chain whose first condition is `cond`: execute the
 * first true branch (leaving a frame open for its #else/#end) or skip. */
static void run_if(Parser *P, const Token *d, bool cond)
{
    while (!cond) {
        lang_unread(P);
        int r = lang_skip(P, d, BIT(DIR_ELSE) | BIT(DIR_ELSEIF), 0);
        /* The #else frame is opened before the lookahead is read: that
         * token may be a macro call, whose cursor must not own the frame
         * (`#if (0) #else M() #end` was "'#if' without matching '#end'"). */
        if (r == DIR_ELSE)
            push_frame(P, d, FR_IF);
        lang_advance(P);
        if (r == DIR_END || r == DIR_ELSE)
            return;
        cond = parse_value(P) != 0.0; /* #elseif (c) */
    }
    push_frame(P, d, FR_IF);
    expand_lookahead(P);
}

/* `#ifdef ( IDENT )` : is IDENT declared? (a macro name is not expanded) */
static bool parse_defined(Parser *P)
{
    Token open = P->tok;
    lang_protect_after_parens(P);
    P->no_macro = true;
    lang_expect(P, '(');
    P->no_macro = false;
    bool defined = false;
    if (P->tok.kind == TOK_IDENT)
        defined = sym_lookup(&P->tok) != NULL;
    else if (P->tok.kind <= TOK_UNSUPPORTED)
        lang_error(P, "identifier expected in '#ifdef'");
    lang_advance(P);
    if (P->tok.kind == '[') { /* an array element: declared if initialised */
        Binding *b = sym_lookup(&P->prev);
        if (!b || b->val.kind != VAL_ARRAY)
            lang_error(P, "')' expected");
        Value *slot = array_lvalue(P, b->val.p.arr);
        defined = slot->kind != VAL_NONE;
    }
    lang_expect_close(P, ')', "#ifdef", &open);
    P->nomac_cur = 0;
    return defined;
}

/* Skip a loop or switch body from the lookahead to its #end and close it. */
static void skip_rest(Parser *P, const Token *d)
{
    lang_unread(P);
    lang_skip(P, d, 0, 0);
    lang_advance(P);
}

/* #while ( FLOAT ) ... #end */
static void run_while(Parser *P, const Token *d)
{
    int pos = P->cur[P->ncur - 1].pos - 1; /* the condition's first token */
    if (parse_value(P) == 0.0) {
        skip_rest(P, d);
        return;
    }
    push_frame(P, d, FR_WHILE)->pos = pos;
    expand_lookahead(P);
}

static bool for_continues(const CondFrame *f, double v)
{
    return f->step > 0 ? v <= f->end : v >= f->end;
}

/* #for ( IDENT , FLOAT , FLOAT [ , FLOAT ] ) ... #end */
static void run_for(Parser *P, const Token *d)
{
    Token open = P->tok;
    lang_protect_after_parens(P);
    P->no_macro = true;
    lang_expect(P, '(');
    P->no_macro = false;
    if (P->tok.kind != TOK_IDENT)
        lang_error(P, "loop variable name expected in '#for'");
    Intern *var = P->tok.id;
    lang_advance(P);
    lang_expect(P, ',');
    double start = expr_float(P);
    lang_expect(P, ',');
    double end = expr_float(P);
    double step = 1.0;
    if (lang_accept(P, ',')) {
        Token at = P->tok;
        step = expr_float(P);
        if (step == 0.0)
            lang_error_at(P, &at, PT_ERR_PARSE, "the step of '#for' must not be zero");
    }
    lang_expect_close(P, ')', "#for", &open);
    P->nomac_cur = 0;
    Value v = {.kind = VAL_FLOAT, .num = {1, false, {start, 0, 0, 0, 0}}};
    sym_define(P, var, &v, false);
    CondFrame tmp = {.step = step, .end = end};
    if (!for_continues(&tmp, start)) {
        skip_rest(P, d);
        return;
    }
    int pos = P->cur[P->ncur - 1].pos - 1; /* the body's first token */
    CondFrame *f = push_frame(P, d, FR_FOR);
    f->var = var;
    f->end = end;
    f->step = step;
    f->pos = pos;
    expand_lookahead(P);
}

/* In a #switch that has not matched yet: find the first #case/#range that
 * matches the frame's value, or #else, or the #end. */
static void find_case(Parser *P, const Token *d)
{
    double sw = P->conds[P->nconds - 1].sw;
    for (;;) {
        int r = lang_skip(P, d, BIT(DIR_CASE) | BIT(DIR_RANGE) | BIT(DIR_ELSE), 0);
        /* Closed before the lookahead is read (it may call a macro). */
        if (r == DIR_END)
            P->nconds--;
        lang_advance(P);
        if (r == DIR_END)
            return;
        if (r == DIR_ELSE)
            return;
        bool match;
        if (r == DIR_CASE) {
            match = parse_value(P) == sw;
        } else {
            Token open = P->tok;
            lang_protect_after_parens(P);
            lang_expect(P, '(');
            double lo = expr_float(P);
            lang_expect(P, ',');
            double hi = expr_float(P);
            lang_expect_close(P, ')', "#range", &open);
            P->nomac_cur = 0;
            match = lo <= sw && sw <= hi;
        }
        if (match) {
            expand_lookahead(P);
            return;
        }
        lang_unread(P);
    }
}

/* #switch ( FLOAT ) { #case ( FLOAT ) | #range ( FLOAT , FLOAT ) | #else
 *   ... [ #break ] } #end */
static void run_switch(Parser *P, const Token *d)
{
    double sw = parse_value(P);
    push_frame(P, d, FR_SWITCH)->sw = sw;
    lang_unread(P);
    find_case(P, d);
}

/* #end of the innermost frame: close it, or loop. */
static void run_end(Parser *P, const Token *d)
{
    if (!frame_open(P))
        lang_error_at(P, d, PT_ERR_PARSE, "'#end' without matching '#if', '#while', '#for', "
                                          "'#switch' or '#macro'");
    CondFrame *f = &P->conds[P->nconds - 1];
    Cursor *c = &P->cur[P->ncur - 1];
    if (f->kind == FR_WHILE) {
        Token at = f->at;
        c->pos = f->pos;
        lang_advance(P);
        if (parse_value(P) != 0.0) {
            expand_lookahead(P);
            return;
        }
        P->nconds--;
        skip_rest(P, &at);
        return;
    }
    if (f->kind == FR_FOR) {
        Token name = f->at;
        name.kind = TOK_IDENT;
        name.id = f->var;
        Binding *b = sym_lookup(&name);
        if (!b || b->val.kind != VAL_FLOAT)
            lang_error_at(P, d, PT_ERR_PARSE, "the '#for' loop variable '%s' is no longer a float",
                          f->var->name);
        double v = b->val.num.v[0] + f->step;
        b->val.num.v[0] = v;
        if (for_continues(f, v)) {
            c->pos = f->pos;
            lang_advance(P);
            return;
        }
    }
    P->nconds--;
    lang_advance(P);
}

/* #break: leave the innermost #switch, #while or #for of this cursor. */
static void run_break(Parser *P, const Token *d)
{
    int base = P->cur[P->ncur - 1].nconds_at_entry;
    int i = P->nconds - 1;
    while (i >= base && P->conds[i].kind == FR_IF)
        i--;
    if (i < base)
        lang_error_at(P, d, PT_ERR_PARSE, "'#break' outside '#switch', '#while' or '#for'");
    Token at = P->conds[i].at;
    lang_skip(P, &at, 0, P->nconds - 1 - i);
    P->nconds = i;
    lang_advance(P);
}

void flow_directive(Parser *P, const Token *d)
{
    switch (d->sub) {
    case DIR_IF: run_if(P, d, parse_value(P) != 0.0); return;
    case DIR_IFDEF: run_if(P, d, parse_defined(P)); return;
    case DIR_IFNDEF: run_if(P, d, !parse_defined(P)); return;
    case DIR_WHILE: run_while(P, d); return;
    case DIR_FOR: run_for(P, d); return;
    case DIR_SWITCH: run_switch(P, d); return;
    case DIR_END: run_end(P, d); return;
    case DIR_BREAK: run_break(P, d); return;
    default: break;
    }
    /* #else #elseif #case #range met while running a branch. */
    if (!frame_open(P))
        lang_error_at(P, d, PT_ERR_PARSE, "'#%s' without matching '#%s'", lang_dir_name(d->sub),
                      d->sub == DIR_CASE || d->sub == DIR_RANGE ? "switch" : "if");
    CondFrame *f = &P->conds[P->nconds - 1];
    if (f->kind == FR_SWITCH) {
        /* A case that matched falls through the next labels. */
        lang_advance(P);
        if (d->sub == DIR_CASE) {
            (void)parse_value(P);
            expand_lookahead(P);
        } else if (d->sub == DIR_RANGE) {
            Token open = P->tok;
            lang_expect(P, '(');
            (void)expr_float(P);
            lang_expect(P, ',');
            (void)expr_float(P);
            lang_expect_close(P, ')', "#range", &open);
        }
        return;
    }
    if (f->kind != FR_IF || d->sub == DIR_CASE || d->sub == DIR_RANGE)
        lang_error_at(P, d, PT_ERR_PARSE, "'#%s' without matching '#%s'", lang_dir_name(d->sub),
                      d->sub == DIR_CASE || d->sub == DIR_RANGE ? "switch" : "if");
    /* The branch that ran is over: skip the rest of the chain. */
    Token at = f->at;
    lang_skip(P, &at, 0, 0);
    P->nconds--;
    lang_advance(P);
}
