/* test_lexer.c — lang tests: the lexer.  Token kinds, values and
 * line:column positions of hand-written inputs, comments (nested), number
 * forms, strings and escapes, directives, and the lexical errors with
 * their exact positions. */
#include <stdio.h>
#include <string.h>

#include "lang/lang.h"
#include "util/alloc.h"

static int failures, checks;

typedef struct Lexed {
    Parser *P;
    Scene *s;
    SourceFile *f;
    PtError err;
    bool ok;
} Lexed;

static void lex(Lexed *L, const char *src)
{
    memset(L, 0, sizeof *L);
    L->P = pt_calloc(1, sizeof *L->P);
    L->s = scene_new();
    L->P->err = &L->err;
    L->P->scene = L->s;
    arena_init(&L->P->tmp);
    if (setjmp(L->P->on_error) == 0) {
        lang_intern_keywords(L->P);
        int f = lang_lex_file(L->P, "t.pov", src, strlen(src), NULL);
        L->f = L->P->files[f];
        L->ok = true;
    }
}

static void unlex(Lexed *L)
{
    lang_free_files(L->P);
    arena_free(&L->P->tmp);
    scene_free(L->s);
    pt_free(L->P);
}

static void expect(bool cond, const char *what)
{
    checks++;
    if (!cond) {
        failures++;
        printf("FAIL %s\n", what);
    } else {
        printf("ok   %s\n", what);
    }
}

/* Check token i: kind, line, col. */
static void tok(Lexed *L, int i, int kind, int line, int col, const char *what)
{
    bool ok = L->ok && i < L->f->ntoks && L->f->toks[i].kind == kind &&
              L->f->toks[i].line == line && L->f->toks[i].col == col;
    if (!ok && L->ok && i < L->f->ntoks)
        printf("     token %d: kind %d at %d:%d\n", i, L->f->toks[i].kind, L->f->toks[i].line,
               L->f->toks[i].col);
    expect(ok, what);
}

static void lex_error(const char *src, const char *want, const char *what)
{
    Lexed L;
    lex(&L, src);
    bool ok = !L.ok && strcmp(L.err.text, want) == 0;
    if (!ok)
        printf("     got: [%s]\n", L.ok ? "(no error)" : L.err.text);
    expect(ok, what);
    unlex(&L);
}

int main(void)
{
    Lexed L;

    lex(&L, "sphere {\n  <0, 1.5, -2>, R }");
    tok(&L, 0, TOK_SPHERE, 1, 1, "keyword sphere at 1:1");
    tok(&L, 1, '{', 1, 8, "'{' at 1:8");
    tok(&L, 2, '<', 2, 3, "'<' at 2:3");
    tok(&L, 3, TOK_NUMBER, 2, 4, "number 0 at 2:4");
    tok(&L, 4, ',', 2, 5, "',' at 2:5");
    tok(&L, 5, TOK_NUMBER, 2, 7, "number 1.5 at 2:7");
    tok(&L, 7, '-', 2, 12, "'-' is its own token");
    tok(&L, 8, TOK_NUMBER, 2, 13, "number 2 at 2:13");
    tok(&L, 11, TOK_IDENT, 2, 17, "identifier R at 2:17");
    tok(&L, 12, '}', 2, 19, "'}' at 2:19");
    tok(&L, 13, TOK_EOF, 2, 20, "end of file after the last token");
    expect(L.ok && L.f->toks[5].num == 1.5, "value of 1.5");
    expect(L.ok && strcmp(L.f->toks[11].str, "R") == 0, "identifier spelling");
    unlex(&L);

    /* identifiers are interned: the same spelling gives the same pointer */
    lex(&L, "Abc abc Abc");
    expect(L.ok && L.f->toks[0].str == L.f->toks[2].str && L.f->toks[0].str != L.f->toks[1].str,
           "interned identifiers (case-sensitive)");
    unlex(&L);

    lex(&L, "1 .5 1e-3 2. 3.25E+2 007");
    double want[] = {1, 0.5, 0.001, 2, 325, 7};
    bool nums = L.ok && L.f->ntoks == 7;
    for (int i = 0; nums && i < 6; i++)
        nums = L.f->toks[i].kind == TOK_NUMBER && L.f->toks[i].num == want[i];
    expect(nums, "number forms 1 .5 1e-3 2. 3.25E+2 007");
    unlex(&L);

    lex(&L, "a // comment <\n/* one /* nested */ still comment */ b\n/**/c");
    tok(&L, 0, TOK_IDENT, 1, 1, "before a line comment");
    tok(&L, 1, TOK_IDENT, 2, 38, "after a nested block comment");
    tok(&L, 2, TOK_IDENT, 3, 5, "after an empty block comment");
    expect(L.ok && L.f->ntoks == 4, "comments produce no tokens");
    unlex(&L);

    lex(&L, "<= >= != < > = ! . ? : & | ; [ ]");
    int kinds[] = {TOK_LE, TOK_GE, TOK_NE, '<', '>', '=', '!', '.', '?', ':', '&', '|', ';', '[', ']'};
    bool pk = L.ok;
    for (int i = 0; pk && i < 15; i++)
        pk = L.f->toks[i].kind == kinds[i];
    expect(pk, "punctuation and two-character operators");
    unlex(&L);

    lex(&L, "\"a\\tb\\\"c\\\\\" \"\"");
    expect(L.ok && L.f->toks[0].kind == TOK_STRING && strcmp(L.f->toks[0].str, "a\tb\"c\\") == 0,
           "string escapes \\t \\\" \\\\");
    expect(L.ok && L.f->toks[1].kind == TOK_STRING && L.f->toks[1].str[0] == '\0', "empty string");
    unlex(&L);

    lex(&L, "#declare X = 1;\n  # include \"f\"\n#end");
    tok(&L, 0, TOK_DIRECTIVE, 1, 1, "#declare directive");
    expect(L.ok && L.f->toks[0].sub == DIR_DECLARE, "#declare sub-kind");
    tok(&L, 5, TOK_DIRECTIVE, 2, 3, "'# include' with a space");
    expect(L.ok && L.f->toks[5].sub == DIR_INCLUDE, "#include sub-kind");
    expect(L.ok && L.f->toks[7].sub == DIR_END, "#end sub-kind");
    unlex(&L);

    lex(&L, "blob lathe");
    tok(&L, 0, TOK_UNSUPPORTED, 1, 1, "known but unsupported POV-Ray word");
    unlex(&L);

    lex(&L, "x\ty");
    tok(&L, 1, TOK_Y, 1, 3, "a tab counts as one column");
    unlex(&L);

    lex_error("a \"abc\nd", "t.pov:1:3: error: unterminated string\na \"abc\n  ^",
              "unterminated string at its quote");
    lex_error("a\n  /* x /* y */\n z", "t.pov:2:3: error: unterminated comment\n  /* x /* y */\n  ^",
              "unterminated nested comment at its start");
    lex_error("\t1e+ 2", "t.pov:1:2: error: bad number: exponent has no digits\n\t1e+ 2\n\t^",
              "bad exponent; tab kept in the caret line");
    lex_error("x @", "t.pov:1:3: error: unexpected character '@'\nx @\n  ^", "stray character");
    lex_error("#whilst", "t.pov:1:1: error: unknown directive '#whilst'\n#whilst\n^",
              "unknown directive");
    lex_error("\"a\\q\"", "t.pov:1:3: error: unknown escape sequence '\\q' in string\n\"a\\q\"\n  ^",
              "unknown escape");

    printf("%d/%d lexer checks passed\n", checks - failures, checks);
    return failures ? 1 : 0;
}
