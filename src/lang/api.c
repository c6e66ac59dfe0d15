/* api.c — lang stage: the public parse entry points.  Sets up a Parser,
 * runs the grammar under the one error handler (setjmp), and on every
 * path frees the token arrays, intern table and parse arena; on error it
 * also frees the half-built scene. */
#include <math.h>
#include <string.h>
#include <time.h>

#include "lang/lang.h"
#include "lang/shapes.h"
#include "scene/ptscene.h"
#include "util/alloc.h"

/* Working gamma as POV-Ray 3.7 decides it: assumed_gamma when given; else
 * 1.0 for a scene declaring #version 3.7 or later; else the legacy
 * behaviour (no gamma handling), which is the display gamma 2.2. */

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void release(Parser *P)
{
    dirio_close_all(P);
    pt_free(P->rng);
    P->rng = NULL;
    lang_free_files(P);
    arena_free(&P->tmp);
}

/* The Declare= settings of `opt`, bound as global floats.  Reserved
 * words keep their meaning (measured: POV-Ray 3.7 with Declare=pi=3 still
 * has pi = 3.14159...). */
static void declare_settings(Parser *P, const PtOptions *opt)
{
    for (int i = 0; opt && i < opt->n_declares; i++) {
        const PtDeclare *d = &opt->declares[i];
        Intern *name = lang_intern(P, d->name, strlen(d->name));
        if (name->kind != TOK_IDENT)
            continue;
        Value v = {.kind = VAL_FLOAT};
        v.num.dim = 1;
        v.num.v[0] = d->value;
        sym_define(P, name, &v, true);
    }
}

/* Parse `text` (or the file `name` when text is NULL) into a new scene. */
static int parse(const char *name, const char *text, size_t len, const PtOptions *opt,
                 PtScene **out, PtError *err)
{
    double t0 = now_seconds();
    *out = NULL;
    err->code = PT_OK;
    err->text[0] = '\0';
    Parser *P = pt_calloc(1, sizeof *P);
    PtScene *ps = pt_calloc(1, sizeof *ps);
    Scene *s = scene_new();
    if (!P || !s || !ps) {
        pt_free(P);
        pt_free(ps);
        scene_free(s);
        err->code = PT_ERR_NOMEM;
        strcpy(err->text, "error: out of memory");
        return PT_ERR_NOMEM;
    }
    P->err = err;
    P->opt = opt;
    P->scene = s;
    arena_init(&P->tmp);
    if (setjmp(P->on_error)) {
        int code = err->code;
        release(P);
        pt_free(P);
        pt_free(ps);
        scene_free(s);
        return code;
    }
    if (opt && opt->language_version > 0)
        s->globals.version = opt->language_version;
    lang_intern_keywords(P);
    declare_settings(P, opt);
    int f = lang_lex_file(P, name, text, len, NULL);
    lang_stream_push(P, f);
    lang_advance(P);
    item_parse_scene(P);
    int threshold = opt && opt->bounding_threshold > 0 ? opt->bounding_threshold
                                                       : LANG_BOUNDING_THRESHOLD;
    bool few = (opt && opt->bounding_off) || s->n_objects + s->n_lights < threshold;
    for (int i = 0; i < s->n_objects; i++) {
        shape_settle_bounds(s->objects[i], few);
        object_prepare(s->objects[i]);
    }
    double rules_version = s->globals.version;
    if (!P->version_set && !(opt && opt->language_version > 0))
        rules_version = LANG_UNVERSIONED_VERSION;
    s->globals.legacy_opacity = lround(rules_version * 100.0) < LANG_OPACITY_VERSION_X100;
    if (s->globals.assumed_gamma > 0)
        ps->working_gamma = s->globals.assumed_gamma;
    else if (P->version_set && s->globals.version >= 3.7)
        ps->working_gamma = 1.0;
    else
        ps->working_gamma = 0.0; /* pre-3.7 scene: no gamma handling at all */
    release(P);
    pt_free(P);
    ps->scene = s;
    ps->parse_seconds = now_seconds() - t0;
    *out = ps;
    return PT_OK;
}

int pt_parse_file(const char *path, const PtOptions *opt, PtScene **out, PtError *err)
{
    return parse(path, NULL, 0, opt, out, err);
}

int pt_parse_string(const char *text, size_t len, const char *name, const PtOptions *opt,
                    PtScene **out, PtError *err)
{
    return parse(name ? name : "<string>", text ? text : "", text ? len : 0, opt, out, err);
}

void pt_scene_free(PtScene *scene)
{
    if (!scene)
        return;
    scene_free(scene->scene);
    pt_free(scene);
}

double pt_scene_working_gamma(const PtScene *scene)
{
    return scene ? scene->working_gamma : 1.0;
}
