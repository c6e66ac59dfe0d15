/* bicubic.c — shapes stage: bicubic_patch in POV-Ray 3.7's tessellation.
 *
 * What POV-Ray renders (measured with small orthographic renders of flat,
 * bent patches): the parameter square is cut into sub-patches by halving,
 * up to 2^u_steps x 2^v_steps of them, u along the first control-point
 * index (the rows of four given in the scene) and v along the second;
 * with flatness > 0 flat enough pieces stop early (bicubic_tess.c).  Each
 * sub-patch is the two triangles of its corner points split along the
 * diagonal from its (u0,v0) corner to its (u1,v1) corner.  With u_steps = v_steps = 0 a
 * patch whose corners form a dart in projection renders as the dart, which
 * fixes the diagonal.  The triangles are shaded smooth: the normal is the
 * barycentric blend of the true surface normals at the three corners.
 *
 * Each triangle is intersected with the watertight routine of triangle.c,
 * so sub-patches sharing an edge never let a ray slip between them.  Two
 * levels of boxes (blocks of pieces, then pieces) skip most of them.
 * Hit.face is the triangle (2*piece + 0|1); Hit.u, Hit.v are the patch
 * parameters at the hit (affine over each triangle). */
#include "shapes/bicubic.h"

#include <string.h>

#include "math/raybox.h"
#include "scene/arena.h"
#include "shapes/polytri.h"

/* A corner normal shorter than this (relative to the squared size of the
 * patch) counts as degenerate (coincident or collinear control points):
 * the normal is then taken a little inside the patch. */
#define BICUBIC_DEGENERATE_REL 1e-20
/* How far inside (in parameter units) a degenerate corner's normal is
 * sampled instead. */
#define BICUBIC_NUDGE 1e-4
/* The exact mode's box is padded by this fraction of the patch size. */
#define BICUBIC_BOX_PAD 1e-9

void bicubic_bernstein(double t, double b[4], double db[4])
{
    double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3.0 * t * s * s;
    b[2] = 3.0 * t * t * s;
    b[3] = t * t * t;
    db[0] = -3.0 * s * s;
    db[1] = 3.0 * s * s - 6.0 * t * s;
    db[2] = 6.0 * t * s - 3.0 * t * t;
    db[3] = 3.0 * t * t;
}

Vec3 bicubic_eval(const Vec3 cp[16], double u, double v, Vec3 *du, Vec3 *dv)
{
    double bu[4], dbu[4], bv[4], dbv[4];
    bicubic_bernstein(u, bu, dbu);
    bicubic_bernstein(v, bv, dbv);
    Vec3 p = v3(0, 0, 0), pu = v3(0, 0, 0), pv = v3(0, 0, 0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            Vec3 c = cp[4 * i + j];
            p = v3_madd(p, c, bu[i] * bv[j]);
            pu = v3_madd(pu, c, dbu[i] * bv[j]);
            pv = v3_madd(pv, c, bu[i] * dbv[j]);
        }
    if (du)
        *du = pu;
    if (dv)
        *dv = pv;
    return p;
}

Vec3 bicubic_normal_at(const Vec3 cp[16], double u, double v, double size2)
{
    for (int k = 0; k < 2; k++) {
        Vec3 du, dv;
        bicubic_eval(cp, u, v, &du, &dv);
        Vec3 n = v3_cross(du, dv);
        if (v3_dot(n, n) > BICUBIC_DEGENERATE_REL * size2 * size2)
            return v3_norm(n);
        u += (u < 0.5 ? 1.0 : -1.0) * BICUBIC_NUDGE;
        v += (v < 0.5 ? 1.0 : -1.0) * BICUBIC_NUDGE;
    }
    return v3(0, 0, 0);
}

/* The two triangles of piece p: corners (u0,v0) (u1,v0) (u1,v1) | (u0,v0)
 * (u1,v1) (u0,v1), as vertex indices. */
static void piece_tri(const Bicubic *b, const BicubicPiece *p, int k, Vec3 q[3], int idx[3])
{
    idx[0] = p->vtx[0];
    idx[1] = p->vtx[k == 0 ? 1 : 2];
    idx[2] = p->vtx[k == 0 ? 2 : 3];
    for (int m = 0; m < 3; m++)
        q[m] = b->pts[idx[m]];
}

static int piece_hits(const Bicubic *b, int pi, const Ray *r, double tmin, double tmax,
                      HitList *out)
{
    const BicubicPiece *p = &b->piece[pi];
    int n = 0;
    for (int k = 0; k < 2; k++) {
        Vec3 q[3];
        int idx[3];
        double t, w[3];
        piece_tri(b, p, k, q, idx);
        if (!triangle_ray(q, r, tmin, tmax, &t, w))
            continue;
        Hit h = {t, &b->base, 2 * pi + k, 0, 0};
        if (k == 0) {
            h.u = p->u0 + (w[1] + w[2]) * p->du;
            h.v = p->v0 + w[2] * p->dv;
        } else {
            h.u = p->u0 + w[1] * p->du;
            h.v = p->v0 + (w[1] + w[2]) * p->dv;
        }
        if (hitlist_push(out, h))
            n++;
    }
    return n;
}

static int bicubic_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                             HitList *out)
{
    const Bicubic *b = (const Bicubic *)o;
    RayBox rb = raybox_pre(r->o, r->d);
    if (!raybox_hit_d(&rb, b->box.lo, b->box.hi, tmin, tmax))
        return 0;
    if (b->exact)
        return bicubic_exact_intersect(b, r, tmin, tmax, out);
    int n = 0;
    for (int bk = 0; bk < b->nblock; bk++) {
        if (!raybox_hit_d(&rb, b->block[bk].lo, b->block[bk].hi, tmin, tmax))
            continue;
        int end = bk * BICUBIC_BLOCK + BICUBIC_BLOCK;
        if (end > b->npiece)
            end = b->npiece;
        for (int pi = bk * BICUBIC_BLOCK; pi < end; pi++)
            if (raybox_hit_d(&rb, b->piece[pi].box.lo, b->piece[pi].box.hi, tmin, tmax))
                n += piece_hits(b, pi, r, tmin, tmax, out);
    }
    return n;
}

static bool bicubic_inside(const Object *o, Vec3 p)
{
    (void)o;
    (void)p;
    return false; /* a patch has no inside (as in POV-Ray) */
}

static Vec3 bicubic_normal(const Object *o, Vec3 p, const Hit *h)
{
    (void)p;
    const Bicubic *b = (const Bicubic *)o;
    if (h->face == BICUBIC_FACE_EXACT) {
        Vec3 ext = v3_sub(b->box.hi, b->box.lo);
        Vec3 n = bicubic_normal_at(b->cp, h->u, h->v, v3_dot(ext, ext));
        return v3_dot(n, n) > 0.0 ? n : v3(0, 1, 0);
    }
    const BicubicPiece *pc = &b->piece[h->face / 2];
    int k = h->face % 2;
    Vec3 q[3];
    int idx[3];
    piece_tri(b, pc, k, q, idx);
    /* Barycentric weights back from the (affine) parameters. */
    double a = (h->u - pc->u0) / pc->du, c = (h->v - pc->v0) / pc->dv;
    double w[3];
    if (k == 0) {
        w[2] = c;
        w[1] = a - c;
    } else {
        w[1] = a;
        w[2] = c - a;
    }
    w[0] = 1.0 - w[1] - w[2];
    Vec3 face = v3_cross(v3_sub(q[1], q[0]), v3_sub(q[2], q[0]));
    Vec3 n = v3(0, 0, 0);
    for (int m = 0; m < 3; m++) {
        Vec3 vn = b->nrm[idx[m]];
        if (v3_dot(vn, vn) == 0.0)
            vn = v3_norm(face);
        n = v3_madd(n, vn, w[m]);
    }
    if (v3_dot(n, n) == 0.0)
        n = face;
    return n;
}

/* uv_mapping: the corners' uv vectors blended bilinearly at the hit's
 * parameters (affine over each triangle of the tessellation, as the
 * parameters are). */
static void bicubic_uv(const Object *o, Vec3 p, const Hit *h, double uv[2])
{
    (void)p;
    const Bicubic *b = (const Bicubic *)o;
    double s = h->v, t = h->u; /* POV-Ray's u, v */
    double w[4] = {(1 - s) * (1 - t), s * (1 - t), s * t, (1 - s) * t};
    uv[0] = uv[1] = 0.0;
    for (int k = 0; k < 4; k++) {
        uv[0] += w[k] * b->uvc[k][0];
        uv[1] += w[k] * b->uvc[k][1];
    }
}

void bicubic_set_uv(Object *o, const double uv[4][2])
{
    Bicubic *b = (Bicubic *)o;
    memcpy(b->uvc, uv, sizeof b->uvc);
}

static BBox bicubic_bounds(const Object *o) { return ((const Bicubic *)o)->box; }

/* The pieces (with flatness > 0) and the corner normals depend on the
 * world-space control points: cut the patch again under its final
 * transform.  Out of memory keeps the object-space cut (a valid
 * tessellation, cut as if untransformed). */
static void bicubic_prepare(Object *o)
{
    Bicubic *b = (Bicubic *)o;
    if (b->exact || o->trans == b->tess_trans)
        return;
    (void)bicubic_tessellate(b, b->arena, o->trans);
}

const ObjectClass bicubic_class = {
    .name = "bicubic_patch",
    .intersect = bicubic_intersect,
    .inside = bicubic_inside,
    .normal = bicubic_normal,
    .bounds = bicubic_bounds,
    .prepare = bicubic_prepare,
    .size = sizeof(Bicubic),
    .uv = bicubic_uv,
};

static int clamp_steps(int s)
{
    return s < 0 ? 0 : s > BICUBIC_MAX_STEPS ? BICUBIC_MAX_STEPS : s;
}

Object *bicubic_new(Arena *a, const Vec3 cp[16], int type, double flatness, int u_steps,
                    int v_steps)
{
    Bicubic *b = arena_alloc(a, sizeof *b);
    if (!b)
        return NULL;
    *b = (Bicubic){0};
    b->base.cls = &bicubic_class;
    for (int k = 0; k < 16; k++)
        b->cp[k] = cp[k];
    b->type = type;
    b->flatness = flatness;
    static const double uv_default[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    memcpy(b->uvc, uv_default, sizeof b->uvc);
    b->nu = 1 << clamp_steps(u_steps);
    b->nv = 1 << clamp_steps(v_steps);
    b->arena = a;
    if (!bicubic_tessellate(b, a, NULL))
        return NULL;
    return &b->base;
}

void bicubic_set_exact(Object *o)
{
    Bicubic *b = (Bicubic *)o;
    b->exact = true;
    BBox cb = {b->cp[0], b->cp[0]};
    for (int k = 1; k < 16; k++) {
        cb.lo = v3_min(cb.lo, b->cp[k]);
        cb.hi = v3_max(cb.hi, b->cp[k]);
    }
    Vec3 ext = v3_sub(cb.hi, cb.lo);
    double pd = BICUBIC_BOX_PAD * v3_len(ext) + 1e-300;
    cb.lo = v3_sub(cb.lo, v3(pd, pd, pd));
    cb.hi = v3_add(cb.hi, v3(pd, pd, pd));
    b->box = cb;
}
