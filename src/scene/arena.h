/* arena.h — scene stage: a bump allocator.  Everything a scene (or a parse)
 * allocates comes from one arena and is released by one arena_free(). */
#ifndef PT_ARENA_H
#define PT_ARENA_H

#include <stddef.h>

typedef struct ArenaBlock ArenaBlock;

typedef struct Arena {
    ArenaBlock *head;
    size_t used_total; /* bytes handed out, for statistics */
} Arena;

void arena_init(Arena *a);
/* Zeroed memory aligned to 8 bytes (enough for the doubles, pointers and
 * integers scene records hold; not for long double or vector types), or
 * NULL if out of memory. */
void *arena_alloc(Arena *a, size_t size);
/* Copy of `size` bytes at p, or NULL. */
void *arena_dup(Arena *a, const void *p, size_t size);
char *arena_strdup(Arena *a, const char *s);
void arena_free(Arena *a);

#endif /* PT_ARENA_H */
