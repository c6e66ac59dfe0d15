/* csg.h — shapes stage: the method table of the CSG nodes (csg.c), for
 * code that needs to recognise a Csg.  csg_new() and object_copy() are
 * declared in scene/scene.h. */
#ifndef PT_SHAPES_CSG_H
#define PT_SHAPES_CSG_H

#include "scene/scene.h"

extern const ObjectClass csg_class;

#endif /* PT_SHAPES_CSG_H */
