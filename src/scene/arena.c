/* arena.c — scene stage: bump allocator (see arena.h). */
#include "scene/arena.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "util/alloc.h"

#define ARENA_BLOCK_MIN (64 * 1024) /* first blocks small: small scenes stay small */
#define ARENA_BLOCK_MAX (8 * 1024 * 1024)
/* Every scene record holds doubles and pointers, nothing wider, so 8 bytes
 * suffice; 16 cost a 72-byte sphere 8 bytes of padding (10%). */
#define ARENA_ALIGN 8
/* Blocks of at least this size are placed on a 2 MiB boundary and offered
 * to the kernel for transparent huge pages: filling a big arena then takes
 * one page fault per 2 MiB instead of per 4 KiB (on the 1M-sphere loop the
 * faults were a quarter of the parse time). */
#define ARENA_HUGE (2 * 1024 * 1024)

struct ArenaBlock {
    ArenaBlock *next;
    size_t size, used;
    unsigned char *data; /* size bytes, zeroed, ARENA_ALIGN-aligned at least */
};

void arena_init(Arena *a)
{
    a->head = NULL;
    a->used_total = 0;
}

/* A zeroed block of `want` data bytes (calloc: fresh pages are not
 * touched, so nothing is written until the arena hands the bytes out). */
static ArenaBlock *block_new(size_t want)
{
    size_t hdr = (sizeof(ArenaBlock) + ARENA_ALIGN - 1) & ~(size_t)(ARENA_ALIGN - 1);
    size_t extra = want >= ARENA_HUGE ? ARENA_HUGE : 0;
    unsigned char *raw = pt_calloc(1, hdr + want + extra);
    if (!raw)
        return NULL;
    ArenaBlock *b = (ArenaBlock *)raw;
    b->size = want;
    b->used = 0;
    b->data = raw + hdr;
#ifdef MADV_HUGEPAGE
    if (extra) {
        uintptr_t d = ((uintptr_t)b->data + ARENA_HUGE - 1) & ~(uintptr_t)(ARENA_HUGE - 1);
        b->data = (unsigned char *)d;
        /* Advice only: without huge pages the block works the same. */
        (void)madvise(b->data, want & ~(size_t)(ARENA_HUGE - 1), MADV_HUGEPAGE);
    }
#endif
    return b;
}

/* Contract: `size` bytes, ARENA_ALIGN-aligned and zero (blocks start
 * zeroed and bytes are handed out once, so no memset is needed). */
void *arena_alloc(Arena *a, size_t size)
{
    size = (size + ARENA_ALIGN - 1) & ~(size_t)(ARENA_ALIGN - 1);
    ArenaBlock *b = a->head;
    if (!b || b->size - b->used < size) {
        size_t want = b ? b->size * 2 : ARENA_BLOCK_MIN;
        if (want > ARENA_BLOCK_MAX)
            want = ARENA_BLOCK_MAX;
        if (want < size)
            want = size;
        ArenaBlock *nb = block_new(want);
        if (!nb)
            return NULL;
        nb->next = b;
        a->head = b = nb;
    }
    void *p = b->data + b->used;
    b->used += size;
    a->used_total += size;
    return p;
}

void *arena_dup(Arena *a, const void *p, size_t size)
{
    void *q = arena_alloc(a, size);
    if (q)
        memcpy(q, p, size);
    return q;
}

char *arena_strdup(Arena *a, const char *s)
{
    return arena_dup(a, s, strlen(s) + 1);
}

void arena_free(Arena *a)
{
    ArenaBlock *b = a->head;
    while (b) {
        ArenaBlock *n = b->next;
        free(b);
        b = n;
    }
    a->head = NULL;
    a->used_total = 0;
}
