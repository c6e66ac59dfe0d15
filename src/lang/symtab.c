/* symtab.c — lang stage: identifier bindings.  Each interned name carries a
 * stack of bindings, innermost first; #declare writes the innermost
 * binding (a new name: the global one), #local the binding of the current
 * scope (one scope per include file and macro call),
 * and leaving a file drops the bindings of its scope.  Bindings live in
 * the parse arena; those of closed scopes are reused (a free list), so a
 * million macro calls do not grow it. */
#include "lang/lang.h"

const char *sym_kind_name(ValKind k)
{
    switch (k) {
    case VAL_FLOAT: return "float";
    case VAL_VECTOR: return "vector";
    case VAL_COLOUR: return "colour";
    case VAL_STRING: return "string";
    case VAL_OBJECT: return "object";
    case VAL_PIGMENT: return "pigment";
    case VAL_FINISH: return "finish";
    case VAL_TEXTURE: return "texture";
    case VAL_INTERIOR: return "interior";
    case VAL_MAP: return "map";
    case VAL_MATERIAL: return "material";
    case VAL_TRANSFORM: return "transform";
    case VAL_CAMERA: return "camera";
    case VAL_MACRO: return "macro";
    case VAL_ARRAY: return "array";
    case VAL_FUNCTION: return "function";
    default: return "undefined";
    }
}

void sym_define_alias(Parser *P, Intern *name, Binding *target)
{
    Value none = {.kind = VAL_NONE};
    sym_define(P, name, &none, false);
    name->binding->alias = target->alias ? target->alias : target;
}

/* Contract: a #declare of a name that exists assigns its most local
 * binding (POV-Ray's rule: a macro's `#local S = ...; #declare S = ...`
 * changes the local S), and creates a global binding otherwise; a #local
 * replaces or creates the binding of the current scope.  Either, on a
 * parameter passed by reference, assigns the caller's variable. */
void sym_define(Parser *P, Intern *name, const Value *v, bool global)
{
    Binding *top = name->binding;
    if (top && top->alias && (global || top->depth == P->scope)) {
        top->alias->val = *v;
        return;
    }
    if (top && global) {
        top->val = *v;
        return;
    }
    int depth = global ? 0 : P->scope;
    Binding **link = &name->binding;
    while (*link && (*link)->depth > depth)
        link = &(*link)->below;
    if (*link && (*link)->depth == depth) {
        (*link)->val = *v;
        return;
    }
    Binding *b = P->bind_free;
    if (b)
        P->bind_free = b->next_local;
    else
        b = lang_tmp_alloc(P, sizeof *b);
    b->val = *v;
    b->alias = NULL;
    b->depth = depth;
    b->name = name;
    b->below = *link;
    b->next_local = NULL;
    *link = b;
    if (depth > 0) {
        b->next_local = P->locals;
        P->locals = b;
    }
}

void sym_undef(Intern *name)
{
    if (name->binding)
        name->binding = name->binding->below;
}

void sym_pop_scope(Parser *P)
{
    while (P->locals && P->locals->depth >= P->scope) {
        Binding *b = P->locals;
        /* Unlink b from its name's stack, wherever #undef left it. */
        for (Binding **link = &b->name->binding; *link; link = &(*link)->below) {
            if (*link == b) {
                *link = b->below;
                break;
            }
        }
        P->locals = b->next_local;
        /* Nothing refers to a closed scope's binding any more (aliases
         * point outwards only): keep it for the next definition. */
        b->next_local = P->bind_free;
        P->bind_free = b;
    }
}
