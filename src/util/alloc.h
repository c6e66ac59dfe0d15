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
/* Make the allocation after `n` more succeed fail (n < 0: never fail). */
void pt_alloc_fail_after(long n);

#endif
