/* material.c — lang stage: material blocks (a texture and an interior
 * together), and the textures that hold what povtrace does not render yet.
 * Standard include files declare such textures by the dozen (textures.inc:
 * `normal { bumps ... }` in 7 of them, layered textures); POV-Ray users
 * include those files for the plain ones.  So a texture declaration may
 * hold a `normal` block or several layers: it is recorded with a note of
 * the first such feature, and the scene is refused only when that texture
 * is put on an object (tex_check_usable), with the place of the feature. */
#include <string.h>

#include "lang/lang.h"

/* One texture holding a feature that is parsed but not rendered. */
typedef struct TexNote {
    const Texture *tex;
    Token at;         /* where the feature was written */
    const char *what; /* "'normal'", "layered textures" */
    struct TexNote *next;
} TexNote;

void tex_defer(Parser *P, const Texture *t, const Token *at, const char *what)
{
    if (tex_note_of(P, t))
        return; /* the first feature is reported */
    TexNote *n = lang_tmp_alloc(P, sizeof *n);
    n->tex = t;
    n->at = *at;
    n->what = what;
    n->next = P->tex_notes;
    P->tex_notes = n;
}

const Token *tex_note_of(Parser *P, const Texture *t)
{
    for (const TexNote *n = P->tex_notes; n; n = n->next)
        if (n->tex == t)
            return &n->at;
    return NULL;
}

void tex_inherit_note(Parser *P, const Texture *to, const Texture *from)
{
    for (const TexNote *n = P->tex_notes; n; n = n->next)
        if (n->tex == from) {
            tex_defer(P, to, &n->at, n->what);
            return;
        }
}

void tex_check_usable(Parser *P, const Texture *t, const Token *use)
{
    if (P->tex_decl_depth > 0)
        return;
    for (const TexNote *n = P->tex_notes; n; n = n->next)
        if (n->tex == t) {
            const SourceFile *f = P->files[n->at.file];
            lang_error_at(P, use, PT_ERR_PARSE, "this texture has %s (%s:%d:%d), not supported yet",
                          n->what, f->name, n->at.line, n->at.col);
        }
}

void tex_skip_normal(Parser *P, Texture *t)
{
    Token kw = P->tok;
    lang_advance(P);
    Token open = P->tok;
    lang_expect(P, '{');
    /* The block's contents are read (macros and identifiers expanded as
     * anywhere) up to its matching brace, and not kept. */
    int level = 1;
    for (;;) {
        if (P->tok.kind == TOK_EOF)
            lang_expect_close(P, '}', "normal", &open);
        if (P->tok.kind == '{')
            level++;
        else if (P->tok.kind == '}' && --level == 0)
            break;
        lang_advance(P);
    }
    lang_advance(P);
    tex_defer(P, t, &kw, "a 'normal'");
}

/* MATERIAL = 'material' '{' [ MATERIAL_IDENT ] { TEXTURE | INTERIOR | TRANSFORM_ITEM } '}' */
Material *tex_parse_material(Parser *P)
{
    lang_expect(P, TOK_MATERIAL);
    Token open = P->tok;
    lang_expect(P, '{');
    Material *m = lang_alloc(P, sizeof *m);
    m->tex = NULL;
    m->inr = NULL;
    if (P->tok.kind == TOK_IDENT) {
        Binding *b = sym_lookup(&P->tok);
        if (!b)
            lang_error(P, "undeclared identifier '%s'", P->tok.str);
        if (b->val.kind == VAL_MATERIAL) {
            *m = *b->val.p.mat;
            lang_advance(P);
        }
    }
    P->tex_decl_depth++; /* its texture is checked when the material is used */
    for (;;) {
        Transform x;
        if (P->tok.kind == TOK_TEXTURE) {
            m->tex = tex_parse_texture(P);
        } else if (P->tok.kind == TOK_INTERIOR) {
            m->inr = tex_parse_interior(P);
        } else if (xform_parse_item(P, &x)) {
            if (m->tex) {
                Texture *t = lang_alloc(P, sizeof *t);
                *t = *m->tex;
                /* (a compact texture's solid colour is the same everywhere) */
                if (!texture_is_rgb(t))
                    t->pigment = tex_transform_pigment(P, t->pigment, &x);
                tex_inherit_note(P, t, m->tex);
                m->tex = t;
            }
        } else {
            break;
        }
    }
    P->tex_decl_depth--;
    lang_expect_close(P, '}', "material", &open);
    return m;
}
