/* bicubic_tess.c — shapes stage: the sub-patches of a bicubic_patch as
 * POV-Ray 3.7 cuts it (measured by rendering; doc/patch.md).
 *
 * The patch is halved recursively by de Casteljau's construction.  A piece
 * is kept whole when it is at the step limit in both directions, or when
 * flatness > 0 and every one of its 16 control points lies within
 * `flatness` of the plane through its corner points q[0], q[3], q[12] (the
 * plane through q[0], q[15], q[12] when those three are collinear; never
 * flat when that one is degenerate too).  Otherwise it is halved in every
 * direction that has steps left: into four when both have, into two when
 * only one has.  Neighbouring pieces of different depth do not share their
 * edges, so a render shows the cracks POV-Ray shows.
 *
 * POV-Ray judges flatness on the control points as transformed (a patch
 * scaled by 0.6 is cut as one of 0.6 times the height): the walk runs on
 * the world-space net, the pieces' corners are object-space points.
 *
 * Corner normals (measured by fitting POV-Ray's shading normals over a
 * single piece to a blend of its corners' normals): the unit world-space
 * cross(dS/du, dS/dv), blended by the hit's barycentric weights; where it
 * vanishes (a collapsed edge of the net, as at the teapot's lid) POV-Ray
 * takes the world +x axis, whatever the patch's orientation.  They are
 * stored so that the object-to-world normal transform gives exactly those
 * world vectors (fwd^T n), so the blend is POV-Ray's under any transform.
 *
 * Piece corners lie on the grid of the finest subdivision (2^u_steps x
 * 2^v_steps cells); corners shared by pieces are stored once, evaluated on
 * the exact surface, so pieces that do share an edge are watertight. */
#include "shapes/bicubic.h"

#include <math.h>
#include <string.h>

#include "math/matrix.h"
#include "scene/arena.h"
#include "util/alloc.h"

/* A plane normal whose squared length is below this (relative to the
 * patch's squared size, squared) counts as degenerate: the corners that
 * span it coincide or are collinear. */
#define TESS_DEGENERATE_REL 1e-20
/* POV-Ray's normal at a corner where the surface normal vanishes (world
 * space; measured). */
static const Vec3 TESS_DEGENERATE_NORMAL = {1.0, 0.0, 0.0};
/* Boxes are padded by this fraction of the patch size, so rounding in the
 * slab test never rejects a piece whose triangle the ray touches. */
#define TESS_BOX_PAD 1e-9

/* The corner normal at (u, v) as stored (see the top of the file): the
 * world unit normal, or TESS_DEGENERATE_NORMAL when its squared length is
 * below TESS_DEGENERATE_REL * wsize2^2, carried back by fwd^T. */
static Vec3 corner_normal(const Vec3 cp[16], double u, double v, const Transform *tr,
                          double wsize2)
{
    Vec3 du, dv;
    bicubic_eval(cp, u, v, &du, &dv);
    Vec3 n = v3_cross(du, dv);
    if (tr)
        n = matrix_normal(&tr->inv, n);
    n = v3_dot(n, n) > TESS_DEGENERATE_REL * wsize2 * wsize2 ? v3_norm(n) : TESS_DEGENERATE_NORMAL;
    return tr ? matrix_normal(&tr->fwd, n) : n;
}

static Vec3 mid(Vec3 a, Vec3 b) { return v3_scale(v3_add(a, b), 0.5); }

/* Halve the cubic c[0], c[s], c[2s], c[3s] (stride s) into lo and hi (same
 * stride). */
static void halve(const Vec3 *c, int s, Vec3 *lo, Vec3 *hi)
{
    Vec3 a0 = mid(c[0], c[s]), a1 = mid(c[s], c[2 * s]), a2 = mid(c[2 * s], c[3 * s]);
    Vec3 b0 = mid(a0, a1), b1 = mid(a1, a2), m = mid(b0, b1);
    Vec3 c3 = c[3 * s];
    lo[0] = c[0];
    lo[s] = a0;
    lo[2 * s] = b0;
    lo[3 * s] = m;
    hi[0] = m;
    hi[s] = b1;
    hi[2 * s] = a2;
    hi[3 * s] = c3;
}

/* Split the net along u (the first index) into lo (u in [0, 1/2]) and hi. */
static void split_u(const Vec3 q[16], Vec3 lo[16], Vec3 hi[16])
{
    for (int j = 0; j < 4; j++)
        halve(q + j, 4, lo + j, hi + j);
}

/* Split the net along v (the second index). */
static void split_v(const Vec3 q[16], Vec3 lo[16], Vec3 hi[16])
{
    for (int i = 0; i < 4; i++)
        halve(q + 4 * i, 1, lo + 4 * i, hi + 4 * i);
}

double bicubic_flat_distance(const Vec3 q[16], double size2)
{
    double lim = TESS_DEGENERATE_REL * size2 * size2;
    Vec3 n = v3_cross(v3_sub(q[3], q[0]), v3_sub(q[12], q[0]));
    if (!(v3_dot(n, n) > lim))
        n = v3_cross(v3_sub(q[15], q[0]), v3_sub(q[12], q[0]));
    if (!(v3_dot(n, n) > lim))
        return INFINITY;
    n = v3_norm(n);
    double worst = 0.0;
    for (int k = 0; k < 16; k++)
        worst = fmax(worst, fabs(v3_dot(n, v3_sub(q[k], q[0]))));
    return worst;
}

/* The walk: counts pieces and marks used grid corners (fill == false),
 * or stores the pieces (fill == true). */
typedef struct Tess {
    Bicubic *b;
    int us, vs;     /* step limits */
    double size2;   /* squared size of the patch */
    int *corner;    /* (nu+1)*(nv+1): -1 unused, else vertex index */
    bool fill;
    int npiece;
} Tess;

static void tess_leaf(Tess *t, int i0, int j0, int di, int dj)
{
    Bicubic *b = t->b;
    int w = b->nv + 1;
    int g[4] = {i0 * w + j0, (i0 + di) * w + j0, (i0 + di) * w + j0 + dj, i0 * w + j0 + dj};
    if (!t->fill) {
        for (int k = 0; k < 4; k++)
            t->corner[g[k]] = 0;
        t->npiece++;
        return;
    }
    BicubicPiece *p = &b->piece[t->npiece++];
    p->u0 = (double)i0 / b->nu;
    p->v0 = (double)j0 / b->nv;
    p->du = (double)di / b->nu;
    p->dv = (double)dj / b->nv;
    for (int k = 0; k < 4; k++)
        p->vtx[k] = t->corner[g[k]];
}

/* Piece q at grid cell (i0, j0), depths du, dv. */
static void tess_walk(Tess *t, const Vec3 q[16], int i0, int j0, int du, int dv)
{
    Bicubic *b = t->b;
    bool su = du < t->us, sv = dv < t->vs;
    int di = b->nu >> du, dj = b->nv >> dv;
    if ((!su && !sv) ||
        (b->flatness > 0.0 && bicubic_flat_distance(q, t->size2) <= b->flatness)) {
        tess_leaf(t, i0, j0, di, dj);
        return;
    }
    Vec3 lo[16], hi[16];
    if (su && sv) {
        Vec3 a[16], c[16];
        split_u(q, lo, hi);
        split_v(lo, a, c);
        tess_walk(t, a, i0, j0, du + 1, dv + 1);
        tess_walk(t, c, i0, j0 + dj / 2, du + 1, dv + 1);
        split_v(hi, a, c);
        tess_walk(t, a, i0 + di / 2, j0, du + 1, dv + 1);
        tess_walk(t, c, i0 + di / 2, j0 + dj / 2, du + 1, dv + 1);
    } else if (su) {
        split_u(q, lo, hi);
        tess_walk(t, lo, i0, j0, du + 1, dv);
        tess_walk(t, hi, i0 + di / 2, j0, du + 1, dv);
    } else {
        split_v(q, lo, hi);
        tess_walk(t, lo, i0, j0, du, dv + 1);
        tess_walk(t, hi, i0, j0 + dj / 2, du, dv + 1);
    }
}

static int log2i(int n)
{
    int k = 0;
    while ((1 << k) < n)
        k++;
    return k;
}

static BBox box_empty(void)
{
    BBox b = {v3(INFINITY, INFINITY, INFINITY), v3(-INFINITY, -INFINITY, -INFINITY)};
    return b;
}

bool bicubic_tessellate(Bicubic *b, Arena *a, const Transform *tr)
{
    Vec3 wcp[16];
    BBox cb = box_empty(), wb = box_empty();
    for (int k = 0; k < 16; k++) {
        wcp[k] = tr ? matrix_point(&tr->fwd, b->cp[k]) : b->cp[k];
        cb.lo = v3_min(cb.lo, b->cp[k]);
        cb.hi = v3_max(cb.hi, b->cp[k]);
        wb.lo = v3_min(wb.lo, wcp[k]);
        wb.hi = v3_max(wb.hi, wcp[k]);
    }
    Vec3 ext = v3_sub(cb.hi, cb.lo), wext = v3_sub(wb.hi, wb.lo);
    double size2 = v3_dot(ext, ext);
    Tess t = {b, log2i(b->nu), log2i(b->nv), v3_dot(wext, wext), NULL, false, 0};
    size_t ng = (size_t)(b->nu + 1) * (size_t)(b->nv + 1);
    t.corner = pt_malloc(ng * sizeof *t.corner);
    if (!t.corner)
        return false;
    memset(t.corner, 0xff, ng * sizeof *t.corner); /* all -1 */
    tess_walk(&t, wcp, 0, 0, 0, 0);
    int npiece = t.npiece, npts = 0;
    for (size_t g = 0; g < ng; g++)
        if (t.corner[g] == 0)
            t.corner[g] = npts++;
    int nblock = (npiece + BICUBIC_BLOCK - 1) / BICUBIC_BLOCK;
    Vec3 *pts = arena_alloc(a, (size_t)npts * sizeof *pts);
    Vec3 *nrm = arena_alloc(a, (size_t)npts * sizeof *nrm);
    BicubicPiece *piece = arena_alloc(a, (size_t)npiece * sizeof *piece);
    BBox *block = arena_alloc(a, (size_t)nblock * sizeof *block);
    if (!pts || !nrm || !piece || !block) {
        pt_free(t.corner);
        return false;
    }
    b->npiece = npiece;
    b->npts = npts;
    b->nblock = nblock;
    b->pts = pts;
    b->nrm = nrm;
    b->piece = piece;
    b->block = block;
    b->tess_trans = tr;
    int w = b->nv + 1;
    for (size_t g = 0; g < ng; g++) {
        int k = t.corner[g];
        if (k < 0)
            continue;
        double u = (double)(g / (size_t)w) / b->nu, v = (double)(g % (size_t)w) / b->nv;
        b->pts[k] = bicubic_eval(b->cp, u, v, NULL, NULL);
        b->nrm[k] = corner_normal(b->cp, u, v, tr, t.size2);
    }
    t.fill = true;
    t.npiece = 0;
    tess_walk(&t, wcp, 0, 0, 0, 0);
    pt_free(t.corner);

    double pd = TESS_BOX_PAD * sqrt(size2) + 1e-300;
    Vec3 pad = v3(pd, pd, pd);
    b->box = box_empty();
    for (int k = 0; k < b->nblock; k++)
        b->block[k] = box_empty();
    for (int k = 0; k < b->npiece; k++) {
        BicubicPiece *p = &b->piece[k];
        BBox c = box_empty();
        for (int m = 0; m < 4; m++) {
            c.lo = v3_min(c.lo, b->pts[p->vtx[m]]);
            c.hi = v3_max(c.hi, b->pts[p->vtx[m]]);
        }
        c.lo = v3_sub(c.lo, pad);
        c.hi = v3_add(c.hi, pad);
        p->box = c;
        BBox *bl = &b->block[k / BICUBIC_BLOCK];
        bl->lo = v3_min(bl->lo, c.lo);
        bl->hi = v3_max(bl->hi, c.hi);
        b->box.lo = v3_min(b->box.lo, c.lo);
        b->box.hi = v3_max(b->box.hi, c.hi);
    }
    return true;
}
