/* array.c — lang stage: arrays.  `array[N]{[M]...}` with an optional
 * nested initialiser; elements are Values of any kind, stored row major
 * in the parse arena; an element not yet assigned has kind VAL_NONE and
 * reading it is an error, as is any subscript out of range. */
#include <string.h>

#include "lang/lang.h"

/* Up to this many dimensions (POV-Ray allows 5). */
#define ARRAY_MAX_DIMS 5
/* Elements in one array: guards the size computation. */
#define ARRAY_MAX_ELEMS 100000000

/* INIT(d) = '{' ( INIT(d+1) | RVALUE ) { [','] ... } [','] '}' : fills the
 * elements of dimension d starting at index base. */
static void parse_init(Parser *P, Array *a, int d, int base, int stride)
{
    Token open = P->tok;
    lang_expect(P, '{');
    lang_enter(P);
    int i = 0;
    while (P->tok.kind != '}') {
        if (i == a->dims[d])
            lang_error(P, "too many elements in array initialiser (dimension %d has size %d)",
                       d + 1, a->dims[d]);
        int sub = stride / a->dims[d];
        /* ndims <= ARRAY_MAX_DIMS always; the second test says so to the
         * compiler (GCC -O3 inlines the recursion and warned of dims[5]). */
        if (d + 1 < a->ndims && d + 1 < ARRAY_MAX_DIMS) {
            parse_init(P, a, d + 1, base + i * sub, sub);
        } else {
            Token at = P->tok;
            Value v = item_parse_rvalue(P);
            array_store(P, a, &a->elem[base + i], &v, &at);
        }
        i++;
        /* The commas are optional, as POV-Ray 3.7 reads them (measured:
         * array[3] {1, 2 3}; the Debian sample tiling.pov leaves one out
         * between two colours). */
        lang_accept(P, ',');
    }
    if (i < a->dims[d])
        lang_error(P, "too few elements in array initialiser (%d of %d in dimension %d)", i,
                   a->dims[d], d + 1);
    lang_expect_close(P, '}', "array initialiser", &open);
    lang_leave(P);
}

/* ARRAY = array '[' F ']' { '[' F ']' } [ INIT(0) ] */
Value array_parse(Parser *P)
{
    Token kw = P->tok;
    lang_expect(P, TOK_ARRAY);
    Array *a = lang_tmp_alloc(P, sizeof *a);
    long long n = 1;
    while (P->tok.kind == '[') {
        Token open = P->tok;
        lang_advance(P);
        if (a->ndims == ARRAY_MAX_DIMS)
            lang_error(P, "an array has at most %d dimensions", ARRAY_MAX_DIMS);
        Token at = P->tok;
        double s = expr_float(P);
        if (s < 1 || s > ARRAY_MAX_ELEMS)
            lang_error_at(P, &at, PT_ERR_PARSE, "array size must be between 1 and %d, not %g",
                          ARRAY_MAX_ELEMS, s);
        a->dims[a->ndims++] = (int)s;
        n *= (int)s;
        if (n > ARRAY_MAX_ELEMS)
            lang_error_at(P, &at, PT_ERR_PARSE, "array too large (more than %d elements)",
                          ARRAY_MAX_ELEMS);
        lang_expect_close(P, ']', "[", &open);
    }
    if (a->ndims == 0)
        lang_error_at(P, &kw, PT_ERR_PARSE, "array size '[N]' expected after 'array'");
    a->n = (int)n;
    a->elem = lang_tmp_alloc(P, (size_t)n * sizeof *a->elem);
    if (P->tok.kind == '{')
        parse_init(P, a, 0, 0, a->n);
    Value v = {.kind = VAL_ARRAY};
    v.p.arr = a;
    return v;
}

/* SUBSCRIPTS = '[' F ']' { '[' F ']' } (one per dimension) */
Value *array_lvalue(Parser *P, Array *a)
{
    int idx = 0;
    for (int d = 0; d < a->ndims; d++) {
        Token open = P->tok;
        if (P->tok.kind != '[')
            lang_error(P, "'[' expected: the array has %d dimension%s", a->ndims,
                       a->ndims == 1 ? "" : "s");
        lang_advance(P);
        bool save = P->rel;
        P->rel = false;
        Token at = P->tok;
        double f = expr_float(P);
        P->rel = save;
        int i = (int)f;
        if (f < 0 || i >= a->dims[d])
            lang_error_at(P, &at, PT_ERR_PARSE, "array index %g out of range 0..%d", f,
                          a->dims[d] - 1);
        idx = idx * a->dims[d] + i;
        lang_expect_close(P, ']', "[", &open);
    }
    return &a->elem[idx];
}

const Value *array_rvalue(Parser *P, Array *a)
{
    Token name = P->tok;
    lang_advance(P);
    const Value *v = array_lvalue(P, a);
    if (v->kind == VAL_NONE)
        lang_error_at(P, &name, PT_ERR_PARSE, "element of array '%s' used before it was set",
                      name.str);
    return v;
}

static bool numeric(ValKind k) { return k == VAL_FLOAT || k == VAL_VECTOR || k == VAL_COLOUR; }

void array_store(Parser *P, Array *a, Value *slot, const Value *v, const Token *at)
{
    /* POV-Ray 3.7 arrays hold one kind of element (numbers mix freely). */
    if (a->kind != VAL_NONE && a->kind != v->kind && !(numeric(a->kind) && numeric(v->kind)))
        lang_error_at(P, at, PT_ERR_PARSE, "cannot store a %s in an array of %ss",
                      sym_kind_name(v->kind), sym_kind_name(a->kind));
    if (a->kind == VAL_NONE)
        a->kind = v->kind;
    *slot = *v;
}

const Value *sym_value(Parser *P)
{
    Binding *b = sym_lookup(&P->tok);
    if (!b)
        lang_error(P, "undeclared identifier '%s'", P->tok.str);
    if (b->val.kind == VAL_ARRAY) {
        const Cursor *c = &P->cur[P->ncur - 1];
        if (c->pos != c->end && P->files[c->file]->toks[c->pos].kind == '[')
            return array_rvalue(P, b->val.p.arr);
    }
    lang_advance(P);
    return &b->val;
}

/* Contract: the lookahead is an identifier naming an object or an array
 * of objects subscripted to one element (`object { A[i] ... }`); it is
 * consumed and a copy of the object returned (as for a plain object
 * identifier).  Anything else is an error at the identifier. */
Object *array_object_ref(Parser *P)
{
    Token name = P->tok;
    const Value *v = sym_value(P);
    if (v->kind != VAL_OBJECT)
        lang_error_at(P, &name, PT_ERR_PARSE, "object expected but found %s %s '%s'",
                      sym_kind_name(v->kind),
                      sym_lookup(&name) && sym_lookup(&name)->val.kind == VAL_ARRAY &&
                              v->kind != VAL_ARRAY
                          ? "element of array"
                          : "identifier",
                      name.str);
    return obj_copy(P, v->p.obj, &name);
}
