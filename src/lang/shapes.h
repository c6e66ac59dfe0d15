/* shapes.h — lang stage: parsing of the primitives and CSG added with
 * issue 3 (cylinder, cone, torus, disc, polygon, triangle, smooth_triangle,
 * union, intersection, difference, merge) and of their modifiers (open,
 * sturm, clipped_by, bounded_by).  Used by objects.c only. */
#ifndef PT_LANG_SHAPES_H
#define PT_LANG_SHAPES_H

#include "lang/lang.h"

/* Is token kind k one of the statements shapes.c parses? */
bool shape_starts(int k);
/* After `kind '{'`: the object's own arguments (a CSG's children, parsed
 * with obj_parse), up to its modifiers; never NULL (errors unwind). */
Object *shape_parse_args(Parser *P, int kind, const Token *kw);
/* If the lookahead is a modifier shapes.c knows (open, sturm, clipped_by,
 * bounded_by), parse it, possibly replacing *o by a clip/bound node around
 * it, and return true. */
bool shape_parse_modifier(Parser *P, Object **o);
/* The object whose texture a texture modifier changes: the clipped or
 * bounded object inside clip/bound nodes, o itself otherwise. */
Object *shape_texture_target(Object *o);
/* The bounded_by rule of top-level object o, once the scene is read: few
 * (fewer objects and lights than the Bounding_Threshold, or Bounding=off)
 * drops the bounds of its sphere, box, triangle, smooth_triangle or plane
 * (CsgBoundRule in scene.h). */
void shape_settle_bounds(Object *o, bool few);
/* POV-Ray 3.7's built-in Bounding_Threshold, measured (its manual says 25;
 * Debian's /etc/povray/3.7/povray.ini sets 3): with no setting, a scene of
 * one sphere and no light keeps a bound a threshold of 2 would drop. */
#define LANG_BOUNDING_THRESHOLD 1
/* (A CSG's texture and interior reach its untextured children when the
 * scene is prepared for rendering: see csg_bounds in src/shapes/csg.c.) */

#endif /* PT_LANG_SHAPES_H */
