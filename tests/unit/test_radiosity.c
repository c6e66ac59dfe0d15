/* test_radiosity.c — tests of radiosity (src/render/radiosity.c): the
 * sample directions are cosine-weighted (their moments and the share of
 * them within a cone, from the cosine density p(theta) = cos / pi), Ward's
 * reuse weight on hand-computed cases, the pretrace steps, and whole
 * renders whose value follows from the definition (a plane under a uniform
 * sky receives exactly the sky; the same scene with 1 and 2 threads gives
 * the same pixels). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "povtrace.h"
#include "render/radiosity.h"

#include "check.h"

static void test_directions(int n)
{
    char what[128];
    double mz = 0.0, mx = 0.0, my = 0.0;
    int unit = 1, up = 1, cone60 = 0;
    int bins[10] = {0};
    for (int i = 0; i < n; i++) {
        Vec3 d = radiosity_direction(i, n);
        unit &= fabs(v3_len(d) - 1.0) < 1e-12;
        up &= d.z > 0.0;
        mx += d.x;
        my += d.y;
        mz += d.z;
        cone60 += d.z > 0.5;
        /* Under the cosine density, cos^2(theta) is uniform on [0, 1]. */
        int b = (int)(d.z * d.z * 10.0);
        bins[b > 9 ? 9 : b]++;
    }
    mx /= n;
    my /= n;
    mz /= n;
    snprintf(what, sizeof what, "n=%d: directions unit length", n);
    check(unit, what);
    snprintf(what, sizeof what, "n=%d: directions in the upper hemisphere", n);
    check(up, what);
    /* E[cos theta] = integral of cos^2 / pi over the hemisphere = 2/3. */
    snprintf(what, sizeof what, "n=%d: mean cosine %.5f is 2/3", n, mz);
    check(fabs(mz - 2.0 / 3.0) < 0.5 / n + 1e-3, what);
    snprintf(what, sizeof what, "n=%d: mean x %.4f, y %.4f near 0", n, mx, my);
    check(fabs(mx) < 0.02 && fabs(my) < 0.02, what);
    /* P(theta < 60 deg) = sin^2(60 deg) = 3/4. */
    snprintf(what, sizeof what, "n=%d: %d of them within 60 degrees (3/4)", n, cone60);
    check(abs(cone60 - (3 * n + 2) / 4) <= 1, what);
    for (int b = 0; b < 10; b++) {
        snprintf(what, sizeof what, "n=%d: cos^2 bin %d holds %d (n/10)", n, b, bins[b]);
        check(abs(bins[b] * 10 - n) <= 10, what);
    }
}

static int close_to(double a, double b) { return fabs(a - b) < 1e-9; }

static void test_weights(void)
{
    RadEntry e = {.p = v3(0, 0, 0), .n = v3(0, 0, 1), .e = rgb(1, 1, 1), .r = 1.0};
    Vec3 up = v3(0, 0, 1);
    /* eps = dist / r + sqrt(1 - n.n'), w = 1/eps - 1/a. */
    check(close_to(radiosity_weight(&e, v3(0.25, 0, 0), up, 0.5), 2.0), "in-plane 0.25: w 2");
    check(close_to(radiosity_weight(&e, v3(0, 0.1, 0), up, 0.5), 8.0), "in-plane 0.1: w 8");
    check(radiosity_weight(&e, v3(0.5, 0, 0), up, 0.5) == 0.0, "at the bound: w 0");
    check(radiosity_weight(&e, v3(0.7, 0, 0), up, 0.5) == 0.0, "beyond the bound: w 0");
    e.r = 2.0;
    check(close_to(radiosity_weight(&e, v3(0.5, 0, 0), up, 0.5), 2.0), "radius 2: 0.5 away w 2");
    e.r = 1.0;
    /* 1 - cos = 0.04: eps 0.2 at the entry's own position. */
    Vec3 tilt = v3(sqrt(1.0 - 0.96 * 0.96), 0, 0.96);
    check(close_to(radiosity_weight(&e, v3(0, 0, 0), tilt, 0.5), 3.0), "tilted normal: w 3");
    check(radiosity_weight(&e, v3(0, 0, 0), v3(0, 0, -1), 0.5) == 0.0, "opposite normal: w 0");
    /* Ward's in-front test: the entry 0.1 above p (in front of it) is
     * rejected, 0.1 below it (behind) kept. */
    check(radiosity_weight(&e, v3(0, 0, -0.1), up, 0.5) == 0.0, "entry in front: w 0");
    check(close_to(radiosity_weight(&e, v3(0, 0, 0.1), up, 0.5), 8.0), "entry behind: w 8");
    check(radiosity_weight(&e, v3(0, 0, 0), up, 0.5) > 1e5, "at the entry: very large w");
}

static void test_steps(void)
{
    Radiosity r = {.pretrace_start = 0.08, .pretrace_end = 0.01};
    double s[32];
    int k = radiosity_pretrace_steps(&r, 320, s, 32);
    check(k == 4 && close_to(s[0], 25.6) && close_to(s[3], 3.2), "0.08..0.01 at 320: 4 steps");
    r.pretrace_end = 0.02;
    k = radiosity_pretrace_steps(&r, 320, s, 32);
    check(k == 3 && close_to(s[2], 6.4), "0.08..0.02 at 320: 3 steps");
    r.pretrace_end = 0.08;
    check(radiosity_pretrace_steps(&r, 320, s, 32) == 1, "start = end: 1 step");
    r.pretrace_start = 1.0;
    r.pretrace_end = 0.0001;
    k = radiosity_pretrace_steps(&r, 8, s, 32);
    check(k == 4 && s[3] == 1.0, "steps stop at one pixel");
}

/* Render `src` at w x h with nt threads into a new buffer. */
static float *render(const char *src, int w, int h, int nt)
{
    PtOptions o;
    pt_options_default(&o);
    o.width = w;
    o.height = h;
    o.threads = nt;
    PtScene *ps;
    PtError err;
    if (pt_parse_string(src, strlen(src), "test.pov", &o, &ps, &err) != PT_OK) {
        printf("parse: %s\n", err.text);
        return NULL;
    }
    float *buf = malloc((size_t)w * h * 4 * sizeof *buf);
    PtStats st;
    if (!buf || pt_render(ps, &o, buf, &st, &err) != PT_OK) {
        printf("render: %s\n", err.text);
        free(buf);
        buf = NULL;
    }
    pt_scene_free(ps);
    return buf;
}

static void test_renders(void)
{
    /* A plane under a sky of rgb 1, no light: every sample ray sees 1, so
     * the plane shows diffuse * pigment = .8 * .5 = .4, its ambient .3
     * unused (radiosity replaces it). */
    const char *sky = "#version 3.7; global_settings { assumed_gamma 1 radiosity { count 50 "
                      "recursion_limit 1 } } camera { location <0,3,-3> look_at 0 } "
                      "sky_sphere { pigment { rgb 1 } } "
                      "plane { y, 0 pigment { rgb .5 } finish { ambient .3 diffuse .8 } }";
    float *a = render(sky, 24, 18, 1);
    check(a != NULL, "uniform sky renders");
    if (a) {
        int ok = 1;
        for (int i = 0; i < 24 * 18; i++)
            ok &= fabs(a[4 * i] - 0.4) < 1e-6 && fabs(a[4 * i + 2] - 0.4) < 1e-6;
        check(ok, "uniform sky: every pixel .4");
    }
    free(a);
    /* A room with a light, two bounces: 1 and 2 threads agree exactly. */
    const char *room = "#version 3.7; global_settings { assumed_gamma 1 radiosity { count 40 "
                       "recursion_limit 2 pretrace_end .04 } } "
                       "camera { location <0,1,-2> look_at <0,1,0> } "
                       "light_source { <0.5,1.8,-1> rgb 1 } "
                       "box { <-2,0,-3>, <2,2,2> inverse pigment { rgb .8 } } "
                       "sphere { <0.3,0.5,0>, 0.5 pigment { rgb <1,.2,.2> } }";
    float *b1 = render(room, 40, 30, 1), *b2 = render(room, 40, 30, 2);
    check(b1 && b2, "room renders");
    if (b1 && b2)
        check(memcmp(b1, b2, 40 * 30 * 4 * sizeof *b1) == 0, "room: 1 and 2 threads agree");
    free(b1);
    free(b2);
}

int main(void)
{
    test_directions(35);
    test_directions(200);
    test_directions(1600);
    test_weights();
    test_steps();
    test_renders();
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
