/* mesh.h — lang stage: parsing of mesh and mesh2 (mesh.c).  Used by
 * objects.c only. */
#ifndef PT_LANG_MESH_H
#define PT_LANG_MESH_H

#include "lang/lang.h"

/* Is token kind k mesh or mesh2? */
bool mesh_starts(int k);
/* After `kind '{'`: the mesh's own items, up to its modifiers; never NULL
 * (errors unwind). */
Object *mesh_parse_args(Parser *P, int kind, const Token *kw);

#endif /* PT_LANG_MESH_H */
