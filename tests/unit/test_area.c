/* test_area.c — tests of area-light sampling (src/render/area.c): sample
 * positions, the weight each grid sample gets in POV-Ray's block recursion
 * (the expected weights are the steps measured in POV-Ray 3.7's penumbrae:
 * 3x1 1/4 1/2 1/4, 4x1 1/4 each, 6x1 1/8 1/4 1/8 1/8 1/4 1/8, 3x3 corners
 * 1/16 edges 1/8 centre 1/4), how many samples adaptive sampling takes, and
 * its 0.1 split threshold. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/render.h"

#include "check.h"

static int close_to(double a, double b) { return fabs(a - b) < 1e-12; }

/* Sampler: 1 at sample (want_u, want_v), 0 elsewhere; counts its calls. */
typedef struct Probe { int want_u, want_v, calls; double level; } Probe;

static Rgb probe_one(void *data, int u, int v)
{
    Probe *p = data;
    p->calls++;
    double x = u == p->want_u && v == p->want_v ? 1.0 : 0.0;
    return rgb(x, x, x);
}

/* Sampler: `level` where u < 1 (a shadow edge after the first column). */
static Rgb probe_edge(void *data, int u, int v)
{
    Probe *p = data;
    (void)v;
    p->calls++;
    double x = u < 1 ? 0.0 : p->level;
    return rgb(x, x, x);
}

static double weight(int n1, int n2, int adaptive, int u, int v)
{
    Probe p = {u, v, 0, 0};
    return render_area_combine(n1, n2, adaptive, probe_one, &p).r;
}

static void test_weights(void)
{
    const double w3[] = {0.25, 0.5, 0.25}, w4[] = {0.25, 0.25, 0.25, 0.25};
    const double w6[] = {0.125, 0.25, 0.125, 0.125, 0.25, 0.125};
    for (int u = 0; u < 3; u++)
        check(close_to(weight(3, 1, LIGHT_AREA_FULL, u, 0), w3[u]), "3x1 weights");
    for (int u = 0; u < 4; u++) {
        check(close_to(weight(4, 1, LIGHT_AREA_FULL, u, 0), w4[u]), "4x1 weights");
        check(close_to(weight(1, 4, LIGHT_AREA_FULL, 0, u), w4[u]), "1x4 weights");
    }
    for (int u = 0; u < 6; u++)
        check(close_to(weight(6, 1, LIGHT_AREA_FULL, u, 0), w6[u]), "6x1 weights");
    check(close_to(weight(3, 3, LIGHT_AREA_FULL, 0, 0), 1.0 / 16), "3x3 corner weight");
    check(close_to(weight(3, 3, LIGHT_AREA_FULL, 1, 0), 1.0 / 8), "3x3 edge weight");
    check(close_to(weight(3, 3, LIGHT_AREA_FULL, 1, 1), 1.0 / 4), "3x3 centre weight");
    /* The weights of every grid sum to 1. */
    for (int n1 = 1; n1 <= 9; n1++)
        for (int n2 = 1; n2 <= 9; n2++) {
            double s = 0;
            for (int u = 0; u < n1; u++)
                for (int v = 0; v < n2; v++)
                    s += weight(n1, n2, LIGHT_AREA_FULL, u, v);
            check(fabs(s - 1.0) < 1e-12, "grid weights sum to 1");
        }
}

static void test_adaptive(void)
{
    /* Every sample once on a full 5x5 grid; corners only with adaptive 0
     * and equal samples; 9 with adaptive 1 (manual: 4, 9, 25 rays). */
    Probe p = {-1, -1, 0, 0};
    render_area_combine(5, 5, LIGHT_AREA_FULL, probe_one, &p);
    check(p.calls == 25, "full 5x5 grid: 25 samples");
    p.calls = 0;
    render_area_combine(5, 5, 0, probe_one, &p);
    check(p.calls == 4, "adaptive 0, uniform light: 4 samples");
    p.calls = 0;
    render_area_combine(5, 5, 1, probe_one, &p);
    check(p.calls == 9, "adaptive 1, uniform light: 9 samples");
    p.calls = 0;
    render_area_combine(9, 9, 2, probe_one, &p);
    check(p.calls == 25, "adaptive 2, uniform light: 25 samples");
    /* An edge between columns 0 and 1: adaptive 0 splits where corners
     * differ by more than 0.1 in r + g + b, so rgb 0.04 (0.12) splits and
     * rgb 0.03 (0.09) does not. */
    Probe e = {0, 0, 0, 0.04};
    Rgb c = render_area_combine(9, 9, 0, probe_edge, &e);
    check(e.calls > 4 && close_to(c.r, 0.04 * (1.0 - 1.0 / 16)), "0.12 apart: split to the edge");
    e.calls = 0;
    e.level = 0.03;
    c = render_area_combine(9, 9, 0, probe_edge, &e);
    check(e.calls == 4 && close_to(c.r, 0.015), "0.09 apart: corners only");
}

static void test_positions(void)
{
    Light l;
    memset(&l, 0, sizeof l);
    l.pos = v3(1, 2, 3);
    l.area_n1 = 3;
    l.area_n2 = 1;
    Vec3 a1 = v3(4, 0, 0), a2 = v3(0, 0, 2);
    Vec3 q = render_area_sample_pos(&l, a1, a2, 0, 0);
    check(close_to(q.x, -1) && close_to(q.y, 2) && close_to(q.z, 3), "first sample on the edge");
    q = render_area_sample_pos(&l, a1, a2, 2, 0);
    check(close_to(q.x, 3) && close_to(q.z, 3), "last sample on the edge; n2 = 1: centre line");
    l.area_n2 = 5;
    q = render_area_sample_pos(&l, a1, a2, 1, 4);
    check(close_to(q.x, 1) && close_to(q.z, 4), "middle u, last v");
    q = render_area_sample_pos(&l, a1, a2, 0.5, 2);
    check(close_to(q.x, 0) && close_to(q.z, 3), "fractional (jittered) index");
}

int main(void)
{
    test_weights();
    test_adaptive();
    test_positions();
    printf("%d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
