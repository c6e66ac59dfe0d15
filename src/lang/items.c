/* items.c — lang stage: the scene statements (camera, light_source,
 * global_settings, background, objects), the right-hand side of
 * #declare/#local, and the top-level loop that builds the Scene. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lang/lang.h"

/* A right vector shorter than this cannot be re-oriented by look_at. */
#define CAMERA_MIN_LENGTH 1e-12 /* guards the normalisation in look_at */
/* From this language version on the camera's items are collected and
 * applied at its end; before it, each where it stands (measured). */
#define CAMERA_DEFERRED_VERSION 3.5

/* Largest area_light grid side accepted (POV-Ray has no limit; this keeps
 * n1 * n2 samples and the sample cache within int range). */
#define LIGHT_AREA_MAX_SIZE 4096

static _Noreturn void unexpected(Parser *P, const char *block)
{
    lang_reject_unsupported(P);
    if (P->tok.kind == TOK_IDENT && !sym_lookup(&P->tok))
        lang_error(P, "unknown keyword '%s' in %s", P->tok.str, block);
    char b[128];
    lang_error(P, "unexpected %s in %s", lang_describe(&P->tok, b, sizeof b), block);
}

/* look_at: point the camera at `at`, keeping the lengths of direction,
 * up and right and the handedness of right; the new right is
 * perpendicular to sky and the new direction, the new up to both. */
static void camera_look_at(Parser *P, Camera *c, Vec3 sky, Vec3 at, const Token *where)
{
    double dl = v3_len(c->direction), ul = v3_len(c->up), rl = v3_len(c->right);
    double hand = v3_dot(v3_cross(c->up, c->direction), c->right);
    Vec3 d = v3_sub(at, c->location);
    if (v3_len(d) < CAMERA_MIN_LENGTH)
        lang_error_at(P, where, PT_ERR_PARSE, "look_at point equals the camera location");
    d = v3_norm(d);
    Vec3 r = v3_cross(sky, d);
    if (v3_len(r) < CAMERA_MIN_LENGTH)
        lang_error_at(P, where, PT_ERR_PARSE, "look_at direction is parallel to the sky vector");
    r = v3_norm(r);
    Vec3 u = v3_cross(d, r);
    c->direction = v3_scale(d, dl);
    c->right = v3_scale(r, hand > 0 ? rl : -rl);
    c->up = v3_scale(u, ul);
}

/* Apply to c: `angle` (> 0: perspective, the direction length that makes
 * the image width span that many degrees; orthographic, as the manual
 * says, the image area of that perspective camera at distance `dist`
 * (the look_at point's): right and up scaled to the width
 * 2 dist tan(angle/2), VTK's exporter relies on it), then the transform
 * *xf (when not NULL; it is reset to the identity once applied). */
static void camera_finish(Camera *c, double angle, double dist, Transform *xf)
{
    double rl = v3_len(c->right);
    if (angle > 0.0 && c->kind == CAM_PERSPECTIVE) {
        double len = 0.5 * rl / tan(angle * M_PI / 360.0);
        c->direction = v3_scale(v3_norm(c->direction), len);
    } else if (angle > 0.0 && c->kind == CAM_ORTHOGRAPHIC && rl > CAMERA_MIN_LENGTH) {
        double k = 2.0 * dist * tan(angle * M_PI / 360.0) / rl;
        c->right = v3_scale(c->right, k);
        c->up = v3_scale(c->up, k);
    }
    if (xf && !transform_is_identity(xf)) {
        c->location = matrix_point(&xf->fwd, c->location);
        c->direction = matrix_dir(&xf->fwd, c->direction);
        c->up = matrix_dir(&xf->fwd, c->up);
        c->right = matrix_dir(&xf->fwd, c->right);
        transform_identity(xf);
    }
}

/* CAMERA = camera '{' [ CAMERA_IDENT ] { CAMERA_ITEM } '}'
 * CAMERA_ITEM = perspective | orthographic | location V | look_at V
 *   | direction V | up V | right V | sky V | angle F | TRANSFORM_ITEM
 *
 * As POV-Ray 3.7 does (checked against its renders), the items are only
 * collected while parsing; at the closing brace `angle` sets the
 * direction length from the final right vector, then `look_at` re-orients
 * the vectors using the final sky, then the transforms are applied.
 * Under language version 3.4 or lower (+MV3.1, RasMol) each item takes
 * effect where it stands: `look_at` re-orients what was given before it,
 * and an `up <0,-1,0>` after it stays a vertical flip (measured with
 * POV-Ray 3.7 at +MV3.0 to 3.49 against 3.5 and 3.7, orthographic and
 * perspective, all four sign combinations of up and right). */
void item_parse_camera(Parser *P, Camera *cam)
{
    lang_expect(P, TOK_CAMERA);
    Token open = P->tok;
    lang_expect(P, '{');
    Camera c = *cam;
    Vec3 sky = v3(0, 1, 0), look_at = v3(0, 0, 0);
    bool has_look_at = false;
    Token look_tok = open;
    double angle = 0.0;
    Transform xf;
    transform_identity(&xf);
    bool in_order = P->scene->globals.version < CAMERA_DEFERRED_VERSION;
    if (P->tok.kind == TOK_IDENT) {
        Binding *b = sym_lookup(&P->tok);
        if (!b)
            lang_error(P, "undeclared identifier '%s'", P->tok.str);
        if (b->val.kind != VAL_CAMERA)
            lang_error(P, "camera expected but found %s identifier '%s'",
                       sym_kind_name(b->val.kind), P->tok.str);
        c = *b->val.p.cam;
        lang_advance(P);
    }
    for (;;) {
        Token it = P->tok;
        Transform t;
        if (it.kind == '}')
            break;
        if (xform_parse_item(P, &t)) {
            transform_compose(&xf, &t);
            if (in_order)
                camera_finish(&c, 0.0, 0.0, &xf);
            continue;
        }
        lang_advance(P);
        switch (it.kind) {
        case TOK_PERSPECTIVE: c.kind = CAM_PERSPECTIVE; break;
        case TOK_ORTHOGRAPHIC: c.kind = CAM_ORTHOGRAPHIC; break;
        case TOK_LOCATION: c.location = expr_vector(P); break;
        case TOK_DIRECTION: c.direction = expr_vector(P); break;
        case TOK_UP: c.up = expr_vector(P); break;
        case TOK_RIGHT: c.right = expr_vector(P); break;
        case TOK_SKY: sky = expr_vector(P); break;
        case TOK_LOOK_AT:
            look_tok = it;
            look_at = expr_vector(P);
            has_look_at = !in_order;
            if (in_order)
                camera_look_at(P, &c, sky, look_at, &look_tok);
            break;
        case TOK_ANGLE: {
            Token at = P->tok;
            angle = expr_float(P);
            if (angle <= 0.0 || angle >= 180.0)
                lang_error_at(P, &at, PT_ERR_PARSE, "camera angle must be between 0 and 180");
            if (in_order) {
                camera_finish(&c, angle, v3_len(c.direction), NULL);
                angle = 0.0;
            }
            break;
        }
        default:
            P->tok = it;
            unexpected(P, "camera");
        }
    }
    if (has_look_at) {
        camera_finish(&c, angle, v3_len(v3_sub(look_at, c.location)), NULL);
        camera_look_at(P, &c, sky, look_at, &look_tok);
        angle = 0.0;
    }
    camera_finish(&c, angle, v3_len(c.direction), in_order ? NULL : &xf);
    lang_expect_close(P, '}', "camera", &open);
    *cam = c;
}

/* [ BOOL ] after a light switch such as media_interaction: on if absent. */
static bool light_bool(Parser *P)
{
    return !expr_starts(P) || expr_float(P) != 0.0;
}

/* A grid size of area_light: POV-Ray truncates it and refuses one below 1. */
static int light_area_size(Parser *P)
{
    Token at = P->tok;
    double f = expr_float(P);
    if (!(f >= 1.0))
        lang_error_at(P, &at, PT_ERR_PARSE, "area_light size must be at least 1 (found %g)", f);
    if (f > LIGHT_AREA_MAX_SIZE)
        lang_error_at(P, &at, PT_ERR_PARSE, "area_light size %g is more than %d", f,
                      LIGHT_AREA_MAX_SIZE);
    return (int)f;
}

/* spotlight-only items on another light: POV-Ray's parse error. */
static void light_need_spot(Parser *P, const Light *l, const Token *it)
{
    if (l->kind != LIGHT_SPOT)
        lang_error_at(P, it, PT_ERR_PARSE, "'%s' can only be used with a spotlight",
                      lang_kind_name(it->kind));
}

/* LIGHT = light_source '{' VECTOR [','] COLOUR { LIGHT_ITEM } '}'
 * LIGHT_ITEM = shadowless | fade_distance F | fade_power F | parallel
 *   | spotlight | radius F | falloff F | tightness F | point_at V
 *   | area_light V ',' V ',' F ',' F | adaptive F | jitter | circular
 *   | orient | area_illumination [BOOL] | media_interaction [BOOL]
 *   | media_attenuation [BOOL] | TRANSFORM_ITEM
 *
 * As POV-Ray 3.7 does (checked with it): `spotlight` sets radius 30,
 * falloff 45, tightness 0; radius, falloff, tightness before it, and
 * point_at on a point light before `parallel`, are errors; the default
 * point_at is <0,0,1> (measured: the manual says the origin, but a
 * spotlight at <0,10,0> and a parallel light at <0,1,0> render as aimed
 * at <0,0,1>); area_light axes given as floats promote to
 * <f,f,f>; transforms move the location and point_at and turn the axes. */
static void parse_light(Parser *P)
{
    lang_expect(P, TOK_LIGHT_SOURCE);
    Token open = P->tok;
    lang_expect(P, '{');
    Light l;
    memset(&l, 0, sizeof l);
    l.kind = LIGHT_POINT;
    l.area_adaptive = LIGHT_AREA_FULL;
    l.media_interaction = true;
    l.point_at = v3(0, 0, 1);
    bool parallel = false;
    Token spot_tok = open;
    int k = P->tok.kind;
    if (k == TOK_COLOR || k == TOK_COLOUR || k == TOK_RGB || k == TOK_RGBF || k == TOK_RGBT ||
        k == TOK_RGBFT || k == TOK_SRGB || k == TOK_SRGBF || k == TOK_SRGBT || k == TOK_SRGBFT)
        lang_error(P, "light_source needs its location before the colour");
    l.pos = expr_vector(P);
    lang_accept(P, ',');
    l.colour = colour_rgb(expr_colour(P));
    for (;;) {
        Token it = P->tok;
        Transform t;
        if (it.kind == '}')
            break;
        if (xform_parse_item(P, &t)) {
            l.pos = matrix_point(&t.fwd, l.pos);
            l.point_at = matrix_point(&t.fwd, l.point_at);
            l.area_axis1 = matrix_dir(&t.fwd, l.area_axis1);
            l.area_axis2 = matrix_dir(&t.fwd, l.area_axis2);
            continue;
        }
        lang_advance(P);
        switch (it.kind) {
        case TOK_SHADOWLESS: l.shadowless = true; break;
        case TOK_FADE_DISTANCE: l.fade_distance = expr_float(P); break;
        case TOK_FADE_POWER: l.fade_power = expr_float(P); break;
        case TOK_PARALLEL: parallel = true; break;
        case TOK_POINT_AT:
            if (l.kind != LIGHT_SPOT && !parallel)
                lang_error_at(P, &it, PT_ERR_PARSE,
                              "'point_at' needs spotlight or parallel before it");
            l.point_at = expr_vector(P);
            break;
        case TOK_SPOTLIGHT:
            l.kind = LIGHT_SPOT;
            spot_tok = it;
            l.spot_radius = 30.0;
            l.spot_falloff = 45.0;
            l.spot_tightness = 0.0;
            break;
        case TOK_RADIUS: light_need_spot(P, &l, &it); l.spot_radius = expr_float(P); break;
        case TOK_FALLOFF: light_need_spot(P, &l, &it); l.spot_falloff = expr_float(P); break;
        case TOK_TIGHTNESS:
            light_need_spot(P, &l, &it);
            l.spot_tightness = expr_float(P);
            break;
        case TOK_AREA_LIGHT:
            l.area_axis1 = expr_vector(P);
            lang_expect(P, ',');
            l.area_axis2 = expr_vector(P);
            lang_expect(P, ',');
            l.area_n1 = light_area_size(P);
            lang_expect(P, ',');
            l.area_n2 = light_area_size(P);
            break;
        case TOK_ADAPTIVE: {
            /* POV-Ray accepts a negative level; it samples as adaptive 0. */
            double f = expr_float(P);
            l.area_adaptive = f < 0.0 ? 0 : f > LIGHT_AREA_FULL ? LIGHT_AREA_FULL : (int)f;
            break;
        }
        case TOK_JITTER: l.area_jitter = true; break;
        case TOK_CIRCULAR:
        case TOK_ORIENT:
            lang_error_at(P, &it, PT_ERR_PARSE, "'%s' is not supported yet",
                          lang_kind_name(it.kind));
        case TOK_AREA_ILLUMINATION:
            l.area_illumination = light_bool(P);
            if (l.area_illumination)
                lang_error_at(P, &it, PT_ERR_PARSE, "'area_illumination on' is not supported yet");
            break;
        case TOK_MEDIA_INTERACTION: l.media_interaction = light_bool(P); break;
        case TOK_MEDIA_ATTENUATION: l.media_attenuation = light_bool(P); break;
        default:
            P->tok = it;
            unexpected(P, "light_source");
        }
    }
    lang_expect_close(P, '}', "light_source", &open);
    if (parallel && l.kind == LIGHT_SPOT)
        lang_error_at(P, &spot_tok, PT_ERR_PARSE, "a parallel spotlight is not supported yet");
    if (parallel && l.area_n1 > 0)
        lang_error_at(P, &open, PT_ERR_PARSE, "a parallel area light is not supported yet");
    if (parallel)
        l.kind = LIGHT_PARALLEL;
    if (l.area_n1 == 0) {
        l.area_jitter = l.area_circular = l.area_orient = l.area_illumination = false;
    } else if (l.area_orient) {
        /* POV-Ray: orient implies circular, and uses the first axis's
         * length for both (it warns about either). */
        l.area_circular = true;
    }
    if (!scene_add_light(P->scene, &l))
        lang_nomem(P);
}

/* GLOBALS = global_settings '{' { assumed_gamma F | max_trace_level F
 *   | adc_bailout F | ambient_light COLOUR | RADIOSITY } '}' */
static void parse_global_settings(Parser *P)
{
    lang_expect(P, TOK_GLOBAL_SETTINGS);
    Token open = P->tok;
    lang_expect(P, '{');
    Globals *g = &P->scene->globals;
    for (;;) {
        Token it = P->tok;
        if (it.kind == '}')
            break;
        lang_advance(P);
        switch (it.kind) {
        case TOK_ASSUMED_GAMMA: {
            Token at = P->tok;
            g->assumed_gamma = expr_float(P);
            if (g->assumed_gamma <= 0.0)
                lang_error_at(P, &at, PT_ERR_PARSE, "assumed_gamma must be positive");
            P->gamma_set = true;
            break;
        }
        case TOK_MAX_TRACE_LEVEL: g->max_trace_level = (int)expr_float(P); break;
        case TOK_ADC_BAILOUT: g->adc_bailout = expr_float(P); break;
        case TOK_AMBIENT_LIGHT: g->ambient_light = colour_rgb(expr_colour(P)); break;
        case TOK_RADIOSITY: rad_parse_settings(P, &it); break;
        default:
            P->tok = it;
            unexpected(P, "global_settings");
        }
    }
    lang_expect_close(P, '}', "global_settings", &open);
}

/* BACKGROUND = background '{' COLOUR '}' */
static void parse_background(Parser *P)
{
    lang_expect(P, TOK_BACKGROUND);
    Token open = P->tok;
    lang_expect(P, '{');
    P->scene->background = expr_colour(P);
    lang_expect_close(P, '}', "background", &open);
}

/* EXPR [ COMPONENT_KEYWORD F ... ] as a float, vector or colour value. */
static Value rvalue_expression(Parser *P)
{
    Value v;
    memset(&v, 0, sizeof v);
    const char *old = P->expect;
    P->expect = "value";
    Num n = expr_parse(P);
    P->expect = old;
    int c = P->tok.kind;
    if (n.colour || c == TOK_RED || c == TOK_GREEN || c == TOK_BLUE || c == TOK_FILTER ||
        c == TOK_TRANSMIT) {
        Colour col = expr_num_to_colour(&n);
        /* Trailing component keywords: "Cyan red 0.6". */
        while (P->tok.kind == TOK_RED || P->tok.kind == TOK_GREEN || P->tok.kind == TOK_BLUE ||
               P->tok.kind == TOK_FILTER || P->tok.kind == TOK_TRANSMIT) {
            int kw = P->tok.kind;
            lang_advance(P);
            double f = expr_float(P);
            if (kw == TOK_RED) col.r = f;
            else if (kw == TOK_GREEN) col.g = f;
            else if (kw == TOK_BLUE) col.b = f;
            else if (kw == TOK_FILTER) col.f = f;
            else col.t = f;
        }
        v.kind = VAL_COLOUR;
        /* POV-Ray stores colours in single precision (seen in the last
         * digits of colors.inc's CRGB2HSV results). */
        Num cn = {5, true, {(float)col.r, (float)col.g, (float)col.b, (float)col.f, (float)col.t}};
        v.num = cn;
    } else {
        v.kind = n.dim == 1 ? VAL_FLOAT : VAL_VECTOR;
        v.num = n;
    }
    return v;
}

/* RVALUE = OBJECT | PIGMENT | FINISH | TEXTURE | INTERIOR | CAMERA
 *        | transform ( IDENT | '{' ... '}' ) | ARRAY | FUNCTION | STRING_EXPR
 *        | IDENT [ SUBSCRIPTS ] | EXPR */
Value item_parse_rvalue(Parser *P)
{
    Value v;
    memset(&v, 0, sizeof v);
    int k = P->tok.kind;
    if (obj_starts(P)) {
        v.kind = VAL_OBJECT;
        v.p.obj = obj_parse(P);
    } else if (k == TOK_PIGMENT) {
        v.kind = VAL_PIGMENT;
        v.p.pig = tex_parse_pigment(P);
    } else if (k == TOK_FINISH) {
        v.kind = VAL_FINISH;
        v.p.fin = tex_parse_finish(P);
    } else if (k == TOK_TEXTURE) {
        v.kind = VAL_TEXTURE;
        P->tex_decl_depth++;
        v.p.tex = tex_parse_texture(P);
        /* Layered: `texture {...} texture {...}`, the last one on top. */
        while (P->tok.kind == TOK_TEXTURE) {
            Token at = P->tok;
            Texture *top = tex_parse_texture(P);
            tex_defer(P, top, &at, "layered textures");
            v.p.tex = top;
        }
        P->tex_decl_depth--;
    } else if (k == TOK_MATERIAL) {
        v.kind = VAL_MATERIAL;
        v.p.mat = tex_parse_material(P);
    } else if (k == TOK_INTERIOR) {
        v.kind = VAL_INTERIOR;
        v.p.inr = tex_parse_interior(P);
    } else if (k == TOK_COLOR_MAP || k == TOK_COLOUR_MAP || k == TOK_PIGMENT_MAP) {
        v.kind = VAL_MAP;
        v.p.map = pat_parse_map(P);
    } else if (k == TOK_CAMERA) {
        v.kind = VAL_CAMERA;
        v.p.cam = lang_alloc(P, sizeof *v.p.cam);
        /* A declared camera starts from POV-Ray's defaults. */
        Camera def = {CAM_PERSPECTIVE, {0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1.33, 0, 0}};
        *v.p.cam = def;
        item_parse_camera(P, v.p.cam);
    } else if (k == TOK_TRANSFORM) {
        lang_advance(P);
        v.kind = VAL_TRANSFORM;
        v.p.tr = lang_alloc(P, sizeof *v.p.tr);
        *v.p.tr = xform_parse_body(P);
    } else if (k == TOK_ARRAY) {
        v = array_parse(P);
    } else if (k == TOK_FUNCTION) {
        v = func_parse(P);
    } else if (str_starts(P)) {
        v.kind = VAL_STRING;
        v.str = str_parse(P);
    } else if (k == TOK_IDENT && sym_lookup(&P->tok) &&
               (sym_lookup(&P->tok)->val.kind == VAL_ARRAY ||
                !expr_starts(P))) { /* a non-numeric identifier or array element: copy it */
        Token name = P->tok;
        const Value *e = sym_value(P);
        if (e->kind == VAL_FLOAT || e->kind == VAL_VECTOR || e->kind == VAL_COLOUR) {
            /* A numeric array element starts an expression. */
            P->have_pending = true;
            P->pending = e->num;
            return rvalue_expression(P);
        }
        v = *e;
        if (v.kind == VAL_OBJECT)
            v.p.obj = obj_copy(P, v.p.obj, &name);
        else if (v.kind == VAL_MACRO)
            lang_error_at(P, &name, PT_ERR_PARSE, "macro '%s' cannot be used as a value here",
                          name.str);
    } else {
        return rvalue_expression(P);
    }
    return v;
}

/* #default: what an object added to the scene from now on uses where it
 * has no texture, or still has the built-in default pigment or finish.
 * `inherited`: an enclosing CSG has a texture, which o takes over at
 * prepare time when it has none of its own (so it must not get the
 * default: FreeCAD's union { mesh2 {...} ... texture {...} } under
 * #default { finish { ambient 0 } } rendered black). */
static void apply_defaults(Parser *P, Object *o, bool inherited)
{
    if (!P->def_texture)
        return;
    if (o->cls->csg) {
        Csg *c = (Csg *)o;
        for (int i = 0; i < c->n; i++)
            apply_defaults(P, c->children[i], inherited || o->texture);
    }
    if (!o->texture) {
        if (!inherited)
            o->texture = P->def_texture;
        return;
    }
    /* (P->def_texture is in the general form; a compact texture has its
     * own pigment, and may still have the default finish.) */
    if (o->texture->pigment == &pigment_default || texture_finish(o->texture) == &finish_default) {
        Texture *t = lang_alloc(P, sizeof *t);
        *t = *o->texture;
        if (t->pigment == &pigment_default)
            t->pigment = P->def_texture->pigment;
        if (texture_finish(t) == &finish_default)
            tex_set_finish(P, t, texture_finish(P->def_texture));
        o->texture = t;
    }
}

/* DEFAULT = '#default' '{' { TEXTURE | PIGMENT | FINISH } '}' */
void item_parse_default(Parser *P)
{
    Token open = P->tok;
    lang_expect(P, '{');
    Texture *t = lang_alloc(P, sizeof *t);
    *t = P->def_texture ? *P->def_texture : texture_default;
    for (;;) {
        if (P->tok.kind == TOK_TEXTURE) {
            /* Kept general: its pigment is given to objects' textures
             * that still have the default one (apply_defaults, mesh.c). */
            *t = tex_general(P, tex_parse_texture(P));
        } else if (P->tok.kind == TOK_PIGMENT) {
            t->pigment = tex_parse_pigment(P);
        } else if (P->tok.kind == TOK_FINISH) {
            t->finish = tex_parse_finish(P); /* t is general (above) */
        } else {
            break;
        }
    }
    lang_expect_close(P, '}', "#default", &open);
    P->def_texture = t;
}

/* SCENE = { STATEMENT } EOF
 * STATEMENT = CAMERA | LIGHT | GLOBALS | BACKGROUND | SKY_SPHERE | FOG | OBJECT | OBJECT_IDENT
 *             (directives anywhere) */
void item_parse_scene(Parser *P)
{
    while (P->tok.kind != TOK_EOF) {
        switch (P->tok.kind) {
        case TOK_CAMERA: item_parse_camera(P, &P->scene->camera); break;
        case TOK_LIGHT_SOURCE: parse_light(P); break;
        case TOK_GLOBAL_SETTINGS: parse_global_settings(P); break;
        case TOK_BACKGROUND: parse_background(P); break;
        case TOK_SKY_SPHERE: atmos_parse_sky_sphere(P); break;
        case TOK_FOG: atmos_parse_fog(P); break;
        default:
            if (obj_starts(P)) { /* every object statement (objects.c) */
                Object *o = obj_parse(P);
                apply_defaults(P, o, false);
                if (!scene_add_object(P->scene, o))
                    lang_nomem(P);
                break;
            }
            lang_reject_unsupported(P);
            if (P->tok.kind == TOK_IDENT) {
                Binding *b = sym_lookup(&P->tok);
                if (!b)
                    lang_error(P, "unknown keyword '%s'", P->tok.str);
                if (b->val.kind == VAL_OBJECT) {
                    /* A bare object identifier adds the object, as in
                     * POV-Ray (Open Babel ends its files with `mol_0`). */
                    Object *o = array_object_ref(P);
                    apply_defaults(P, o, false);
                    if (!scene_add_object(P->scene, o))
                        lang_nomem(P);
                    break;
                }
                lang_error(P, "a %s identifier cannot stand alone here ('%s')",
                           sym_kind_name(b->val.kind), P->tok.str);
            }
            char buf[128];
            lang_error(P, "unexpected %s: an object, camera, light_source, "
                          "global_settings or background was expected",
                       lang_describe(&P->tok, buf, sizeof buf));
        }
    }
}
