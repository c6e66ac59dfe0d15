/* test_texture.c — scene/lang tests: the two forms of a texture (scene.h,
 * Texture).  Scenes are parsed from strings and the model is inspected:
 * which texture statements give the compact form (a solid rgb colour
 * inline) and which the general one, that the colour, finish and #default
 * rules come out as the general form gives them, that finishes and
 * compact-texture markers are shared, and that the renderer shows a compact
 * texture exactly as the general form of the same colour. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "povtrace.h"
#include "scene/ptscene.h"

#include "check.h"

static PtScene *parse(const char *src)
{
    PtOptions opt;
    pt_options_default(&opt);
    PtScene *ps = NULL;
    PtError err;
    if (pt_parse_string(src, strlen(src), "t.pov", &opt, &ps, &err) != PT_OK) {
        printf("parse failed: %s\n", err.text);
        return NULL;
    }
    return ps;
}

static const Texture *tex(const PtScene *ps, int i)
{
    return ps->scene->objects[i]->texture;
}

static int rgb_is(const Texture *t, double r, double g, double b)
{
    return texture_is_rgb(t) && t->rgb.r == r && t->rgb.g == g && t->rgb.b == b;
}

/* Which statements give which form, and what they hold. */
static void test_forms(void)
{
    PtScene *ps = parse(
        "#version 3.7;\n"
        "sphere { 0, 1 pigment { rgb <0.25, 0.5, 0.75> } }\n"                   /* 0 */
        "sphere { 0, 1 pigment { rgbf <0.25, 0.5, 0.75, 0.5> } }\n"             /* 1 */
        "sphere { 0, 1 pigment { rgb 0.5 } translate x finish { phong 0.7 } }\n" /* 2 */
        "sphere { 0, 1 pigment { checker } }\n"                                 /* 3 */
        "#declare T = texture { pigment { rgb <1, 0, 0> } finish { diffuse 0.3 } }\n"
        "sphere { 0, 1 texture { T translate y } }\n"                           /* 4 */
        "sphere { 0, 1 texture { T pigment { checker } } }\n"                   /* 5 */
        "sphere { 0, 1 pigment { checker } scale 2 pigment { rgb 0.125 } }\n"   /* 6 */
        "sphere { 0, 1 pigment { rgb <0.1, 0.2, 0.3> transmit 0.25 } }\n");     /* 7 */
    if (!ps) {
        check(0, "forms scene parses");
        return;
    }
    check(rgb_is(tex(ps, 0), 0.25, 0.5, 0.75), "pigment { rgb V } is compact, colour exact");
    check(texture_finish(tex(ps, 0)) == &finish_default, "... with the default finish");
    check(texture_trans(tex(ps, 0)) == NULL, "... and no transform");
    const Texture *t1 = tex(ps, 1);
    check(!texture_is_rgb(t1) && t1->pigment->kind == PIG_SOLID && t1->pigment->colour.f == 0.5,
          "rgbf keeps the general form with its filter");
    check(rgb_is(tex(ps, 2), 0.5, 0.5, 0.5) && texture_finish(tex(ps, 2))->phong == 0.7,
          "a finish after pigment and transform keeps the compact colour");
    check(!texture_is_rgb(tex(ps, 3)) && tex(ps, 3)->pigment->kind == PIG_CHECKER,
          "checker: general form");
    check(rgb_is(tex(ps, 4), 1, 0, 0) && texture_finish(tex(ps, 4))->diffuse == 0.3,
          "a declared compact texture moved stays compact with its finish");
    check(!texture_is_rgb(tex(ps, 5)) && tex(ps, 5)->pigment->kind == PIG_CHECKER &&
              texture_finish(tex(ps, 5))->diffuse == 0.3,
          "a compact texture given a checker turns general, finish kept");
    check(rgb_is(tex(ps, 6), 0.125, 0.125, 0.125) && texture_trans(tex(ps, 6)) == NULL,
          "rgb replacing a transformed checker is compact");
    check(!texture_is_rgb(tex(ps, 7)) && tex(ps, 7)->pigment->colour.t == 0.25,
          "transmit keeps the general form");
    pt_scene_free(ps);
}

/* A loop writing the same finish every iteration builds one finish and one
 * marker; a different finish gets its own marker. */
static void test_sharing(void)
{
    PtScene *ps = parse(
        "#version 3.7;\n"
        "#declare I = 0;\n"
        "#while (I < 50)\n"
        "  sphere { x * I, 0.5 texture { pigment { rgb <I / 50, 0, 0> } finish { phong 1 } } }\n"
        "  #declare I = I + 1;\n"
        "#end\n"
        "sphere { 0, 1 pigment { rgb 1 } finish { phong 0.5 } }\n"
        "sphere { 0, 1 pigment { rgb 1 } }\n");
    if (!ps) {
        check(0, "sharing scene parses");
        return;
    }
    int same = 1;
    for (int i = 1; i < 50; i++)
        same &= texture_is_rgb(tex(ps, i)) && tex(ps, i)->pigment == tex(ps, 0)->pigment &&
                tex(ps, i)->rgb.r == i / 50.0;
    check(same, "50 loop textures: compact, one marker, their own colours");
    check(texture_finish(tex(ps, 0))->phong == 1.0, "the loop's finish");
    check(tex(ps, 50)->pigment != tex(ps, 0)->pigment &&
              texture_finish(tex(ps, 50))->phong == 0.5,
          "another finish, another marker");
    check(texture_is_rgb(tex(ps, 51)) && texture_finish(tex(ps, 51)) == &finish_default,
          "no finish: the default one");
    check(sizeof(Texture) == 32, "a texture is 32 bytes (LP64)");
    pt_scene_free(ps);
}

/* #default gives its finish to compact textures still on the default one,
 * and its pigment to textures without one, as to general textures. */
static void test_defaults(void)
{
    PtScene *ps = parse(
        "#version 3.7;\n"
        "#default { texture { pigment { rgb <0, 1, 0> } finish { ambient 0.3 } } }\n"
        "sphere { 0, 1 pigment { rgb <1, 0, 0> } }\n"
        "sphere { 0, 1 finish { phong 1 } }\n"
        "sphere { 0, 1 }\n"
        "sphere { 0, 1 pigment { rgb <0, 0, 1> } finish { diffuse 0.2 } }\n");
    if (!ps) {
        check(0, "defaults scene parses");
        return;
    }
    check(rgb_is(tex(ps, 0), 1, 0, 0) && texture_finish(tex(ps, 0))->ambient.r == 0.3,
          "#default finish reaches a compact texture");
    const Texture *t1 = tex(ps, 1);
    check(!texture_is_rgb(t1) && t1->pigment && t1->pigment->colour.g == 1.0 &&
              texture_finish(t1)->phong == 1.0,
          "#default pigment fills an object with only a finish");
    check(tex(ps, 2) && texture_finish(tex(ps, 2))->ambient.r == 0.3,
          "an object without texture takes the #default one");
    /* POV-Ray 3.7 starts a finish block from the #default finish
     * (scenes/default_finish.pov): its own diffuse, the default's ambient. */
    check(rgb_is(tex(ps, 3), 0, 0, 1) && texture_finish(tex(ps, 3))->diffuse == 0.2 &&
              texture_finish(tex(ps, 3))->ambient.r == 0.3,
          "an own finish builds on the #default finish");
    pt_scene_free(ps);
}

/* Render a 6x6 image of a sphere in front of the camera; malloc'd RGBA. */
static float *render(PtScene *ps)
{
    PtOptions opt;
    pt_options_default(&opt);
    opt.width = opt.height = 6;
    opt.threads = 1;
    float *px = calloc(6 * 6 * 4, sizeof *px);
    PtError err;
    if (px && pt_render(ps, &opt, px, NULL, &err) != PT_OK) {
        printf("render failed: %s\n", err.text);
        free(px);
        px = NULL;
    }
    return px;
}

/* The renderer shows a compact texture as the general form of the same
 * colour: the parsed scene renders the same pixels after its compact
 * textures are replaced by hand-built general ones. */
static void test_render_same(void)
{
    static const char src[] =
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1 }\n"
        "camera { location <0, 0, -4> look_at 0 }\n"
        "light_source { <-3, 4, -5>, rgb 1 }\n"
        "sphere { 0, 1 pigment { rgb <0.9, 0.35, 0.2> } finish { phong 0.8 reflection 0.2 } }\n"
        "plane { z, 2 pigment { rgb <0.3, 0.6, 0.9> } }\n";
    PtScene *a = parse(src), *b = parse(src);
    if (!a || !b) {
        check(0, "render scene parses");
        return;
    }
    Scene *s = b->scene;
    int compact = 0;
    for (int i = 0; i < s->n_objects; i++) {
        const Texture *t = s->objects[i]->texture;
        if (!t || !texture_is_rgb(t))
            continue;
        compact++;
        Pigment *p = arena_alloc(&s->arena, sizeof *p);
        Texture *g = arena_alloc(&s->arena, sizeof *g);
        p->kind = PIG_SOLID;
        p->colour = colour(t->rgb.r, t->rgb.g, t->rgb.b, 0, 0);
        g->pigment = p;
        g->finish = texture_finish(t);
        g->trans = NULL;
        s->objects[i]->texture = g;
    }
    check(compact == 2, "both textures were compact");
    float *pa = render(a), *pb = render(b);
    check(pa && pb && memcmp(pa, pb, 6 * 6 * 4 * sizeof *pa) == 0,
          "compact and general textures render the same pixels");
    int lit = 0;
    for (int i = 0; pa && i < 6 * 6 * 4; i++)
        lit += pa[i] > 0.05f;
    check(lit > 20, "the image is not blank");
    free(pa);
    free(pb);
    pt_scene_free(a);
    pt_scene_free(b);
}

/* texture_opaque / pigment_opaque (scene.c): what lets light through
 * anywhere and what cannot. */
static void test_opaque(void)
{
    PtScene *ps = parse(
        "#version 3.7;\n"
        "sphere { 0, 1 pigment { rgb 1 } }\n"                                       /* 0 */
        "sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.5> } }\n"                         /* 1 */
        "sphere { 0, 1 pigment { checker rgb 1, rgbt <1, 1, 1, 0.2> } }\n"          /* 2 */
        "sphere { 0, 1 pigment { checker rgb 1, rgb 0 } }\n"                        /* 3 */
        "sphere { 0, 1 pigment { bozo } }\n"                                        /* 4 */
        "sphere { 0, 1 pigment { bozo color_map { [0 rgb 1] [1 rgbt 1] } } }\n"     /* 5 */
        "sphere { 0, 1 pigment { marble pigment_map { [0 rgb 1]\n"
        "  [1 checker rgb 0, rgbf 1] } } }\n"                                       /* 6 */
        "sphere { 0, 1 pigment { agate color_map { [0 rgb 1] [1 rgb 0.5] } } }\n"  /* 7 */
        "sphere { 0, 1 }\n");                                                      /* 8 */
    if (!ps) {
        check(0, "opaque scene parses");
        return;
    }
    const int want[] = {1, 0, 0, 1, 1, 0, 0, 1, 1};
    for (int i = 0; i < 9; i++) {
        char what[64];
        snprintf(what, sizeof what, "object %d: opaque %s", i, want[i] ? "yes" : "no");
        check(texture_opaque(tex(ps, i)) == want[i], what);
    }
    pt_scene_free(ps);
    check(texture_opaque(NULL), "no texture: the default, opaque");
    check(pigment_opaque(NULL), "no pigment: the default black, opaque");
    Pigment img = {.kind = PIG_IMAGE};
    check(!pigment_opaque(&img), "an image map may hold filter or transmit");
    /* Checkers nested PIGMENT_OPAQUE_DEPTH deep are looked into, deeper
     * ones count as not opaque. */
    Pigment solid = {.kind = PIG_SOLID, .colour = {1, 1, 1, 0, 0}};
    Pigment chain[PIGMENT_OPAQUE_DEPTH + 1];
    for (int n = PIGMENT_OPAQUE_DEPTH; n <= PIGMENT_OPAQUE_DEPTH + 1; n++) {
        for (int i = 0; i < n; i++) {
            chain[i] = (Pigment){.kind = PIG_CHECKER};
            chain[i].sub[0] = &solid;
            chain[i].sub[1] = i + 1 < n ? &chain[i + 1] : &solid;
        }
        check(pigment_opaque(&chain[0]) == (n <= PIGMENT_OPAQUE_DEPTH),
              n <= PIGMENT_OPAQUE_DEPTH ? "checkers nested to the depth limit: opaque"
                                        : "checkers nested beyond the limit: not opaque");
    }
}

int main(void)
{
    test_opaque();
    test_forms();
    test_sharing();
    test_defaults();
    test_render_same();
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
