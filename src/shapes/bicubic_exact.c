/* bicubic_exact.c — shapes stage: exact ray intersection of a bicubic
 * Bezier patch (povtrace's `accuracy exact`), not POV-Ray's tessellation.
 *
 * The ray is made the z axis of an orthonormal frame: each control point
 * becomes (x, y) across the ray and z along it, so the ray meets the
 * surface where the 2-D patch F(u,v) = (x(u,v), y(u,v)) is zero.  The
 * control net is split by de Casteljau halving (along u or v, whichever
 * has the larger extent); a piece whose control points' (x, y) box does
 * not contain the origin, or whose z range lies outside the ray segment,
 * cannot meet the ray (convex hull property) and is dropped.  A piece
 * small in parameter space starts Newton's method on F from its centre;
 * a root inside the piece (with a little slack) is a hit.  If Newton
 * fails (near a silhouette, where the Jacobian vanishes) the piece is
 * split further, down to a depth where the piece is below the tolerance
 * in (x, y): its centre is then taken as the hit, so a ray grazing the
 * surface is not missed.  Roots found by neighbouring pieces are merged. */
#include "shapes/bicubic.h"

/* A piece at most this wide in u and v starts Newton's method. */
#define EXACT_NEWTON_SPAN (1.0 / 16.0)
/* Newton iterations from one start; |F| below EXACT_TOL_REL times the
 * patch size is converged. */
#define EXACT_NEWTON_ITERS 16
#define EXACT_TOL_REL 1e-12
/* A Newton root may lie this far (in parameter units) outside its piece. */
#define EXACT_SLACK 1e-6
/* Deepest split (u and v together: pieces 2^-30 wide at most). */
#define EXACT_MAX_DEPTH 60
/* Two roots closer than this in (u, v) are one. */
#define EXACT_SAME_UV 1e-7
/* Most distinct roots kept per ray (a bicubic has at most 18). */
#define EXACT_MAX_ROOTS 32

typedef struct Piece {
    double q[16][3]; /* control points in the ray frame */
    double u0, u1, v0, v1;
} Piece;

typedef struct Ctx {
    const Bicubic *b;
    double frame[16][3]; /* the whole patch's control points in the ray frame */
    double tol;          /* |F| tolerance */
    double zmin, zmax;   /* the ray segment along z */
    double dlen;         /* |d| (t = z / dlen) */
    double roots[EXACT_MAX_ROOTS][3]; /* u, v, t */
    int nroots;
} Ctx;

/* F and its Jacobian at (u, v) from the whole frame net. */
static void eval_frame(const Ctx *c, double u, double v, double f[3], double fu[3], double fv[3])
{
    double bu[4], dbu[4], bv[4], dbv[4];
    bicubic_bernstein(u, bu, dbu);
    bicubic_bernstein(v, bv, dbv);
    for (int k = 0; k < 3; k++)
        f[k] = fu[k] = fv[k] = 0.0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 3; k++) {
                double q = c->frame[4 * i + j][k];
                f[k] += q * bu[i] * bv[j];
                fu[k] += q * dbu[i] * bv[j];
                fv[k] += q * bu[i] * dbv[j];
            }
}

static void add_root(Ctx *c, double u, double v, double z)
{
    if (z <= c->zmin || z >= c->zmax)
        return;
    for (int i = 0; i < c->nroots; i++)
        if (fabs(c->roots[i][0] - u) < EXACT_SAME_UV && fabs(c->roots[i][1] - v) < EXACT_SAME_UV)
            return;
    if (c->nroots == EXACT_MAX_ROOTS)
        return;
    c->roots[c->nroots][0] = u;
    c->roots[c->nroots][1] = v;
    c->roots[c->nroots][2] = z / c->dlen;
    c->nroots++;
}

/* Newton on F from the piece's centre; true if it found a root there. */
static bool newton(Ctx *c, const Piece *p)
{
    double u = 0.5 * (p->u0 + p->u1), v = 0.5 * (p->v0 + p->v1);
    for (int it = 0; it < EXACT_NEWTON_ITERS; it++) {
        double f[3], fu[3], fv[3];
        eval_frame(c, u, v, f, fu, fv);
        if (fabs(f[0]) <= c->tol && fabs(f[1]) <= c->tol) {
            if (u < p->u0 - EXACT_SLACK || u > p->u1 + EXACT_SLACK || v < p->v0 - EXACT_SLACK ||
                v > p->v1 + EXACT_SLACK)
                return false;
            add_root(c, fmin(fmax(u, 0.0), 1.0), fmin(fmax(v, 0.0), 1.0), f[2]);
            return true;
        }
        double det = fu[0] * fv[1] - fu[1] * fv[0];
        if (det == 0.0 || !isfinite(det))
            return false;
        double du = (f[0] * fv[1] - f[1] * fv[0]) / det;
        double dv = (fu[0] * f[1] - fu[1] * f[0]) / det;
        u -= du;
        v -= dv;
        if (u < -0.5 || u > 1.5 || v < -0.5 || v > 1.5)
            return false;
    }
    return false;
}

/* Split p in half along u (dir 0) or v (dir 1) into a and b. */
static void split(const Piece *p, int dir, Piece *a, Piece *b)
{
    *a = *p;
    *b = *p;
    for (int line = 0; line < 4; line++) {
        int idx[4];
        for (int k = 0; k < 4; k++)
            idx[k] = dir == 0 ? 4 * k + line : 4 * line + k;
        for (int d = 0; d < 3; d++) {
            double x0 = p->q[idx[0]][d], x1 = p->q[idx[1]][d], x2 = p->q[idx[2]][d],
                   x3 = p->q[idx[3]][d];
            double m01 = 0.5 * (x0 + x1), m12 = 0.5 * (x1 + x2), m23 = 0.5 * (x2 + x3);
            double m012 = 0.5 * (m01 + m12), m123 = 0.5 * (m12 + m23);
            double mid = 0.5 * (m012 + m123);
            a->q[idx[0]][d] = x0;
            a->q[idx[1]][d] = m01;
            a->q[idx[2]][d] = m012;
            a->q[idx[3]][d] = mid;
            b->q[idx[0]][d] = mid;
            b->q[idx[1]][d] = m123;
            b->q[idx[2]][d] = m23;
            b->q[idx[3]][d] = x3;
        }
    }
    if (dir == 0) {
        a->u1 = b->u0 = 0.5 * (p->u0 + p->u1);
    } else {
        a->v1 = b->v0 = 0.5 * (p->v0 + p->v1);
    }
}

static void recurse(Ctx *c, const Piece *p, int depth)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < 16; k++)
        for (int d = 0; d < 3; d++) {
            lo[d] = fmin(lo[d], p->q[k][d]);
            hi[d] = fmax(hi[d], p->q[k][d]);
        }
    if (lo[0] > c->tol || hi[0] < -c->tol || lo[1] > c->tol || hi[1] < -c->tol)
        return;
    if (hi[2] < c->zmin || lo[2] > c->zmax)
        return;
    bool small = p->u1 - p->u0 <= EXACT_NEWTON_SPAN && p->v1 - p->v0 <= EXACT_NEWTON_SPAN;
    if (small && newton(c, p))
        return;
    if (depth >= EXACT_MAX_DEPTH ||
        (hi[0] - lo[0] <= c->tol && hi[1] - lo[1] <= c->tol)) {
        /* Below the tolerance: the piece touches the ray (grazing). */
        add_root(c, 0.5 * (p->u0 + p->u1), 0.5 * (p->v0 + p->v1), 0.5 * (lo[2] + hi[2]));
        return;
    }
    /* Split along the direction in which the net is longer. */
    double eu = 0, ev = 0;
    for (int i = 0; i < 4; i++)
        for (int d = 0; d < 2; d++) {
            eu += fabs(p->q[12 + i][d] - p->q[i][d]);
            ev += fabs(p->q[4 * i + 3][d] - p->q[4 * i][d]);
        }
    Piece a, b;
    split(p, eu >= ev ? 0 : 1, &a, &b);
    recurse(c, &a, depth + 1);
    recurse(c, &b, depth + 1);
}

int bicubic_exact_intersect(const Bicubic *b, const Ray *r, double tmin, double tmax,
                            HitList *out)
{
    Ctx c;
    c.b = b;
    c.dlen = v3_len(r->d);
    if (c.dlen == 0.0)
        return 0;
    Vec3 ez = v3_scale(r->d, 1.0 / c.dlen);
    Vec3 helper = fabs(ez.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0);
    Vec3 ex = v3_norm(v3_cross(helper, ez));
    Vec3 ey = v3_cross(ez, ex);
    Piece p;
    double size = 0.0;
    for (int k = 0; k < 16; k++) {
        Vec3 q = v3_sub(b->cp[k], r->o);
        c.frame[k][0] = p.q[k][0] = v3_dot(q, ex);
        c.frame[k][1] = p.q[k][1] = v3_dot(q, ey);
        c.frame[k][2] = p.q[k][2] = v3_dot(q, ez);
        size = fmax(size, v3_len(v3_sub(b->cp[k], b->cp[0])));
    }
    c.tol = EXACT_TOL_REL * (size + v3_len(v3_sub(b->cp[0], r->o)));
    c.zmin = tmin * c.dlen;
    c.zmax = tmax * c.dlen;
    c.nroots = 0;
    p.u0 = p.v0 = 0.0;
    p.u1 = p.v1 = 1.0;
    recurse(&c, &p, 0);
    int n = 0;
    for (int i = 0; i < c.nroots; i++) {
        Hit h = {c.roots[i][2], &b->base, BICUBIC_FACE_EXACT, c.roots[i][0], c.roots[i][1]};
        if (hitlist_push(out, h))
            n++;
    }
    return n;
}
