/* radsettings.c — lang stage: the radiosity { } block of global_settings
 * (POV-Ray 3.7, manual 3.4.4.3.3), parsed into the scene's Radiosity with
 * the manual's defaults and range checks.  The renderer's use of each item
 * is described in src/render/radiosity.c. */
#include "lang/lang.h"

#include <string.h>

/* Largest nearest_count and recursion_limit the manual allows. */
#define RAD_NEAREST_MAX 20
#define RAD_RECURSION_MAX 20
/* Largest count accepted: each new value traces this many rays, and the
 * direction table holds count_pool entries (POV-Ray itself switches to a
 * Halton sequence above 1600; this only bounds memory and time). */
#define RAD_COUNT_MAX 65536

/* The manual's defaults (3.4.1, "Radiosity:" list). */
static void rad_defaults(Radiosity *r)
{
    *r = (Radiosity){.count = 35,
                     .count_pool = 35,
                     .nearest_count = 5,
                     .recursion_limit = 2,
                     .error_bound = 1.8,
                     .low_error_factor = 0.5,
                     .gray_threshold = 0.0,
                     .minimum_reuse = 0.015,
                     .maximum_reuse = 0.2,
                     .brightness = 1.0,
                     .adc_bailout = 0.01,
                     .pretrace_start = 0.08,
                     .pretrace_end = 0.04,
                     .max_sample = -1.0};
}

/* A float item's value, which must be above lo (lo_open) or at least lo,
 * and at most hi (hi_one: 1, else unbounded); else an error at the value
 * naming the item. */
static double rad_float(Parser *P, const char *item, double lo, bool lo_open, bool hi_one)
{
    Token at = P->tok;
    double v = expr_float(P);
    if (v < lo || (lo_open && v == lo) || (hi_one && v > 1.0))
        lang_error_at(P, &at, PT_ERR_PARSE, "radiosity %s must be %s %g%s (found %g)", item,
                      lo_open ? "above" : "at least", lo, hi_one ? " and at most 1" : "", v);
    return v;
}

/* An integer item in [lo, hi]. */
static int rad_int(Parser *P, const char *item, int lo, int hi)
{
    Token at = P->tok;
    double v = expr_float(P);
    if (!(v >= lo && v <= hi))
        lang_error_at(P, &at, PT_ERR_PARSE, "radiosity %s must be from %d to %d (found %g)",
                      item, lo, hi, v);
    return (int)v;
}

/* An optional boolean after a switch item: absent means on. */
static bool rad_bool(Parser *P)
{
    return expr_starts(P) ? expr_float(P) != 0.0 : true;
}

/* RADIOSITY = radiosity '{' { adc_bailout F | always_sample [B] | brightness F
 *   | count I [',' I] | error_bound F | gray_threshold F | low_error_factor F
 *   | max_sample F | maximum_reuse F | minimum_reuse F | media [B]
 *   | nearest_count I [',' I] | normal [B] | pretrace_start F | pretrace_end F
 *   | recursion_limit I | subsurface [B] } '}'
 * Just after 'radiosity' (the token `kw`).  A later block replaces an
 * earlier one (the manual: the last global_settings wins). */
void rad_parse_settings(Parser *P, const Token *kw)
{
    Token open = *kw;
    lang_expect(P, '{');
    Radiosity *r = arena_alloc(&P->scene->arena, sizeof *r);
    if (!r)
        lang_nomem(P);
    rad_defaults(r);
    bool pool_given = false, min_given = false, max_given = false;
    Token min_at = open;
    for (;;) {
        Token it = P->tok;
        if (it.kind == '}')
            break;
        /* `normal` (a keyword since normal blocks are read) and `media`
         * (not supported elsewhere yet) are the two switches of the block. */
        if (it.kind == TOK_NORMAL) {
            lang_advance(P);
            r->normal = rad_bool(P);
            continue;
        }
        if (it.kind == TOK_UNSUPPORTED && strcmp(it.str, "media") == 0) {
            lang_advance(P);
            r->media = rad_bool(P);
            continue;
        }
        lang_advance(P);
        switch (it.kind) {
        case TOK_ADC_BAILOUT: r->adc_bailout = rad_float(P, "adc_bailout", 0.0, false, false); break;
        case TOK_ALWAYS_SAMPLE: r->always_sample = rad_bool(P); break;
        case TOK_BRIGHTNESS: r->brightness = rad_float(P, "brightness", 0.0, false, false); break;
        case TOK_COUNT:
            r->count = rad_int(P, "count", 1, RAD_COUNT_MAX);
            if (lang_accept(P, ',')) {
                r->count_pool = rad_int(P, "count", 1, RAD_COUNT_MAX);
                pool_given = true;
            }
            break;
        case TOK_ERROR_BOUND: r->error_bound = rad_float(P, "error_bound", 0.0, true, false); break;
        case TOK_GRAY_THRESHOLD:
            r->gray_threshold = rad_float(P, "gray_threshold", 0.0, false, true);
            break;
        case TOK_LOW_ERROR_FACTOR:
            r->low_error_factor = rad_float(P, "low_error_factor", 0.0, true, true);
            break;
        case TOK_MAX_SAMPLE: r->max_sample = expr_float(P); break;
        case TOK_MAXIMUM_REUSE:
            r->maximum_reuse = rad_float(P, "maximum_reuse", 0.0, true, false);
            max_given = true;
            break;
        case TOK_MINIMUM_REUSE:
            min_at = P->tok;
            r->minimum_reuse = rad_float(P, "minimum_reuse", 0.0, false, false);
            min_given = true;
            break;
        case TOK_NEAREST_COUNT:
            r->nearest_count = rad_int(P, "nearest_count", 1, RAD_NEAREST_MAX);
            /* The second value (adaptive pretrace) is accepted; the
             * pretrace here always runs to pretrace_end. */
            if (lang_accept(P, ','))
                (void)rad_int(P, "nearest_count", 1, RAD_NEAREST_MAX);
            break;
        case TOK_PRETRACE_START:
            r->pretrace_start = rad_float(P, "pretrace_start", 0.0, true, true);
            break;
        case TOK_PRETRACE_END:
            r->pretrace_end = rad_float(P, "pretrace_end", 0.0, true, true);
            break;
        case TOK_RECURSION_LIMIT:
            r->recursion_limit = rad_int(P, "recursion_limit", 1, RAD_RECURSION_MAX);
            break;
        case TOK_SUBSURFACE: r->subsurface = rad_bool(P); break;
        default:
            P->tok = it;
            lang_reject_unsupported(P);
            if (P->tok.kind == TOK_IDENT && !sym_lookup(&P->tok))
                lang_error(P, "unknown keyword '%s' in radiosity", P->tok.str);
            char b[128];
            lang_error(P, "unexpected %s in radiosity", lang_describe(&P->tok, b, sizeof b));
        }
    }
    if (!pool_given || r->count_pool < r->count)
        r->count_pool = r->count;
    /* The manual: minimum_reuse >= maximum_reuse is an error; above half
     * of it, the value not given is adjusted (POV-Ray warns). */
    if (r->minimum_reuse >= r->maximum_reuse)
        lang_error_at(P, min_given ? &min_at : &open, PT_ERR_PARSE,
                      "radiosity minimum_reuse (%g) must be below maximum_reuse (%g)",
                      r->minimum_reuse, r->maximum_reuse);
    if (r->minimum_reuse > r->maximum_reuse / 2.0 && min_given != max_given) {
        if (min_given)
            r->maximum_reuse = 2.0 * r->minimum_reuse;
        else
            r->minimum_reuse = r->maximum_reuse / 2.0;
    }
    lang_expect_close(P, '}', "radiosity", &open);
    P->scene->globals.radiosity = r;
}
