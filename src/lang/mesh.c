/* mesh.c — lang stage: the items of mesh and mesh2.
 *
 * MESH  = mesh '{' { MESH_TRIANGLE } [inside_vector VECTOR] [hierarchy [BOOL]]
 *         { MODIFIER } '}'
 * MESH_TRIANGLE = triangle '{' V ',' V ',' V [uv_vectors V2 ',' V2 ',' V2]
 *                 [TEXTURE] '}'
 *               | smooth_triangle '{' V ',' N ',' V ',' N ',' V ',' N
 *                 [uv_vectors ...] [TEXTURE] '}'
 * MESH2 = mesh2 '{' vertex_vectors '{' COUNT { ',' V } '}'
 *         [normal_vectors '{' COUNT { ',' V } '}']
 *         [uv_vectors '{' COUNT { ',' V2 } '}']
 *         [texture_list '{' COUNT { TEXTURE } '}']
 *         face_indices '{' COUNT { ',' <i,j,k> [',' T [',' T ',' T]] } '}'
 *         [normal_indices '{' COUNT { ',' <i,j,k> } '}']
 *         [uv_indices '{' COUNT { ',' <i,j,k> } '}']
 *         [inside_vector VECTOR] { MODIFIER } '}'
 * Without normal_indices a mesh2 with as many normals as vertices uses the
 * vertex indices for the normals (POV-Ray's rule).  A triangle's own
 * texture (mesh) or texture indices (mesh2: one, or three blended across
 * the triangle by barycentric weights) win over the mesh's texture.  uv
 * vectors give uv_mapping its (u, v) (a mesh2 without uv_indices indexes
 * them by the vertex indices).  Not used (parsed only): hierarchy (the BVH
 * is always built). */
#include "lang/mesh.h"

#include "shapes/mesh.h"
#include <string.h>

bool mesh_starts(int k) { return k == TOK_MESH || k == TOK_MESH2; }

/* A growable array in the parser's temporary arena (freed with it, also
 * when an error unwinds), moved into the scene arena at the end. */
typedef struct Grow {
    void *p;
    size_t n, cap, elem;
} Grow;

static void *grow_push(Parser *P, Grow *g)
{
    if (g->n == g->cap) {
        size_t cap = g->cap ? 2 * g->cap : 256;
        void *np = lang_tmp_alloc(P, cap * g->elem);
        if (g->n)
            memcpy(np, g->p, g->n * g->elem);
        g->p = np;
        g->cap = cap;
    }
    return (char *)g->p + g->elem * g->n++;
}

/* Copy into the scene arena. */
static void *grow_finish(Parser *P, Grow *g)
{
    void *a = arena_alloc(&P->scene->arena, g->n ? g->n * g->elem : 1);
    if (a && g->n)
        memcpy(a, g->p, g->n * g->elem);
    if (!a)
        lang_nomem(P);
    return a;
}

/* The uv vectors of a mesh being collected: uv (entry 0 is (0, 0), for
 * triangles that give none) and one index triple per triangle. */
typedef struct UvGrow {
    Grow uv, idx;
    bool any; /* some triangle gave uv_vectors */
} UvGrow;

static void uv_push(Parser *P, Grow *g, Vec3 v)
{
    double *e = grow_push(P, g);
    e[0] = v.x;
    e[1] = v.y;
}

/* uv_vectors V2 ',' V2 ',' V2 of a mesh triangle (after the keyword);
 * uv[0] must already hold (0, 0). */
static void mesh_tri_uv(Parser *P, UvGrow *g, bool given)
{
    int32_t *ix = grow_push(P, &g->idx);
    for (int k = 0; k < 3; k++) {
        if (!given) {
            ix[k] = 0;
            continue;
        }
        if (k)
            lang_comma(P);
        ix[k] = (int32_t)g->uv.n;
        uv_push(P, &g->uv, expr_vector(P));
    }
    g->any |= given;
}

/* The textures of a mesh's triangles being collected: distinct textures
 * (by pointer) and one set per textured triangle. */
typedef struct TexGrow {
    Grow tex, set;
} TexGrow;

/* A triangle's texture with the #default in force filled in where it
 * still has the built-in pigment or finish (as an object's own texture
 * gets it, items.c).  Measured on POV-Ray 3.7: PyMOL's texture_list
 * entries give only a pigment and take the #default finish. */
static const Texture *tex_defaults(Parser *P, const Texture *t)
{
    const Texture *d = P->def_texture;
    if (!d || (t->pigment != &pigment_default && texture_finish(t) != &finish_default))
        return t;
    Texture *n = lang_alloc(P, sizeof *n);
    *n = *t;
    if (n->pigment == &pigment_default)
        n->pigment = d->pigment; /* n is general, as d is (items.c) */
    if (texture_finish(n) == &finish_default)
        tex_set_finish(P, n, texture_finish(d));
    return n;
}

static int32_t tex_index(Parser *P, TexGrow *g, const Texture *t)
{
    const Texture **all = g->tex.p;
    for (size_t i = g->tex.n; i-- > 0;)
        if (all[i] == t)
            return (int32_t)i;
    *(const Texture **)grow_push(P, &g->tex) = t;
    return (int32_t)(g->tex.n - 1);
}

/* A triangle of a mesh: flat (n = 0) or smooth. */
static void mesh_triangle(Parser *P, Grow *gv, Grow *gn, Grow *gt, TexGrow *gx, UvGrow *gu,
                          bool smooth)
{
    Token open = P->tok;
    lang_expect(P, '{');
    Vec3 p[3], n[3];
    for (int k = 0; k < 3; k++) {
        if (k)
            lang_comma(P);
        p[k] = expr_vector(P);
        if (smooth) {
            lang_comma(P);
            n[k] = expr_vector(P);
        }
    }
    mesh_tri_uv(P, gu, lang_accept(P, TOK_UV_VECTORS));
    const Texture *tx = NULL;
    if (lang_test(P, TOK_TEXTURE))
        tx = tex_defaults(P, tex_parse_texture(P));
    lang_expect_close(P, '}', smooth ? "smooth_triangle" : "triangle", &open);
    MeshTri *t = grow_push(P, gt);
    int base = (int)gv->n;
    /* A zero normal falls back to the face normal (as smooth_triangle). */
    Vec3 face = v3_cross(v3_sub(p[1], p[0]), v3_sub(p[2], p[0]));
    for (int k = 0; k < 3; k++) {
        *(Vec3 *)grow_push(P, gv) = p[k];
        t->v[k] = base + k;
        if (smooth) {
            Vec3 u = v3_len(n[k]) > 0.0 ? v3_norm(n[k]) : v3_norm(face);
            t->n[k] = (int32_t)gn->n;
            *(Vec3 *)grow_push(P, gn) = u;
        } else {
            t->n[k] = -1;
        }
    }
    t->tex = -1;
    if (tx) {
        int32_t *set = grow_push(P, &gx->set);
        set[0] = tex_index(P, gx, tx);
        set[1] = set[2] = -1;
        t->tex = (int32_t)(gx->set.n - 1);
    }
}

static Object *parse_mesh(Parser *P, Mesh **mp)
{
    Grow gv = {NULL, 0, 0, sizeof(Vec3)}, gn = {NULL, 0, 0, sizeof(Vec3)},
         gt = {NULL, 0, 0, sizeof(MeshTri)};
    TexGrow gx = {{NULL, 0, 0, sizeof(const Texture *)}, {NULL, 0, 0, 3 * sizeof(int32_t)}};
    UvGrow gu = {{NULL, 0, 0, 2 * sizeof(double)}, {NULL, 0, 0, 3 * sizeof(int32_t)}, false};
    uv_push(P, &gu.uv, v3(0, 0, 0));
    while (lang_test(P, TOK_TRIANGLE) || lang_test(P, TOK_SMOOTH_TRIANGLE)) {
        bool smooth = lang_test(P, TOK_SMOOTH_TRIANGLE);
        lang_advance(P);
        mesh_triangle(P, &gv, &gn, &gt, &gx, &gu, smooth);
    }
    MeshUv uv = {NULL, 0, NULL};
    if (gu.any) {
        uv.nuv = (int)gu.uv.n;
        uv.uv = grow_finish(P, &gu.uv);
        uv.idx = grow_finish(P, &gu.idx);
    }
    int nv = (int)gv.n, nn = (int)gn.n, nt = (int)gt.n;
    Vec3 *v = grow_finish(P, &gv);
    Vec3 *n = grow_finish(P, &gn);
    MeshTri *t = grow_finish(P, &gt);
    MeshTextures mt = {grow_finish(P, &gx.tex), (int)gx.tex.n, grow_finish(P, &gx.set),
                       (int)gx.set.n};
    Object *o = mesh_new_uv(&P->scene->arena, v, nv, n, nn, t, nt, &mt, &uv);
    if (!o)
        lang_nomem(P);
    *mp = (Mesh *)o;
    return o;
}

/* '{' COUNT then COUNT entries read by `each`, separated by optional commas. */
static int block_count(Parser *P, const char *what)
{
    lang_expect(P, '{');
    Token at = P->tok;
    double c = expr_float(P);
    if (c < 0 || c > 1e9)
        lang_error_at(P, &at, PT_ERR_PARSE, "bad %s count", what);
    return (int)c;
}

static Vec3 *vector_block(Parser *P, const char *what, int *count)
{
    Token open = P->tok;
    int c = block_count(P, what);
    Vec3 *v = arena_alloc(&P->scene->arena, (size_t)(c ? c : 1) * sizeof *v);
    if (!v)
        lang_nomem(P);
    for (int i = 0; i < c; i++) {
        lang_accept(P, ',');
        v[i] = expr_vector(P);
    }
    lang_accept(P, ','); /* a trailing comma (VTK writes one) */
    lang_expect_close(P, '}', what, &open);
    *count = c;
    return v;
}

static int32_t check_index(Parser *P, const Token *at, double x, int n, const char *what)
{
    if (x < 0 || x >= n || x != (double)(int32_t)x)
        lang_error_at(P, at, PT_ERR_PARSE, "%s index %g out of range (0 to %d)", what, x, n - 1);
    return (int32_t)x;
}

static Object *parse_mesh2(Parser *P, Mesh **mp)
{
    Arena *a = &P->scene->arena;
    int nv = 0, nn = 0, nuv = 0, ntex = 0, nt = 0;
    Vec3 *v = NULL, *n = NULL;
    MeshTri *t = NULL;
    if (!lang_test(P, TOK_VERTEX_VECTORS))
        lang_error(P, "mesh2 needs vertex_vectors");
    lang_advance(P);
    v = vector_block(P, "vertex_vectors", &nv);
    if (lang_accept(P, TOK_NORMAL_VECTORS)) {
        n = vector_block(P, "normal_vectors", &nn);
        for (int i = 0; i < nn; i++)
            n[i] = v3_len(n[i]) > 0.0 ? v3_norm(n[i]) : n[i];
    }
    Vec3 *uvv = NULL;
    if (lang_accept(P, TOK_UV_VECTORS))
        uvv = vector_block(P, "uv_vectors", &nuv);
    const Texture **texl = NULL;
    if (lang_accept(P, TOK_TEXTURE_LIST)) {
        Token open = P->tok;
        ntex = block_count(P, "texture_list");
        texl = arena_alloc(a, (size_t)(ntex ? ntex : 1) * sizeof *texl);
        if (!texl)
            lang_nomem(P);
        for (int i = 0; i < ntex; i++) {
            lang_accept(P, ',');
            if (!lang_test(P, TOK_TEXTURE)) {
                char b[128];
                lang_error(P, "texture_list has %d entries but entry %d is %s", ntex, i + 1,
                           lang_describe(&P->tok, b, sizeof b));
            }
            texl[i] = tex_defaults(P, tex_parse_texture(P));
        }
        lang_accept(P, ',');
        lang_expect_close(P, '}', "texture_list", &open);
    }
    int32_t(*sets)[3] = NULL;
    int nsets = 0;
    if (!lang_accept(P, TOK_FACE_INDICES))
        lang_error(P, "mesh2 needs face_indices");
    {
        Token open = P->tok;
        nt = block_count(P, "face_indices");
        t = arena_alloc(a, (size_t)(nt ? nt : 1) * sizeof *t);
        if (ntex)
            sets = arena_alloc(a, (size_t)(nt ? nt : 1) * sizeof *sets);
        if (!t || (ntex && !sets))
            lang_nomem(P);
        for (int i = 0; i < nt; i++) {
            lang_accept(P, ',');
            Token at = P->tok;
            Vec3 f = expr_vector(P);
            t[i].v[0] = check_index(P, &at, f.x, nv, "vertex");
            t[i].v[1] = check_index(P, &at, f.y, nv, "vertex");
            t[i].v[2] = check_index(P, &at, f.z, nv, "vertex");
            t[i].n[0] = t[i].n[1] = t[i].n[2] = -1;
            t[i].tex = -1;
            int32_t ti[3];
            int k = 0;
            Token tt = at;
            for (; k < 3 && lang_test(P, ','); k++) {
                lang_advance(P);
                if (lang_test(P, '<') || lang_test(P, '}'))
                    break; /* the comma separated faces */
                tt = P->tok;
                if (!ntex)
                    lang_error(P, "face_indices gives a texture index but there is no "
                                  "texture_list");
                ti[k] = check_index(P, &tt, expr_float(P), ntex, "texture");
            }
            if (k == 2)
                lang_error_at(P, &tt, PT_ERR_PARSE,
                              "face_indices entry has 2 texture indices (1 or 3 expected)");
            if (k) {
                sets[nsets][0] = ti[0];
                sets[nsets][1] = k == 3 ? ti[1] : -1;
                sets[nsets][2] = k == 3 ? ti[2] : -1;
                t[i].tex = nsets++;
            }
        }
        lang_accept(P, ',');
        lang_expect_close(P, '}', "face_indices", &open);
    }
    bool have_ni = false;
    if (lang_accept(P, TOK_NORMAL_INDICES)) {
        Token open = P->tok;
        int c = block_count(P, "normal_indices");
        if (c != nt)
            lang_error_at(P, &open, PT_ERR_PARSE,
                          "normal_indices has %d entries, face_indices %d", c, nt);
        for (int i = 0; i < c; i++) {
            lang_accept(P, ',');
            Token at = P->tok;
            Vec3 f = expr_vector(P);
            t[i].n[0] = check_index(P, &at, f.x, nn, "normal");
            t[i].n[1] = check_index(P, &at, f.y, nn, "normal");
            t[i].n[2] = check_index(P, &at, f.z, nn, "normal");
        }
        lang_accept(P, ',');
        lang_expect_close(P, '}', "normal_indices", &open);
        have_ni = true;
    }
    if (!have_ni && nn > 0 && nn == nv)
        for (int i = 0; i < nt; i++)
            for (int k = 0; k < 3; k++)
                t[i].n[k] = t[i].v[k];
    MeshUv uv = {NULL, 0, NULL};
    if (nuv > 0) {
        double(*u2)[2] = arena_alloc(a, (size_t)nuv * sizeof *u2);
        uv.idx = arena_alloc(a, (size_t)(nt ? nt : 1) * sizeof *uv.idx);
        if (!u2 || !uv.idx)
            lang_nomem(P);
        for (int i = 0; i < nuv; i++) {
            u2[i][0] = uvv[i].x;
            u2[i][1] = uvv[i].y;
        }
        uv.uv = (const double(*)[2])u2;
        uv.nuv = nuv;
    }
    if (lang_test(P, TOK_UV_INDICES)) {
        Token kw = P->tok;
        lang_advance(P);
        Token open = P->tok;
        int c = block_count(P, "uv_indices");
        if (!uv.idx)
            lang_error_at(P, &kw, PT_ERR_PARSE, "uv_indices without uv_vectors");
        if (c != nt)
            lang_error_at(P, &open, PT_ERR_PARSE, "uv_indices has %d entries, face_indices %d",
                          c, nt);
        for (int i = 0; i < c; i++) {
            lang_accept(P, ',');
            Token at = P->tok;
            Vec3 f = expr_vector(P);
            uv.idx[i][0] = check_index(P, &at, f.x, nuv, "uv");
            uv.idx[i][1] = check_index(P, &at, f.y, nuv, "uv");
            uv.idx[i][2] = check_index(P, &at, f.z, nuv, "uv");
        }
        lang_accept(P, ',');
        lang_expect_close(P, '}', "uv_indices", &open);
    } else if (uv.idx) {
        /* POV-Ray's rule, as for normals: the vertex indices index the uv
         * vectors too (measured: a mesh2 with as many uv_vectors as
         * vertices and no uv_indices blends them per vertex). */
        for (int i = 0; i < nt; i++)
            for (int k = 0; k < 3; k++) {
                if (t[i].v[k] >= nuv)
                    lang_error_at(P, &P->tok, PT_ERR_PARSE,
                                  "mesh2 has %d uv_vectors and no uv_indices, but face %d uses "
                                  "vertex %d",
                                  nuv, i, (int)t[i].v[k]);
                uv.idx[i][k] = t[i].v[k];
            }
    }
    /* A smooth triangle whose normals are all zero is drawn flat. */
    for (int i = 0; i < nt; i++)
        if (t[i].n[0] >= 0 && v3_len(n[t[i].n[0]]) == 0.0 && v3_len(n[t[i].n[1]]) == 0.0 &&
            v3_len(n[t[i].n[2]]) == 0.0)
            t[i].n[0] = t[i].n[1] = t[i].n[2] = -1;
    MeshTextures mt = {texl, ntex, (const int32_t(*)[3])sets, nsets};
    Object *o = mesh_new_uv(a, v, nv, n, nn, t, nt, &mt, &uv);
    if (!o)
        lang_nomem(P);
    *mp = (Mesh *)o;
    return o;
}

Object *mesh_parse_args(Parser *P, int kind, const Token *kw)
{
    Mesh *m = NULL;
    Object *o;
    Binding *b = P->tok.kind == TOK_IDENT ? sym_lookup(&P->tok) : NULL;
    if (b && b->val.kind == VAL_OBJECT && b->val.p.obj->cls == &mesh_class) {
        /* mesh2 { MESH_IDENT ... } (FreeCAD writes it): a copy of a declared
         * mesh, its triangles shared, with the modifiers that follow. */
        o = obj_copy(P, b->val.p.obj, &P->tok);
        m = (Mesh *)o;
        lang_advance(P);
    } else if (b && b->val.kind == VAL_OBJECT) {
        lang_error(P, "%s expected but found a %s identifier '%s'", lang_kind_name(kw->kind),
                   b->val.p.obj->cls->name, P->tok.str);
    } else {
        o = kind == TOK_MESH ? parse_mesh(P, &m) : parse_mesh2(P, &m);
    }
    for (;;) {
        if (lang_accept(P, TOK_INSIDE_VECTOR)) {
            Token at = P->tok;
            Vec3 iv = expr_vector(P);
            if (v3_len(iv) == 0.0)
                lang_error_at(P, &at, PT_ERR_PARSE, "inside_vector must not be zero");
            m->has_inside = true;
            m->inside_vector = v3_norm(iv);
        } else if (lang_accept(P, TOK_HIERARCHY)) {
            if (expr_starts(P))
                (void)expr_float(P);
        } else {
            break;
        }
    }
    return o;
}
