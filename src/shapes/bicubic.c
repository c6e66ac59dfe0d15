/* bicubic.c — shapes stage: bicubic_patch in POV-Ray 3.7's tessellation.
 *
 * What POV-Ray renders (measured with small orthographic renders of flat,
 * bent patches): the parameter square is cut into 2^u_steps x 2^v_steps
 * equal sub-patches, u along the first control-point index (the rows of
 * four given in the scene) and v along the second; each sub-patch is the
 * two triangles of its corner points split along the diagonal from its
 * (u0,v0) corner to its (u1,v1) corner.  With u_steps = v_steps = 0 a
 * patch whose corners form a dart in projection renders as the dart, which
 * fixes the diagonal.  The triangles are shaded smooth: the normal is the
 * barycentric blend of the true surface normals at the three corners.
 *
 * Each triangle is intersected with the watertight routine of triangle.c,
 * so neighbouring sub-patches never let a ray slip between them.  A
 * two-level grid of boxes (blocks of cells, then cells) skips most of
 * them.  Hit.face is the triangle (2*cell + 0|1); Hit.u, Hit.v are the
 * patch parameters at the hit (affine over each triangle). */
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
/* Boxes are padded by this fraction of the patch size, so rounding in the
 * slab test never rejects a cell whose triangle the ray touches. */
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

/* Unit normal at (u, v); a degenerate one is sampled nudged toward the
 * centre; zero if the patch is degenerate there as well. */
static Vec3 patch_normal(const Vec3 cp[16], double u, double v, double size2)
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

static BBox box_empty(void)
{
    BBox b = {v3(INFINITY, INFINITY, INFINITY), v3(-INFINITY, -INFINITY, -INFINITY)};
    return b;
}

static void box_add(BBox *b, Vec3 p)
{
    b->lo = v3_min(b->lo, p);
    b->hi = v3_max(b->hi, p);
}

static void box_join(BBox *b, const BBox *c)
{
    b->lo = v3_min(b->lo, c->lo);
    b->hi = v3_max(b->hi, c->hi);
}

/* The two triangles of cell (i, j): corners in grid order. */
static void cell_tri(const Bicubic *b, int i, int j, int k, Vec3 p[3], int idx[3])
{
    int w = b->nv + 1;
    int c00 = i * w + j, c10 = (i + 1) * w + j, c11 = (i + 1) * w + j + 1, c01 = i * w + j + 1;
    if (k == 0) {
        idx[0] = c00;
        idx[1] = c10;
        idx[2] = c11;
    } else {
        idx[0] = c00;
        idx[1] = c11;
        idx[2] = c01;
    }
    for (int m = 0; m < 3; m++)
        p[m] = b->pts[idx[m]];
}

static int cell_hits(const Bicubic *b, int i, int j, const Ray *r, double tmin, double tmax,
                     HitList *out)
{
    int n = 0;
    for (int k = 0; k < 2; k++) {
        Vec3 p[3];
        int idx[3];
        double t, w[3];
        cell_tri(b, i, j, k, p, idx);
        if (!triangle_ray(p, r, tmin, tmax, &t, w))
            continue;
        /* Parameters: corners (u0,v0) (u1,v0) (u1,v1) | (u0,v0) (u1,v1) (u0,v1). */
        double du = 1.0 / b->nu, dv = 1.0 / b->nv;
        double u0 = i * du, v0 = j * dv;
        Hit h = {t, &b->base, 2 * (i * b->nv + j) + k, 0, 0};
        if (k == 0) {
            h.u = u0 + (w[1] + w[2]) * du;
            h.v = v0 + w[2] * dv;
        } else {
            h.u = u0 + w[1] * du;
            h.v = v0 + (w[1] + w[2]) * dv;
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
    for (int bi = 0; bi < b->nbu; bi++)
        for (int bj = 0; bj < b->nbv; bj++) {
            if (!raybox_hit_d(&rb, b->block[bi * b->nbv + bj].lo, b->block[bi * b->nbv + bj].hi, tmin,
                              tmax))
                continue;
            int ie = bi * b->bs + b->bs, je = bj * b->bs + b->bs;
            if (ie > b->nu)
                ie = b->nu;
            if (je > b->nv)
                je = b->nv;
            for (int i = bi * b->bs; i < ie; i++)
                for (int j = bj * b->bs; j < je; j++)
                    if (raybox_hit_d(&rb, b->cell[i * b->nv + j].lo, b->cell[i * b->nv + j].hi,
                                     tmin, tmax))
                        n += cell_hits(b, i, j, r, tmin, tmax, out);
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
        Vec3 n = patch_normal(b->cp, h->u, h->v, v3_dot(ext, ext));
        return v3_dot(n, n) > 0.0 ? n : v3(0, 1, 0);
    }
    int cell = h->face / 2, k = h->face % 2;
    int i = cell / b->nv, j = cell % b->nv;
    Vec3 q[3];
    int idx[3];
    cell_tri(b, i, j, k, q, idx);
    /* Barycentric weights back from the (affine) parameters. */
    double a = h->u * b->nu - i, c = h->v * b->nv - j;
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

const ObjectClass bicubic_class = {
    .name = "bicubic_patch",
    .intersect = bicubic_intersect,
    .inside = bicubic_inside,
    .normal = bicubic_normal,
    .bounds = bicubic_bounds,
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
    size_t np = (size_t)(b->nu + 1) * (size_t)(b->nv + 1);
    b->pts = arena_alloc(a, np * sizeof *b->pts);
    b->nrm = arena_alloc(a, np * sizeof *b->nrm);
    b->cell = arena_alloc(a, (size_t)b->nu * (size_t)b->nv * sizeof *b->cell);
    b->bs = 8;
    b->nbu = (b->nu + b->bs - 1) / b->bs;
    b->nbv = (b->nv + b->bs - 1) / b->bs;
    b->block = arena_alloc(a, (size_t)b->nbu * (size_t)b->nbv * sizeof *b->block);
    if (!b->pts || !b->nrm || !b->cell || !b->block)
        return NULL;
    BBox cb = box_empty();
    for (int k = 0; k < 16; k++)
        box_add(&cb, cp[k]);
    Vec3 ext = v3_sub(cb.hi, cb.lo);
    double size2 = v3_dot(ext, ext);
    for (int i = 0; i <= b->nu; i++)
        for (int j = 0; j <= b->nv; j++) {
            double u = (double)i / b->nu, v = (double)j / b->nv;
            b->pts[i * (b->nv + 1) + j] = bicubic_eval(cp, u, v, NULL, NULL);
            b->nrm[i * (b->nv + 1) + j] = patch_normal(cp, u, v, size2);
        }
    double pd = BICUBIC_BOX_PAD * sqrt(size2) + 1e-300;
    Vec3 pad = v3(pd, pd, pd);
    b->box = box_empty();
    for (int i = 0; i < b->nbu * b->nbv; i++)
        b->block[i] = box_empty();
    for (int i = 0; i < b->nu; i++)
        for (int j = 0; j < b->nv; j++) {
            BBox c = box_empty();
            int w = b->nv + 1;
            box_add(&c, b->pts[i * w + j]);
            box_add(&c, b->pts[i * w + j + 1]);
            box_add(&c, b->pts[(i + 1) * w + j]);
            box_add(&c, b->pts[(i + 1) * w + j + 1]);
            c.lo = v3_sub(c.lo, pad);
            c.hi = v3_add(c.hi, pad);
            b->cell[i * b->nv + j] = c;
            box_join(&b->block[(i / b->bs) * b->nbv + j / b->bs], &c);
            box_join(&b->box, &c);
        }
    return &b->base;
}

void bicubic_set_exact(Object *o)
{
    Bicubic *b = (Bicubic *)o;
    b->exact = true;
    BBox cb = box_empty();
    for (int k = 0; k < 16; k++)
        box_add(&cb, b->cp[k]);
    Vec3 ext = v3_sub(cb.hi, cb.lo);
    double pd = BICUBIC_BOX_PAD * v3_len(ext) + 1e-300;
    cb.lo = v3_sub(cb.lo, v3(pd, pd, pd));
    cb.hi = v3_add(cb.hi, v3(pd, pd, pd));
    b->box = cb;
}
