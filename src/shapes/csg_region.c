/* csg_region.c — shapes stage: a world box for an intersection, difference
 * or clipped_by node whose children's own boxes do not bound it (unbounded
 * quadrics and planes), by interval constraint propagation.
 *
 * Every child of a kind with a polynomial inside test (plane, quadric,
 * sphere, box) gives one or more constraints g(x) <= 0 with g of degree at
 * most 2, written in one common frame: the object space of the first
 * quadric child (where it is usually axis-aligned, as written in the scene)
 * or world space.  A node's hits lie in the closure of the meet of those
 * regions (a hit is on one child's surface and inside the others), so any
 * box that holds every x with all g(x) <= 0 holds the hits.  Starting from
 * the box the children's world boxes already give, each constraint in turn
 * narrows each coordinate's interval to the hull of the values it can take
 * given the other two's intervals (the "hull consistency" step of interval
 * constraint solvers: Benhamou et al., "Revising hull and box consistency",
 * ICLP 1999), until nothing narrows.  Children of other kinds, and
 * constraints that cannot be written (the complement of a box), are left
 * out: dropping a constraint only widens the box.  The result is padded by
 * CSG_REGION_PAD_REL against rounding, and a numerically empty region gives
 * up (the box is never allowed to cut off a hit). */
#include "shapes/csg.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "shapes/shapes.h"

/* g(x) = x.A x + b.x + c <= 0 in the frame's coordinates (A symmetric). */
typedef struct RegionCon {
    double a[3][3];
    double b[3];
    double c;
} RegionCon;

/* Most constraints one node gathers (a box child gives 6); children past
 * this are left out (a wider box, never a wrong one). */
#define REGION_MAX_CONS 64

/* Propagation sweeps over all constraints; it usually settles in 2-4. */
#define REGION_MAX_SWEEPS 24

/* A bound that moves by less than this, relative to the interval's size,
 * does not count as narrowing (stops the sweeps creeping forever towards a
 * limit). */
#define REGION_SETTLE_REL 1e-6

/* Relative widening of the final box (of each axis's |lo| + |hi| + width,
 * plus one unit so a box at the origin gets some): far above the rounding
 * of the propagation (a root near a tangency is good to ~sqrt(eps) of its
 * size) and of the hit points and the CSG nudge (csg.c's
 * CSG_COINCIDENT_REL, 1e-13 of the hit's scale), so no hit falls outside. */
#define CSG_REGION_PAD_REL 1e-6

typedef struct Region {
    RegionCon con[REGION_MAX_CONS];
    int n;
    /* frame -> world (NULL: world space is the frame) */
    const Transform *frame;
    bool useful; /* a plane or quadric among the constraints */
} Region;

typedef struct Ival {
    double lo, hi;
} Ival;

/* x * y with 0 * inf taken as 0 (bounds of products of finite sets). */
static double ival_mul_bound(double x, double y)
{
    return (x == 0.0 || y == 0.0) ? 0.0 : x * y;
}

/* The interval s * v for a scalar s. */
static Ival ival_scale(double s, Ival v)
{
    double p = ival_mul_bound(s, v.lo), q = ival_mul_bound(s, v.hi);
    Ival r = {fmin(p, q), fmax(p, q)};
    return r;
}

/* Lower bound of u * v over the two intervals. */
static double ival_mul_lo(Ival u, Ival v)
{
    double p[4] = {ival_mul_bound(u.lo, v.lo), ival_mul_bound(u.lo, v.hi),
                   ival_mul_bound(u.hi, v.lo), ival_mul_bound(u.hi, v.hi)};
    return fmin(fmin(p[0], p[1]), fmin(p[2], p[3]));
}

/* Minimum of a x^2 + b x over x in v (exact for a 1-D quadratic). */
static double quad1_min(double a, double b, Ival v)
{
    if (a > 0.0) {
        double x = -b / (2.0 * a);
        x = fmin(fmax(x, v.lo), v.hi);
        return a * x * x + b * x;
    }
    if (a < 0.0) {
        if (isinf(v.lo) || isinf(v.hi))
            return -INFINITY;
        return fmin(a * v.lo * v.lo + b * v.lo, a * v.hi * v.hi + b * v.hi);
    }
    if (b > 0.0)
        return ival_mul_bound(b, v.lo);
    if (b < 0.0)
        return ival_mul_bound(b, v.hi);
    return 0.0;
}

/* Contract: the hull of { x in [lo, hi] : a x^2 + b x + c <= 0 } (a, b, c
 * finite, lo <= hi, either may be infinite); false if that set is empty. */
static bool quad1_solve(double a, double b, double c, double lo, double hi, Ival *out)
{
    Ival r = {lo, hi};
    if (a == 0.0) {
        if (b == 0.0) {
            *out = r;
            return c <= 0.0;
        }
        double x = -c / b;
        if (b > 0.0)
            r.hi = fmin(hi, x);
        else
            r.lo = fmax(lo, x);
    } else {
        double disc = b * b - 4.0 * a * c;
        if (disc <= 0.0) {
            /* no two distinct roots: below zero nowhere (a > 0, or at one
             * point) or everywhere (a < 0) */
            *out = r;
            if (a < 0.0)
                return true;
            if (disc < 0.0)
                return false;
            double x = -b / (2.0 * a);
            r.lo = fmax(lo, x);
            r.hi = fmin(hi, x);
        } else {
            double q = -0.5 * (b + copysign(sqrt(disc), b));
            double r1 = q / a, r2 = c / q;
            if (r1 > r2) {
                double t = r1;
                r1 = r2;
                r2 = t;
            }
            if (a > 0.0) {
                r.lo = fmax(lo, r1);
                r.hi = fmin(hi, r2);
            } else { /* outside (r1, r2) */
                r.lo = lo <= r1 ? lo : fmax(lo, r2);
                r.hi = hi >= r2 ? hi : fmin(hi, r1);
            }
        }
    }
    *out = r;
    return r.lo <= r.hi;
}

/* Contract: narrow box[i] with constraint g (the hull of the x_i for
 * which some x_j, x_k in their intervals give g <= 0).  Returns false if no
 * x_i does (the region is empty, at least numerically). */
static bool region_narrow(const RegionCon *g, Ival box[3], int i)
{
    int j = (i + 1) % 3, k = (i + 2) % 3;
    /* g = a x_i^2 + beta x_i + rest, beta = b_i + 2 A_ij x_j + 2 A_ik x_k */
    double a = g->a[i][i];
    Ival bj = ival_scale(2.0 * g->a[i][j], box[j]), bk = ival_scale(2.0 * g->a[i][k], box[k]);
    Ival beta = {g->b[i] + bj.lo + bk.lo, g->b[i] + bj.hi + bk.hi};
    double rest = g->c + quad1_min(g->a[j][j], g->b[j], box[j]) +
                  quad1_min(g->a[k][k], g->b[k], box[k]) +
                  ival_mul_lo(ival_scale(2.0 * g->a[j][k], box[j]), box[k]);
    if (isnan(rest) || isnan(beta.lo) || isnan(beta.hi) || rest == -INFINITY)
        return true; /* no information */
    /* min over beta of beta x is beta.lo x for x >= 0, beta.hi x for x <= 0 */
    Ival v = box[i], res = {INFINITY, -INFINITY}, part;
    if (v.hi >= 0.0) {
        double lo = fmax(v.lo, 0.0);
        if (beta.lo == -INFINITY) {
            part.lo = lo;
            part.hi = v.hi;
            res = part;
        } else if (quad1_solve(a, beta.lo, rest, lo, v.hi, &part)) {
            res = part;
        }
    }
    if (v.lo <= 0.0) {
        double hi = fmin(v.hi, 0.0);
        bool ok = true;
        if (beta.hi == INFINITY) {
            part.lo = v.lo;
            part.hi = hi;
        } else {
            ok = quad1_solve(a, beta.hi, rest, v.lo, hi, &part);
        }
        if (ok) {
            res.lo = fmin(res.lo, part.lo);
            res.hi = fmax(res.hi, part.hi);
        }
    }
    if (!(res.lo <= res.hi))
        return false;
    box[i] = res;
    return true;
}

/* The frame's coordinates x_f of child space: x_child = M x_f (affine). */
static void region_child_map(const Region *rg, const Object *ch, Matrix *m)
{
    const Transform *t = ch->trans;
    if (rg->frame && t && memcmp(&t->fwd, &rg->frame->fwd, sizeof t->fwd) == 0) {
        matrix_identity(m); /* the same transform: exactly the frame */
        return;
    }
    Matrix f;
    if (rg->frame)
        f = rg->frame->fwd;
    else
        matrix_identity(&f);
    if (t)
        matrix_mul(m, &t->inv, &f);
    else
        *m = f;
}

/* Contract: appends sign * (p.A p + b.p + c) <= 0, given in child space,
 * as a constraint in the frame (child space = m applied to the frame's
 * coordinates: A' = L^T A L, b' = L^T (2 A t + b), c' = g(t) for m = [L|t]).
 * Past REGION_MAX_CONS it is left out. */
static void region_add(Region *rg, const Matrix *m, const double a[3][3], const double b[3],
                       double c, double sign)
{
    if (rg->n >= REGION_MAX_CONS)
        return;
    RegionCon *g = &rg->con[rg->n++];
    double t[3] = {m->m[0][3], m->m[1][3], m->m[2][3]};
    double at[3]; /* A t */
    for (int r = 0; r < 3; r++)
        at[r] = a[r][0] * t[0] + a[r][1] * t[1] + a[r][2] * t[2];
    double al[3][3]; /* A L */
    for (int r = 0; r < 3; r++)
        for (int col = 0; col < 3; col++)
            al[r][col] = a[r][0] * m->m[0][col] + a[r][1] * m->m[1][col] + a[r][2] * m->m[2][col];
    for (int r = 0; r < 3; r++) {
        for (int col = 0; col < 3; col++)
            g->a[r][col] = sign * (m->m[0][r] * al[0][col] + m->m[1][r] * al[1][col] +
                                   m->m[2][r] * al[2][col]);
        double lb = 0.0;
        for (int s = 0; s < 3; s++)
            lb += m->m[s][r] * (2.0 * at[s] + b[s]);
        g->b[r] = sign * lb;
    }
    g->c = sign * (t[0] * at[0] + t[1] * at[1] + t[2] * at[2] + b[0] * t[0] + b[1] * t[1] +
                   b[2] * t[2] + c);
}

/* A linear constraint n.p <= d in child space. */
static void region_add_linear(Region *rg, const Matrix *m, Vec3 n, double d)
{
    static const double zero[3][3];
    double b[3] = {n.x, n.y, n.z};
    region_add(rg, m, zero, b, -d, 1.0);
}

static void region_add_node(Region *rg, const Csg *c, int sign, int depth);

/* Nested CSG nodes whose constraints are gathered, at most (deeper ones
 * are left out). */
#define REGION_MAX_DEPTH 8

/* Contract: the constraints of child ch of a node.  `sign` +1 bounds its
 * inside, -1 its outside (its OBJ_INVERSE flag already applied by the
 * caller), 0 its surface (both). */
static void region_add_child(Region *rg, const Object *ch, int sign, int depth)
{
    Matrix m;
    if (ch->cls == &csg_class) {
        /* an intersection-like node's inside and surface lie in the meet
         * of its own constraints; its outside is a union (left out) */
        if (sign >= 0 && depth < REGION_MAX_DEPTH)
            region_add_node(rg, (const Csg *)ch, sign, depth + 1);
        return;
    }
    region_child_map(rg, ch, &m);
    if (ch->cls == &plane_class) {
        const Plane *p = (const Plane *)ch;
        rg->useful = true;
        if (sign >= 0)
            region_add_linear(rg, &m, p->normal, p->dist);
        if (sign <= 0)
            region_add_linear(rg, &m, v3_scale(p->normal, -1.0), -p->dist);
    } else if (ch->cls == &quadric_class || ch->cls == &sphere_class) {
        double a[3][3] = {{0}}, b[3], c;
        if (ch->cls == &quadric_class) {
            const Quadric *q = (const Quadric *)ch;
            double a2[3][3] = {{q->a, 0.5 * q->d, 0.5 * q->e},
                               {0.5 * q->d, q->b, 0.5 * q->f},
                               {0.5 * q->e, 0.5 * q->f, q->c}};
            memcpy(a, a2, sizeof a);
            b[0] = q->g;
            b[1] = q->h;
            b[2] = q->i;
            c = q->j;
            rg->useful = true;
        } else { /* |p - centre|^2 - r^2 */
            const Sphere *s = (const Sphere *)ch;
            a[0][0] = a[1][1] = a[2][2] = 1.0;
            b[0] = -2.0 * s->centre.x;
            b[1] = -2.0 * s->centre.y;
            b[2] = -2.0 * s->centre.z;
            c = v3_dot(s->centre, s->centre) - s->radius * s->radius;
        }
        if (sign >= 0)
            region_add(rg, &m, a, b, c, 1.0);
        if (sign <= 0)
            region_add(rg, &m, a, b, c, -1.0);
    } else if (ch->cls == &box_class && sign >= 0) {
        /* the box's surface lies in the solid too; its outside is no
         * meet of half-spaces */
        const Box *bx = (const Box *)ch;
        region_add_linear(rg, &m, v3(1, 0, 0), bx->hi.x);
        region_add_linear(rg, &m, v3(0, 1, 0), bx->hi.y);
        region_add_linear(rg, &m, v3(0, 0, 1), bx->hi.z);
        region_add_linear(rg, &m, v3(-1, 0, 0), -bx->lo.x);
        region_add_linear(rg, &m, v3(0, -1, 0), -bx->lo.y);
        region_add_linear(rg, &m, v3(0, 0, -1), -bx->lo.z);
    }
}

/* Contract: the constraints of node c's hits (sign 0) or of its inside
 * (sign +1), by csg.c's rules: an intersection's children's insides, a
 * difference's first child's inside and the others' outsides, a clip's
 * clipping objects' insides and its object's surface or inside.  Unions,
 * merges and bound nodes give none. */
static void region_add_node(Region *rg, const Csg *c, int sign, int depth)
{
    if (!(c->kind == CSG_INTERSECTION || c->kind == CSG_DIFFERENCE || c->kind == CSG_CLIP))
        return;
    for (int j = 0; j < c->n; j++) {
        const Object *ch = c->children[j];
        int s = (ch->flags & OBJ_INVERSE) ? -1 : 1;
        if (c->kind == CSG_CLIP && j == 0 && sign == 0)
            s = 0;
        else if (c->kind == CSG_DIFFERENCE && j > 0)
            s = -s;
        region_add_child(rg, ch, s, depth);
    }
}

/* The transform of the first quadric leaf under node c, NULL if none. */
static const Transform *region_frame(const Csg *c, int depth)
{
    for (int j = 0; j < c->n; j++) {
        const Object *ch = c->children[j];
        if (ch->cls == &quadric_class)
            return ch->trans;
        if (ch->cls == &csg_class && depth < REGION_MAX_DEPTH) {
            const Transform *t = region_frame((const Csg *)ch, depth + 1);
            if (t)
                return t;
        }
    }
    return NULL;
}

BBox csg_region_box(const Csg *c, BBox known)
{
    if (known.lo.x > known.hi.x || known.lo.y > known.hi.y || known.lo.z > known.hi.z)
        return known; /* empty already */
    Region rg;
    rg.n = 0;
    rg.useful = false;
    rg.frame = region_frame(c, 0);
    region_add_node(&rg, c, 0, 0);
    if (!rg.useful)
        return known; /* only finite children: their boxes are the answer */
    /* the known world box's finite faces, as world half-spaces */
    Object world = {0};
    Matrix m;
    region_child_map(&rg, &world, &m);
    const double klo[3] = {known.lo.x, known.lo.y, known.lo.z};
    const double khi[3] = {known.hi.x, known.hi.y, known.hi.z};
    for (int a = 0; a < 3; a++) {
        Vec3 e = v3(a == 0, a == 1, a == 2);
        if (khi[a] < DBL_MAX)
            region_add_linear(&rg, &m, e, khi[a]);
        if (klo[a] > -DBL_MAX)
            region_add_linear(&rg, &m, v3_scale(e, -1.0), -klo[a]);
    }
    Ival box[3] = {{-INFINITY, INFINITY}, {-INFINITY, INFINITY}, {-INFINITY, INFINITY}};
    for (int sweep = 0; sweep < REGION_MAX_SWEEPS; sweep++) {
        bool moved = false;
        for (int k = 0; k < rg.n; k++)
            for (int i = 0; i < 3; i++) {
                Ival old = box[i];
                if (!region_narrow(&rg.con[k], box, i))
                    return known; /* empty within rounding: give up */
                double w = old.hi - old.lo;
                double tol = REGION_SETTLE_REL * (isinf(w) ? 0.0 : w);
                if (box[i].lo > old.lo + tol || box[i].hi < old.hi - tol)
                    moved = true;
            }
        if (!moved)
            break;
    }
    for (int i = 0; i < 3; i++)
        if (isinf(box[i].lo) || isinf(box[i].hi))
            return known;
    BBox fb = {v3(box[0].lo, box[1].lo, box[2].lo), v3(box[0].hi, box[1].hi, box[2].hi)};
    BBox wb = bbox_transform(&fb, rg.frame);
    double lo[3] = {wb.lo.x, wb.lo.y, wb.lo.z}, hi[3] = {wb.hi.x, wb.hi.y, wb.hi.z};
    for (int a = 0; a < 3; a++) {
        double pad = CSG_REGION_PAD_REL * (1.0 + fabs(lo[a]) + fabs(hi[a]) + (hi[a] - lo[a]));
        lo[a] = fmax(lo[a] - pad, klo[a]);
        hi[a] = fmin(hi[a] + pad, khi[a]);
    }
    BBox r = {v3(lo[0], lo[1], lo[2]), v3(hi[0], hi[1], hi[2])};
    return r;
}
