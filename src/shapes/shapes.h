/* shapes.h — shapes stage: the method tables of the primitives, for code
 * that needs to recognise a kind (tests, the renderer's statistics).  The
 * constructors are declared in scene/scene.h. */
#ifndef PT_SHAPES_H
#define PT_SHAPES_H

#include "scene/scene.h"

extern const ObjectClass sphere_class;
extern const ObjectClass plane_class;
extern const ObjectClass box_class;

/* Box face numbering stored in Hit.face: 2*axis + (0 for the lo side, 1 for
 * the hi side), axis 0 = x, 1 = y, 2 = z. */
enum { BOX_FACE_XLO, BOX_FACE_XHI, BOX_FACE_YLO, BOX_FACE_YHI, BOX_FACE_ZLO, BOX_FACE_ZHI };

#endif /* PT_SHAPES_H */
