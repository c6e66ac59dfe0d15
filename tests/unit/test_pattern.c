/* test_pattern.c — tests of the render stage's pattern module
 * (src/render/pattern.c, noise.c) and of the sky_sphere and fog
 * compositing (src/render/atmos.c).  Expected values are worked out by
 * hand from the definitions in POV-Ray's manual (gradient, onion, leopard,
 * wood, radial, the frequency/phase formula, colour map lookup, the fog
 * formula) or, where the manual is silent or wrong, from the measured
 * rules the code cites (ground fog density, sky layering). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "render/pattern.h"
#include "render/render.h"
#include "scene/scene.h"

#include "check.h"

static int near(double a, double b) { return fabs(a - b) <= 1e-12 * fmax(1.0, fabs(b)); }

static void checkf(double got, double want, const char *what)
{
    if (!near(got, want))
        printf("  %s: got %.15g want %.15g\n", what, got, want);
    check(near(got, want), what);
}

static Pigment pat(PatternKind k)
{
    Pigment p = {.kind = PIG_PATTERN, .pattern = k, .frequency = 1.0, .axis = {1, 0, 0}};
    p.wave = (k == PAT_MARBLE || k == PAT_WOOD || k == PAT_SPIRAL1) ? WAVE_TRIANGLE : WAVE_RAMP;
    p.turb.octaves = 6;
    p.turb.omega = 0.5;
    p.turb.lambda = 2.0;
    return p;
}

static void test_patterns(void)
{
    Pigment g = pat(PAT_GRADIENT);
    checkf(pattern_value(&g, v3(0.25, 7, -3)), 0.25, "gradient x at x=.25");
    checkf(pattern_value(&g, v3(2.75, 0, 0)), 0.75, "gradient x repeats at x=2.75");
    checkf(pattern_value(&g, v3(-0.25, 0, 0)), 0.75, "gradient x at x=-.25 (no mirror since 3.5)");
    g.axis = v3(sqrt(0.5), sqrt(0.5), 0);
    checkf(pattern_value(&g, v3(0.5, 0.5, 0)), sqrt(0.5), "gradient <1,1,0> at <.5,.5,0>");
    g.axis = v3(1, 0, 0);
    g.frequency = 2.0;
    g.phase = 0.1;
    checkf(pattern_value(&g, v3(0.3, 0, 0)), 0.7, "fmod(.3 * 2 + .1, 1)");
    checkf(pattern_value(&g, v3(0.8, 0, 0)), fmod(0.8 * 2 + 0.1, 1.0), "fmod(.8 * 2 + .1, 1)");

    Pigment o = pat(PAT_ONION);
    checkf(pattern_value(&o, v3(0.3, 0.4, 0)), 0.5, "onion at radius .5");
    checkf(pattern_value(&o, v3(0, 1.2, 1.6)), fmod(2.0, 1.0), "onion at radius 2");

    Pigment l = pat(PAT_LEOPARD);
    checkf(pattern_value(&l, v3(M_PI / 2, M_PI / 2, M_PI / 2)), 1.0, "leopard peak");
    checkf(pattern_value(&l, v3(M_PI / 2, 0, 0)), 1.0 / 9.0, "leopard ((1+0+0)/3)^2");

    Pigment w = pat(PAT_WOOD);
    checkf(pattern_value(&w, v3(0.3, 0.4, 9)), 1.0, "wood radius .5: triangle peak");
    checkf(pattern_value(&w, v3(0.15, 0.2, 0)), 0.5, "wood radius .25: triangle .5");

    Pigment m = pat(PAT_MARBLE);
    checkf(pattern_value(&m, v3(0.25, 3, 3)), 0.5, "marble x=.25: triangle .5");
    m.wave = WAVE_RAMP;
    checkf(pattern_value(&m, v3(1.25, 0, 0)), 0.25, "marble ramp_wave x=1.25");

    Pigment r = pat(PAT_RADIAL);
    checkf(pattern_value(&r, v3(1, 5, 0)), 0.0, "radial +x");
    checkf(pattern_value(&r, v3(0, 0, -1)), 0.25, "radial -z");
    checkf(pattern_value(&r, v3(-1, 0, 1e-300)), 0.5, "radial -x");
    checkf(pattern_value(&r, v3(0, 0, 1)), 0.75, "radial +z");

    checkf(pattern_wave(WAVE_SINE, 0.25), 1.0, "sine wave at .25");
    checkf(pattern_wave(WAVE_SINE, 0.5), 0.5, "sine wave at .5");
    checkf(pattern_wave(WAVE_TRIANGLE, 0.75), 0.5, "triangle wave at .75");
    checkf(pattern_wave(WAVE_RAMP, 0.3), 0.3, "ramp wave");
}

/* agate: the band function and the built-in map, values measured on
 * POV-Ray renders (16-bit linear): with agate_turb 0 the plane z = 0 is
 * uniformly 0.58641 (= .5^.77), the bands repeat every 1/1.1 along z
 * (minima 90.909 pixels apart at 0.01 units per pixel) and x, y do not
 * matter; the map is white at 0, <.9,.7,.45> at .55, <.8,.5,.2> at .8. */
static void test_agate(void)
{
    Pigment a = pat(PAT_AGATE);
    a.agate_turb = 0.0;
    check(fabs(pattern_value(&a, v3(3, -2, 0)) - 0.58641) < 2e-5, "agate, agate_turb 0, z = 0");
    checkf(pattern_value(&a, v3(0, 0, 0.25 / 1.1)), 1.0, "agate band top at z = .25/1.1");
    checkf(pattern_value(&a, v3(0, 0, -0.25 / 1.1)), 0.0, "agate band bottom at z = -.25/1.1");
    checkf(pattern_value(&a, v3(7, 9, 0.1 + 1 / 1.1)), pattern_value(&a, v3(0, 0, 0.1)),
           "agate period 1/1.1 along z, x and y ignored");
    const BlendMap *m = pattern_default_map(PAT_AGATE);
    Colour c = pattern_map_colour(m, 0.55, v3(0, 0, 0));
    check(near(c.r, 0.9) && near(c.g, 0.7) && near(c.b, 0.45), "agate map at .55");
    c = pattern_map_colour(m, 0.8, v3(0, 0, 0));
    check(near(c.r, 0.8) && near(c.g, 0.5) && near(c.b, 0.2), "agate map at .8");
    c = pattern_map_colour(m, 0.0, v3(0, 0, 0));
    check(near(c.r, 1) && near(c.g, 1) && near(c.b, 1), "agate map at 0");
    a.agate_turb = 1.0;
    check(pattern_value(&a, v3(0.3, 0.2, 0)) != pattern_value(&a, v3(1.3, 0.2, 0)),
          "agate_turb 1: x matters");
}

/* Every built-in map is opaque, as scene.c's pigment_opaque takes them
 * to be (a pattern without a map is then opaque). */
static void test_default_maps_opaque(void)
{
    for (int k = PAT_GRADIENT; k <= PAT_AGATE; k++) {
        const BlendMap *m = pattern_default_map((PatternKind)k);
        int ok = m && m->n > 0;
        for (int i = 0; ok && i < m->n; i++)
            ok = !m->e[i].pigment && m->e[i].colour.f == 0.0 && m->e[i].colour.t == 0.0;
        char what[64];
        snprintf(what, sizeof what, "pattern kind %d: its built-in map is opaque", k);
        check(ok, what);
    }
}

static void test_maps(void)
{
    /* The manual's example: red .1, yellow .3, blue .6, green .6, cyan .8. */
    const MapEntry e[] = {
        {0.1, {1, 0, 0, 0, 0}, NULL}, {0.3, {1, 1, 0, 0, 0}, NULL},
        {0.6, {0, 0, 1, 0, 0}, NULL}, {0.6, {0, 1, 0, 0, 0}, NULL},
        {0.8, {0, 1, 1, 0.5, 0.25}, NULL},
    };
    BlendMap m = {5, false, e};
    Vec3 p = v3(0, 0, 0);
    /* Out of order, as POV-Ray renders it (16-bit reads of a gradient x
     * strip): black 0, white .5, red .7, blue .6 gives white-to-red
     * (g .875) at .525 and blue from .6 on; black 0, white .5, red .3,
     * blue 1 gives grey .91 at .455 and red-to-blue (r .707) at .505. */
    const MapEntry u1[] = {{0, {0, 0, 0, 0, 0}, NULL}, {0.5, {1, 1, 1, 0, 0}, NULL},
                           {0.7, {1, 0, 0, 0, 0}, NULL}, {0.6, {0, 0, 1, 0, 0}, NULL}};
    const MapEntry u2[] = {{0, {0, 0, 0, 0, 0}, NULL}, {0.5, {1, 1, 1, 0, 0}, NULL},
                           {0.3, {1, 0, 0, 0, 0}, NULL}, {1.0, {0, 0, 1, 0, 0}, NULL}};
    BlendMap mu1 = {4, false, u1}, mu2 = {4, false, u2};
    check(fabs(pattern_map_colour(&mu1, 0.525, p).g - 0.875) < 1e-3, "unordered map: .525");
    check(pattern_map_colour(&mu1, 0.605, p).b == 1.0, "unordered map: blue from .6 on");
    check(fabs(pattern_map_colour(&mu2, 0.455, p).g - 0.91) < 1e-3, "unordered map: .455");
    check(fabs(pattern_map_colour(&mu2, 0.505, p).r - 0.707) < 1e-3, "unordered map: .505");
    Colour c = pattern_map_colour(&m, 0.05, p);
    check(c.r == 1 && c.g == 0 && c.b == 0, "below the first entry: the first colour");
    c = pattern_map_colour(&m, 0.2, p);
    checkf(c.g, 0.5, "halfway red-yellow: g .5");
    c = pattern_map_colour(&m, 0.6 - 1e-9, p);
    check(c.b > 0.99 && c.g < 0.01, "just below .6: blue");
    c = pattern_map_colour(&m, 0.6, p);
    check(c.g == 1 && c.b == 0, "exactly .6: green (the later entry)");
    c = pattern_map_colour(&m, 0.7, p);
    checkf(c.b, 0.5, "green-cyan halfway: b .5");
    checkf(c.f, 0.25, "filter is interpolated");
    checkf(c.t, 0.125, "transmit is interpolated");
    c = pattern_map_colour(&m, 0.95, p);
    check(c.g == 1 && c.b == 1, "above the last entry: the last colour");

    /* A pigment map: entry pigments evaluated at p. */
    Pigment a = {.kind = PIG_SOLID, .colour = {0.2, 0.4, 0.6, 0, 0}};
    Pigment b = pat(PAT_GRADIENT); /* default grey ramp: grey = x */
    const MapEntry pe[] = {{0.0, {0, 0, 0, 0, 0}, &a}, {1.0, {0, 0, 0, 0, 0}, &b}};
    BlendMap pm = {2, true, pe};
    c = pattern_map_colour(&pm, 0.25, v3(0.6, 0, 0));
    checkf(c.r, 0.75 * 0.2 + 0.25 * 0.6, "pigment map: .75 a + .25 grey(.6)");

    Pigment g = pat(PAT_GRADIENT);
    g.map = &m;
    Transform t;
    transform_scale(&t, v3(2, 2, 2));
    g.trans = &t;
    c = pattern_pigment_eval(&g, v3(0.4, 0, 0)); /* pattern space x = .2 */
    checkf(c.g, 0.5, "scaled gradient through the map");
}

static void test_noise(void)
{
    double lo = 1, hi = 0;
    unsigned x = 12345;
    for (int i = 0; i < 20000; i++) {
        x = x * 1103515245u + 12345u;
        double a = (x >> 8) / 65536.0 - 100.0;
        x = x * 1103515245u + 12345u;
        double b = (x >> 8) / 65536.0 - 100.0;
        double n = pattern_noise(v3(a, b, 0.37 * a - b));
        lo = fmin(lo, n);
        hi = fmax(hi, n);
    }
    check(lo >= 0.0 && hi <= 1.0, "noise stays in [0, 1]");
    check(lo < 0.3 && hi > 0.7, "noise spreads over most of [0, 1]");
    double n0 = pattern_noise(v3(0.3, 0.4, 0.5)), n1 = pattern_noise(v3(0.3 + 1e-6, 0.4, 0.5));
    check(fabs(n0 - n1) < 1e-4, "noise is continuous");
    check(pattern_noise(v3(0.3, 0.4, 0.5)) == n0, "noise is deterministic");
    Turbulence t = {{0, 0, 0}, 6, 0.5, 2.0};
    Vec3 d = pattern_turbulence(&t, v3(0.3, 0.4, 0.5));
    check(d.x == 0 && d.y == 0 && d.z == 0, "zero turbulence moves nothing");
    t.amount = v3(1, 0, 0);
    d = pattern_turbulence(&t, v3(0.3, 0.4, 0.5));
    check(d.y == 0 && d.z == 0 && d.x != 0, "turbulence <1,0,0> moves along x only");
}

static void test_atmos(void)
{
    Scene *s = scene_new();
    if (!s)
        exit(77);
    Fog f = {.type = 1, .distance = 10, .colour = {1, 0.5, 0, 0, 0}, .up = {0, 1, 0}};
    s->fogs = &f;
    s->n_fogs = 1;
    Ray r = {{0, 0, 0}, {0, 0, 1}};
    double tr = 0.0;
    Rgb c = atmos_fog(s, &r, 10.0, rgb(0.2, 0.4, 0.6), &tr);
    double a = exp(-1.0);
    checkf(c.r, a * 0.2 + (1 - a) * 1.0, "manual: exp(-d/D) C + (1 - exp(-d/D)) F (r)");
    checkf(c.b, a * 0.6, "manual fog formula (b)");
    /* transmit .9: at least 90 % of what lies behind shows. */
    f.colour.t = 0.9;
    tr = 1.0;
    c = atmos_fog(s, &r, 10.0, rgb(0.2, 0.4, 0.6), &tr);
    checkf(c.r, 0.9 * 0.2 + 0.1 * 1.0, "fog transmit .9 floor");
    checkf(tr, 0.9, "fog transmit passes the alpha background");
    /* Ground fog: density 1 below the offset (the manual). */
    f = (Fog){.type = 2, .distance = 10, .colour = {1, 1, 1, 0, 0}, .offset = 1, .alt = 2,
              .up = {0, 1, 0}};
    tr = 0.0;
    c = atmos_fog(s, &r, 10.0, rgb(0, 0, 0), &tr);
    checkf(c.r, 1.0 - a, "ground fog below the offset: constant density");
    Ray high = {{0, 3, 0}, {0, 0, 1}}; /* x = (3 - 1)/2 = 1: density .5 (measured) */
    c = atmos_fog(s, &high, 10.0, rgb(0, 0, 0), &tr);
    checkf(c.r, 1.0 - exp(-0.5), "ground fog at offset + alt: density .5");
    s->n_fogs = 0;
    s->fogs = NULL;

    /* Sky: one opaque layer replaces the background; a transmitting top
     * layer lets the lower one through. */
    Pigment blue = {.kind = PIG_SOLID, .colour = {0, 0, 1, 0, 0}};
    Pigment top = {.kind = PIG_SOLID, .colour = {1, 0.5, 0, 0.5, 0.2}};
    const Pigment *layers[2] = {&blue, &top};
    SkySphere sky = {layers, 2, NULL, {1, 1, 1}};
    s->sky = &sky;
    s->background = colour(0.2, 0.4, 0.6, 0, 0);
    c = atmos_background(s, v3(0, 0, 1), &tr);
    checkf(c.r, 0.3, "sky: .3 C of the top layer");
    checkf(c.b, 0.2, "sky: (.5 C + .2) of the blue layer beneath");
    checkf(tr, 0.0, "an opaque sky hides an alpha background");

    /* Fog turbulence, against pixels POV-Ray rendered (16-bit linear, a
     * black plane at distance 10 seen through a white fog of distance 10
     * from an orthographic camera at the origin): with turbulence
     * <0,0,1e-6>, octaves 1, turb_depth 1 the pixel was .618799 (no
     * turbulence: .632121); with <1,0,0> and turb_depth .7 the ray at
     * x = -1.5 had depth 6.3213, the floor (1 - 1/e) 10. */
    s->sky = NULL;
    f = (Fog){.type = 1, .distance = 10, .colour = {1, 1, 1, 0, 0}, .up = {0, 1, 0},
              .turb = {{0, 0, 1e-6}, 1, 0.5, 2.0}, .turb_depth = 1.0};
    s->fogs = &f;
    s->n_fogs = 1;
    tr = 1.0;
    c = atmos_fog(s, &r, 10.0, rgb(0, 0, 0), &tr);
    check(fabs(c.r - 0.618799) < 2e-5, "fog turbulence: POV-Ray's pixel .618799");
    f.turb = (Turbulence){{1, 0, 0}, 6, 0.5, 2.0};
    f.turb_depth = 0.7;
    Ray at = {{-1.5, 0, 0}, {0, 0, 1}};
    c = atmos_fog(s, &at, 10.0, rgb(0, 0, 0), &tr);
    check(fabs(c.r - (1.0 - exp(-0.63213))) < 2e-5, "fog turbulence: the depth's floor");
    scene_free(s);
}

/* The checker's cell rule as the manual states it, with libm: the cube
 * of floor(x) + floor(y) + floor(z), a coordinate within CHECKER_SNAP_REL
 * (1e-9) relative of an integer taken as on it. */
static int checker_ref(Vec3 p)
{
    const double c[3] = {p.x, p.y, p.z};
    double s = 0.0;
    for (int i = 0; i < 3; i++) {
        double r = nearbyint(c[i]);
        s += fabs(c[i] - r) <= 1e-9 * fmax(1.0, fabs(c[i])) ? r : floor(c[i]);
    }
    return fmod(fabs(s), 2.0) == 1.0;
}

/* pattern.c's checker takes no libm calls (floor, nearbyint and fmod done
 * inline): the same cells as checker_ref at seeded random points of every
 * size, at and next to integers and half-integers, and at huge values. */
static void test_checker(void)
{
    Pigment even = {.kind = PIG_SOLID, .colour = {0, 0, 0, 0, 0}};
    Pigment odd = {.kind = PIG_SOLID, .colour = {1, 1, 1, 0, 0}};
    Pigment ck = {.kind = PIG_CHECKER, .sub = {&even, &odd}};
    unsigned long long x = 12345;
    int bad = 0, n = 0;
    for (int i = 0; i < 200000; i++) {
        double c[3];
        for (int k = 0; k < 3; k++) {
            x = x * 6364136223846793005ull + 1442695040888963407ull;
            double u = (double)(x >> 11) / 9007199254740992.0; /* [0, 1) */
            double scale = ldexp(1.0, (int)(x >> 3 & 63) - 8); /* 2^-8 .. 2^55 */
            double v = (u - 0.5) * scale;
            /* Integers, half-integers, the doubles next to an integer, and
             * points about the snapping distance from one. */
            int kind = (int)(x >> 9 & 7);
            if (kind == 0)
                v = nearbyint(v);
            else if (kind == 1)
                v = nearbyint(v) + 0.5;
            else if (kind == 2)
                v = nextafter(nearbyint(v), INFINITY);
            else if (kind == 3)
                v = nextafter(nearbyint(v), -INFINITY);
            else if (kind == 4)
                v = nearbyint(v) + (u - 0.5) * 2e-9;
            c[k] = v;
        }
        Vec3 p = v3(c[0], c[1], c[2]);
        int want = checker_ref(p);
        int got = pattern_pigment_eval(&ck, p).r == 1.0;
        bad += got != want;
        n++;
    }
    const double special[] = {0.0, -0.0, 1e300, -1e300, 9007199254740993.0, -4503599627370497.0};
    for (int i = 0; i < 6; i++) {
        Vec3 p = v3(special[i], 0.5, -0.5);
        bad += (pattern_pigment_eval(&ck, p).r == 1.0) != checker_ref(p);
        n++;
    }
    if (bad)
        printf("  checker: %d of %d points in the other cell\n", bad, n);
    check(bad == 0, "checker cells as floor/nearbyint/fmod give them");
}

int main(void)
{
    test_patterns();
    test_checker();
    test_agate();
    test_maps();
    test_default_maps_opaque();
    test_noise();
    test_atmos();
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
