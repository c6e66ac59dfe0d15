/* lexer.c — lang stage: turns a whole source file into a token array, once.
 * Owns the source files (text, name, tokens) and the intern table, in which
 * every reserved word and identifier spelling is stored exactly once so
 * that later stages compare names by pointer. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/lang.h"
#include "util/alloc.h"

/* ---- intern table ------------------------------------------------------ */

static size_t hash_bytes(const char *s, size_t n)
{
    size_t h = 2166136261u; /* FNV-1a */
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

static void intern_grow(Parser *P)
{
    size_t ncap = P->icap ? P->icap * 2 : 512;
    Intern **nt = pt_calloc(ncap, sizeof *nt);
    if (!nt)
        lang_nomem(P);
    for (size_t i = 0; i < P->icap; i++) {
        Intern *e = P->itab[i];
        while (e) {
            Intern *next = e->next;
            size_t h = hash_bytes(e->name, strlen(e->name)) & (ncap - 1);
            e->next = nt[h];
            nt[h] = e;
            e = next;
        }
    }
    pt_free(P->itab);
    P->itab = nt;
    P->icap = ncap;
}

Intern *lang_intern(Parser *P, const char *s, size_t n)
{
    if (P->icount * 2 >= P->icap)
        intern_grow(P);
    size_t h = hash_bytes(s, n) & (P->icap - 1);
    for (Intern *e = P->itab[h]; e; e = e->next)
        if (strncmp(e->name, s, n) == 0 && e->name[n] == '\0')
            return e;
    Intern *e = lang_tmp_alloc(P, sizeof *e);
    char *name = lang_tmp_alloc(P, n + 1);
    memcpy(name, s, n);
    e->name = name;
    e->kind = TOK_IDENT;
    e->next = P->itab[h];
    P->itab[h] = e;
    P->icount++;
    return e;
}

void lang_intern_keywords(Parser *P)
{
    static const char *const kw[] = {
#define PT_X(n, s) s,
        PT_KEYWORDS(PT_X)
#undef PT_X
    };
    static const char *const unsup[] = {
#define PT_X(s) s,
        PT_UNSUPPORTED(PT_X)
#undef PT_X
    };
    for (size_t i = 0; i < sizeof kw / sizeof kw[0]; i++)
        lang_intern(P, kw[i], strlen(kw[i]))->kind = TOK_UNSUPPORTED + 1 + (int)i;
    for (size_t i = 0; i < sizeof unsup / sizeof unsup[0]; i++)
        lang_intern(P, unsup[i], strlen(unsup[i]))->kind = TOK_UNSUPPORTED;
}

/* ---- lexing ------------------------------------------------------------- */

typedef struct Lex {
    Parser *P;
    SourceFile *f;
    int file;
    const char *p, *end, *line_start;
    int line;
    int cap;
} Lex;

static Token lex_pos(const Lex *L, const char *at, int line, const char *line_start)
{
    (void)L;
    Token t = {0};
    t.file = L->file;
    t.line = line;
    t.col = (int)(at - line_start) + 1;
    return t;
}

static _Noreturn void lex_error(const Lex *L, const char *at, const char *fmt, const char *arg)
{
    Token t = lex_pos(L, at, L->line, L->line_start);
    lang_error_at(L->P, &t, PT_ERR_PARSE, fmt, arg);
}

static Token *lex_push(Lex *L, int kind, const char *start)
{
    SourceFile *f = L->f;
    if (f->ntoks == L->cap) {
        int ncap = L->cap ? L->cap * 2 : 256;
        Token *nt = pt_realloc(f->toks, (size_t)ncap * sizeof *nt);
        if (!nt)
            lang_nomem(L->P);
        f->toks = nt;
        L->cap = ncap;
    }
    Token *t = &f->toks[f->ntoks++];
    *t = lex_pos(L, start, L->line, L->line_start);
    t->kind = kind;
    return t;
}

static bool is_ident_start(int c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
static bool is_digit(int c) { return c >= '0' && c <= '9'; }
static bool is_ident_char(int c) { return is_ident_start(c) || is_digit(c); }

/* Skip blanks and comments; block comments nest as in POV-Ray. */
static void skip_space(Lex *L)
{
    for (;;) {
        while (L->p < L->end && (*L->p == ' ' || *L->p == '\t' || *L->p == '\r' ||
                                 *L->p == '\n' || *L->p == '\f' || *L->p == '\v')) {
            if (*L->p == '\n') {
                L->line++;
                L->line_start = L->p + 1;
            }
            L->p++;
        }
        if (L->p + 1 < L->end && L->p[0] == '/' && L->p[1] == '/') {
            while (L->p < L->end && *L->p != '\n')
                L->p++;
        } else if (L->p + 1 < L->end && L->p[0] == '/' && L->p[1] == '*') {
            Token start = lex_pos(L, L->p, L->line, L->line_start);
            int level = 0;
            do {
                if (L->p >= L->end)
                    lang_error_at(L->P, &start, PT_ERR_PARSE, "unterminated comment");
                if (L->p + 1 < L->end && L->p[0] == '/' && L->p[1] == '*') {
                    level++;
                    L->p += 2;
                } else if (L->p + 1 < L->end && L->p[0] == '*' && L->p[1] == '/') {
                    level--;
                    L->p += 2;
                } else {
                    if (*L->p == '\n') {
                        L->line++;
                        L->line_start = L->p + 1;
                    }
                    L->p++;
                }
            } while (level > 0);
        } else {
            return;
        }
    }
}

/* NUMBER = digits [ "." [digits] ] [exponent] | "." digits [exponent] */
static void lex_number(Lex *L)
{
    const char *s = L->p;
    while (L->p < L->end && is_digit(*L->p))
        L->p++;
    if (L->p < L->end && *L->p == '.') {
        L->p++;
        while (L->p < L->end && is_digit(*L->p))
            L->p++;
    }
    if (L->p < L->end && (*L->p == 'e' || *L->p == 'E')) {
        const char *q = L->p + 1;
        if (q < L->end && (*q == '+' || *q == '-'))
            q++;
        if (q >= L->end || !is_digit(*q))
            lex_error(L, s, "bad number: exponent has no digits%s", "");
        while (q < L->end && is_digit(*q))
            q++;
        L->p = q;
    }
    if (L->p < L->end && is_ident_start(*L->p))
        lex_error(L, s, "bad number: letter '%.1s' inside a number", L->p);
    char buf[128];
    size_t n = (size_t)(L->p - s);
    if (n >= sizeof buf)
        lex_error(L, s, "bad number: too long%s", "");
    memcpy(buf, s, n);
    buf[n] = '\0';
    errno = 0;
    double v = strtod(buf, NULL);
    if (errno == ERANGE && (v > 1.0 || v < -1.0))
        lex_error(L, s, "bad number: '%s' is out of range", buf);
    Token *t = lex_push(L, TOK_NUMBER, s);
    t->num = v;
}

/* STRING = '"' { char | escape } '"' ; escapes \n \t \r \\ \" \' \a \b \f \v */
static void lex_string(Lex *L)
{
    const char *s = L->p++;
    size_t cap = 64, n = 0;
    char *buf = lang_tmp_alloc(L->P, cap);
    for (;;) {
        if (L->p >= L->end || *L->p == '\n' || *L->p == '\r')
            lex_error(L, s, "unterminated string%s", "");
        char c = *L->p++;
        if (c == '"')
            break;
        if (c == '\\') {
            if (L->p >= L->end)
                lex_error(L, s, "unterminated string%s", "");
            char e = *L->p++;
            switch (e) {
            case 'n': c = '\n'; break;
            case 't': c = '\t'; break;
            case 'r': c = '\r'; break;
            case 'a': c = '\a'; break;
            case 'b': c = '\b'; break;
            case 'f': c = '\f'; break;
            case 'v': c = '\v'; break;
            case '\\': case '"': case '\'': c = e; break;
            default: lex_error(L, L->p - 2, "unknown escape sequence '\\%.1s' in string", L->p - 1);
            }
        }
        if (n + 2 > cap) {
            char *nb = lang_tmp_alloc(L->P, cap * 2);
            memcpy(nb, buf, n);
            buf = nb;
            cap *= 2;
        }
        buf[n++] = c;
    }
    buf[n] = '\0';
    lex_push(L, TOK_STRING, s)->str = buf;
}

static void lex_directive(Lex *L)
{
    static const char *const names[] = {
#define PT_X(n, s) s,
        PT_DIRECTIVES(PT_X)
#undef PT_X
    };
    const char *s = L->p++;
    while (L->p < L->end && (*L->p == ' ' || *L->p == '\t'))
        L->p++;
    const char *w = L->p;
    while (L->p < L->end && is_ident_char(*L->p))
        L->p++;
    size_t n = (size_t)(L->p - w);
    if (n == 0)
        lex_error(L, s, "directive name expected after '#'%s", "");
    for (int i = 0; i < DIR_COUNT; i++) {
        if (strlen(names[i]) == n && memcmp(names[i], w, n) == 0) {
            lex_push(L, TOK_DIRECTIVE, s)->sub = i;
            return;
        }
    }
    char word[64];
    snprintf(word, sizeof word, "%.*s", (int)(n < 40 ? n : 40), w);
    lex_error(L, s, "unknown directive '#%s'", word);
}

/* Lex every token of L->f, ending with TOK_EOF. */
static void lex_all(Lex *L)
{
    for (;;) {
        skip_space(L);
        if (L->p >= L->end) {
            lex_push(L, TOK_EOF, L->p);
            return;
        }
        const char *s = L->p;
        int c = (unsigned char)*s;
        if (is_digit(c) || (c == '.' && s + 1 < L->end && is_digit(s[1]))) {
            lex_number(L);
        } else if (is_ident_start(c)) {
            while (L->p < L->end && is_ident_char(*L->p))
                L->p++;
            Intern *in = lang_intern(L->P, s, (size_t)(L->p - s));
            Token *t = lex_push(L, in->kind, s);
            t->str = in->name;
            t->id = in;
        } else if (c == '"') {
            lex_string(L);
        } else if (c == '#') {
            lex_directive(L);
        } else if ((c == '<' || c == '>' || c == '!') && s + 1 < L->end && s[1] == '=') {
            lex_push(L, c == '<' ? TOK_LE : c == '>' ? TOK_GE : TOK_NE, s);
            L->p += 2;
        } else if (strchr("{}()[]<>,;=+-*/.?:!&|", c) && c != 0) {
            lex_push(L, c, s);
            L->p++;
        } else {
            char ch[8];
            if (c >= 32 && c < 127)
                snprintf(ch, sizeof ch, "%c", c);
            else
                snprintf(ch, sizeof ch, "\\x%02x", c);
            lex_error(L, s, "unexpected character '%s'", ch);
        }
    }
}

/* Read a whole file into a NUL-terminated malloc'd buffer. */
static char *read_file(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    size_t cap = 4096, n = 0;
    char *buf = pt_malloc(cap);
    while (buf) {
        if (n + 1 >= cap) {
            char *nb = pt_realloc(buf, cap * 2);
            if (!nb) {
                pt_free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - n - 1, fp);
        if (got == 0)
            break;
        n += got;
    }
    bool bad = ferror(fp);
    fclose(fp);
    if (bad) {
        pt_free(buf);
        return NULL;
    }
    if (buf)
        buf[n] = '\0';
    *len = n;
    return buf;
}

int lang_lex_file(Parser *P, const char *name, const char *text, size_t len, const Token *from)
{
    if (P->nfiles == P->capfiles) {
        int ncap = P->capfiles ? P->capfiles * 2 : 8;
        SourceFile **nf = pt_realloc(P->files, (size_t)ncap * sizeof *nf);
        if (!nf)
            lang_nomem(P);
        P->files = nf;
        P->capfiles = ncap;
    }
    SourceFile *f = pt_calloc(1, sizeof *f);
    if (!f)
        lang_nomem(P);
    P->files[P->nfiles++] = f;
    size_t nl = strlen(name);
    f->name = pt_malloc(nl + 1);
    if (!f->name)
        lang_nomem(P);
    memcpy(f->name, name, nl + 1);
    if (text) {
        f->text = pt_malloc(len + 1);
        if (!f->text)
            lang_nomem(P);
        memcpy(f->text, text, len);
        f->text[len] = '\0';
        f->len = len;
    } else {
        f->text = read_file(name, &f->len);
        if (!f->text) {
            int e = errno;
            if (from)
                lang_error_at(P, from, PT_ERR_IO, "cannot open include file '%s': %s", name,
                              strerror(e));
            lang_error_at(P, NULL, PT_ERR_IO, "cannot open '%s': %s", name, strerror(e));
        }
    }
    Lex L = {P, f, P->nfiles - 1, f->text, f->text + f->len, f->text, 1, 0};
    lex_all(&L);
    return P->nfiles - 1;
}

void lang_free_files(Parser *P)
{
    for (int i = 0; i < P->nfiles; i++) {
        pt_free(P->files[i]->name);
        pt_free(P->files[i]->text);
        pt_free(P->files[i]->toks);
        pt_free(P->files[i]);
    }
    pt_free(P->files);
    P->files = NULL;
    P->nfiles = P->capfiles = 0;
    pt_free(P->itab);
    P->itab = NULL;
    P->icap = P->icount = 0;
}
