/* macro.c — lang stage: #macro definitions and macro calls.  A definition
 * records the token range of its body; a call evaluates its arguments,
 * binds them as locals of a new scope and pushes a cursor over the body,
 * so the body's tokens are read in place of the call (a macro can yield
 * a value, an object, or any part of an item).  An argument that is a
 * bare identifier is passed by reference, as POV-Ray does: the macro's
 * #declare/#local of that parameter changes the caller's variable. */
#include <string.h>

#include "lang/lang.h"

/* MACRO_DEF = '#macro' IDENT '(' [ PARAM { [','] PARAM } ] ')' BODY '#end'
 * PARAM = [ 'optional' ] IDENT
 * The lookahead is the #macro token; the tokens are read raw from the
 * cursor (nothing in a definition is executed or expanded). */
void macro_define(Parser *P, const Token *d)
{
    Cursor *c = &P->cur[P->ncur - 1];
    const Token *t = P->files[c->file]->toks;
    const Token *name = &t[c->pos];
    if (name->kind != TOK_IDENT)
        lang_error_at(P, name, PT_ERR_PARSE, "macro name expected after '#macro'");
    c->pos++;
    if (t[c->pos].kind != '(')
        lang_error_at(P, &t[c->pos], PT_ERR_PARSE, "'(' expected after the macro name '%s'",
                      name->str);
    c->pos++; /* the ( */
    Macro *m = lang_tmp_alloc(P, sizeof *m);
    m->name = name->id;
    m->at = *name;
    m->file = c->file;
    int cap = 0;
    while (t[c->pos].kind != ')') {
        /* POV-Ray takes the commas as optional (ASE writes `TRANS FIN`). */
        if (m->nparams > 0 && t[c->pos].kind == ',')
            c->pos++;
        bool opt = false;
        if (t[c->pos].kind == TOK_IDENT && strcmp(t[c->pos].str, "optional") == 0 &&
            t[c->pos + 1].kind == TOK_IDENT) {
            opt = true;
            c->pos++;
        }
        if (t[c->pos].kind != TOK_IDENT)
            lang_error_at(P, &t[c->pos], PT_ERR_PARSE, "parameter name expected in macro '%s'",
                          name->str);
        if (m->nparams == cap) {
            int ncap = cap ? cap * 2 : 4;
            Intern **np = lang_tmp_alloc(P, (size_t)ncap * sizeof *np);
            bool *no = lang_tmp_alloc(P, (size_t)ncap * sizeof *no);
            if (cap) {
                memcpy(np, m->params, (size_t)cap * sizeof *np);
                memcpy(no, m->optional, (size_t)cap * sizeof *no);
            }
            m->params = np;
            m->optional = no;
            cap = ncap;
        }
        m->params[m->nparams] = t[c->pos].id;
        m->optional[m->nparams++] = opt;
        c->pos++;
    }
    c->pos++;
    m->body = c->pos;
    lang_skip(P, d, 0, 0);
    m->end = c->pos - 1;
    Value v = {.kind = VAL_MACRO};
    v.p.mac = m;
    sym_define(P, m->name, &v, true);
    lang_advance(P);
}

/* Parameters whose arguments are held on the stack during a call (more
 * go to the parse arena). */
#define MACRO_STACK_ARGS 8
/* Retired notes kept before looking for ones no chain reaches. */
#define MACRO_RETIRE_BATCH 16

/* Does the chain from n upwards pass through `note`? */
static bool chain_reaches(const MacroNote *n, const MacroNote *note)
{
    for (; n && n->depth >= note->depth; n = n->up)
        if (n == note)
            return true;
    return false;
}

/* Contract: a retired note is moved to the free list only when none of
 * P->chain, P->tok_chain and P->prev_chain (the only holders of notes,
 * read by diag.c) reaches it; a sweep runs when the retired list has
 * grown by a batch beyond twice what the last sweep kept. */
void macro_note_retire(Parser *P, MacroNote *note)
{
    note->next = P->note_retired;
    P->note_retired = note;
    if (++P->nretired < P->retire_at)
        return;
    MacroNote *keep = NULL;
    int nkeep = 0;
    for (MacroNote *r = P->note_retired, *next; r; r = next) {
        next = r->next;
        if (chain_reaches(P->chain, r) || chain_reaches(P->tok_chain, r) ||
            chain_reaches(P->prev_chain, r)) {
            r->next = keep;
            keep = r;
            nkeep++;
        } else {
            r->next = P->note_free;
            P->note_free = r;
        }
    }
    P->note_retired = keep;
    P->nretired = nkeep;
    P->retire_at = 2 * nkeep + MACRO_RETIRE_BATCH; /* sweeps stay linear overall */
}

/* Is the raw token after the lookahead a ',' or ')' (the lookahead then
 * being a whole argument)? */
static bool arg_ends_after_lookahead(Parser *P)
{
    const Cursor *c = &P->cur[P->ncur - 1];
    if (c->pos == c->end)
        return false;
    int k = P->files[c->file]->toks[c->pos].kind;
    return k == ',' || k == ')';
}

/* CALL = IDENT '(' [ ARG ] { [','] [ ARG ] } ')'   ARG = RVALUE (commas optional)
 * The lookahead is the macro's name.  On return the lookahead is the
 * first token of the body (or what follows the call if it is empty). */
void macro_invoke(Parser *P, const Macro *m)
{
    Token call = P->tok;
    if (P->macro_depth >= LANG_MAX_MACRO_DEPTH)
        lang_error_at(P, &call, PT_ERR_PARSE,
                      "macro calls nested too deep (more than %d): runaway recursion in '%s'?",
                      LANG_MAX_MACRO_DEPTH, m->name->name);
    lang_advance(P);
    if (P->tok.kind != '(')
        lang_error(P, "'(' expected after the macro name '%s'", m->name->name);
    Token open = P->tok;
    lang_advance(P);
    int n = m->nparams;
    /* Arguments of the usual few parameters live on the C stack. */
    Value args_buf[MACRO_STACK_ARGS];
    Binding *refs_buf[MACRO_STACK_ARGS];
    Value *args = args_buf;
    Binding **refs = refs_buf;
    if (n > MACRO_STACK_ARGS) {
        args = lang_tmp_alloc(P, (size_t)n * sizeof *args);
        refs = lang_tmp_alloc(P, (size_t)n * sizeof *refs);
    }
    memset(args, 0, (size_t)n * sizeof *args);
    memset(refs, 0, (size_t)n * sizeof *refs);
    int got = 0;
    bool save_gt = P->rel;
    P->rel = false;
    for (;;) {
        if (P->tok.kind == ')' && got == 0)
            break;
        if (got == n)
            lang_error_at(P, &call, PT_ERR_PARSE, "macro '%s' takes %d parameter%s but more were "
                          "given", m->name->name, n, n == 1 ? "" : "s");
        if (P->tok.kind == ',' || P->tok.kind == ')') {
            if (!m->optional[got])
                lang_error_at(P, &call, PT_ERR_PARSE, "macro '%s': parameter '%s' is missing",
                              m->name->name, m->params[got]->name);
        } else if (P->tok.kind == TOK_IDENT && sym_lookup(&P->tok) &&
                   arg_ends_after_lookahead(P)) {
            refs[got] = sym_lookup(&P->tok);
            lang_advance(P);
        } else {
            args[got] = item_parse_rvalue(P);
        }
        got++;
        if (P->tok.kind == ')')
            break;
        if (P->tok.kind == TOK_EOF)
            lang_error(P, "',' or ')' expected in the call of macro '%s' but found end of file",
                       m->name->name);
        lang_comma(P); /* optional between arguments, as in POV-Ray */
    }
    P->rel = save_gt;
    for (int i = got; i < n; i++)
        if (!m->optional[i])
            lang_error_at(P, &call, PT_ERR_PARSE,
                          "macro '%s' takes %d parameter%s but %d %s given (defined at %s:%d)",
                          m->name->name, n, n == 1 ? "" : "s", got, got == 1 ? "was" : "were",
                          P->files[m->file]->name, m->at.line);
    (void)open;
    /* The lookahead is the ')': the body is read in its place. */
    lang_stream_push(P, m->file);
    Cursor *c = &P->cur[P->ncur - 1];
    c->pos = m->body;
    c->end = m->end;
    c->mac = m;
    c->call = call;
    P->macro_depth++;
    MacroNote *note = P->note_free;
    if (note)
        P->note_free = note->next;
    else
        note = lang_tmp_alloc(P, sizeof *note);
    note->next = NULL;
    note->call = call;
    note->mac = m;
    note->up = P->chain;
    note->depth = P->chain ? P->chain->depth + 1 : 1;
    P->chain = note;
    for (int i = 0; i < n; i++) {
        if (refs[i])
            sym_define_alias(P, m->params[i], refs[i]);
        else if (args[i].kind != VAL_NONE)
            sym_define(P, m->params[i], &args[i], false);
    }
    lang_advance(P);
}
