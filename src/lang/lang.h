/* lang.h — lang stage: the parser's internal interface, shared by the
 * lexer, the token stream (directives), the expression evaluator, the
 * texture/object/scene-item parsers and the public entry points.  Nothing
 * outside src/lang includes it.
 *
 * Life of a parse: every file is lexed once into a token array
 * (SourceFile.toks); a stack of cursors walks those arrays (an #include
 * pushes one); lang_advance() hands the grammar functions one token of
 * lookahead (Parser.tok) after executing any directives in between.
 * Every error formats a PtError and longjmps to the one handler in
 * api.c, which frees the token arrays, the parse arena and the scene. */
#ifndef PT_LANG_H
#define PT_LANG_H

#include <setjmp.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "povtrace.h"
#include "lang/keywords.h"
#include "scene/scene.h"

/* ---- tokens --------------------------------------------------------- */

/* Single-character punctuation uses its own character code. */
enum {
    TOK_EOF = 0,
    TOK_LE = 256, /* <= */
    TOK_GE,       /* >= */
    TOK_NE,       /* != */
    TOK_NUMBER,
    TOK_STRING,
    TOK_IDENT,       /* not a reserved word; str is the interned name */
    TOK_DIRECTIVE,   /* '#word'; sub is a DIR_* */
    TOK_UNSUPPORTED, /* a POV-Ray word povtrace does not implement yet */
#define PT_X(n, s) TOK_##n,
    PT_KEYWORDS(PT_X)
#undef PT_X
    TOK_KIND_END
};

enum {
#define PT_X(n, s) DIR_##n,
    PT_DIRECTIVES(PT_X)
#undef PT_X
    DIR_COUNT
};

/* One token, 32 bytes: every file's whole token array stays in memory
 * (loops and macros replay it), so its size is the parser's memory on big
 * exported scenes (48 bytes made the tokens 2/3 of a 108,000-atom ASE
 * scene's peak).  num and id share their word: a number has no interned
 * entry, and every other token reads as a NULL or valid id. */
typedef struct Token {
    uint16_t kind;   /* a TOK_* (below TOK_KIND_END) or a character */
    uint16_t sub;    /* DIR_* for TOK_DIRECTIVE */
    int file;        /* index into Parser.files */
    int line, col;   /* 1-based; col counts bytes (a tab is one column) */
    union {
        double num;         /* TOK_NUMBER */
        struct Intern *id;  /* other kinds: the interned entry of an identifier or
                               keyword (bindings hang off it), else NULL */
    };
    const char *str; /* TOK_IDENT/TOK_UNSUPPORTED: interned name; TOK_STRING: text */
} Token;
_Static_assert(TOK_KIND_END <= 65536, "token kinds fit Token.kind");

typedef struct SourceFile {
    char *name;   /* as shown in diagnostics (malloc'd) */
    char *text;   /* whole file, NUL-terminated (malloc'd) */
    size_t len;
    Token *toks;  /* ntoks tokens, the last one TOK_EOF (malloc'd) */
    int ntoks;
} SourceFile;

/* ---- values ---------------------------------------------------------- */

typedef enum ValKind {
    VAL_NONE, VAL_FLOAT, VAL_VECTOR, VAL_COLOUR, VAL_STRING, VAL_OBJECT,
    VAL_PIGMENT, VAL_FINISH, VAL_TEXTURE, VAL_INTERIOR, VAL_TRANSFORM,
    VAL_CAMERA, VAL_MACRO, VAL_ARRAY, VAL_FUNCTION,
    VAL_MAP, /* a color_map or pigment_map */
    VAL_MATERIAL
} ValKind;

/* material { texture interior }: what an object takes from it. */
typedef struct Material {
    Texture *tex;     /* NULL: none given */
    Interior *inr;    /* NULL: none given */
} Material;

struct Macro;
struct Array;
struct PtFunc;

/* A numeric expression value: dim 1 is a float, 2..5 a vector; a colour
 * always has dim 5. */
/* Kinds of read-but-unrendered features warned about once each. */
#define LANG_MAX_UNRENDERED 16

typedef struct Num {
    int dim;
    bool colour;
    double v[5];
} Num;

typedef struct Value {
    ValKind kind;
    Num num;              /* FLOAT, VECTOR, COLOUR */
    const char *str;      /* STRING (parse arena) */
    union {
        Object *obj;      /* a prototype: copied on each use */
        Pigment *pig;
        Finish *fin;
        Texture *tex;
        Interior *inr;
        Transform *tr;
        Camera *cam;
        struct Macro *mac;
        struct Array *arr;
        struct PtFunc *fn;
        const BlendMap *map;
        Material *mat;
    } p;
} Value;

/* One binding of a name; bindings of one name stack by scope depth. */
typedef struct Binding {
    Value val;
    int depth;               /* 0 = global (#declare) */
    struct Binding *below;   /* same name, outer scope */
    struct Binding *next_local; /* Parser.locals chain */
    struct Intern *name;
    struct Binding *alias; /* a macro parameter passed as a bare identifier:
                              reads and writes go to the caller's binding */
} Binding;

/* A #macro: its body is the token range [body, end) of one file, `end`
 * being the index of its #end token. */
typedef struct Macro {
    struct Intern *name;
    Token at;            /* the name token in the definition */
    int file, body, end;
    int nparams;
    struct Intern **params;
    bool *optional;      /* parameter declared with `optional` */
} Macro;

/* One macro call in progress, for "note: in macro 'M' called from here";
 * nodes are shared (a persistent stack) so the chain in force when a
 * token was read survives the macro's end. */
typedef struct MacroNote {
    Token call;
    const Macro *mac;
    struct MacroNote *up;
    int depth;
    struct MacroNote *next; /* retired or free list (macro.c) */
} MacroNote;

/* An array: n elements of dims[0] x dims[1] ... (row major). */
typedef struct Array {
    int ndims;
    int dims[5];
    int n;
    ValKind kind;        /* of the elements set so far (VAL_NONE: none) */
    Value *elem;         /* kind VAL_NONE = not initialised yet */
} Array;

/* An interned spelling.  Reserved words are interned with kind set. */
typedef struct Intern {
    const char *name;
    int kind;            /* TOK_IDENT, TOK_UNSUPPORTED or a keyword TOK_* */
    Binding *binding;    /* innermost binding, NULL if undeclared */
    struct Intern *next; /* hash chain */
} Intern;

/* ---- parser state ------------------------------------------------------ */

enum {
    LANG_MAX_INCLUDE = 64, /* include nesting (POV-Ray allows about 10) */
    LANG_MAX_COND = 256,   /* open #if/#ifdef/#ifndef at once */
    LANG_MAX_DEPTH = 200,  /* grammar/expression recursion guard */
    LANG_MAX_MACRO_DEPTH = 100, /* nested macro calls (runaway recursion) */
    LANG_MAX_FILES = 32    /* #fopen handles open at once */
};

/* From this language version on a #declare of a float, vector or colour
 * needs its ';' (POV-Ray 3.7's rule; 3.1 and older did not). */
#define LANG_SEMICOLON_VERSION 3.5

/* The version POV-Ray 3.7 applies its compatibility rules for when a scene
 * has no #version and no +MV (its parse warning; measured on the opacity
 * rule below: a file without #version renders as '#version 3.62'). */
#define LANG_UNVERSIONED_VERSION 3.62

/* From this version, times 100 and rounded as POV-Ray compares versions,
 * ambient + diffuse keep 1 - filter - transmit; below it 1 - filter *
 * max(r, g, b) - transmit (measured: #version 3.694 is old, 3.695 new). */
#define LANG_OPACITY_VERSION_X100 370

typedef struct Cursor {
    const Token *toks;   /* P->files[file]->toks (fixed once a file is lexed) */
    int file, pos;
    int nconds_at_entry; /* #if frames open when this file was entered */
    int end;             /* macro body: stop at this token index; -1: file end */
    const Macro *mac;    /* the macro being expanded, NULL for a file */
    Token call;          /* macro: the call's name token (for notes) */
} Cursor;

/* A frame of an open block directive, closed by its #end. */
enum { FR_IF, FR_WHILE, FR_FOR, FR_SWITCH };
typedef struct CondFrame {
    Token at;    /* the opening directive, for "#if without #end" */
    int kind;    /* FR_* */
    bool done;   /* FR_IF: a branch has been taken: skip the rest */
    int pos;     /* FR_WHILE: token index of the condition (same file) */
    Intern *var; /* FR_FOR: the loop variable */
    double end, step; /* FR_FOR: bounds */
    double sw;   /* FR_SWITCH: the value switched on */
} CondFrame;

typedef struct Parser {
    jmp_buf on_error;
    PtError *err;
    const PtOptions *opt;
    Scene *scene;              /* built here; freed by api.c on error */
    Arena tmp;                 /* interned names, bindings, strings */
    SourceFile **files;        /* every file lexed (malloc'd array) */
    int nfiles, capfiles;
    Intern **itab;             /* intern hash table (malloc'd) */
    size_t icap, icount;
    Cursor cur[LANG_MAX_INCLUDE + LANG_MAX_MACRO_DEPTH]; /* files and macro bodies */
    int ncur;
    CondFrame conds[LANG_MAX_COND];
    int nconds;
    Token tok;                 /* lookahead */
    Token prev;                /* last token consumed */
    int depth;                 /* recursion depth */
    int scope;                 /* local scope depth (one per include) */
    Binding *locals;           /* bindings with depth > 0, innermost first */
    int brace;                 /* '{' minus '}' handed out so far */
    bool hold;                 /* inside a directive: do not run another one ... */
    int hold_brace;            /* ... that follows at this brace level */
    int hold_cur;              /* ... in this cursor (a macro body runs its own) */
    bool no_macro;             /* next advance: a macro name is not expanded */
    int nomac_cur, nomac_pos;  /* nor the token at this cursor depth/index */
    bool decl_watch;           /* in a #declare's value: a macro name right after a
                                  string or a '}' at this brace level and cursor
                                  depth ends the value and is held (not expanded)
                                  until the name is bound */
    int decl_brace, decl_cur;
    bool decl_held;            /* the lookahead is such a held macro name */
    bool rel;                  /* comparisons, & | and ?: allowed: as in POV-Ray, only
                                  inside parentheses (not at top level, in a
                                  vector literal or in a list of arguments) */
    const char *expect;        /* "float", "vector", "colour": for type errors */
    bool version_set;          /* a #version was given */
    const char *unrendered[LANG_MAX_UNRENDERED]; /* features warned about */
    int n_unrendered;
    bool gamma_set;            /* assumed_gamma was given */
    unsigned *rng;             /* seed() streams: LCG states (malloc'd) */
    int nrng, caprng;
    int macro_depth;           /* macro cursors on the stack */
    MacroNote *chain;          /* macro calls in progress, innermost first */
    MacroNote *tok_chain, *prev_chain; /* ... when P->tok / P->prev were read */
    MacroNote *note_retired;   /* notes of finished calls, maybe still referenced */
    MacroNote *note_free;      /* notes no chain reaches: reused by the next call */
    int nretired, retire_at;   /* retired count; sweep when it reaches retire_at */
    Binding *bind_free;        /* bindings of closed scopes, reused by sym_define */
    unsigned char *chunk;      /* lang_alloc: the rest of the current chunk ... */
    size_t chunk_left, chunk_size; /* ... its free bytes, its size */
    struct LangFile *fh;       /* #fopen handles (dirio.c) */
    const Texture *def_texture; /* #default, NULL: the built-in one */
    const Pigment **marks;     /* compact.c: compact-texture markers by finish ... */
    size_t nmarks, capmarks;   /* ... (hash table in the parse arena) */
    const Pigment *last_mark;  /* ... the one returned last */
    Finish *last_finish;       /* the finish stored last (shared when repeated) */
    struct TexNote *tex_notes; /* textures holding what is not rendered (material.c) */
    int tex_decl_depth;        /* > 0: parsing a texture or material declaration */
    bool have_pending;         /* expr: the next primary is `pending` ... */
    Num pending;               /* ... (an array element already parsed) */
} Parser;

/* ---- diag.c: errors and token checks ------------------------------------- */

/* Format "file:line:col: error: msg", the source line and a caret under
 * token t into P->err with `code`, then unwind to the handler. */
_Noreturn void lang_error_at(Parser *P, const Token *t, int code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* The same at the lookahead token, code PT_ERR_PARSE. */
_Noreturn void lang_error(Parser *P, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* Report that allocation failed (code PT_ERR_NOMEM). */
_Noreturn void lang_nomem(Parser *P);
/* Checked, zeroed allocations in the scene arena (lang_alloc: 8-byte
 * aligned, carved from chunks) and in the parse arena. */
void *lang_alloc(Parser *P, size_t n);
void *lang_tmp_alloc(Parser *P, size_t n);
/* Error out if a POV-Ray word povtrace does not implement is next. */
void lang_reject_unsupported(Parser *P);
/* Printable name of a token kind: "'{'", "'sphere'", "number"... */
const char *lang_kind_name(int kind);
/* Describe token t for messages: "'sphere'", "identifier 'Foo'", "number 3"... */
const char *lang_describe(const Token *t, char *buf, size_t n);

_Noreturn void lang_expect_failed(Parser *P, int kind);
_Noreturn void lang_expect_close_failed(Parser *P, int close, const char *what,
                                        const Token *open);
void lang_advance(Parser *P);
/* Lookahead is kind? */
static inline bool lang_test(Parser *P, int kind) { return P->tok.kind == kind; }
/* If the lookahead is kind, consume it. */
static inline bool lang_accept(Parser *P, int kind)
{
    if (P->tok.kind != kind)
        return false;
    lang_advance(P);
    return true;
}
/* POV-Ray's separator between items: a comma is optional. */
static inline void lang_comma(Parser *P) { lang_accept(P, ','); }
/* Consume kind or fail with "'x' expected but found ...". */
static inline void lang_expect(Parser *P, int kind)
{
    if (P->tok.kind != kind)
        lang_expect_failed(P, kind);
    lang_advance(P);
}
/* Consume `close` or fail with "'}' expected (to close 'what' at line N)". */
static inline void lang_expect_close(Parser *P, int close, const char *what, const Token *open)
{
    if (P->tok.kind != close)
        lang_expect_close_failed(P, close, what, open);
    lang_advance(P);
}
_Noreturn void lang_too_deep(Parser *P);   /* "nesting too deep" */
static inline void lang_enter(Parser *P)    /* recursion guard */
{
    if (++P->depth > LANG_MAX_DEPTH)
        lang_too_deep(P);
}
static inline void lang_leave(Parser *P) { P->depth--; }

/* ---- lexer.c ------------------------------------------------------------------ */

/* Intern a spelling (n bytes at s).  Never NULL (errors unwind). */
Intern *lang_intern(Parser *P, const char *s, size_t n);
/* Enter the reserved words into the intern table. */
void lang_intern_keywords(Parser *P);
/* Read `path` (NULL text) or take `text` (len bytes), lex it into a new
 * SourceFile and return its index.  `name` is shown in diagnostics.
 * `from` is the #include token for I/O errors (NULL for the main file:
 * then a missing file is a plain "cannot open" PT_ERR_IO). */
int lang_lex_file(Parser *P, const char *name, const char *text, size_t len,
                  const Token *from);
void lang_free_files(Parser *P);

/* ---- stream.c: the token stream and directives ---------------------------- */

/* Start reading file index f (pushes a cursor and a local scope). */
void lang_stream_push(Parser *P, int f);
/* Move the lookahead on by one token, expanding macro calls and
 * executing directives. */
void lang_advance(Parser *P);
/* Give the lookahead back to the current cursor (it must have come from
 * it) so that skipping starts at it. */
void lang_unread(Parser *P);
/* Skip raw tokens of the current cursor to the #end matching the block
 * opened by `open`, after `level` inner #ends; with bit DIR_x set in
 * `stop`, also stop at a DIR_x of that level.  Returns the DIR_* found;
 * the cursor is left after it.  Reaching the end is an error at `open`. */
int lang_skip(Parser *P, const Token *open, unsigned stop, int level);
/* With the lookahead at '(', arrange that the token after the matching
 * ')' is not macro-expanded when read (P->nomac_cur = 0 cancels). */
void lang_protect_after_parens(Parser *P);
const char *lang_dir_name(int sub);

/* ---- flow.c, macro.c, dirio.c: directives ------------------------------- */

/* #if #ifdef #ifndef #else #elseif #end #while #for #switch #case #range
 * #break: d is the directive; the lookahead is the token after it (for
 * #else #elseif #end #case #range #break: still the directive). */
void flow_directive(Parser *P, const Token *d);
/* #macro: the lookahead is the directive, the cursor at the name. */
void macro_define(Parser *P, const Token *d);
/* Expand a call of m; the lookahead is the name; on return it is the
 * first token of the body. */
void macro_invoke(Parser *P, const Macro *m);
/* Warn once per parse (a "file:line:col: warning:" message at `at`) that
 * `what` ("'caustics'") is accepted but has no effect on the picture yet;
 * `what` must be a string literal (the once-only test compares pointers). */
void lang_warn_unrendered(Parser *P, const Token *at, const char *what);
/* If the lookahead is a macro name held by a #declare (P->decl_held),
 * expand it now: the lookahead becomes the first token of its body. */
void lang_release_held(Parser *P);
/* The call of `note` has ended (P->chain has moved up past it): recycle
 * it once no chain in P reaches it. */
void macro_note_retire(Parser *P, MacroNote *note);
/* #debug #render #statistics #warning #error #fopen #fclose #read #write
 * (lookahead after d). */
void dirio_directive(Parser *P, const Token *d);
void dirio_close_all(Parser *P);

/* ---- funcparse.c: user functions (evaluator: func.h) ------------------------ */

Value func_parse(Parser *P);                      /* at 'function' */
Num func_call_expr(Parser *P, const struct PtFunc *f); /* at its name */

/* ---- builtin.c, array.c ------------------------------------------------- */

bool str_starts(Parser *P);           /* can the lookahead start a string? */
/* Find a file the scene names (image_map, #include): absolute as given,
 * else beside the file holding token `from`, in the library paths, then
 * POV-Ray's include directory.  The path goes in buf; false if nowhere. */
bool lang_find_file(Parser *P, const Token *from, const char *name, char *buf, size_t n);
/* imagemap.c: IMAGE_MAP (at 'image_map'): makes p a PIG_IMAGE pigment. */
void imagemap_parse(Parser *P, Pigment *p);
const char *str_parse(Parser *P);     /* a string expression (parse arena) */
/* What min_extent()/max_extent() give on an axis an object does not bound
 * (POV-Ray 3.7's value, measured). */
#define LANG_EXTENT_INFINITE 1e10
bool builtin_is_float(int kind);      /* strlen rand select div ... */
Num builtin_call(Parser *P);          /* the lookahead is the function */
/* Advance a seed() stream and return its next value in [0, 1]. */
double builtin_rand_next(unsigned *state);
Value array_parse(Parser *P);         /* at 'array' */
/* Parse the subscripts (lookahead '[') and return the element's slot. */
Value *array_lvalue(Parser *P, Array *a);
/* The lookahead is an array identifier: its subscripted element (set). */
const Value *array_rvalue(Parser *P, Array *a);
void array_store(Parser *P, Array *a, Value *slot, const Value *v, const Token *at);
/* The lookahead names an object or subscripts an array element holding
 * one: consume it and return a copy (for objects.c: object { A[i] }). */
Object *array_object_ref(Parser *P);
/* The value of the identifier in the lookahead (an array element when
 * subscripted), consumed; undeclared is an error. */
const Value *sym_value(Parser *P);

/* ---- symtab.c --------------------------------------------------------------- */

/* Innermost binding of the identifier in token t, NULL if undeclared
 * (the token carries its interned name: no hashing here). */
static inline Binding *sym_lookup(const Token *t)
{
    if (t->kind != TOK_IDENT || !t->id)
        return NULL;
    Binding *b = t->id->binding;
    return b && b->alias ? b->alias : b;
}
/* #declare (global=true) or #local a value. */
void sym_define(Parser *P, Intern *name, const Value *v, bool global);
void sym_undef(Intern *name);
/* Bind a macro parameter to the caller's variable (pass by reference). */
void sym_define_alias(Parser *P, Intern *name, Binding *target);
/* Drop the bindings of the innermost local scope. */
void sym_pop_scope(Parser *P);
const char *sym_kind_name(ValKind k);

/* ---- expr.c ------------------------------------------------------------------- */

/* Can the lookahead start a numeric expression? */
bool expr_starts(Parser *P);
Num expr_parse(Parser *P);           /* any numeric expression */
double expr_float(Parser *P);
Vec3 expr_vector(Parser *P);         /* a float promotes to <f,f,f> */
Colour expr_colour(Parser *P);       /* COLOUR with POV-Ray's conversions */
/* Convert a parsed numeric value to a colour (POV-Ray's rules). */
Colour expr_num_to_colour(const Num *n);
/* sRGB-encoded component to linear. */
double expr_srgb_decode(double c);

/* ---- xform.c ---------------------------------------------------------------- */

/* If the lookahead is translate/rotate/scale/matrix/transform, parse it
 * into *t and return true. */
bool xform_parse_item(Parser *P, Transform *t);
/* transform { items } (also `transform Ident`). */
Transform xform_parse_body(Parser *P);

/* ---- texture.c ---------------------------------------------------------------- */

Pigment *tex_parse_pigment(Parser *P);   /* at 'pigment' */
/* The same, left in the full-size working pigment *work (nothing of the
 * pigment itself is stored; sub-pigments and maps are). */
void tex_parse_pigment_into(Parser *P, Pigment *work);
/* Can pigment p be a compact texture's colour (solid, no filter/transmit)? */
bool tex_pigment_is_rgb(const Pigment *p);
Finish *tex_parse_finish(Parser *P);     /* at 'finish' */
Texture *tex_parse_texture(Parser *P);   /* at 'texture' */

/* ---- compact.c: compact textures (scene.h, Texture) ------------------------- */

/* The compact texture of colour c (filter and transmit 0) with finish f. */
Texture tex_compact(Parser *P, const Finish *f, Colour c);
/* The marker compact textures with finish f point to (one per finish). */
const Pigment *tex_rgb_marker(Parser *P, const Finish *f);
/* Give texture t (either form) finish f. */
void tex_set_finish(Parser *P, Texture *t, const Finish *f);
/* Texture t in the general form (a compact one gets a solid pigment of
 * its colour, in the scene arena). */
Texture tex_general(Parser *P, const Texture *t);
/* Store a parsed finish, sharing the last one stored when identical. */
Finish *tex_store_finish(Parser *P, const Finish *w);
Interior *tex_parse_interior(Parser *P); /* at 'interior' */
/* A copy of p (and its sub-pigments' headers) in the scene arena. */
Pigment *tex_copy_pigment(Parser *P, const Pigment *p);
/* A pigment transformed by t (a copy; p is not changed). */
Pigment *tex_transform_pigment(Parser *P, const Pigment *p, const Transform *t);

/* Parse the items of a pigment up to (not including) the closing token:
 * what a pigment_map entry holds.  `block` names it in messages. */
Pigment *tex_parse_pigment_body(Parser *P, const char *block);

/* ---- material.c: materials; textures holding what is not rendered yet --------- */

Material *tex_parse_material(Parser *P); /* at 'material' */
/* Note that texture t holds `what` (written at `at`); the first note stays. */
void tex_defer(Parser *P, const Texture *t, const Token *at, const char *what);
/* Where t's noted feature was written, or NULL. */
const Token *tex_note_of(Parser *P, const Texture *t);
/* Texture `to`, made from `from`, holds what `from` holds. */
void tex_inherit_note(Parser *P, const Texture *to, const Texture *from);
/* Refuse (an error at `use`) a texture put on an object that holds a
 * feature not rendered yet; nothing while a declaration is parsed. */
void tex_check_usable(Parser *P, const Texture *t, const Token *use);
/* At 'normal' in texture t: read the block, keep nothing, note it on t. */
void tex_skip_normal(Parser *P, Texture *t);

/* ---- pattern.c: patterns, colour and pigment maps ---------------------------- */

/* If the lookahead is a pattern keyword, parse it with its arguments into
 * p (kind PIG_PATTERN, POV-Ray's defaults) and return true. */
bool pat_parse_kind(Parser *P, Pigment *p);
/* If the lookahead is a pattern modifier (color_map, pigment_map,
 * frequency, phase, a wave, turbulence, octaves, omega, lambda), parse it
 * into p and return true. */
bool pat_parse_modifier(Parser *P, Pigment *p);
/* At color_map/colour_map/pigment_map: the map (scene arena). */
const BlendMap *pat_parse_map(Parser *P);
/* octaves/omega/lambda value (kw consumed, the value is next) into t. */
void pat_parse_turb_item(Parser *P, const Token *kw, Turbulence *t);

/* ---- atmos.c: sky_sphere and fog ------------------------------------------- */

void atmos_parse_sky_sphere(Parser *P); /* at 'sky_sphere' */
void atmos_parse_fog(Parser *P);        /* at 'fog' */

/* ---- radsettings.c: global_settings { radiosity { } } -------------------- */

/* After 'radiosity' (token kw, for messages). */
void rad_parse_settings(Parser *P, const Token *kw);

/* ---- objects.c ---------------------------------------------------------------- */

bool obj_starts(Parser *P);
Object *obj_parse(Parser *P);            /* sphere/plane/box/object {...} */
Object *obj_copy(Parser *P, const Object *o, const Token *where);

/* ---- items.c ------------------------------------------------------------------ */

void item_parse_camera(Parser *P, Camera *cam); /* at 'camera' */
void item_parse_scene(Parser *P);               /* the whole file */
/* Parse the value after '=' in #declare/#local. */
Value item_parse_rvalue(Parser *P);
/* #default { texture/pigment/finish } (lookahead after the directive). */
void item_parse_default(Parser *P);

#endif /* PT_LANG_H */
