/* patch.h — lang stage: parsing of bicubic_patch (patch.c).  Used by
 * objects.c only. */
#ifndef PT_LANG_PATCH_H
#define PT_LANG_PATCH_H

#include "lang/lang.h"

/* Is token kind k a statement patch.c parses? */
bool patch_starts(int k);
/* After `kind '{'`: the object's own items, up to its modifiers; never
 * NULL (errors unwind). */
Object *patch_parse_args(Parser *P, int kind, const Token *kw);

#endif /* PT_LANG_PATCH_H */
