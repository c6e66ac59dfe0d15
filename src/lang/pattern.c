/* pattern.c — lang stage: the pattern part of a pigment block: the pattern
 * keywords (gradient, marble, wood, onion, radial, leopard, spiral1, bozo,
 * spotted, granite, agate), colour maps and pigment maps (also as identifiers),
 * and the pattern modifiers (frequency, phase, wave shapes, turbulence).
 * The renderer's side is src/render/pattern.c. */
#include <stdio.h>
#include <string.h>

#include "lang/lang.h"

/* The defaults POV-Ray gives a pattern pigment (turbulence: the manual's
 * octaves 6, omega .5, lambda 2). */
static void pattern_defaults(Pigment *p, PatternKind k)
{
    p->kind = PIG_PATTERN;
    p->pattern = k;
    p->trans = NULL;
    p->frequency = 1.0;
    p->phase = 0.0;
    p->map = NULL;
    p->wave = (k == PAT_MARBLE || k == PAT_WOOD || k == PAT_SPIRAL1) ? WAVE_TRIANGLE : WAVE_RAMP;
    p->turb.amount = v3(0, 0, 0);
    p->turb.octaves = 6;
    p->turb.omega = 0.5;
    p->turb.lambda = 2.0;
    p->agate_turb = 1.0;
}

bool pat_parse_kind(Parser *P, Pigment *p)
{
    Token kw = P->tok;
    PatternKind k;
    switch (kw.kind) {
    case TOK_GRADIENT: k = PAT_GRADIENT; break;
    case TOK_MARBLE: k = PAT_MARBLE; break;
    case TOK_WOOD: k = PAT_WOOD; break;
    case TOK_ONION: k = PAT_ONION; break;
    case TOK_RADIAL: k = PAT_RADIAL; break;
    case TOK_LEOPARD: k = PAT_LEOPARD; break;
    case TOK_SPIRAL1: k = PAT_SPIRAL1; break;
    case TOK_BOZO: case TOK_SPOTTED: k = PAT_BOZO; break;
    case TOK_GRANITE: k = PAT_GRANITE; break;
    case TOK_AGATE: k = PAT_AGATE; break;
    default: return false;
    }
    lang_advance(P);
    pattern_defaults(p, k);
    if (k == PAT_GRADIENT) {
        /* Normalised (measured: gradient <1,1,0> has period sqrt 2); POV-Ray
         * accepts a zero vector, which gives the value 0 everywhere. */
        Vec3 a = expr_vector(P);
        double len = v3_len(a);
        p->axis = len > 0.0 ? v3_scale(a, 1.0 / len) : v3(0, 0, 0);
    } else if (k == PAT_SPIRAL1) {
        p->arms = (int)expr_float(P);
    }
    return true;
}

/* Can the lookahead start a float (not a colour)?  Decides between the
 * two forms of a colour map entry. */
static bool float_starts(Parser *P)
{
    if (P->tok.kind == TOK_NUMBER || P->tok.kind == '-' || P->tok.kind == '+' ||
        P->tok.kind == '(')
        return true;
    if (P->tok.kind == TOK_IDENT) {
        Binding *b = sym_lookup(&P->tok);
        return b && b->val.kind == VAL_FLOAT;
    }
    return false;
}

/* The body of a pigment_map entry: PIGMENT_BODY without the braces (or a
 * whole `pigment { }`). */
static const Pigment *map_pigment(Parser *P)
{
    if (P->tok.kind == TOK_PIGMENT)
        return tex_parse_pigment(P);
    return tex_parse_pigment_body(P, "pigment_map entry");
}

/* COLOUR_MAP  = ( 'color_map' | 'colour_map' ) '{' ( MAP_IDENT | { CMAP_ENTRY } ) '}'
 * CMAP_ENTRY  = '[' F [','] COLOUR ']' | '[' F [','] F [','] COLOUR [','] COLOUR ']'
 * PIGMENT_MAP = 'pigment_map' '{' ( MAP_IDENT | { '[' F [','] PIGMENT_BODY ']' } ) '}'
 * Values must not decrease; 1 to BLEND_MAP_MAX entries (POV-Ray's limit
 * is 256 and it refuses an empty map). */
const BlendMap *pat_parse_map(Parser *P)
{
    Token kw = P->tok;
    bool pigments = kw.kind == TOK_PIGMENT_MAP;
    const char *what = lang_kind_name(kw.kind); /* as spelt: color_map or colour_map */
    lang_advance(P);
    Token open = P->tok;
    lang_expect(P, '{');
    lang_enter(P);
    if (P->tok.kind == TOK_IDENT) {
        Binding *b = sym_lookup(&P->tok);
        if (b && b->val.kind == VAL_MAP) {
            const BlendMap *m = b->val.p.map;
            if (m->pigments != pigments)
                lang_error(P, "'%s' is a %s, not a %s", P->tok.str,
                           m->pigments ? "pigment_map" : "color_map", what);
            lang_advance(P);
            lang_expect_close(P, '}', what, &open);
            lang_leave(P);
            return m;
        }
    }
    MapEntry tmp[BLEND_MAP_MAX];
    int n = 0;
    while (P->tok.kind == '[') {
        Token eopen = P->tok;
        lang_advance(P);
        double v0 = expr_float(P);
        lang_accept(P, ',');
        if (!pigments && float_starts(P)) {
            /* [v0 v1 colour0 colour1]: two entries. */
            double v1 = expr_float(P);
            lang_accept(P, ',');
            Colour c0 = expr_colour(P);
            lang_accept(P, ',');
            Colour c1 = expr_colour(P);
            if (n + 2 > BLEND_MAP_MAX)
                lang_error_at(P, &eopen, PT_ERR_PARSE, "a %s has at most %d entries", what,
                              BLEND_MAP_MAX);
            tmp[n++] = (MapEntry){v0, c0, NULL};
            tmp[n++] = (MapEntry){v1, c1, NULL};
        } else {
            if (n + 1 > BLEND_MAP_MAX)
                lang_error_at(P, &eopen, PT_ERR_PARSE, "a %s has at most %d entries", what,
                              BLEND_MAP_MAX);
            MapEntry e = {v0, {0, 0, 0, 0, 0}, NULL};
            if (pigments)
                e.pigment = map_pigment(P);
            else
                e.colour = expr_colour(P);
            tmp[n++] = e;
        }
        lang_expect_close(P, ']', "map entry", &eopen);
    }
    if (n == 0) {
        if (P->tok.kind == '}')
            lang_error(P, "a %s needs at least one entry", what);
        char b[128];
        lang_error(P, "'[' or '}' expected in %s but found %s", what,
                   lang_describe(&P->tok, b, sizeof b));
    }
    lang_expect_close(P, '}', what, &open);
    lang_leave(P);
    BlendMap *m = lang_alloc(P, sizeof *m);
    MapEntry *e = lang_alloc(P, (size_t)n * sizeof *e);
    memcpy(e, tmp, (size_t)n * sizeof *e);
    m->n = n;
    m->pigments = pigments;
    m->e = e;
    return m;
}

/* A map needs a pattern to index it (POV-Ray: "Cannot use color_map with
 * this pattern type"). */
static void need_pattern(Parser *P, const Pigment *p, const Token *kw)
{
    if (p->kind != PIG_PATTERN)
        lang_error_at(P, kw, PT_ERR_PARSE,
                      "'%s' needs a pattern (gradient, marble, bozo...) before it in the pigment",
                      lang_kind_name(kw->kind));
}

/* Modifiers other than maps are accepted on any pigment, as POV-Ray
 * accepts them (they do nothing on a solid colour; turbulence warps a
 * checker).  A solid or checker pigment gets the pattern defaults here so
 * that a pattern keyword is not needed to make them meaningful. */
static void turb_defaults(Pigment *p)
{
    if (p->kind == PIG_PATTERN || p->turb.octaves)
        return;
    p->frequency = 1.0;
    p->turb.octaves = 6;
    p->turb.omega = 0.5;
    p->turb.lambda = 2.0;
}

bool pat_parse_modifier(Parser *P, Pigment *p)
{
    Token kw = P->tok;
    switch (kw.kind) {
    case TOK_COLOR_MAP: case TOK_COLOUR_MAP: case TOK_PIGMENT_MAP:
        need_pattern(P, p, &kw);
        p->map = pat_parse_map(P);
        return true;
    case TOK_AGATE_TURB:
        if (p->kind != PIG_PATTERN || p->pattern != PAT_AGATE) /* POV-Ray's rule */
            lang_error(P, "'agate_turb' needs the agate pattern before it in the pigment");
        lang_advance(P);
        p->agate_turb = expr_float(P);
        return true;
    case TOK_FREQUENCY: case TOK_PHASE: case TOK_OCTAVES: case TOK_OMEGA: case TOK_LAMBDA:
    case TOK_TURBULENCE: case TOK_RAMP_WAVE: case TOK_TRIANGLE_WAVE: case TOK_SINE_WAVE:
        break;
    default:
        return false;
    }
    turb_defaults(p);
    lang_advance(P);
    switch (kw.kind) {
    case TOK_FREQUENCY: p->frequency = expr_float(P); break;
    case TOK_PHASE: p->phase = expr_float(P); break;
    case TOK_RAMP_WAVE: p->wave = WAVE_RAMP; break;
    case TOK_TRIANGLE_WAVE: p->wave = WAVE_TRIANGLE; break;
    case TOK_SINE_WAVE: p->wave = WAVE_SINE; break;
    case TOK_TURBULENCE: p->turb.amount = expr_vector(P); break;
    default: pat_parse_turb_item(P, &kw, &p->turb); break;
    }
    return true;
}

void pat_parse_turb_item(Parser *P, const Token *kw, Turbulence *t)
{
    double v = expr_float(P);
    switch (kw->kind) {
    case TOK_OCTAVES:
        /* POV-Ray accepts any value and keeps it within 1..10. */
        t->octaves = v < 1.0 ? 1 : v > 10.0 ? 10 : (int)v;
        break;
    case TOK_OMEGA: t->omega = v; break;
    default: t->lambda = v; break;
    }
}
