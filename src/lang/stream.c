/* stream.c — lang stage: the token stream and the directive dispatcher.
 * A stack of cursors walks the files' token arrays: an #include pushes
 * one for the whole file, a macro call one for the macro body's token
 * range.  lang_advance() gives the grammar one token of lookahead after
 * expanding macro calls and executing any directives on the way.  The
 * block directives live in flow.c (#if #while #for #switch), macros in
 * macro.c, messages and files in dirio.c.  Nothing is ever re-lexed:
 * skipping and looping move a cursor within a token array. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "lang/lang.h"

static const char *const dir_names[] = {
#define PT_X(n, s) s,
    PT_DIRECTIVES(PT_X)
#undef PT_X
};

const char *lang_dir_name(int sub) { return sub >= 0 && sub < DIR_COUNT ? dir_names[sub] : "?"; }

void lang_stream_push(Parser *P, int f)
{
    if (P->ncur == LANG_MAX_INCLUDE + LANG_MAX_MACRO_DEPTH)
        lang_error(P, "include files nested too deep (more than %d)", LANG_MAX_INCLUDE);
    Cursor *c = &P->cur[P->ncur++];
    memset(c, 0, sizeof *c);
    c->file = f;
    c->toks = P->files[f]->toks;
    c->pos = 0;
    c->end = -1;
    c->nconds_at_entry = P->nconds;
    if (P->ncur > 1)
        P->scope++;
}

/* Pop the innermost cursor (end of an included file or of a macro body),
 * after checking that every block it opened was closed. */
static void pop_cursor(Parser *P)
{
    Cursor *c = &P->cur[P->ncur - 1];
    if (P->nconds > c->nconds_at_entry) {
        const Token *at = &P->conds[P->nconds - 1].at;
        lang_error_at(P, at, PT_ERR_PARSE, "'#%s' without matching '#end'", dir_names[at->sub]);
    }
    if (c->mac) {
        P->macro_depth--;
        MacroNote *done = P->chain;
        P->chain = done->up;
        macro_note_retire(P, done);
    }
    P->ncur--;
    sym_pop_scope(P);
    P->scope--;
}

/* Next token of the innermost cursor; at the end of an included file or
 * a macro body pop back to the includer/caller.  The main file's TOK_EOF
 * repeats forever. */
static Token raw_next(Parser *P)
{
    for (;;) {
        Cursor *c = &P->cur[P->ncur - 1];
        const SourceFile *f = P->files[c->file];
        if (c->pos != c->end) {
            Token t = f->toks[c->pos];
            if (t.kind != TOK_EOF) {
                c->pos++;
                return t;
            }
            if (P->ncur == 1) {
                if (P->nconds > c->nconds_at_entry)
                    pop_cursor(P); /* reports the open block */
                return t;
            }
        }
        pop_cursor(P);
    }
}

static void do_directive(Parser *P);

/* lang_advance at the end of a cursor's range (out of line, so the fast
 * path saves no registers). */
static __attribute__((noinline)) void advance_slow(Parser *P)
{
    P->tok = raw_next(P);
    P->tok_chain = P->chain;
}

/* Whether a #declare's value may end with a token of this kind (a macro
 * name after it is then held: see do_declare). */
static bool value_may_end(int kind)
{
    return kind == TOK_STRING || kind == TOK_NUMBER || kind == TOK_IDENT || kind == '}' ||
           kind == ')' || kind == ']' || kind == '>';
}

void lang_release_held(Parser *P)
{
    if (!P->decl_held)
        return;
    P->decl_held = false;
    Binding *b = sym_lookup(&P->tok);
    if (b && b->val.kind == VAL_MACRO) {
        Token prev = P->prev;
        macro_invoke(P, b->val.p.mac); /* lookahead: first token of the body */
        P->prev = prev;
    }
}

/* The rest of lang_advance for a lookahead that may need work: a brace
 * (counted), an identifier (a macro name is expanded unless `protect` or
 * P->no_macro says not), a directive (run unless held). */
static __attribute__((noinline)) void advance_special(Parser *P, bool protect)
{
    int k = P->tok.kind;
    if (k == '{') {
        P->brace++;
        return;
    }
    if (k == '}') {
        P->brace--;
        return;
    }
    if (k == TOK_IDENT) {
        if (P->no_macro || protect) {
            P->no_macro = false;
        } else if (P->decl_watch && P->brace == P->decl_brace && P->ncur == P->decl_cur &&
                   value_may_end(P->prev.kind) &&
                   sym_lookup(&P->tok) && sym_lookup(&P->tok)->val.kind == VAL_MACRO) {
            P->decl_held = true;
        } else {
            Binding *b = sym_lookup(&P->tok);
            if (b && b->val.kind == VAL_MACRO) {
                Token prev = P->prev;
                macro_invoke(P, b->val.p.mac); /* lookahead: first token of the body */
                P->prev = prev;
            }
        }
        return;
    }
    while (P->tok.kind == TOK_DIRECTIVE &&
           !(P->hold && P->brace == P->hold_brace && P->ncur <= P->hold_cur))
        do_directive(P);
}

/* Contract: P->prev takes the old lookahead and P->tok the next token of
 * the innermost cursor (fast path: a token inside the cursor's range),
 * then advance_special() handles braces, macro names and directives. */
void lang_advance(Parser *P)
{
    Cursor *c = &P->cur[P->ncur - 1];
    int pos = c->pos;
    bool protect = P->ncur == P->nomac_cur && pos == P->nomac_pos;
    P->prev = P->tok;
    P->prev_chain = P->tok_chain;
    P->tok_chain = P->chain;
    const Token *t = &c->toks[pos];
    int k;
    if (pos != c->end && (k = t->kind) != TOK_EOF) {
        c->pos = pos + 1;
        P->tok = *t;
    } else {
        advance_slow(P);
        k = P->tok.kind;
    }
    if (k == '{' || k == '}' || k == TOK_IDENT || k == TOK_DIRECTIVE)
        advance_special(P, protect);
}

void lang_protect_after_parens(Parser *P)
{
    P->nomac_cur = 0;
    if (P->tok.kind != '(')
        return;
    const Cursor *c = &P->cur[P->ncur - 1];
    const Token *t = P->files[c->file]->toks;
    int level = 1;
    for (int i = c->pos; t[i].kind != TOK_EOF && i != c->end; i++) {
        if (t[i].kind == '(')
            level++;
        else if (t[i].kind == ')' && --level == 0) {
            P->nomac_cur = P->ncur;
            P->nomac_pos = i + 1;
            return;
        }
    }
}

void lang_unread(Parser *P)
{
    if (P->tok.kind == TOK_EOF)
        return;
    P->cur[P->ncur - 1].pos--;
    if (P->tok.kind == '{')
        P->brace--;
    else if (P->tok.kind == '}')
        P->brace++;
}

int lang_skip(Parser *P, const Token *open, unsigned stop, int level)
{
    Cursor *c = &P->cur[P->ncur - 1];
    const SourceFile *f = P->files[c->file];
    for (;;) {
        const Token *t = &f->toks[c->pos];
        if (t->kind == TOK_EOF || c->pos == c->end)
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
                return DIR_END;
            level--;
            break;
        default:
            if (level == 0 && (stop & (1u << t->sub)))
                return t->sub;
            break;
        }
    }
}

/* Find an include file: absolute as given; else in the including file's
 * directory, the library paths, then POV-Ray's include directory.  The
 * result goes in buf; false if nowhere. */
static bool resolve_include(Parser *P, const Token *from, const char *name, char *buf, size_t n)
{
    if (name[0] == '/') {
        snprintf(buf, n, "%s", name);
        return access(buf, R_OK) == 0;
    }
    const char *inc = P->files[from->file]->name;
    const char *slash = strrchr(inc, '/');
    if (slash)
        snprintf(buf, n, "%.*s/%s", (int)(slash - inc), inc, name);
    else
        snprintf(buf, n, "%s", name);
    if (access(buf, R_OK) == 0)
        return true;
    const PtOptions *o = P->opt;
    for (int i = 0; o && i < o->n_library_paths; i++) {
        snprintf(buf, n, "%s/%s", o->library_paths[i], name);
        if (access(buf, R_OK) == 0)
            return true;
    }
#ifdef PT_POVRAY_INCLUDE
    snprintf(buf, n, "%s/%s", PT_POVRAY_INCLUDE, name);
    if (access(buf, R_OK) == 0)
        return true;
#endif
    return false;
}

bool lang_find_file(Parser *P, const Token *from, const char *name, char *buf, size_t n)
{
    return resolve_include(P, from, name, buf, n);
}

/* #include STRING_EXPR */
static void do_include(Parser *P, const Token *d)
{
    Token str = P->tok;
    const char *name;
    bool literal = str.kind == TOK_STRING;
    if (literal)
        name = str.str; /* consumed by the push below: no lookahead read */
    else if (str_starts(P))
        name = str_parse(P);
    else
        lang_error(P, "file name string expected after '#include'");
    char path[4096];
    if (!resolve_include(P, &str, name, path, sizeof path))
        lang_error_at(P, d, PT_ERR_IO, "cannot find include file '%s'", name);
    int f = -1;
    for (int i = 0; i < P->nfiles; i++)
        if (strcmp(P->files[i]->name, path) == 0)
            f = i;
    if (f < 0)
        f = lang_lex_file(P, path, NULL, 0, d);
    /* A computed name: the lookahead read past it is given back first. */
    if (!literal)
        lang_unread(P);
    lang_stream_push(P, f);
    lang_advance(P);
}

/* The end of a #declare/#local of v.  POV-Ray (measured with 3.7)
 * requires the ';' after a float, vector or colour from language version
 * 3.5 on (`#declare T = 0` alone is legal under #version 3.1, as RasMol
 * writes it); elsewhere it is optional.  Since '<' is no comparison
 * outside parentheses, `#declare A = 1 < 2;` ends up here too. */
static void declare_end(Parser *P, const Value *v)
{
    if (lang_accept(P, ';'))
        return;
    bool numeric = v->kind == VAL_FLOAT || v->kind == VAL_VECTOR || v->kind == VAL_COLOUR;
    if (numeric && P->scene->globals.version >= LANG_SEMICOLON_VERSION) {
        char b[128];
        int k = P->tok.kind;
        bool op = k == '<' || k == '>' || k == '=' || k == TOK_LE || k == TOK_GE ||
                  k == TOK_NE || k == '&' || k == '|' || k == '?';
        lang_error(P, "';' expected after the #declare of a %s but found %s (required from "
                   "#version 3.5 on)%s", sym_kind_name(v->kind),
                   lang_describe(&P->tok, b, sizeof b),
                   op ? "; comparisons, & | and ?: work only inside parentheses" : "");
    }
}

/* #declare LVALUE = RVALUE [;]   |   #local LVALUE = RVALUE [;]
 * LVALUE = IDENT { '[' FLOAT ']' } */
static void do_declare(Parser *P, bool global)
{
    /* POV-Ray 3.7: '#declare deprecated [once] "message" IDENT = ...' (the
     * warning on use is not given). */
    if (P->tok.kind == TOK_IDENT && strcmp(P->tok.str, "deprecated") == 0) {
        const Cursor *c = &P->cur[P->ncur - 1];
        const Token *next = &P->files[c->file]->toks[c->pos];
        if (next->kind == TOK_STRING || next->kind == TOK_ONCE) {
            P->no_macro = true;
            lang_advance(P);
            if (P->tok.kind == TOK_ONCE)
                lang_advance(P);
            if (P->tok.kind != TOK_STRING)
                lang_error(P, "message string expected after 'deprecated'");
            P->no_macro = true;
            lang_advance(P);
            P->no_macro = false;
        }
    }
    if (P->tok.kind != TOK_IDENT) {
        char b[128];
        if (P->tok.kind > TOK_UNSUPPORTED || P->tok.kind == TOK_UNSUPPORTED)
            lang_error(P, "cannot redeclare reserved word '%s'", P->tok.str);
        lang_error(P, "identifier expected but found %s", lang_describe(&P->tok, b, sizeof b));
    }
    Intern *name = P->tok.id;
    Binding *b = sym_lookup(&P->tok);
    lang_advance(P);
    if (P->tok.kind == '[' && b && b->val.kind == VAL_ARRAY) {
        Value *slot = array_lvalue(P, b->val.p.arr);
        lang_expect(P, '=');
        Token at = P->tok;
        Value v = item_parse_rvalue(P);
        array_store(P, b->val.p.arr, slot, &v, &at);
        declare_end(P, &v);
        return;
    }
    lang_expect(P, '=');
    /* A macro called right after the value (a string or a block needs no
     * ';') is the next statement: POV-Ray 3.7 runs it after the name is
     * bound (`#declare C = ""` then `M(C)`, measured), so a macro name met
     * after a token that may end the value waits for the binding here.
     * Where the value does go on (`<1 M()>`, commas left out), the
     * expression parser asks for it (expr_starts, identifier_value) and
     * lang_release_held() expands it there. */
    bool watch = P->decl_watch;
    int wbrace = P->decl_brace, wcur = P->decl_cur;
    P->decl_watch = true;
    P->decl_brace = P->brace;
    P->decl_cur = P->ncur;
    Value v = item_parse_rvalue(P);
    P->decl_watch = watch;
    P->decl_brace = wbrace;
    P->decl_cur = wcur;
    sym_define(P, name, &v, global);
    declare_end(P, &v);
    lang_release_held(P);
}

/* Execute the directive in the lookahead; on return the lookahead is the
 * token after it.  Directives met while parsing this one's operands at
 * the same brace level of the same cursor are left for the caller's loop
 * (P->hold), so `#declare A = sphere {...} #declare B = object { A }`
 * runs in order. */
static void do_directive(Parser *P)
{
    Token d = P->tok;
    bool old_hold = P->hold;
    int old_brace = P->hold_brace, old_cur = P->hold_cur;
    P->hold = true;
    P->hold_brace = P->brace;
    P->hold_cur = P->ncur;
    bool old_rel = P->rel;
    P->rel = false; /* a directive's expressions start at top level */
    lang_enter(P);
    switch (d.sub) {
    case DIR_ELSE: case DIR_ELSEIF: case DIR_END: case DIR_CASE: case DIR_RANGE:
    case DIR_BREAK:
        flow_directive(P, &d);
        break;
    case DIR_MACRO: macro_define(P, &d); break;
    default:
        P->no_macro = d.sub == DIR_DECLARE || d.sub == DIR_LOCAL || d.sub == DIR_UNDEF;
        lang_advance(P);
        P->no_macro = false;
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
        case DIR_IF: case DIR_IFDEF: case DIR_IFNDEF: case DIR_WHILE: case DIR_FOR:
        case DIR_SWITCH:
            flow_directive(P, &d);
            break;
        case DIR_DEBUG: case DIR_WARNING: case DIR_ERROR: case DIR_FOPEN: case DIR_FCLOSE:
        case DIR_READ: case DIR_WRITE: case DIR_RENDER: case DIR_STATISTICS:
            dirio_directive(P, &d);
            break;
        case DIR_DEFAULT: item_parse_default(P); break;
        default:
            lang_error_at(P, &d, PT_ERR_PARSE, "'#%s' is not supported yet", dir_names[d.sub]);
        }
    }
    lang_leave(P);
    P->rel = old_rel;
    P->hold = old_hold;
    P->hold_brace = old_brace;
    P->hold_cur = old_cur;
}
