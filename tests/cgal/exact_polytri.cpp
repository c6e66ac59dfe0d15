// exact_polytri.cpp — tests stage (CGAL exact check): povtrace's triangle,
// smooth_triangle and polygon intersections against exact rational
// arithmetic (CGAL::Gmpq), over random and adversarial ray families, plus
// the watertightness of triangle fans.
//
// Exactness.  Every input (vertex, ray origin and direction) is a double,
// hence a rational.  For a triangle the exact answer is Möller–Trumbore
// evaluated in rationals: det = e1.(d x e2), barycentric weights u, v and
// the parameter t are exact quotients, so "hit or miss" (u, v >= 0,
// u + v <= 1, t > 0) is decided exactly.  For a polygon the hit point on the
// exact plane through its first three points is exact, and the even-odd
// crossing rule is applied exactly in the projection that drops the
// dominant axis of the exact normal.
//
// The epsilon band (a disagreement there is not counted as a missed or a
// false hit, but reported in the "band" column):
//  - BAND_EDGE: the exact hit point lies within BAND_EDGE * L / |cos| of an
//    edge line, L = the largest |vertex - origin| coordinate and cos the
//    cosine between ray and plane normal.  povtrace works on the vertices
//    translated to the ray origin and sheared (a few roundings, each of
//    relative size 2^-53 of L), which moves the edges by ~L ulps across the
//    ray, and a factor 1/|cos| along the plane.  64 ulps cover the ~5
//    roundings with a wide margin.
//  - BAND_PAR: 0 < |cos| <= BAND_PAR: a ray almost in the plane; the sign
//    of the plane crossing is rounding noise.  An exactly parallel ray is
//    decided (it must miss) and checked.
//  - BAND_T0: the exact t lies within BAND_T0 * L / |d| of t = 0 (the
//    ray starts on the surface): t may round to either side of tmin = 0.
// Outside the band missed and false hits must be 0.  The relative error of
// t, |dt|/t, must stay below 1e-9 for hits outside the band of grazing
// rays; it is reported for every family.  It is not applied to the grazing
// families (|cos| down to 1e-9): there t is conditioned as 1/|cos|, and
// for a polygon the exact reference plane (through its first three
// rounded points) and povtrace's (Newell's, through all of them) differ by
// a tilt of the points' rounding, which a grazing ray amplifies.
#include <CGAL/Gmpq.h>

#include <cmath>
#include <cstdio>
#include <vector>

extern "C" {
#include "math/matrix.h"
#include "scene/arena.h"
}
#include "scene/scene.h"
extern "C" {
#include "shapes/polytri.h"
}

typedef CGAL::Gmpq Q;

static const double EPS = 2.220446049250313e-16; // 2^-52
static const double BAND_EDGE = 64 * EPS;
static const double BAND_PAR = 64 * EPS;
static const double BAND_T0 = 1024 * EPS;
static const double DT_BOUND = 1e-9;

struct QV {
    Q x, y, z;
};
static QV qv(Vec3 a) { return {Q(a.x), Q(a.y), Q(a.z)}; }
static QV sub(const QV &a, const QV &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
static Q dot(const QV &a, const QV &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static QV cross(const QV &a, const QV &b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static double dbl(const Q &q) { return CGAL::to_double(q); }
static Vec3 vd(const QV &a) { return v3(dbl(a.x), dbl(a.y), dbl(a.z)); }

// xorshift64 with a fixed seed: failures can be replayed.
static unsigned long long rng = 0x9E3779B97F4A7C15ULL;
static double urand()
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}
static double srand1() { return 2 * urand() - 1; }
static Vec3 rvec() { return v3(srand1(), srand1(), srand1()); }

struct Stats {
    const char *name;
    long rays = 0, hits = 0, missed = 0, falsehit = 0, band = 0, band_agree = 0;
    double max_dt = 0, max_nerr = 0;
    bool check_dt = true;
};

// Distance (as double) from point h to the line through a, b.
static double line_dist(Vec3 h, Vec3 a, Vec3 b)
{
    Vec3 e = v3_sub(b, a), w = v3_sub(h, a);
    double l = v3_len(e);
    return l > 0 ? v3_len(v3_cross(e, w)) / l : v3_len(w);
}

// Exact triangle answer.  Returns hit; fills t (double of the exact t),
// weights (of p0, p1, p2) and band.
struct Exact {
    bool hit, band;
    double t;
    double w[3];
};

static Exact exact_triangle(const Vec3 p[3], Vec3 o, Vec3 d)
{
    Exact ex = {false, false, 0, {0, 0, 0}};
    QV P0 = qv(p[0]), E1 = sub(qv(p[1]), P0), E2 = sub(qv(p[2]), P0), D = qv(d), O = qv(o);
    QV N = cross(E1, E2);
    QV Pv = cross(D, E2);
    Q det = dot(E1, Pv);
    double nl = v3_len(vd(N)), dl = v3_len(d);
    double cosv = nl > 0 && dl > 0 ? fabs(dbl(dot(N, D))) / (nl * dl) : 0;
    double L = 0;
    for (int i = 0; i < 3; i++) {
        Vec3 q = v3_sub(p[i], o);
        L = fmax(L, fmax(fabs(q.x), fmax(fabs(q.y), fabs(q.z))));
    }
    // An exactly parallel ray (det = -d.N = 0) is decided: it must miss.
    if (det == 0)
        return ex;
    if (cosv <= BAND_PAR)
        ex.band = true;
    QV T = sub(O, P0);
    Q u = dot(T, Pv) / det;
    QV Qc = cross(T, E1);
    Q v = dot(D, Qc) / det;
    Q t = dot(E2, Qc) / det;
    ex.t = dbl(t);
    ex.w[1] = dbl(u);
    ex.w[2] = dbl(v);
    ex.w[0] = dbl(Q(1) - u - v);
    ex.hit = u >= 0 && v >= 0 && u + v <= 1 && t > 0;
    if (fabs(ex.t) * dl <= BAND_T0 * L)
        ex.band = true;
    // Near an edge of the triangle (only matters when the point is near it).
    Vec3 h = v3_madd(o, d, ex.t);
    double m = BAND_EDGE * L / fmax(cosv, 1e-300);
    for (int i = 0; i < 3; i++)
        if (line_dist(h, p[i], p[(i + 1) % 3]) <= m)
            ex.band = true;
    return ex;
}

static void record(Stats &s, const Exact &ex, int got, double t_got, double nerr)
{
    s.rays++;
    bool ok = (got > 0) == ex.hit;
    if (ex.band) {
        s.band++;
        s.band_agree += ok;
        return;
    }
    if (!ok) {
        if (ex.hit)
            s.missed++;
        else
            s.falsehit++;
        return;
    }
    if (ex.hit) {
        s.hits++;
        double dt = fabs(t_got - ex.t) / fabs(ex.t);
        if (dt > s.max_dt)
            s.max_dt = dt;
        if (nerr > s.max_nerr)
            s.max_nerr = nerr;
    }
}

static int first_hit(const Object *ob, Vec3 o, Vec3 d, Hit *h)
{
    Hit buf[4];
    HitList hl;
    hitlist_init(&hl, buf, 4);
    Ray r = {o, d};
    int n = object_intersect(ob, &r, 0, 1e300, &hl);
    if (n)
        *h = hl.hits[0];
    hitlist_free(&hl);
    return n;
}

// Angle (radians) between two directions, sign ignored.
static double angle(Vec3 a, Vec3 b)
{
    a = v3_norm(a);
    b = v3_norm(b);
    double c = fabs(v3_dot(a, b));
    double s = v3_len(v3_cross(a, b));
    return atan2(s, c);
}

enum Family { F_RANDOM, F_GRAZING, F_EDGE, F_VERTEX, F_PARALLEL, F_FAR, F_TINY, F_HUGE, F_SMOOTH };

static void run_triangles(Arena *ar, Family f, Stats &s, int n)
{
    for (int k = 0; k < n; k++) {
        double scale = 1, off = 0;
        if (f == F_TINY)
            scale = pow(10, -6 - 6 * urand());
        if (f == F_HUGE)
            scale = pow(10, 6 + 6 * urand());
        Vec3 c0 = v3_scale(rvec(), 3);
        if (f == F_FAR)
            off = pow(10, 6 + 6 * urand());
        Vec3 p[3];
        for (int i = 0; i < 3; i++)
            p[i] = v3_scale(v3_add(c0, rvec()), scale);
        if (f == F_PARALLEL)
            for (int i = 0; i < 3; i++)
                p[i].z = 0.5 * scale; // plane z = const
        // Target point from (possibly out-of-range) weights.
        double a = urand() * 1.4 - 0.2, b = urand() * 1.4 - 0.2;
        if (f == F_EDGE) {
            a = urand();
            b = 1 - a; // on edge p1 p2 (up to rounding)
            if (k % 3 == 1)
                b = 0;
            if (k % 3 == 2)
                a = 0;
        }
        if (f == F_VERTEX) {
            a = (k % 3 == 1);
            b = (k % 3 == 2);
        }
        Vec3 tgt = v3_add(p[0], v3_add(v3_scale(v3_sub(p[1], p[0]), a),
                                       v3_scale(v3_sub(p[2], p[0]), b)));
        Vec3 o = v3_scale(v3_add(c0, v3_scale(rvec(), 6)), scale);
        if (f == F_FAR)
            o = v3_add(tgt, v3_scale(v3_norm(rvec()), off));
        Vec3 d = v3_sub(tgt, o);
        if (f == F_GRAZING) {
            // Direction in the plane plus a small normal component.
            Vec3 nn = v3_norm(v3_cross(v3_sub(p[1], p[0]), v3_sub(p[2], p[0])));
            Vec3 in = v3_norm(v3_sub(v3_sub(p[1], p[0]), v3_scale(nn, 0)));
            double c = pow(10, -3 - 6 * urand());
            d = v3_add(in, v3_scale(nn, c));
            o = v3_madd(tgt, d, -(1 + 5 * urand()));
        }
        if (f == F_PARALLEL) {
            d = v3(srand1(), srand1(), 0); // exactly in the plane's direction
            o = v3(tgt.x, tgt.y, k % 2 ? 0.5 * scale : 0.7 * scale);
            o = v3_madd(o, d, -2);
        }
        Object *ob;
        Vec3 vn[3];
        if (f == F_SMOOTH) {
            for (int i = 0; i < 3; i++)
                vn[i] = v3_norm(rvec());
            ob = smooth_triangle_new(ar, p[0], vn[0], p[1], vn[1], p[2], vn[2]);
            // Keep the blend away from zero (a random set can cancel).
            Vec3 sum = v3_add(vn[0], v3_add(vn[1], vn[2]));
            if (v3_len(sum) < 0.5) {
                k--;
                continue;
            }
        } else {
            ob = triangle_new(ar, p[0], p[1], p[2]);
        }
        Exact ex = exact_triangle(p, o, d);
        Hit h;
        int got = first_hit(ob, o, d, &h);
        double nerr = 0;
        if (got && ex.hit) {
            Vec3 hp = v3_madd(o, d, h.t);
            Vec3 n = object_normal(&h, hp), want;
            if (f == F_SMOOTH) {
                Triangle *tr = (Triangle *)ob;
                want = v3_add(v3_scale(tr->vn[0], ex.w[0]),
                              v3_add(v3_scale(tr->vn[1], ex.w[1]), v3_scale(tr->vn[2], ex.w[2])));
            } else {
                want = vd(cross(sub(qv(p[1]), qv(p[0])), sub(qv(p[2]), qv(p[0]))));
            }
            nerr = angle(n, want);
        }
        record(s, ex, got, got ? h.t : 0, nerr);
    }
}

// Watertightness: a fan of K triangles around c (planar, or a pyramid seen
// from below its open base), rays aimed at shared edges and at c; counts
// rays that hit none of the triangles.  Offset/scale families included.
static long fan_slips(Arena *ar, double lift, double scale, double off, int rays)
{
    enum { K = 9 };
    Vec3 c = v3(off + 0.1 * scale, off - 0.3 * scale, off + lift * scale), rim[K];
    Object *fan[K];
    for (int i = 0; i < K; i++) {
        double ang = 2 * M_PI * i / K + 0.2 * urand();
        rim[i] = v3(off + scale * (0.1 + 1.5 * cos(ang)), off + scale * (-0.3 + 1.2 * sin(ang)),
                    off);
    }
    for (int i = 0; i < K; i++)
        fan[i] = triangle_new(ar, c, rim[i], rim[(i + 1) % K]);
    long slips = 0;
    for (int r = 0; r < rays; r++) {
        int e = r % K;
        double s = r % 40 == 0 ? 0 : urand();
        Vec3 p = v3_add(c, v3_scale(v3_sub(rim[e], c), s));
        Vec3 o;
        if (lift == 0) {
            o = v3(off + scale * 6 * srand1(), off + scale * 6 * srand1(),
                   off + scale * (1 + 5 * urand()) * (r & 1 ? 1 : -1));
        } else {
            o = v3(off + scale * (0.1 + 0.5 * srand1()), off + scale * (-0.3 + 0.5 * srand1()),
                   off - scale * (1 + 5 * urand()));
        }
        Vec3 d = v3_sub(p, o);
        int tot = 0;
        Hit h;
        for (int i = 0; i < K; i++)
            tot += first_hit(fan[i], o, d, &h);
        slips += tot == 0;
    }
    return slips;
}

// ---- polygons ---------------------------------------------------------------

// Exact even-odd test of point h (exact) against the polygon's edges in the
// projection dropping axis `drop`, half-open rule as povtrace's.
static bool exact_in_poly(const std::vector<QV> &pts, const std::vector<int> &ea,
                          const std::vector<int> &eb, const QV &h, int drop)
{
    auto X = [drop](const QV &p) { return drop == 0 ? p.y : p.x; };
    auto Y = [drop](const QV &p) { return drop == 2 ? p.y : p.z; };
    bool in = false;
    Q hx = X(h), hy = Y(h);
    for (size_t i = 0; i < ea.size(); i++) {
        const QV &a = pts[ea[i]], &b = pts[eb[i]];
        Q y0 = Y(a), y1 = Y(b);
        if ((y0 <= hy) == (y1 <= hy))
            continue;
        Q xc = X(a) + (hy - y0) * (X(b) - X(a)) / (y1 - y0);
        if (hx < xc)
            in = !in;
    }
    return in;
}

static void run_polygons(Arena *ar, Stats &s, int n, bool grazing)
{
    for (int k = 0; k < n; k++) {
        // A star-shaped outer ring of m points and an inner square hole, in
        // 2-D, placed in a random plane by two random in-plane axes.
        int m = 5 + (int)(urand() * 6);
        std::vector<Vec3> pts2;
        for (int i = 0; i < m; i++) {
            double ang = 2 * M_PI * i / m, r = 0.6 + 0.8 * urand();
            pts2.push_back(v3(r * cos(ang), r * sin(ang), 0));
        }
        pts2.push_back(pts2[0]);
        double hs = 0.25;
        Vec3 hole[4] = {v3(-hs, -hs, 0), v3(hs, -hs, 0), v3(hs, hs, 0), v3(-hs, hs, 0)};
        for (int i = 0; i < 4; i++)
            pts2.push_back(hole[i]);
        pts2.push_back(hole[0]);
        // Plane: axes from a random rotation, exactly representable origin.
        Transform rot;
        transform_rotate(&rot, v3(360 * urand(), 360 * urand(), 360 * urand()));
        Vec3 c0 = v3_scale(rvec(), 3);
        std::vector<Vec3> pts;
        for (Vec3 q : pts2)
            pts.push_back(v3_add(c0, matrix_dir(&rot.fwd, q)));
        PolygonStatus st;
        bool unclosed;
        Object *ob = polygon_new(ar, pts.data(), (int)pts.size(), &st, &unclosed);
        if (!ob || st != POLYGON_OK) {
            k--; // rounding put a point off the plane by > 2e-10: not this test
            continue;
        }
        // Exact plane through the first three points; edges as povtrace's.
        std::vector<QV> qp;
        for (Vec3 q : pts)
            qp.push_back(qv(q));
        QV N = cross(sub(qp[1], qp[0]), sub(qp[2], qp[0]));
        Vec3 nd = vd(N);
        int drop = fabs(nd.x) > fabs(nd.y) ? (fabs(nd.x) > fabs(nd.z) ? 0 : 2)
                                           : (fabs(nd.y) > fabs(nd.z) ? 1 : 2);
        std::vector<int> ea, eb;
        int start = 0;
        for (size_t i = 1; i < pts.size(); i++) {
            if ((int)i - 1 < start)
                continue;
            ea.push_back((int)i - 1);
            eb.push_back((int)i);
            if (pts[i].x == pts[start].x && pts[i].y == pts[start].y && pts[i].z == pts[start].z)
                start = (int)i + 1;
        }
        // Ray aimed at a random point of the plane region.
        Vec3 tgt2 = v3(srand1() * 1.6, srand1() * 1.6, 0);
        Vec3 tgt = v3_add(c0, matrix_dir(&rot.fwd, tgt2));
        Vec3 o = v3_add(c0, v3_scale(rvec(), 6));
        Vec3 d = v3_sub(tgt, o);
        if (grazing) {
            Vec3 nn = v3_norm(nd), in = v3_norm(matrix_dir(&rot.fwd, v3(1, 0.3, 0)));
            d = v3_add(in, v3_scale(nn, pow(10, -3 - 6 * urand())));
            o = v3_madd(tgt, d, -(1 + 5 * urand()));
        }
        QV O = qv(o), D = qv(d);
        Q den = dot(N, D);
        Exact ex = {false, false, 0, {0, 0, 0}};
        double L = 0;
        for (Vec3 q : pts) {
            Vec3 w = v3_sub(q, o);
            L = fmax(L, fmax(fabs(w.x), fmax(fabs(w.y), fabs(w.z))));
        }
        double cosv = fabs(dbl(den)) / (v3_len(nd) * v3_len(d));
        if (cosv <= BAND_PAR)
            ex.band = true;
        if (den != 0) {
            Q t = dot(N, sub(qp[0], O)) / den;
            ex.t = dbl(t);
            QV H = {O.x + D.x * t, O.y + D.y * t, O.z + D.z * t};
            ex.hit = t > 0 && exact_in_poly(qp, ea, eb, H, drop);
            Vec3 h = vd(H);
            double mband = BAND_EDGE * L / fmax(cosv, 1e-300);
            for (size_t i = 0; i < ea.size(); i++)
                if (line_dist(h, pts[ea[i]], pts[eb[i]]) <= mband)
                    ex.band = true;
            if (fabs(ex.t) * v3_len(d) <= BAND_T0 * L)
                ex.band = true;
        }
        Hit h;
        int got = first_hit(ob, o, d, &h);
        double nerr = 0;
        if (got && ex.hit)
            nerr = angle(object_normal(&h, v3_madd(o, d, h.t)), nd);
        record(s, ex, got, got ? h.t : 0, nerr);
    }
}

int main()
{
    Arena ar;
    arena_init(&ar);
    std::vector<Stats> all;
    struct { const char *name; Family f; int n; bool dt; } fams[] = {
        {"tri random", F_RANDOM, 40000, true},   {"tri grazing", F_GRAZING, 10000, false},
        {"tri edge", F_EDGE, 10000, true},       {"tri vertex", F_VERTEX, 6000, true},
        {"tri parallel", F_PARALLEL, 4000, true}, {"tri far", F_FAR, 10000, true},
        {"tri tiny", F_TINY, 10000, true},       {"tri huge", F_HUGE, 10000, true},
        {"smooth random", F_SMOOTH, 10000, true},
    };
    for (auto &fm : fams) {
        Stats s;
        s.name = fm.name;
        s.check_dt = fm.dt;
        run_triangles(&ar, fm.f, s, fm.n);
        all.push_back(s);
    }
    {
        Stats s;
        s.name = "poly random";
        run_polygons(&ar, s, 20000, false);
        all.push_back(s);
        Stats g;
        g.name = "poly grazing";
        g.check_dt = false;
        run_polygons(&ar, g, 5000, true);
        all.push_back(g);
    }
    int fail = 0;
    long total = 0;
    printf("%-14s %7s %7s %6s %6s %6s %6s %10s %10s\n", "family", "rays", "hits", "missed",
           "false", "band", "b_agr", "max|dt|/t", "max nerr");
    for (auto &s : all) {
        total += s.rays;
        printf("%-14s %7ld %7ld %6ld %6ld %6ld %6ld %10.3g %10.3g\n", s.name, s.rays, s.hits,
               s.missed, s.falsehit, s.band, s.band_agree, s.max_dt, s.max_nerr);
        if (s.missed || s.falsehit)
            fail = 1;
        if (s.check_dt && s.max_dt > DT_BOUND)
            fail = 1;
        if (s.max_nerr > 1e-9)
            fail = 1;
    }
    // Watertightness.
    struct { const char *name; double lift, scale, off; } fans[] = {
        {"fan planar", 0, 1, 0},       {"fan pyramid", 0.8, 1, 0},
        {"fan far 1e6", 0, 1, 1e6},    {"fan tiny 1e-9", 0.8, 1e-9, 0},
        {"fan huge 1e9", 0.8, 1e9, 0}, {"fan far+small", 0.8, 1e-3, 1e4},
    };
    for (auto &fn : fans) {
        int rays = 10000;
        long sl = fan_slips(&ar, fn.lift, fn.scale, fn.off, rays);
        total += rays;
        printf("%-14s %7d rays at shared edges/vertex: %ld slipped through\n", fn.name, rays, sl);
        if (sl)
            fail = 1;
    }
    printf("exact_polytri: %ld rays; %s\n", total, fail ? "FAIL" : "all within bounds");
    arena_free(&ar);
    return fail;
}
