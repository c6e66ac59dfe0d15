/* dirio.c — lang stage: the directives that talk to the outside: #debug,
 * #render and #statistics (deprecated aliases of #debug, with a warning)
 * and #warning (handed to PtOptions.message, never printed here), #error,
 * and #fopen #read #write #fclose, which may only use files in the
 * scene's directory or PtOptions.output_dir (anything else is refused
 * with an error naming the path).  Open files are closed at the end of
 * the parse, also when it fails. */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/lang.h"
#include "util/alloc.h"

typedef struct LangFile {
    Intern *name;
    FILE *fp;
    bool reading;
    struct LangFile *next;
} LangFile;

void dirio_close_all(Parser *P)
{
    while (P->fh) {
        LangFile *f = P->fh;
        P->fh = f->next;
        fclose(f->fp);
        pt_free(f);
    }
}

static void send(Parser *P, int kind, const char *text)
{
    if (P->opt && P->opt->message)
        P->opt->message(P->opt->message_ctx, kind, text);
}

/* The message string after #debug/#warning/#error. */
static const char *message_arg(Parser *P)
{
    if (!str_starts(P)) {
        lang_reject_unsupported(P);
        lang_error(P, "string expected");
    }
    return str_parse(P);
}

/* Directory part of `path` made absolute and canonical into out. */
static bool canonical_dir(const char *path, char *out)
{
    char dir[PATH_MAX];
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, sizeof dir, ".");
    else if (slash == path)
        snprintf(dir, sizeof dir, "/");
    else
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    return realpath(dir, out) != NULL;
}

/* Resolve a #fopen name against the scene's directory and check that it
 * lies in the scene's directory or the output directory. */
static void allowed_path(Parser *P, const Token *at, const char *name, char *out, size_t n)
{
    const char *scene = P->files[0]->name;
    const char *slash = strrchr(scene, '/');
    if (name[0] == '/' || !slash)
        snprintf(out, n, "%s", name);
    else
        snprintf(out, n, "%.*s/%s", (int)(slash - scene), scene, name);
    char want[PATH_MAX], sdir[PATH_MAX], odir[PATH_MAX];
    if (!canonical_dir(out, want))
        lang_error_at(P, at, PT_ERR_IO, "cannot open '%s': %s", name, strerror(errno));
    bool ok = canonical_dir(scene, sdir) && strcmp(want, sdir) == 0;
    if (!ok && P->opt && P->opt->output_dir && realpath(P->opt->output_dir, odir))
        ok = strcmp(want, odir) == 0;
    if (!ok)
        lang_error_at(P, at, PT_ERR_IO,
                      "'#fopen' refused for '%s': only files in the scene's directory or the "
                      "output directory may be used", name);
}

/* The open file named by the lookahead; want: 1 reading, 0 writing, -1 any. */
static LangFile *handle(Parser *P, int want)
{
    if (P->tok.kind != TOK_IDENT)
        lang_error(P, "file identifier expected");
    for (LangFile *f = P->fh; f; f = f->next) {
        if (f->name == P->tok.id) {
            if (want >= 0 && f->reading != (want == 1))
                lang_error(P, "file '%s' was opened for %s", P->tok.str,
                           f->reading ? "reading" : "writing");
            lang_advance(P);
            return f;
        }
    }
    lang_error(P, "'%s' is not an open file (see '#fopen')", P->tok.str);
}

static void close_file(Parser *P, LangFile *f)
{
    for (LangFile **l = &P->fh; *l; l = &(*l)->next) {
        if (*l == f) {
            *l = f->next;
            break;
        }
    }
    fclose(f->fp);
    pt_free(f);
}

/* #fopen IDENT STRING ( read | write | append ) */
static void do_fopen(Parser *P)
{
    P->no_macro = true;
    if (P->tok.kind != TOK_IDENT)
        lang_error(P, "file identifier expected after '#fopen'");
    P->no_macro = false;
    Intern *name = P->tok.id;
    lang_advance(P);
    Token at = P->tok;
    const char *fname = message_arg(P);
    int mode = P->tok.kind;
    if (mode != TOK_READ && mode != TOK_WRITE && mode != TOK_APPEND)
        lang_error(P, "'read', 'write' or 'append' expected after the file name");
    char path[PATH_MAX + 256];
    allowed_path(P, &at, fname, path, sizeof path);
    int nopen = 0;
    for (LangFile *f = P->fh; f; f = f->next)
        nopen++;
    if (nopen >= LANG_MAX_FILES)
        lang_error_at(P, &at, PT_ERR_IO, "too many open files (more than %d)", LANG_MAX_FILES);
    FILE *fp = fopen(path, mode == TOK_READ ? "r" : mode == TOK_WRITE ? "w" : "a");
    if (!fp)
        lang_error_at(P, &at, PT_ERR_IO, "cannot open '%s': %s", fname, strerror(errno));
    LangFile *f = pt_malloc(sizeof *f);
    if (!f) {
        fclose(fp);
        lang_nomem(P);
    }
    f->name = name;
    f->fp = fp;
    f->reading = mode == TOK_READ;
    f->next = P->fh;
    P->fh = f;
    lang_advance(P);
}

static int skip_separators(FILE *fp)
{
    int c;
    do
        c = getc(fp);
    while (c != EOF && (isspace(c) || c == ','));
    return c;
}

/* One item of a data file: "string", <f, f, ...> or a number. */
static bool read_item(Parser *P, LangFile *f, Value *v, const Token *at)
{
    int c = skip_separators(f->fp);
    memset(v, 0, sizeof *v);
    if (c == EOF)
        return false;
    if (c == '"') {
        size_t n = 0, cap = 64;
        char *s = lang_tmp_alloc(P, cap);
        while ((c = getc(f->fp)) != EOF && c != '"') {
            if (n + 2 > cap) {
                char *ns = lang_tmp_alloc(P, cap * 2);
                memcpy(ns, s, n);
                s = ns;
                cap *= 2;
            }
            s[n++] = (char)c;
        }
        v->kind = VAL_STRING;
        v->str = s;
        return true;
    }
    char buf[128];
    if (c == '<') {
        v->kind = VAL_VECTOR;
        while (v->num.dim < 5) {
            if (fscanf(f->fp, " %127[-+0-9.eE]", buf) != 1)
                break;
            v->num.v[v->num.dim++] = strtod(buf, NULL);
            c = skip_separators(f->fp);
            if (c == '>')
                break;
            ungetc(c, f->fp);
        }
        if (v->num.dim < 2)
            lang_error_at(P, at, PT_ERR_PARSE, "bad vector in data file");
        return true;
    }
    ungetc(c, f->fp);
    if (fscanf(f->fp, "%127[-+0-9.eE]", buf) != 1)
        lang_error_at(P, at, PT_ERR_PARSE, "bad data in file: a float, vector or string expected");
    v->kind = VAL_FLOAT;
    v->num.dim = 1;
    v->num.v[0] = strtod(buf, NULL);
    return true;
}

/* #read ( FILE_IDENT [,] IDENT { [,] IDENT } ): at the end of the file the
 * file is closed and the identifiers left undefined, as POV-Ray does. */
static void do_read(Parser *P, const Token *d)
{
    Token open = P->tok;
    lang_expect(P, '(');
    LangFile *f = handle(P, 1);
    /* The commas are optional, as POV-Ray 3.7 reads them (measured:
     * #read(G S N) reads two values). */
    while (lang_accept(P, ',') || P->tok.kind == TOK_IDENT) {
        if (P->tok.kind != TOK_IDENT)
            lang_error(P, "identifier expected in '#read'");
        Intern *name = P->tok.id;
        Value v;
        if (f && read_item(P, f, &v, d)) {
            sym_define(P, name, &v, false);
        } else {
            if (f)
                close_file(P, f);
            f = NULL;
        }
        P->no_macro = true;
        lang_advance(P);
        P->no_macro = false;
    }
    lang_expect_close(P, ')', "#read", &open);
}

/* #write ( FILE_IDENT [,] ITEM { [,] ITEM } )   ITEM = STRING_EXPR | FLOAT | VECTOR */
static void do_write(Parser *P)
{
    Token open = P->tok;
    lang_expect(P, '(');
    LangFile *f = handle(P, 0);
    /* The commas are optional, as POV-Ray 3.7 reads them (measured:
     * #write(F "b" "c") and #write(F, "d" 1 "e"); the Debian portfolio's
     * html_gen.inc writes #write(HTMLFile Header1)). */
    for (;;) {
        if (!lang_accept(P, ',') && !str_starts(P) && !expr_starts(P))
            break;
        if (str_starts(P)) {
            fputs(str_parse(P), f->fp);
            continue;
        }
        Num n = expr_parse(P);
        if (n.dim == 1) {
            fprintf(f->fp, "%g", n.v[0]);
        } else {
            fputc('<', f->fp);
            for (int i = 0; i < n.dim; i++)
                fprintf(f->fp, i ? ",%g" : "%g", n.v[i]);
            fputs("> ", f->fp);
        }
    }
    lang_expect_close(P, ')', "#write", &open);
}

/* The deprecated streams' warning (the lang tests filter it by this text). */
#define RENDER_STREAM_WARNING \
    "#render and #statistics streams are deprecated: the text goes to #debug"

/* A warning message "file:line:col: warning: m" at directive d. */
static void warn_at(Parser *P, const Token *d, const char *m)
{
    const SourceFile *f = P->files[d->file];
    size_t n = strlen(m) + strlen(f->name) + 64;
    char *t = lang_tmp_alloc(P, n);
    snprintf(t, n, "%s:%d:%d: warning: %s\n", f->name, d->line, d->col, m);
    send(P, PT_MSG_WARNING, t);
}

void lang_warn_unrendered(Parser *P, const Token *at, const char *what)
{
    for (int i = 0; i < P->n_unrendered; i++)
        if (P->unrendered[i] == what)
            return;
    if (P->n_unrendered < LANG_MAX_UNRENDERED)
        P->unrendered[P->n_unrendered++] = what;
    size_t n = strlen(what) + 64;
    char *m = lang_tmp_alloc(P, n);
    snprintf(m, n, "%s is read but not rendered yet (further uses not reported)", what);
    warn_at(P, at, m);
}

void dirio_directive(Parser *P, const Token *d)
{
    switch (d->sub) {
    case DIR_DEBUG: send(P, PT_MSG_DEBUG, message_arg(P)); return;
    case DIR_RENDER: case DIR_STATISTICS:
        /* POV-Ray 3.7 warns at each use and sends the text to #debug. */
        warn_at(P, d, RENDER_STREAM_WARNING);
        send(P, PT_MSG_DEBUG, message_arg(P));
        return;
    case DIR_WARNING: warn_at(P, d, message_arg(P)); return;
    case DIR_ERROR: {
        const char *m = message_arg(P);
        lang_error_at(P, d, PT_ERR_PARSE, "#error: %s", m);
    }
    case DIR_FOPEN: do_fopen(P); return;
    case DIR_FCLOSE: close_file(P, handle(P, -1)); return;
    case DIR_READ: do_read(P, d); return;
    default: do_write(P); return;
    }
}
