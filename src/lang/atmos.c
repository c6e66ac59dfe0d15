/* atmos.c — lang stage: the top-level sky_sphere and fog statements.
 * Each builds its record in the scene arena; the renderer's side is in
 * src/render/atmos.c. */
#include <string.h>

#include "lang/lang.h"

/* Compose t after *slot (a fresh arena copy; *slot NULL = identity). */
static void compose(Parser *P, const Transform **slot, const Transform *t)
{
    Transform *nt = lang_alloc(P, sizeof *nt);
    if (*slot) {
        *nt = **slot;
        transform_compose(nt, t);
    } else {
        *nt = *t;
    }
    *slot = nt;
}

/* SKY_SPHERE = 'sky_sphere' '{' { PIGMENT | TRANSFORM_ITEM | 'emission' COLOUR } '}'
 * A later sky_sphere replaces an earlier one (POV-Ray keeps one). */
void atmos_parse_sky_sphere(Parser *P)
{
    lang_expect(P, TOK_SKY_SPHERE);
    Token open = P->tok;
    lang_expect(P, '{');
    lang_enter(P);
    SkySphere *sky = lang_alloc(P, sizeof *sky);
    sky->emission = rgb(1, 1, 1);
    const Pigment *layers[BLEND_MAP_MAX];
    for (;;) {
        Transform t;
        if (P->tok.kind == TOK_PIGMENT) {
            Token at = P->tok;
            if (sky->n == BLEND_MAP_MAX)
                lang_error_at(P, &at, PT_ERR_PARSE, "a sky_sphere has at most %d pigments",
                              BLEND_MAP_MAX);
            layers[sky->n++] = tex_parse_pigment(P);
        } else if (xform_parse_item(P, &t)) {
            compose(P, &sky->trans, &t);
        } else if (lang_accept(P, TOK_EMISSION)) {
            sky->emission = colour_rgb(expr_colour(P));
        } else if (P->tok.kind == '}') {
            break;
        } else {
            lang_reject_unsupported(P);
            if (P->tok.kind == TOK_IDENT && !sym_lookup(&P->tok))
                lang_error(P, "unknown keyword '%s' in sky_sphere", P->tok.str);
            char b[128];
            lang_error(P, "unexpected %s in sky_sphere", lang_describe(&P->tok, b, sizeof b));
        }
    }
    if (sky->n == 0)
        lang_error(P, "a sky_sphere needs at least one pigment");
    lang_expect_close(P, '}', "sky_sphere", &open);
    lang_leave(P);
    const Pigment **l = lang_alloc(P, (size_t)sky->n * sizeof *l);
    memcpy(l, layers, (size_t)sky->n * sizeof *l);
    sky->layer = l;
    P->scene->sky = sky;
}

/* FOG = 'fog' '{' { FOG_ITEM } '}'
 * FOG_ITEM = 'fog_type' F | 'distance' F | COLOUR | 'turbulence' VECTOR
 *   | 'turb_depth' F | 'omega' F | 'lambda' F | 'octaves' F | 'fog_offset' F
 *   | 'fog_alt' F | 'up' VECTOR | TRANSFORM_ITEM
 * Fogs add up: each statement is one more layer. */
void atmos_parse_fog(Parser *P)
{
    lang_expect(P, TOK_FOG);
    Token open = P->tok;
    lang_expect(P, '{');
    lang_enter(P);
    Fog f;
    memset(&f, 0, sizeof f);
    f.type = 1;
    f.up = v3(0, 1, 0);
    f.turb.octaves = 6;
    f.turb.omega = 0.5;
    f.turb.lambda = 2.0;
    f.turb_depth = 0.5;
    Token upat = open;
    for (;;) {
        Token kw = P->tok;
        Transform t;
        if (P->tok.kind == '}')
            break;
        if (xform_parse_item(P, &t)) {
            compose(P, &f.trans, &t);
            continue;
        }
        switch (kw.kind) {
        case TOK_FOG_TYPE: {
            lang_advance(P);
            Token at = P->tok;
            double v = expr_float(P);
            if (v != 1.0 && v != 2.0)
                lang_error_at(P, &at, PT_ERR_PARSE,
                              "fog_type must be 1 (constant) or 2 (ground fog)");
            f.type = (int)v;
            break;
        }
        case TOK_DISTANCE: lang_advance(P); f.distance = expr_float(P); break;
        case TOK_FOG_OFFSET: lang_advance(P); f.offset = expr_float(P); break;
        case TOK_FOG_ALT: lang_advance(P); f.alt = expr_float(P); break;
        case TOK_TURB_DEPTH: lang_advance(P); f.turb_depth = expr_float(P); break;
        case TOK_TURBULENCE: lang_advance(P); f.turb.amount = expr_vector(P); break;
        case TOK_UP:
            lang_advance(P);
            upat = P->tok;
            f.up = expr_vector(P);
            if (v3_len(f.up) == 0.0)
                lang_error_at(P, &upat, PT_ERR_PARSE, "the fog's up vector must not be zero");
            break;
        case TOK_OCTAVES: case TOK_OMEGA: case TOK_LAMBDA:
            lang_advance(P);
            pat_parse_turb_item(P, &kw, &f.turb);
            break;
        default:
            if (P->tok.kind == TOK_IDENT && !sym_lookup(&P->tok))
                lang_error(P, "unknown keyword '%s' in fog", P->tok.str);
            if (expr_starts(P)) {
                /* The fog's colour item: POV-Ray accepts any number of
                 * 'color' keywords before a colour (Open Babel writes
                 * 'color color rgb ...'; measured: 'color color color
                 * color rgb' and 'color color C' parse, and nowhere but
                 * in fog does a second one). */
                Token c = P->tok;
                while (P->tok.kind == TOK_COLOR || P->tok.kind == TOK_COLOUR) {
                    c = P->tok;
                    lang_advance(P);
                    if (!expr_starts(P))
                        lang_error_at(P, &c, PT_ERR_PARSE, "a colour expected after '%s'", c.str);
                    if (P->tok.kind != TOK_COLOR && P->tok.kind != TOK_COLOUR)
                        break;
                }
                f.colour = expr_colour(P);
                break;
            }
            lang_reject_unsupported(P);
            char b[128];
            lang_error(P, "unexpected %s in fog", lang_describe(&P->tok, b, sizeof b));
        }
    }
    lang_expect_close(P, '}', "fog", &open);
    lang_leave(P);
    /* fog_alt 0 (POV-Ray accepts it) is the limit of the density formula:
     * 1 below fog_offset, 0 above; src/render/atmos.c computes that limit. */
    if (f.trans)
        f.up = matrix_dir(&f.trans->fwd, f.up);
    f.up = v3_norm(f.up);
    Fog *arr = lang_alloc(P, (size_t)(P->scene->n_fogs + 1) * sizeof *arr);
    if (P->scene->n_fogs)
        memcpy(arr, P->scene->fogs, (size_t)P->scene->n_fogs * sizeof *arr);
    arr[P->scene->n_fogs++] = f;
    P->scene->fogs = arr;
}
