/* stream.c — lang stage: the token stream and the directive engine.
 * A stack of cursors walks the files' token arrays (an #include pushes
 * one); lang_advance() gives the grammar one token of lookahead after
 * executing any directives on the way: #declare #local #undef #version
 * #include #if #ifdef #ifndef #elseif #else #end #macro (definitions are
 * recorded and skipped) #debug #warning #error.  Skipped branches are
 * walked over in the token array, never re-lexed. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "lang/lang.h"

static const char *const dir_names[] = {
#define PT_X(n, s) s,
    PT_DIRECTIVES(PT_X)
#undef PT_X
};

void lang_stream_push(Parser *P, int f)
{
    if (P->ncur == LANG_MAX_INCLUDE)
        lang_error(P, "include files nested too deep (more than %d)", LANG_MAX_INCLUDE);
    Cursor *c = &P->cur[P->ncur++];
    c->file = f;
    c->pos = 0;
    c->nconds_at_entry = P->nconds;
    if (P->ncur > 1)
        P->scope++;
}

/* Next token of the innermost file; at the end of an included file pop
 * back to the includer.  The main file's TOK_EOF repeats forever. */
static Token raw_next(Parser *P)
{
    for (;;) {
        Cursor *c = &P->cur[P->ncur - 1];
        const SourceFile *f = P->files[c->file];
        Token t = f->toks[c->pos];
        if (t.kind != TOK_EOF) {
            c->pos++;
            return t;
        }
        if (P->nconds > c->nconds_at_entry)
            lang_error_at(P, &P->conds[P->nconds - 1].at, PT_ERR_PARSE,
                          "'#%s' without matching '#end'",
                          dir_names[P->conds[P->nconds - 1].at.sub]);
        if (P->ncur == 1)
            return t;
        P->ncur--;
        sym_pop_scope(P);
        P->scope--;
    }
}

static void do_directive(Parser *P);

void lang_advance(Parser *P)
{
    P->prev = P->tok;
    P->tok = raw_next(P);
    if (P->tok.kind == '{')
        P->brace++;
    else if (P->tok.kind == '}')
        P->brace--;
    while (P->tok.kind == TOK_DIRECTIVE && !(P->hold && P->brace == P->hold_brace))
        do_directive(P);
}

enum { SKIP_END, SKIP_ELSE, SKIP_ELSEIF };

/* Skip raw tokens of the current file up to the #end that matches the
 * construct opened by `open` (nested #if/#while/#macro... counted); with
 * `stop_at_else`, also stop at an #else/#elseif of the same level.  The
 * cursor is left after the directive found. */
static int skip_block(Parser *P, const Token *open, bool stop_at_else)
{
    Cursor *c = &P->cur[P->ncur - 1];
    const SourceFile *f = P->files[c->file];
    int level = 0;
    for (;;) {
        const Token *t = &f->toks[c->pos];
        if (t->kind == TOK_EOF)
            lang_error_at(P, open, PT_ERR_PARSE, "'#%s' without matching '#end'",
                          dir_names[open->sub]);
        c->pos++;
        if (t->kind != TOK_DIRECTIVE)
            continue;
        switch (t->sub) {
        case DIR_IF: case DIR_IFDEF: case DIR_IFNDEF: case DIR_WHILE: case DIR_FOR:
        case DIR_SWITCH: case DIR_MACRO:
            level++;
            break;
        case DIR_END:
            if (level == 0)
                return SKIP_END;
            level--;
            break;
        case DIR_ELSE:
            if (level == 0 && stop_at_else)
                return SKIP_ELSE;
            break;
        case DIR_ELSEIF:
            if (level == 0 && stop_at_else)
                return SKIP_ELSEIF;
            break;
        default:
            break;
        }
    }
}

static void push_cond(Parser *P, const Token *at)
{
    if (P->nconds == LANG_MAX_COND)
        lang_error_at(P, at, PT_ERR_PARSE, "too many nested '#if' (more than %d)", LANG_MAX_COND);
    P->conds[P->nconds].at = *at;
    P->conds[P->nconds].done = true;
    P->nconds++;
}

/* Is a #if frame of the current file open? */
static bool cond_open(Parser *P)
{
    return P->nconds > P->cur[P->ncur - 1].nconds_at_entry;
}

/* Evaluate the condition after #if/#elseif (lookahead at its start). */
static bool parse_condition(Parser *P)
{
    P->expect = "float";
    return expr_float(P) != 0.0;
}

/* Give back the lookahead (read past the end of an #if condition) so that
 * skipping starts at it; undoes its brace count. */
static void unread_lookahead(Parser *P)
{
    if (P->tok.kind == TOK_EOF)
        return;
    P->cur[P->ncur - 1].pos--;
    if (P->tok.kind == '{')
        P->brace--;
    else if (P->tok.kind == '}')
        P->brace++;
}

/* Run an #if-style chain whose first condition is `cond`: execute the
 * first true branch (leaving a frame open for its #else/#end) or skip. */
static void run_if(Parser *P, const Token *d, bool cond)
{
    while (!cond) {
        unread_lookahead(P);
        int r = skip_block(P, d, true);
        if (r == SKIP_END) {
            lang_advance(P);
            return;
        }
        lang_advance(P);
        if (r == SKIP_ELSE)
            break;
        cond = parse_condition(P); /* #elseif (c) */
    }
    push_cond(P, d);
}

/* `#ifdef ( IDENT )` : is IDENT declared? */
static bool parse_defined(Parser *P)
{
    Token open = P->tok;
    lang_expect(P, '(');
    bool defined = false;
    if (P->tok.kind == TOK_IDENT)
        defined = sym_lookup(&P->tok) != NULL;
    else if (P->tok.kind <= TOK_UNSUPPORTED)
        lang_error(P, "identifier expected in '#ifdef'");
    lang_advance(P);
    lang_expect_close(P, ')', "#ifdef", &open);
    return defined;
}

static bool file_readable(const char *path) { return access(path, R_OK) == 0; }

/* Find an include file: absolute as given; else in the including file's
 * directory, the library paths, then POV-Ray's include directory.  The
 * result goes in buf; false if nowhere. */
static bool resolve_include(Parser *P, const Token *from, const char *name, char *buf, size_t n)
{
    if (name[0] == '/') {
        snprintf(buf, n, "%s", name);
        return file_readable(buf);
    }
    const char *inc = P->files[from->file]->name;
    const char *slash = strrchr(inc, '/');
    if (slash)
        snprintf(buf, n, "%.*s/%s", (int)(slash - inc), inc, name);
    else
        snprintf(buf, n, "%s", name);
    if (file_readable(buf))
        return true;
    const PtOptions *o = P->opt;
    for (int i = 0; o && i < o->n_library_paths; i++) {
        snprintf(buf, n, "%s/%s", o->library_paths[i], name);
        if (file_readable(buf))
            return true;
    }
#ifdef PT_POVRAY_INCLUDE
    snprintf(buf, n, "%s/%s", PT_POVRAY_INCLUDE, name);
    if (file_readable(buf))
        return true;
#endif
    return false;
}

/* #include "file" */
static void do_include(Parser *P, const Token *d)
{
    if (P->tok.kind != TOK_STRING)
        lang_error(P, "file name string expected after '#include'");
    Token str = P->tok;
    char path[4096];
    if (!resolve_include(P, &str, str.str, path, sizeof path))
        lang_error_at(P, d, PT_ERR_IO, "cannot find include file '%s'", str.str);
    int f = -1;
    for (int i = 0; i < P->nfiles; i++)
        if (strcmp(P->files[i]->name, path) == 0)
            f = i;
    if (f < 0)
        f = lang_lex_file(P, path, NULL, 0, d);
    lang_stream_push(P, f);
    lang_advance(P);
}

/* #declare IDENT = RVALUE [;]   |   #local IDENT = RVALUE [;] */
static void do_declare(Parser *P, bool global)
{
    if (P->tok.kind != TOK_IDENT) {
        char b[128];
        if (P->tok.kind > TOK_UNSUPPORTED || P->tok.kind == TOK_UNSUPPORTED)
            lang_error(P, "cannot redeclare reserved word '%s'", P->tok.str);
        lang_error(P, "identifier expected but found %s", lang_describe(&P->tok, b, sizeof b));
    }
    Intern *name = P->tok.id;
    lang_advance(P);
    lang_expect(P, '=');
    Value v = item_parse_rvalue(P);
    sym_define(P, name, &v, global);
    lang_accept(P, ';');
}

/* #macro NAME ( params ) body #end : recorded, body skipped.  The
 * lookahead is still the #macro token; the cursor is at the name. */
static void do_macro(Parser *P, const Token *d)
{
    Cursor *c = &P->cur[P->ncur - 1];
    const Token *name = &P->files[c->file]->toks[c->pos];
    if (name->kind != TOK_IDENT)
        lang_error_at(P, name, PT_ERR_PARSE, "macro name expected after '#macro'");
    Value v = {.kind = VAL_MACRO};
    sym_define(P, name->id, &v, true);
    skip_block(P, d, false);
    lang_advance(P);
}

/* The string after #debug/#warning/#error. */
static const char *parse_message(Parser *P)
{
    if (P->tok.kind == TOK_STRING) {
        const char *s = P->tok.str;
        lang_advance(P);
        return s;
    }
    Binding *b = sym_lookup(&P->tok);
    if (b && b->val.kind == VAL_STRING) {
        lang_advance(P);
        return b->val.str;
    }
    lang_reject_unsupported(P);
    lang_error(P, "string expected");
}

/* Execute the directive in the lookahead; on return the lookahead is the
 * token after it.  Directives met while parsing this one's operands at
 * the same brace level are left for the caller's loop (P->hold), so
 * `#declare A = sphere {...} #declare B = object { A }` runs in order. */
static void do_directive(Parser *P)
{
    Token d = P->tok;
    bool old_hold = P->hold;
    int old_brace = P->hold_brace;
    P->hold = true;
    P->hold_brace = P->brace;
    lang_enter(P);
    switch (d.sub) {
    case DIR_ELSE:
    case DIR_ELSEIF:
        if (!cond_open(P))
            lang_error_at(P, &d, PT_ERR_PARSE, "'#%s' without matching '#if'", dir_names[d.sub]);
        /* The branch that ran is over: skip the rest of the chain. */
        skip_block(P, &P->conds[P->nconds - 1].at, false);
        P->nconds--;
        lang_advance(P);
        break;
    case DIR_END:
        if (!cond_open(P))
            lang_error_at(P, &d, PT_ERR_PARSE, "'#end' without matching '#if'");
        P->nconds--;
        lang_advance(P);
        break;
    case DIR_MACRO: do_macro(P, &d); break;
    default:
        lang_advance(P);
        switch (d.sub) {
        case DIR_DECLARE: do_declare(P, true); break;
        case DIR_LOCAL: do_declare(P, false); break;
        case DIR_UNDEF:
            if (P->tok.kind != TOK_IDENT)
                lang_error(P, "identifier expected after '#undef'");
            sym_undef(P->tok.id);
            lang_advance(P);
            break;
        case DIR_VERSION:
            P->expect = "float";
            P->scene->globals.version = expr_float(P);
            P->version_set = true;
            lang_accept(P, ';');
            break;
        case DIR_INCLUDE: do_include(P, &d); break;
        case DIR_IF: run_if(P, &d, parse_condition(P)); break;
        case DIR_IFDEF: run_if(P, &d, parse_defined(P)); break;
        case DIR_IFNDEF: run_if(P, &d, !parse_defined(P)); break;
        case DIR_DEBUG:
        case DIR_WARNING:
            (void)parse_message(P); /* the library prints nothing */
            break;
        case DIR_ERROR: {
            const char *m = parse_message(P);
            lang_error_at(P, &d, PT_ERR_PARSE, "#error: %s", m);
        }
        default:
            lang_error_at(P, &d, PT_ERR_PARSE, "'#%s' is not supported yet", dir_names[d.sub]);
        }
    }
    lang_leave(P);
    P->hold = old_hold;
    P->hold_brace = old_brace;
}
