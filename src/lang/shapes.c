/* shapes.c — lang stage: the arguments of the issue-3 primitives and of
 * CSG, and the modifiers open, sturm, clipped_by and bounded_by.
 *
 * clipped_by and bounded_by wrap the object in a clip or bound node
 * (csg.c): modifiers after them transform the node, hence the object and
 * its clipping/bounding objects together, as POV-Ray transforms an
 * object's clip and bound lists with it; texture, interior and `inverse`
 * still reach the object itself (shape_core). */
#include "lang/shapes.h"

#include "shapes/csg.h"
#include "shapes/polytri.h"
#include "shapes/shapes.h"

bool shape_starts(int k)
{
    switch (k) {
    case TOK_CYLINDER:
    case TOK_CONE:
    case TOK_TORUS:
    case TOK_QUADRIC:
    case TOK_DISC:
    case TOK_POLYGON:
    case TOK_TRIANGLE:
    case TOK_SMOOTH_TRIANGLE:
    case TOK_UNION:
    case TOK_INTERSECTION:
    case TOK_DIFFERENCE:
    case TOK_MERGE:
        return true;
    default:
        return false;
    }
}

static Object *checked(Parser *P, Object *o)
{
    if (!o)
        lang_nomem(P);
    return o;
}

/* A point of a polygon: a 2-D vector lies in the plane z = 0. */
static Vec3 parse_point(Parser *P)
{
    Token at = P->tok;
    Num n = expr_parse(P);
    if (n.colour)
        lang_error_at(P, &at, PT_ERR_PARSE, "vector expected but found a colour");
    if (n.dim == 1)
        return v3(n.v[0], n.v[0], n.v[0]);
    if (n.dim == 2)
        return v3(n.v[0], n.v[1], 0.0);
    return v3(n.v[0], n.v[1], n.v[2]);
}

static bool is_kind(const Object *o, const ObjectClass *c) { return o->cls == c; }

/* A growable list of objects in the parse arena. */
typedef struct ObjList {
    Object **v;
    int n, cap;
} ObjList;

static void objlist_push(Parser *P, ObjList *l, Object *o)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 8;
        Object **nv = lang_tmp_alloc(P, (size_t)cap * sizeof *nv);
        for (int i = 0; i < l->n; i++)
            nv[i] = l->v[i];
        l->v = nv;
        l->cap = cap;
    }
    l->v[l->n++] = o;
}

/* OBJECTS = { OBJECT }: the objects up to the first non-object. */
static void parse_objects(Parser *P, ObjList *l)
{
    while (obj_starts(P))
        objlist_push(P, l, obj_parse(P));
}

/* POLYGON args = FLOAT ',' POINT { ',' POINT }  (exactly FLOAT points) */
static Object *parse_polygon(Parser *P)
{
    Token nt = P->tok;
    double fn = expr_float(P);
    if (!(fn >= 3.0) || fn > 1e7)
        lang_error_at(P, &nt, PT_ERR_PARSE, "a polygon needs at least 3 points");
    int n = (int)fn;
    Vec3 *pts = lang_tmp_alloc(P, (size_t)n * sizeof *pts);
    for (int i = 0; i < n; i++) {
        lang_comma(P);
        pts[i] = parse_point(P);
    }
    PolygonStatus st;
    bool unclosed;
    Object *o = polygon_new(&P->scene->arena, pts, n, &st, &unclosed);
    if (st == POLYGON_NOMEM)
        lang_nomem(P);
    if (st != POLYGON_OK && st != POLYGON_NOT_PLANAR)
        lang_error_at(P, &nt, PT_ERR_PARSE, "the points of a polygon must not all lie on one line");
    return o;
}

static Object *parse_csg(Parser *P, CsgKind k)
{
    ObjList l = {0};
    parse_objects(P, &l);
    return checked(P, csg_new(&P->scene->arena, k, l.v, l.n));
}

Object *shape_parse_args(Parser *P, int kind, const Token *kw)
{
    Arena *a = &P->scene->arena;
    (void)kw;
    switch (kind) {
    case TOK_CYLINDER: {
        /* cylinder { BASE, CAP, RADIUS [open] } */
        Vec3 b = expr_vector(P);
        lang_comma(P);
        Vec3 c = expr_vector(P);
        lang_comma(P);
        double r = expr_float(P);
        bool open = lang_accept(P, TOK_OPEN);
        return checked(P, cylinder_new(a, b, c, r, open));
    }
    case TOK_CONE: {
        /* cone { BASE, RBASE, CAP, RCAP [open] } */
        Vec3 b = expr_vector(P);
        lang_comma(P);
        double rb = expr_float(P);
        lang_comma(P);
        Vec3 c = expr_vector(P);
        lang_comma(P);
        double rc = expr_float(P);
        bool open = lang_accept(P, TOK_OPEN);
        return checked(P, cone_new(a, b, rb, c, rc, open));
    }
    case TOK_TORUS: {
        /* torus { MAJOR, MINOR [sturm] } */
        double R = expr_float(P);
        lang_comma(P);
        double r = expr_float(P);
        bool sturm = lang_accept(P, TOK_STURM);
        return checked(P, torus_new(a, R, r, sturm));
    }
    case TOK_QUADRIC: {
        /* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J } */
        Vec3 abc = expr_vector(P);
        lang_comma(P);
        Vec3 def = expr_vector(P);
        lang_comma(P);
        Vec3 ghi = expr_vector(P);
        lang_comma(P);
        double j = expr_float(P);
        return checked(P, quadric_new(a, abc, def, ghi, j));
    }
    case TOK_DISC: {
        /* disc { CENTRE, NORMAL, RADIUS [, HOLE] } */
        Vec3 c = expr_vector(P);
        lang_comma(P);
        Vec3 n = expr_vector(P);
        lang_comma(P);
        double r = expr_float(P);
        double hole = 0.0;
        if (lang_accept(P, ','))
            hole = expr_float(P);
        return checked(P, disc_new(a, c, n, r, hole));
    }
    case TOK_POLYGON: return parse_polygon(P);
    case TOK_TRIANGLE: {
        /* triangle { P1, P2, P3 } */
        Vec3 p0 = expr_vector(P);
        lang_comma(P);
        Vec3 p1 = expr_vector(P);
        lang_comma(P);
        Vec3 p2 = expr_vector(P);
        return checked(P, triangle_new(a, p0, p1, p2));
    }
    case TOK_SMOOTH_TRIANGLE: {
        /* smooth_triangle { P1, N1, P2, N2, P3, N3 } */
        Vec3 v[6];
        for (int i = 0; i < 6; i++) {
            if (i)
                lang_comma(P);
            v[i] = expr_vector(P);
        }
        return checked(P, smooth_triangle_new(a, v[0], v[1], v[2], v[3], v[4], v[5]));
    }
    case TOK_UNION: return parse_csg(P, CSG_UNION);
    case TOK_INTERSECTION: return parse_csg(P, CSG_INTERSECTION);
    case TOK_DIFFERENCE: return parse_csg(P, CSG_DIFFERENCE);
    default: return parse_csg(P, CSG_MERGE);
    }
}

static bool is_node(const Object *o, CsgKind k)
{
    return o->cls == &csg_class && ((const Csg *)o)->kind == k;
}

Object *shape_texture_target(Object *o)
{
    while (is_node(o, CSG_CLIP) || is_node(o, CSG_BOUND))
        o = ((Csg *)o)->children[0];
    return o;
}

/* The clip (or bound) node wrapped around o by an earlier modifier. */
static const Csg *find_node(Object *o, CsgKind k)
{
    while (is_node(o, CSG_CLIP) || is_node(o, CSG_BOUND)) {
        if (is_node(o, k))
            return (const Csg *)o;
        o = ((Csg *)o)->children[0];
    }
    return NULL;
}

/* What POV-Ray 3.7 does with a bounded_by on `core` under the options
 * (CsgBoundRule in scene.h; Remove_Bounds, -UR and Split_Unions, +SU). */
static CsgBoundRule bound_rule(const Parser *P, const Object *core)
{
    if (P->opt && P->opt->keep_bounds)
        return CSG_BOUND_KEEP;
    if (core->cls->csg)
        return ((const Csg *)core)->kind == CSG_UNION && P->opt && P->opt->split_unions
                   ? CSG_BOUND_DROP
                   : CSG_BOUND_KEEP;
    if (is_kind(core, &quadric_class))
        return CSG_BOUND_KEEP;
    if (is_kind(core, &sphere_class) || is_kind(core, &box_class) || is_kind(core, &plane_class) ||
        is_kind(core, &triangle_class) || is_kind(core, &smooth_triangle_class))
        return CSG_BOUND_VOLUME_SIMPLE;
    return CSG_BOUND_VOLUME;
}

void shape_settle_bounds(Object *o, bool few)
{
    while (is_node(o, CSG_CLIP) || is_node(o, CSG_BOUND)) {
        Csg *c = (Csg *)o;
        if (c->kind == CSG_BOUND && c->bound_rule == CSG_BOUND_VOLUME_SIMPLE)
            c->bound_rule = few ? CSG_BOUND_DROP : CSG_BOUND_VOLUME;
        o = c->children[0];
    }
}

/* clipped_by '{' ( OBJECTS | bounded_by ) '}'  and
 * bounded_by '{' ( OBJECTS | clipped_by ) '}' */
static void parse_wrapper(Parser *P, Object **op, CsgKind k)
{
    const char *what = k == CSG_CLIP ? "clipped_by" : "bounded_by";
    int other_kw = k == CSG_CLIP ? TOK_BOUNDED_BY : TOK_CLIPPED_BY;
    lang_advance(P);
    Token open = P->tok;
    lang_expect(P, '{');
    ObjList l = {0};
    objlist_push(P, &l, *op);
    if (P->tok.kind == other_kw) {
        Token at = P->tok;
        lang_advance(P);
        const Csg *src = find_node(*op, k == CSG_CLIP ? CSG_BOUND : CSG_CLIP);
        if (!src)
            lang_error_at(P, &at, PT_ERR_PARSE, "%s { %s } but the object has no %s", what,
                          lang_kind_name(other_kw), lang_kind_name(other_kw));
        for (int i = 1; i < src->n; i++)
            objlist_push(P, &l, checked(P, object_copy(&P->scene->arena, src->children[i])));
    } else {
        parse_objects(P, &l);
        if (l.n == 1)
            lang_error(P, "an object expected in %s", what);
    }
    lang_expect_close(P, '}', what, &open);
    Object *node = checked(P, csg_new(&P->scene->arena, k, l.v, l.n));
    if (k == CSG_BOUND)
        ((Csg *)node)->bound_rule = (unsigned char)bound_rule(P, shape_texture_target(*op));
    /* The render flags are read on the outermost object. */
    node->flags = (*op)->flags & ~(unsigned)OBJ_INVERSE;
    *op = node;
}

bool shape_parse_modifier(Parser *P, Object **op)
{
    Object *core = shape_texture_target(*op);
    switch (P->tok.kind) {
    case TOK_OPEN:
        if (is_kind(core, &cylinder_class))
            ((Cylinder *)core)->open = true;
        else if (is_kind(core, &cone_class))
            ((Cone *)core)->open = true;
        else
            lang_error(P, "'open' applies to cylinder and cone only, not to a %s",
                       core->cls->name);
        lang_advance(P);
        return true;
    case TOK_STURM:
        /* POV-Ray accepts sturm on every polynomial shape; only the torus
         * has a choice of solver here. */
        if (is_kind(core, &torus_class))
            ((Torus *)core)->sturm = true;
        lang_advance(P);
        return true;
    case TOK_CLIPPED_BY: parse_wrapper(P, op, CSG_CLIP); return true;
    case TOK_BOUNDED_BY: parse_wrapper(P, op, CSG_BOUND); return true;
    default: return false;
    }
}
