/* test_render.c — tests of the render stage (src/render) on scenes built in
 * C: the lighting formulas measured on POV-Ray 3.7 (see the report and
 * src/render/trace.c), evaluated here by hand for pixels whose geometry is
 * exact; shadows; filtered shadows; background and alpha for misses;
 * reflection and trace-level cut-off; bit-identical images for 1 and 2
 * threads with and without anti-aliasing; statistics. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "povtrace.h"
#include "scene/ptscene.h"
#include "scene/scene.h"
#include "render/render.h"

#include "check.h"

/* |a - b| within float rounding of the buffer. */
static int close_to(double a, double b) { return fabs(a - b) <= 1e-6 * fmax(1.0, fabs(b)); }

/* Camera at the origin looking along +z, square image, right = up = 1. */
static Scene *base_scene(void)
{
    Scene *s = scene_new();
    if (!s)
        exit(77);
    s->camera.location = v3(0, 0, 0);
    s->camera.direction = v3(0, 0, 1);
    s->camera.up = v3(0, 1, 0);
    s->camera.right = v3(1, 0, 0);
    return s;
}

static Texture *make_texture(Scene *s, Colour c, Finish f)
{
    Pigment *pg = arena_alloc(&s->arena, sizeof *pg);
    Finish *fn = arena_alloc(&s->arena, sizeof *fn);
    Texture *tx = arena_alloc(&s->arena, sizeof *tx);
    pg->kind = PIG_SOLID;
    pg->colour = c;
    *fn = f;
    tx->pigment = pg;
    tx->finish = fn;
    return tx;
}

static float *render(Scene *s, int w, int h, int threads, int aa, int method, PtStats *st)
{
    PtScene ps = {.scene = s, .working_gamma = 1.0};
    PtOptions o;
    pt_options_default(&o);
    o.width = w;
    o.height = h;
    o.threads = threads;
    o.antialias = aa;
    o.aa_method = method;
    o.aa_threshold = 0.1;
    float *buf = malloc((size_t)w * (size_t)h * 4 * sizeof *buf);
    PtError err;
    PtStats local;
    if (!buf || pt_render(&ps, &o, buf, st ? st : &local, &err) != PT_OK) {
        printf("render failed: %s\n", buf ? err.text : "no memory");
        exit(1);
    }
    return buf;
}

static const float *px(const float *b, int w, int x, int y) { return b + ((size_t)y * (size_t)w + (size_t)x) * 4; }

/* A lit sphere seen head-on: the centre pixel of an odd-sized image looks
 * straight down +z, so N = L = -D and N.L = R.L = N.H = 1.  Colour =
 * ambient*P + diffuse*P*Lc + phong*Lc + specular*Lc (measured POV-Ray
 * formulas with all the cosines 1). */
static void test_head_on(void)
{
    Scene *s = base_scene();
    Finish f = finish_default;
    f.phong = 0.25;
    f.specular = 0.125;
    Object *sp = sphere_new(&s->arena, v3(0, 0, 5), 1);
    sp->texture = make_texture(s, colour(0.8, 0.5, 0.25, 0, 0), f);
    scene_add_object(s, sp);
    Light l = {.kind = LIGHT_POINT, .pos = v3(0, 0, 0), .colour = rgb(1, 0.5, 0.25)};
    scene_add_light(s, &l);
    PtStats st;
    float *b = render(s, 11, 11, 1, 0, 1, &st);
    const float *c = px(b, 11, 5, 5);
    double P[3] = {0.8, 0.5, 0.25}, L[3] = {1, 0.5, 0.25};
    int ok = 1;
    for (int k = 0; k < 3; k++)
        ok &= close_to(c[k], 0.1 * P[k] + 0.6 * P[k] * L[k] + 0.25 * L[k] + 0.125 * L[k]);
    check(ok, "head-on lit sphere: ambient + diffuse + phong + specular");
    check(c[3] == 1.0f, "hit pixel has alpha 1");
    free(b);
    /* A shadowless light lights diffusely but causes no highlights. */
    s->lights[0].shadowless = true;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    c = px(b, 11, 5, 5);
    ok = 1;
    for (int k = 0; k < 3; k++)
        ok &= close_to(c[k], 0.1 * P[k] + 0.6 * P[k] * L[k]);
    check(ok, "shadowless light: no phong or specular");
    s->lights[0].shadowless = false;
    free(b);
    b = render(s, 11, 11, 1, 0, 1, &st);
    /* Corner pixel misses: default background is black with transmit 1. */
    const float *m = px(b, 11, 0, 0);
    check(m[0] == 0 && m[1] == 0 && m[2] == 0 && m[3] == 0, "miss: background black, alpha 0");
    /* (The list tests the sphere's box first: rays that miss it are no
     * intersection test.) */
    check(st.samples == 121 && st.rays >= 121 && st.shadow_rays > 0 && st.intersection_tests > 0,
          "stats counted");
    free(b);

    /* Brilliance 2 and a light off-axis: the centre point (0,0,4) with
     * the light at (0,3,0): L = (0,3,-4)/5, N.L = 0.8, diffuse 0.6*0.8^2. */
    s->lights[0].pos = v3(0, 3, 0);
    s->lights[0].colour = rgb(1, 1, 1);
    Finish *fn = (Finish *)sp->texture->finish;
    fn->phong = fn->specular = 0;
    fn->brilliance = 2;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    c = px(b, 11, 5, 5);
    check(close_to(c[0], 0.1 * 0.8 + 0.6 * 0.64 * 0.8), "brilliance: (N.L)^2");
    free(b);
    /* Fading: distance 5, fade_distance 2.5, power 2 -> 2/(1+4) = 0.4. */
    fn->brilliance = 1;
    s->lights[0].fade_distance = 2.5;
    s->lights[0].fade_power = 2;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    c = px(b, 11, 5, 5);
    check(close_to(c[0], 0.1 * 0.8 + 0.6 * 0.8 * 0.8 * 0.4), "light fading 2/(1+(d/fd)^fp)");
    free(b);
    scene_free(s);
}

/* Shadows: a plane z = 10 facing the camera, lit by a light at the camera;
 * a sphere on the line of sight to the centre blocks it (ambient only), a
 * no_shadow sphere does not, a filtering sphere passes (f*P + t) per
 * surface crossed (two surfaces). */
static void test_shadows(void)
{
    Scene *s = base_scene();
    Object *pl = plane_new(&s->arena, v3(0, 0, -1), -10);
    pl->texture = make_texture(s, colour(1, 1, 1, 0, 0), finish_default);
    scene_add_object(s, pl);
    Object *sp = sphere_new(&s->arena, v3(0, 0, 5), 1);
    sp->flags |= OBJ_NO_IMAGE;
    scene_add_object(s, sp);
    Light l = {.kind = LIGHT_POINT, .pos = v3(0, 0, 0), .colour = rgb(1, 1, 1)};
    scene_add_light(s, &l);
    float *b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 0.1), "shadowed: ambient only");
    free(b);
    sp->flags |= OBJ_NO_SHADOW;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 0.7), "no_shadow object casts none");
    free(b);
    sp->flags &= ~(unsigned)OBJ_NO_SHADOW;
    sp->texture = make_texture(s, colour(0.5, 1, 1, 0.5, 0.25), finish_default);
    b = render(s, 11, 11, 1, 0, 1, NULL);
    /* red: (0.5*0.5 + 0.25)^2 = 0.25; green: (0.5 + 0.25)^2 = 0.5625. */
    check(close_to(px(b, 11, 5, 5)[0], 0.1 + 0.6 * 0.25) && close_to(px(b, 11, 5, 5)[1], 0.1 + 0.6 * 0.5625),
          "filtered shadow: (f*P + t) per surface");
    free(b);
    scene_free(s);
}

/* Transparency and reflection on the centre pixel.  A plane z = 2 of
 * rgbt <.5,.5,.5,.5>, ambient 1 (no lights) in front of a plane z = 4 of
 * colour 0.2: (1 - t)*0.5 + t*0.2 = 0.35.  Then a mirror pair with
 * reflection 0.5 and max_trace_level n: n surfaces contribute. */
static void test_transmit_reflect(void)
{
    Scene *s = base_scene();
    Finish amb = finish_default;
    amb.ambient = rgb(1, 1, 1);
    amb.diffuse = 0;
    Object *a = plane_new(&s->arena, v3(0, 0, -1), -2);
    a->texture = make_texture(s, colour(0.5, 0.5, 0.5, 0, 0.5), amb);
    Object *bk = plane_new(&s->arena, v3(0, 0, -1), -4);
    bk->texture = make_texture(s, colour(0.2, 0.2, 0.2, 0, 0), amb);
    scene_add_object(s, a);
    scene_add_object(s, bk);
    float *b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 0.35), "transmit: (1-t)*local + t*behind");
    free(b);
    /* Emission is multiplied by the pigment and by the opacity:
     * (1 - .5) * (ambient 1 + emission .4) * .5 + .5 * .2 = 0.45. */
    ((Finish *)a->texture->finish)->emission = rgb(0.4, 0.4, 0.4);
    b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 0.45), "emission * pigment * opacity");
    free(b);
    scene_free(s);

    s = base_scene();
    Finish mir = amb;
    mir.reflection = mir.reflection_min = rgb(0.5, 0.5, 0.5);
    Object *m1 = plane_new(&s->arena, v3(0, 0, -1), -1);
    m1->texture = make_texture(s, colour(0.5, 0.5, 0.5, 0, 0), mir);
    Object *m2 = plane_new(&s->arena, v3(0, 0, 1), -1); /* z = -1, behind the camera */
    m2->texture = m1->texture;
    scene_add_object(s, m1);
    scene_add_object(s, m2);
    s->globals.adc_bailout = 0;
    for (int n = 1; n <= 4; n++) {
        s->globals.max_trace_level = n;
        b = render(s, 11, 11, 1, 0, 1, NULL);
        /* 0.5 + 0.25 + ... (n terms) = 1 - 0.5^n */
        char what[64];
        snprintf(what, sizeof what, "mirrors: max_trace_level %d -> %d surfaces", n, n);
        check(close_to(px(b, 11, 5, 5)[0], 1 - pow(0.5, n)), what);
        free(b);
    }
    /* Fresnel reflection at normal incidence on ior 1.5:
     * ((1.5 - 1)/(1.5 + 1))^2 = 0.04; the far mirror is made a plain white
     * emitter.  reflection {0.1, 0.8 fresnel}: 0.1 + 0.7 * 0.04. */
    {
        Finish fr = amb;
        fr.ambient = rgb(0, 0, 0);
        fr.reflection = rgb(0.8, 0.8, 0.8);
        fr.reflection_min = rgb(0.1, 0.1, 0.1);
        fr.fresnel = true;
        Interior *glass = arena_alloc(&s->arena, sizeof *glass);
        glass->ior = 1.5;
        m1->texture = make_texture(s, colour(0, 0, 0, 0, 0), fr);
        m1->interior = glass;
        m2->texture = make_texture(s, colour(1, 1, 1, 0, 0), amb);
        s->globals.max_trace_level = 5;
        b = render(s, 11, 11, 1, 0, 1, NULL);
        check(close_to(px(b, 11, 5, 5)[0], 0.1 + 0.7 * 0.04), "fresnel reflection at normal incidence");
        free(b);
        m1->texture = m2->texture = make_texture(s, colour(0.5, 0.5, 0.5, 0, 0), mir);
        m1->interior = NULL;
    }
    /* adc_bailout 0.1: rays of weight 1, .5, .25, .125 traced, 1/16 not. */
    s->globals.max_trace_level = 20;
    s->globals.adc_bailout = 0.1;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 1 - pow(0.5, 4)), "adc_bailout stops at weight <= 0.1");
    free(b);
    scene_free(s);
}

/* Threads and anti-aliasing: the same image bit for bit. */
static void test_threads(void)
{
    Scene *s = base_scene();
    s->camera.location = v3(0, 1, -6);
    Object *pl = plane_new(&s->arena, v3(0, 1, 0), -1);
    Pigment *ck = arena_alloc(&s->arena, sizeof *ck);
    Pigment *p0 = arena_alloc(&s->arena, sizeof *p0), *p1 = arena_alloc(&s->arena, sizeof *p1);
    p0->colour = colour(1, 1, 1, 0, 0);
    p1->colour = colour(0.1, 0.2, 0.6, 0, 0);
    ck->kind = PIG_CHECKER;
    ck->sub[0] = p0;
    ck->sub[1] = p1;
    Texture *tx = arena_alloc(&s->arena, sizeof *tx);
    tx->pigment = ck;
    tx->finish = &finish_default;
    pl->texture = tx;
    scene_add_object(s, pl);
    Object *sp = sphere_new(&s->arena, v3(0, 0.2, 0), 1);
    Finish f = finish_default;
    f.reflection = f.reflection_min = rgb(0.3, 0.3, 0.3);
    f.phong = 0.8;
    sp->texture = make_texture(s, colour(0.9, 0.4, 0.2, 0.3, 0.2), f);
    Interior *in = arena_alloc(&s->arena, sizeof *in);
    in->ior = 1.5;
    sp->interior = in;
    scene_add_object(s, sp);
    Light l = {.kind = LIGHT_POINT, .pos = v3(3, 5, -4), .colour = rgb(1, 1, 1)};
    scene_add_light(s, &l);
    int w = 64, h = 48;
    for (int mode = 0; mode < 3; mode++) {
        int aa = mode > 0, method = mode == 2 ? 2 : 1;
        PtStats s1, s2;
        float *a = render(s, w, h, 1, aa, method, &s1);
        float *b = render(s, w, h, 2, aa, method, &s2);
        float *c = render(s, w, h, 5, aa, method, NULL);
        char what[80];
        snprintf(what, sizeof what, "1, 2 and 5 threads bit-identical (%s)",
                 mode == 0 ? "no AA" : mode == 1 ? "AA method 1" : "AA method 2");
        check(memcmp(a, b, (size_t)w * h * 4 * sizeof *a) == 0 &&
                  memcmp(a, c, (size_t)w * h * 4 * sizeof *a) == 0, what);
        if (aa)
            check(s1.samples > (unsigned long long)w * h && s1.samples == s2.samples,
                  "anti-aliasing adds the same samples whatever the threads");
        free(a);
        free(b);
        free(c);
    }
    scene_free(s);
}

/* Spotlight at the camera pointing down +z onto the plane z = 5, radius
 * 10, falloff 40: the centre pixel (angle 0) gets the full light; the
 * pixel (10, 5) sees the plane at angle a = atan(0.4545...) = 24.4 deg,
 * where t = (cos a - cos 40)/(cos 10 - cos 40) and the factor is
 * 3t^2 - 2t^3 (POV-Ray's curve, fitted); N.L there is cos a.  With
 * falloff 20 that pixel is outside the cone: ambient only. */
static void test_spotlight(void)
{
    Scene *s = base_scene();
    Object *pl = plane_new(&s->arena, v3(0, 0, -1), -5);
    pl->texture = make_texture(s, colour(1, 1, 1, 0, 0), finish_default);
    scene_add_object(s, pl);
    Light l = {.kind = LIGHT_SPOT, .pos = v3(0, 0, 0), .colour = rgb(1, 1, 1),
               .point_at = v3(0, 0, 5), .spot_radius = 10, .spot_falloff = 40};
    scene_add_light(s, &l);
    float *b = render(s, 11, 11, 1, 0, 1, NULL);
    double sx = 10.5 / 11 - 0.5, ca = 1 / sqrt(1 + sx * sx);
    double t = (ca - cos(40 * M_PI / 180)) / (cos(10 * M_PI / 180) - cos(40 * M_PI / 180));
    check(close_to(px(b, 11, 5, 5)[0], 0.7), "spotlight: full intensity on the axis");
    check(close_to(px(b, 11, 10, 5)[0], 0.1 + 0.6 * ca * t * t * (3 - 2 * t)), "spotlight: smooth falloff");
    free(b);
    s->lights[0].spot_falloff = 20;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 10, 5)[0], 0.1), "spotlight: nothing outside the falloff cone");
    free(b);
    scene_free(s);
}

/* Media are tracked by interior: two overlapping clear spheres sharing one
 * Interior (as the children of a CSG do) toggle it at every surface, so on
 * the axis (normal incidence, no bending) all four crossings change the
 * ior (1 -> 1.5 -> 1 -> 1.5 -> 1) and each goes one level deeper: with
 * max_trace_level 3 the ray stops after the second crossing (black), with
 * 5 it reaches the white wall.  Two spheres with separate but equal
 * interiors nest instead (1 -> 1.5 -> 1.5 -> 1.5 -> 1): only two crossings
 * bend and level 3 already reaches the wall. */
static void test_media(void)
{
    Scene *s = base_scene();
    Finish clear = finish_default;
    clear.ambient = rgb(0, 0, 0);
    clear.diffuse = 0;
    Finish amb = finish_default;
    amb.ambient = rgb(1, 1, 1);
    amb.diffuse = 0;
    Interior *glass = arena_alloc(&s->arena, sizeof *glass), *glass2 = arena_alloc(&s->arena, sizeof *glass2);
    glass->ior = glass2->ior = 1.5;
    Texture *tx = make_texture(s, colour(1, 1, 1, 0, 1), clear);
    Object *a = sphere_new(&s->arena, v3(0, 0, 5), 1), *b2 = sphere_new(&s->arena, v3(0, 0, 6), 1);
    a->texture = b2->texture = tx;
    a->interior = b2->interior = glass;
    Object *wall = plane_new(&s->arena, v3(0, 0, -1), -20);
    wall->texture = make_texture(s, colour(1, 1, 1, 0, 0), amb);
    scene_add_object(s, a);
    scene_add_object(s, b2);
    scene_add_object(s, wall);
    s->globals.max_trace_level = 3;
    float *b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 0.0), "shared interior: four bending crossings, cut at level 3");
    free(b);
    s->globals.max_trace_level = 5;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 1.0), "shared interior: reaches the wall at level 5");
    free(b);
    b2->interior = glass2;
    s->globals.max_trace_level = 3;
    b = render(s, 11, 11, 1, 0, 1, NULL);
    check(close_to(px(b, 11, 5, 5)[0], 1.0), "separate interiors nest: wall reached at level 3");
    free(b);
    scene_free(s);
}

/* The opacity rule of the language versions: a plane z = 2 of rgbft
 * <.3,.6,.2,.5,.2>, ambient 0.1, diffuse 0.6, lit head-on by a white light
 * at the camera, black background.  3.7 keeps (1 - f - t) = 0.3 of ambient
 * + diffuse; before 3.7, (1 - f * max(P) - t) = 0.5 (max(P) = 0.6).  The
 * filtered background adds nothing. */
static void test_legacy_opacity(void)
{
    Scene *s = base_scene();
    Object *pl = plane_new(&s->arena, v3(0, 0, -1), -2);
    pl->texture = make_texture(s, colour(0.3, 0.6, 0.2, 0.5, 0.2), finish_default);
    scene_add_object(s, pl);
    Light l = {.kind = LIGHT_POINT, .pos = v3(0, 0, 0), .colour = rgb(1, 1, 1)};
    scene_add_light(s, &l);
    double P[3] = {0.3, 0.6, 0.2};
    for (int legacy = 0; legacy <= 1; legacy++) {
        s->globals.legacy_opacity = legacy;
        float *b = render(s, 11, 11, 1, 0, 1, NULL);
        const float *c = px(b, 11, 5, 5);
        double keep = legacy ? 1.0 - 0.5 * 0.6 - 0.2 : 1.0 - 0.5 - 0.2;
        int ok = 1;
        for (int k = 0; k < 3; k++)
            ok &= close_to(c[k], keep * 0.7 * P[k]);
        check(ok, legacy ? "pre-3.7 opacity: 1 - f*max(P) - t" : "3.7 opacity: 1 - f - t");
        free(b);
    }
    scene_free(s);
}

/* Interior fading against the values POV-Ray 3.7 gave through slabs
 * (File_Gamma 1, 16-bit: .5000, .2, .36602, .60653, .77881, .04979). */
static void test_interior_fade(void)
{
    Interior in = interior_default;
    Rgb one = {1, 1, 1};
    Rgb c = render_interior_fade(&in, 5.0, one);
    check(c.r == 1 && c.g == 1 && c.b == 1, "no fading by default");
    in.fade_distance = 1;
    in.fade_power = 1;
    c = render_interior_fade(&in, 1.0, one);
    check(fabs(c.r - 0.5) < 1e-12 && fabs(c.b - 0.5) < 1e-12, "half at fade_distance");
    in.fade_power = 2;
    c = render_interior_fade(&in, 2.0, one);
    check(fabs(c.g - 0.2) < 1e-12, "power 2 through 2");
    in.fade_power = 0.5;
    c = render_interior_fade(&in, 3.0, one);
    check(fabs(c.g - 0.36602) < 1e-5, "power 1/2 through 3");
    in.fade_power = 1;
    in.fade_colour = (Rgb){1, 0.5, 0};
    c = render_interior_fade(&in, 1.0, one);
    check(c.r == 1 && fabs(c.g - 0.75) < 1e-12 && fabs(c.b - 0.5) < 1e-12, "fade_color tints");
    in.fade_distance = 2;
    in.fade_power = 1000;
    c = render_interior_fade(&in, 1.0, one);
    check(c.r == 1 && fabs(c.g - 0.77881) < 1e-5 && fabs(c.b - 0.60653) < 1e-5,
          "exponential from fade_power 1000, tinted per channel");
    in.fade_distance = 1;
    in.fade_colour = (Rgb){0, 0, 0};
    c = render_interior_fade(&in, 3.0, (Rgb){0.5, 1, 2});
    check(fabs(c.r - 0.5 * 0.04979) < 1e-5 && fabs(c.b - 2 * 0.04979) < 1e-5,
          "scales the colour it is given");
}

/* Antialiasing method 1 at the window's edges: POV-Ray compares the top
 * row with centre samples of the row above the window and the left
 * column with those of the column left of it.  Two white boxes (ambient
 * 1) cover only the outer quarter of the top row's and of the left
 * column's pixels, above and left of their centres: the centre samples
 * there are black, the samples outside the window white, so those pixels
 * are supersampled and take some white; the next row and column stay
 * black. */
static void test_aa_window_edges(void)
{
    Scene *s = base_scene();
    Finish f = finish_default;
    f.ambient = rgb(1, 1, 1);
    f.diffuse = 0.0;
    Texture *white = make_texture(s, colour(1, 1, 1, 0, 0), f);
    /* Screen y = Y / 5 at the boxes' front face z = 5: the top row spans
     * y in (0.375, 0.5) with its centres at 0.4375.  The boxes are thin
     * (to z = 5.01), so no centre ray meets their inner side faces. */
    Object *top = box_new(&s->arena, v3(-10, 0.46 * 5, 5), v3(10, 20, 5.01));
    Object *left = box_new(&s->arena, v3(-20, -20, 5), v3(-0.46 * 5, 20, 5.01));
    top->texture = left->texture = white;
    scene_add_object(s, top);
    scene_add_object(s, left);
    int w = 8, h = 8;
    float *b = render(s, w, h, 1, 1, 1, NULL);
    int top_ss = 1, left_ss = 1, inner = 1;
    for (int x = 1; x < w; x++)
        top_ss &= px(b, w, x, 0)[0] > 0.0f;
    for (int y = 1; y < h; y++)
        left_ss &= px(b, w, 0, y)[0] > 0.0f;
    for (int y = 1; y < h; y++)
        for (int x = 1; x < w; x++)
            inner &= px(b, w, x, y)[0] == 0.0f;
    check(top_ss, "AA method 1: the top row is compared with the row above the window");
    check(left_ss, "AA method 1: the left column is compared with the column left of the window");
    check(inner, "AA method 1: pixels whose neighbours and centres are black stay black");
    free(b);
    scene_free(s);
}

/* The per-kind test counts: a plane and a sphere (a flat list) and no
 * light.  The camera is inside the sphere's box (centre (2, 2, 2), radius
 * 3: the box is [-1, 5]^3) but outside the sphere (|c| = 3.46), so every
 * camera ray passes the box test and tests each object once: w * h tests
 * of each kind, listed in scene order, summing to the total, and the same
 * counts with one thread and with three. */
static void test_stats_kinds(void)
{
    Scene *s = base_scene();
    scene_add_object(s, plane_new(&s->arena, v3(0, 1, 0), -1));
    scene_add_object(s, sphere_new(&s->arena, v3(2, 2, 2), 3));
    int w = 9, h = 7;
    PtStats s1, s3;
    free(render(s, w, h, 1, 0, 1, &s1));
    free(render(s, w, h, 3, 0, 1, &s3));
    check(s1.n_kinds == 2 && strcmp(s1.kinds[0].name, "plane") == 0 &&
              strcmp(s1.kinds[1].name, "sphere") == 0,
          "stats: the kinds tested, in scene order");
    check(s1.kinds[0].tests == (unsigned long long)(w * h) &&
              s1.kinds[1].tests == (unsigned long long)(w * h) &&
              s1.intersection_tests == s1.kinds[0].tests + s1.kinds[1].tests,
          "stats: one test of each object per camera ray, summing to the total");
    /* The rays towards +x +y (top right) meet the sphere, those towards
     * the bottom left do not. */
    check(s1.kinds[1].hits > 0 && s1.kinds[1].hits < s1.kinds[1].tests,
          "stats: the sphere's hits counted apart from its tests");
    check(s3.n_kinds == 2 && s3.kinds[0].tests == s1.kinds[0].tests &&
              s3.kinds[0].hits == s1.kinds[0].hits && s3.kinds[1].tests == s1.kinds[1].tests &&
              s3.kinds[1].hits == s1.kinds[1].hits,
          "stats: the same per-kind counts with three threads");
    scene_free(s);
}

/* Camera rays start at RENDER_TMIN_REL * |location| (render_ray_tmin of
 * their origin; perspective rays share it): with the camera at x = 1e6 that
 * is 1e-5, so a plane 5e-6 in front is passed (the one at z = 1 behind it
 * is seen, red) and one at 2e-5 is seen (green), for both camera kinds. */
static void test_camera_tmin(void)
{
    for (int kind = 0; kind < 2; kind++) {
        for (int near = 0; near < 2; near++) {
            Scene *s = base_scene();
            s->camera.kind = kind ? CAM_ORTHOGRAPHIC : CAM_PERSPECTIVE;
            s->camera.location = v3(1e6, 0, 0);
            Object *a = plane_new(&s->arena, v3(0, 0, -1), near ? -5e-6 : -2e-5);
            Object *b = plane_new(&s->arena, v3(0, 0, -1), -1);
            Finish f = finish_default;
            f.ambient = rgb(1, 1, 1);
            f.diffuse = 0;
            a->texture = make_texture(s, colour(0, 1, 0, 0, 0), f);
            b->texture = make_texture(s, colour(1, 0, 0, 0, 0), f);
            scene_add_object(s, a);
            scene_add_object(s, b);
            float *img = render(s, 3, 3, 1, 0, 1, NULL);
            const float *c = px(img, 3, 1, 1);
            char what[96];
            snprintf(what, sizeof what, "%s camera: a plane %s the camera rays' start is %s",
                     kind ? "orthographic" : "perspective", near ? "before" : "after",
                     near ? "passed" : "seen");
            check(near ? (c[0] == 1.0f && c[1] == 0.0f) : (c[0] == 0.0f && c[1] == 1.0f), what);
            free(img);
            scene_free(s);
        }
    }
}

int main(void)
{
    test_camera_tmin();
    test_stats_kinds();
    test_interior_fade();
    test_legacy_opacity();
    test_media();
    test_spotlight();
    test_head_on();
    test_shadows();
    test_transmit_reflect();
    test_threads();
    test_aa_window_edges();
    printf("test_render: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
