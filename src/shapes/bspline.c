/* bspline.c — shapes stage: bspline_patch (povtrace extension), a
 * tensor-product B-spline surface of degree 1 to 3 in each direction over
 * arbitrary non-decreasing knot vectors (clamped or not; the domain is
 * [k[deg], k[n]] for n control points).
 *
 * Bezier extraction: on a knot span [a, b] the surface is a polynomial
 * patch whose Bezier control points are blossom values f(a..a, b..b),
 * computed by de Boor's algorithm with the blossom's arguments taken one
 * per level (first along u for each needed column, then along v).  Each
 * piece is then degree-elevated to bicubic and handed to the bicubic
 * machinery: exact intersection (bicubic_exact.c) or POV-Ray-style
 * tessellation.  Hit.face is piece index * per + (0 for an exact hit, else
 * the piece's triangle + 1); Hit.u, Hit.v the piece's own parameters (the
 * knot parameters are pu/pv interpolated by them). */
#include "shapes/bspline.h"

#include <stdint.h>

#include "scene/arena.h"

/* The blossom of a curve of degree deg on knots k, evaluated on span s
 * (k[s] < k[s+1]) at the deg arguments t[]; p points at the span's first
 * control point (number s - deg), the next ones `stride` apart. */
static Vec3 blossom(const Vec3 *p, int stride, const double *k, int deg, int s, const double *t)
{
    Vec3 d[BSPLINE_MAX_DEGREE + 1];
    for (int j = 0; j <= deg; j++)
        d[j] = p[j * stride];
    for (int r = 1; r <= deg; r++)
        for (int j = deg; j >= r; j--) {
            int i = s - deg + j;
            double a = (t[r - 1] - k[i]) / (k[i + deg + 1 - r] - k[i]);
            d[j] = v3_add(v3_scale(d[j - 1], 1.0 - a), v3_scale(d[j], a));
        }
    return d[deg];
}

/* Bezier points c[0..deg] of the curve on span s (p as for blossom). */
static void span_bezier(const Vec3 *p, int stride, const double *k, int deg, int s, Vec3 *c)
{
    double t[BSPLINE_MAX_DEGREE];
    for (int j = 0; j <= deg; j++) {
        for (int q = 0; q < deg; q++)
            t[q] = q < deg - j ? k[s] : k[s + 1];
        c[j] = blossom(p, stride, k, deg, s, t);
    }
}

/* Raise a Bezier curve c[0..deg] (stride `stride`) to degree 3 in place
 * (room for 4 points): e_i = i/(n+1) c_(i-1) + (1 - i/(n+1)) c_i per step. */
static void elevate(Vec3 *c, int stride, int deg)
{
    for (int n = deg; n < 3; n++) {
        Vec3 e[4];
        for (int i = 0; i <= n + 1; i++) {
            double w = (double)i / (n + 1);
            Vec3 lo = i > 0 ? c[(i - 1) * stride] : v3(0, 0, 0);
            Vec3 hi = i <= n ? c[i * stride] : v3(0, 0, 0);
            e[i] = v3_add(v3_scale(lo, w), v3_scale(hi, 1.0 - w));
        }
        for (int i = 0; i <= n + 1; i++)
            c[i * stride] = e[i];
    }
}

void bspline_bezier_piece(const BsplineDef *d, int su, int sv, Vec3 out[16])
{
    /* Along u for each column the v span needs, then along v. */
    Vec3 col[BSPLINE_MAX_DEGREE + 1][BSPLINE_MAX_DEGREE + 1]; /* [u index][column] */
    for (int c = 0; c <= d->deg_v; c++) {
        Vec3 b[BSPLINE_MAX_DEGREE + 1];
        const Vec3 *p0 = d->cp + (size_t)(su - d->deg_u) * (size_t)d->cols + (sv - d->deg_v + c);
        span_bezier(p0, d->cols, d->knots_u, d->deg_u, su, b);
        for (int i = 0; i <= d->deg_u; i++)
            col[i][c] = b[i];
    }
    for (int i = 0; i < 16; i++)
        out[i] = v3(0, 0, 0);
    for (int i = 0; i <= d->deg_u; i++) {
        /* Row i: a curve in v over the columns sv-deg_v..sv. */
        Vec3 row[BSPLINE_MAX_DEGREE + 1];
        for (int c = 0; c <= d->deg_v; c++)
            row[c] = col[i][c];
        Vec3 b[BSPLINE_MAX_DEGREE + 1];
        span_bezier(row, 1, d->knots_v, d->deg_v, sv, b);
        for (int j = 0; j <= d->deg_v; j++)
            out[4 * i + j] = b[j];
        elevate(&out[4 * i], 1, d->deg_v);
    }
    for (int j = 0; j < 4; j++)
        elevate(&out[j], 4, d->deg_u);
}

static const char *check_knots(const double *k, int n, int deg)
{
    for (int i = 1; i < n + deg + 1; i++)
        if (!(k[i] >= k[i - 1]))
            return "knots must not decrease";
    for (int i = 0; i + deg + 1 < n + deg + 1; i++)
        if (k[i] == k[i + deg + 1])
            return "a knot is repeated more than degree + 1 times";
    if (!(k[deg] < k[n]))
        return "the knots give an empty domain (knot[degree] = knot[count of points])";
    return NULL;
}

const char *bspline_check(const BsplineDef *d, char *which)
{
    *which = 0;
    if (d->deg_u < 1 || d->deg_u > BSPLINE_MAX_DEGREE || d->deg_v < 1 ||
        d->deg_v > BSPLINE_MAX_DEGREE)
        return "degree must be 1, 2 or 3";
    if (d->rows < d->deg_u + 1 || d->cols < d->deg_v + 1)
        return "needs at least degree + 1 control points in each direction";
    const char *e = check_knots(d->knots_u, d->rows, d->deg_u);
    if (e) {
        *which = 'u';
        return e;
    }
    e = check_knots(d->knots_v, d->cols, d->deg_v);
    if (e)
        *which = 'v';
    return e;
}

/* Cox-de Boor basis value N(i, deg)(x) on knots k, with 0/0 = 0 and the
 * last non-empty span closed at the domain end xe. */
static double basis(const double *k, int i, int deg, double x, double xe)
{
    if (deg == 0) {
        if (x == xe) /* only the last non-empty span before the end */
            return (k[i] < k[i + 1] && k[i + 1] == xe) ? 1.0 : 0.0;
        return (k[i] <= x && x < k[i + 1]) ? 1.0 : 0.0;
    }
    double r = 0.0;
    if (k[i + deg] > k[i])
        r += (x - k[i]) / (k[i + deg] - k[i]) * basis(k, i, deg - 1, x, xe);
    if (k[i + deg + 1] > k[i + 1])
        r += (k[i + deg + 1] - x) / (k[i + deg + 1] - k[i + 1]) * basis(k, i + 1, deg - 1, x, xe);
    return r;
}

Vec3 bspline_eval(const BsplineDef *d, double u, double v)
{
    Vec3 s = v3(0, 0, 0);
    double ue = d->knots_u[d->rows], ve = d->knots_v[d->cols];
    for (int r = 0; r < d->rows; r++) {
        double bu = basis(d->knots_u, r, d->deg_u, u, ue);
        if (bu == 0.0)
            continue;
        for (int c = 0; c < d->cols; c++) {
            double bv = basis(d->knots_v, c, d->deg_v, v, ve);
            if (bv != 0.0)
                s = v3_madd(s, d->cp[r * d->cols + c], bu * bv);
        }
    }
    return s;
}

static int bspline_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                             HitList *out)
{
    const Bspline *b = (const Bspline *)o;
    int n = 0;
    for (int i = 0; i < b->npu * b->npv; i++) {
        const Object *pc = &b->piece[i]->base;
        int first = out->n;
        int k = pc->cls->intersect(pc, r, tmin, tmax, out);
        /* The hits name the surface, the piece goes into face (its own
         * face code is kept for the normal: exact or a triangle). */
        for (int q = first; q < first + k; q++) {
            out->hits[q].obj = o;
            int f = out->hits[q].face;
            out->hits[q].face = i * b->per + (f == BICUBIC_FACE_EXACT ? 0 : f + 1);
        }
        n += k;
    }
    return n;
}

/* Piece index and piece face of a hit's face code. */
static void face_split(const Bspline *b, int face, int *piece, int *pface)
{
    *piece = face / b->per;
    int f = face % b->per;
    *pface = f == 0 ? BICUBIC_FACE_EXACT : f - 1;
}

static Vec3 bspline_normal(const Object *o, Vec3 p, const Hit *h)
{
    const Bspline *b = (const Bspline *)o;
    int piece, pface;
    face_split(b, h->face, &piece, &pface);
    const Object *pc = &b->piece[piece]->base;
    Hit ph = *h;
    ph.obj = pc;
    ph.face = pface;
    return pc->cls->normal(pc, p, &ph);
}

static bool bspline_inside(const Object *o, Vec3 p)
{
    (void)o;
    (void)p;
    return false; /* an open surface, as bicubic_patch */
}

static BBox bspline_bounds(const Object *o) { return ((const Bspline *)o)->box; }

const ObjectClass bspline_class = {
    .name = "bspline_patch",
    .intersect = bspline_intersect,
    .inside = bspline_inside,
    .normal = bspline_normal,
    .bounds = bspline_bounds,
    .size = sizeof(Bspline),
};

/* Indices s of the non-empty spans k[s] < k[s+1] in the domain; count. */
static int spans(const double *k, int n, int deg, int *out)
{
    int c = 0;
    for (int s = deg; s < n; s++)
        if (k[s] < k[s + 1])
            out[c++] = s;
    return c;
}

Object *bspline_new(Arena *a, const BsplineDef *d, int steps)
{
    Bspline *b = arena_alloc(a, sizeof *b);
    int *su = arena_alloc(a, (size_t)d->rows * sizeof *su);
    int *sv = arena_alloc(a, (size_t)d->cols * sizeof *sv);
    if (!b || !su || !sv)
        return NULL;
    *b = (Bspline){0};
    b->base.cls = &bspline_class;
    int st = steps > BICUBIC_MAX_STEPS ? BICUBIC_MAX_STEPS : steps;
    b->per = steps < 0 ? 1 : 2 * (1 << st) * (1 << st) + 1;
    b->npu = spans(d->knots_u, d->rows, d->deg_u, su);
    b->npv = spans(d->knots_v, d->cols, d->deg_v, sv);
    b->piece = arena_alloc(a, (size_t)(b->npu * b->npv) * sizeof *b->piece);
    b->pu = arena_alloc(a, (size_t)(b->npu + 1) * sizeof *b->pu);
    b->pv = arena_alloc(a, (size_t)(b->npv + 1) * sizeof *b->pv);
    if (!b->piece || !b->pu || !b->pv)
        return NULL;
    for (int i = 0; i < b->npu; i++)
        b->pu[i] = d->knots_u[su[i]];
    b->pu[b->npu] = d->knots_u[d->rows];
    for (int j = 0; j < b->npv; j++)
        b->pv[j] = d->knots_v[sv[j]];
    b->pv[b->npv] = d->knots_v[d->cols];
    BBox box = {v3(INFINITY, INFINITY, INFINITY), v3(-INFINITY, -INFINITY, -INFINITY)};
    for (int i = 0; i < b->npu; i++)
        for (int j = 0; j < b->npv; j++) {
            Vec3 cp[16];
            bspline_bezier_piece(d, su[i], sv[j], cp);
            Object *pc = bicubic_new(a, cp, 0, 0.0, steps < 0 ? 0 : steps, steps < 0 ? 0 : steps);
            if (!pc)
                return NULL;
            if (steps < 0)
                bicubic_set_exact(pc);
            object_prepare(pc);
            BBox pb = pc->cls->bounds(pc);
            box.lo = v3_min(box.lo, pb.lo);
            box.hi = v3_max(box.hi, pb.hi);
            b->piece[i * b->npv + j] = (Bicubic *)pc;
        }
    b->box = box;
    return &b->base;
}

int bspline_max_pieces(int steps)
{
    int st = steps > BICUBIC_MAX_STEPS ? BICUBIC_MAX_STEPS : steps;
    int per = steps < 0 ? 1 : 2 * (1 << st) * (1 << st) + 1;
    return INT32_MAX / per;
}

int bspline_pieces(const BsplineDef *d)
{
    int nu = 0, nv = 0;
    for (int s = d->deg_u; s < d->rows; s++)
        nu += d->knots_u[s] < d->knots_u[s + 1];
    for (int s = d->deg_v; s < d->cols; s++)
        nv += d->knots_v[s] < d->knots_v[s + 1];
    return nu * nv;
}
