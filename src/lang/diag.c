/* diag.c — lang stage: diagnostics.  Formats every error as
 * "file:line:col: error: message", the source line and a caret, stores it
 * in the caller's PtError and unwinds to the handler in api.c; also the
 * small token-check helpers every grammar function uses. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "lang/lang.h"

static const char *const keyword_names[] = {
#define PT_X(n, s) s,
    PT_KEYWORDS(PT_X)
#undef PT_X
};

/* One NUL-terminated spelling per single-character token kind. */
static const char punct_names[128][2] = {
#define PT_C(c) [c] = {c, 0},
    PT_C('{') PT_C('}') PT_C('(') PT_C(')') PT_C('[') PT_C(']') PT_C('<') PT_C('>')
    PT_C(',') PT_C(';') PT_C('=') PT_C('+') PT_C('-') PT_C('*') PT_C('/') PT_C('.')
    PT_C('?') PT_C(':') PT_C('!') PT_C('&') PT_C('|')
#undef PT_C
};

const char *lang_kind_name(int kind)
{
    static char buf[8];
    switch (kind) {
    case TOK_EOF: return "end of file";
    case TOK_LE: return "'<='";
    case TOK_GE: return "'>='";
    case TOK_NE: return "'!='";
    case TOK_NUMBER: return "number";
    case TOK_STRING: return "string";
    case TOK_IDENT: return "identifier";
    case TOK_DIRECTIVE: return "directive";
    case TOK_UNSUPPORTED: return "unsupported word";
    default: break;
    }
    if (kind > TOK_UNSUPPORTED && kind < TOK_KIND_END) {
        /* Keyword names are quoted by the caller's format ("'%s'"). */
        return keyword_names[kind - TOK_UNSUPPORTED - 1];
    }
    if (kind > 0 && kind < 128 && punct_names[kind][0])
        return punct_names[kind];
    snprintf(buf, sizeof buf, "%c", kind);
    return buf;
}

/* Quoted name of a kind for "'x' expected" messages. */
static const char *quoted_kind(int kind, char *buf, size_t n)
{
    const char *s = lang_kind_name(kind);
    if (kind > TOK_UNSUPPORTED || kind < 256)
        snprintf(buf, n, "'%s'", s);
    else
        snprintf(buf, n, "%s", s);
    return buf;
}

const char *lang_describe(const Token *t, char *buf, size_t n)
{
    switch (t->kind) {
    case TOK_NUMBER: snprintf(buf, n, "number %g", t->num); break;
    case TOK_STRING: snprintf(buf, n, "string \"%.40s\"", t->str); break;
    case TOK_IDENT: snprintf(buf, n, "identifier '%.60s'", t->str); break;
    case TOK_UNSUPPORTED: snprintf(buf, n, "'%s'", t->str); break;
    case TOK_EOF: snprintf(buf, n, "end of file"); break;
    default: quoted_kind(t->kind, buf, n); break;
    }
    return buf;
}

/* Append the source line `line` of file f and a caret under column col
 * (tabs in the line are kept in the caret line so it lines up). */
static void append_context(char *out, size_t cap, const SourceFile *f, int line, int col)
{
    const char *p = f->text, *end = f->text + f->len;
    for (int l = 1; l < line && p < end; p++)
        if (*p == '\n')
            l++;
    const char *e = p;
    while (e < end && *e != '\n' && *e != '\r')
        e++;
    size_t used = strlen(out);
    size_t linelen = (size_t)(e - p);
    if (linelen > 300) /* keep the message inside PtError.text */
        linelen = 300;
    snprintf(out + used, cap - used, "\n%.*s\n", (int)linelen, p);
    used = strlen(out);
    for (int i = 0; i + 1 < col && used + 2 < cap; i++)
        out[used++] = ((size_t)i < linelen && p[i] == '\t') ? '\t' : ' ';
    if (used + 1 < cap)
        out[used++] = '^';
    out[used] = '\0';
}

/* Notes shown for one error at most; the rest are counted. */
#define DIAG_MAX_NOTES 4

static int note_depth(const MacroNote *n) { return n ? n->depth : 0; }

/* For each macro call in progress when the error's tokens were read,
 * innermost first: "file:line:col: note: in macro 'M' called from here",
 * its line and a caret. */
static void append_macro_notes(const Parser *P, char *out, size_t cap)
{
    const MacroNote *n = P->chain;
    if (note_depth(P->tok_chain) > note_depth(n))
        n = P->tok_chain;
    if (note_depth(P->prev_chain) > note_depth(n))
        n = P->prev_chain;
    for (int shown = 0; n; n = n->up, shown++) {
        size_t used = strlen(out);
        if (shown == DIAG_MAX_NOTES) {
            snprintf(out + used, cap - used, "\nnote: ... and %d more macro calls", n->depth);
            return;
        }
        const Token *t = &n->call;
        const SourceFile *f = P->files[t->file];
        if (used + 64 >= cap)
            return;
        snprintf(out + used, cap - used, "\n%s:%d:%d: note: in macro '%s' called from here",
                 f->name, t->line, t->col, n->mac->name->name);
        append_context(out, cap, f, t->line, t->col);
    }
}

static _Noreturn void verror(Parser *P, const Token *t, int code, const char *fmt, va_list ap)
{
    char msg[1024];
    vsnprintf(msg, sizeof msg, fmt, ap);
    PtError *e = P->err;
    e->code = code;
    if (t && t->file >= 0 && t->file < P->nfiles) {
        const SourceFile *f = P->files[t->file];
        snprintf(e->text, sizeof e->text, "%s:%d:%d: error: %s", f->name, t->line, t->col, msg);
        append_context(e->text, sizeof e->text, f, t->line, t->col);
        append_macro_notes(P, e->text, sizeof e->text);
    } else {
        snprintf(e->text, sizeof e->text, "error: %s", msg);
    }
    longjmp(P->on_error, 1);
}

_Noreturn void lang_error_at(Parser *P, const Token *t, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    verror(P, t, code, fmt, ap);
}

_Noreturn void lang_error(Parser *P, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    verror(P, &P->tok, PT_ERR_PARSE, fmt, ap);
}

_Noreturn void lang_nomem(Parser *P)
{
    lang_error_at(P, P->nfiles ? &P->tok : NULL, PT_ERR_NOMEM, "out of memory");
}

/* The parser's scene records (textures, pigments, transforms...) are
 * carved from chunks of the scene arena at 8-byte alignment (enough for
 * doubles and pointers), where the arena itself rounds every allocation
 * to 16: a solid pigment then takes 72 bytes rather than 80 and a texture
 * 24 rather than 32.  Chunks grow geometrically; big requests go to the
 * arena directly. */
#define LANG_CHUNK_MIN (16 * 1024)
#define LANG_CHUNK_MAX (512 * 1024)
#define LANG_CHUNK_ALIGN 8

void *lang_alloc(Parser *P, size_t n)
{
    n = (n + LANG_CHUNK_ALIGN - 1) & ~(size_t)(LANG_CHUNK_ALIGN - 1);
    if (n > P->chunk_left) {
        if (n > LANG_CHUNK_MIN / 4) {
            void *big = arena_alloc(&P->scene->arena, n);
            if (!big)
                lang_nomem(P);
            return big;
        }
        size_t want = P->chunk_size ? 2 * P->chunk_size : LANG_CHUNK_MIN;
        if (want > LANG_CHUNK_MAX)
            want = LANG_CHUNK_MAX;
        unsigned char *c = arena_alloc(&P->scene->arena, want); /* zeroed */
        if (!c)
            lang_nomem(P);
        P->chunk = c;
        P->chunk_left = want;
        P->chunk_size = want;
    }
    void *p = P->chunk;
    P->chunk += n;
    P->chunk_left -= n;
    return p;
}

void *lang_tmp_alloc(Parser *P, size_t n)
{
    void *p = arena_alloc(&P->tmp, n);
    if (!p)
        lang_nomem(P);
    return p;
}

void lang_reject_unsupported(Parser *P)
{
    if (P->tok.kind == TOK_UNSUPPORTED)
        lang_error(P, "'%s' is not supported yet", P->tok.str);
}

void lang_expect_failed(Parser *P, int kind)
{
    char a[64], b[128];
    lang_reject_unsupported(P);
    lang_error(P, "%s expected but found %s", quoted_kind(kind, a, sizeof a),
               lang_describe(&P->tok, b, sizeof b));
}

void lang_expect_close_failed(Parser *P, int close, const char *what, const Token *open)
{
    char a[64];
    lang_reject_unsupported(P);
    lang_error(P, "%s expected (to close '%s' at line %d)", quoted_kind(close, a, sizeof a), what,
               open->line);
}

void lang_too_deep(Parser *P)
{
    lang_error(P, "nesting too deep (more than %d levels)", LANG_MAX_DEPTH);
}
