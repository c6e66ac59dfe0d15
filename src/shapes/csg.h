/* csg.h — shapes stage: the method table of the CSG nodes (csg.c), for
 * code that needs to recognise a Csg.  csg_new() and object_copy() are
 * declared in scene/scene.h. */
#ifndef PT_SHAPES_CSG_H
#define PT_SHAPES_CSG_H

#include "scene/scene.h"

extern const ObjectClass csg_class;

/* Contract (csg_region.c): a world box for the hits of node c (its
 * children prepared), at most `known` (the box its children's boxes give):
 * narrower when plane, quadric, sphere or box children of an intersection,
 * difference or clipped_by node bound a region `known` does not; `known`
 * itself otherwise.  Never cuts off a hit. */
BBox csg_region_box(const Csg *c, BBox known);

#endif /* PT_SHAPES_CSG_H */
