/* alloc.h — the one allocation path.  A test build can make the Nth
 * allocation fail (pt_alloc_fail_after) to prove that out-of-memory is
 * handled everywhere without leaks. */
#ifndef PT_ALLOC_H
#define PT_ALLOC_H

#include <stddef.h>

void *pt_malloc(size_t n);
void *pt_calloc(size_t n, size_t size);
void *pt_realloc(void *p, size_t n);
void pt_free(void *p);
/* Contract: n zeroed bytes, 16-byte aligned, for a large buffer filled
 * soon after (a framebuffer, a sample grid, a BVH array); NULL when out
 * of memory.  From PT_BIG_MIN bytes up the buffer starts on a 2 MiB
 * boundary and is offered to the kernel for transparent huge pages, so
 * filling it takes a page fault per 2 MiB instead of per 4 KiB.  Free
 * with pt_big_free (never pt_free); pt_big_free(NULL) does nothing. */
void *pt_big_calloc(size_t n);
void pt_big_free(void *p);
/* Advice: transparent huge pages for the part of [p, p + n) that lies on
 * 2 MiB boundaries, for a malloc'd array about to be filled (the buffer
 * works the same without them). */
void pt_advise_huge(void *p, size_t n);
/* Make the allocation after `n` more succeed fail (n < 0: never fail). */
void pt_alloc_fail_after(long n);

#endif
