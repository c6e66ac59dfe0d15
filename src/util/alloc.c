/* alloc.c — the one allocation path (see alloc.h). */
#include "util/alloc.h"

#include <stdlib.h>

static long fail_countdown = -1;

static int should_fail(void)
{
    if (fail_countdown < 0)
        return 0;
    if (fail_countdown == 0)
        return 1;
    fail_countdown--;
    return 0;
}

void pt_alloc_fail_after(long n) { fail_countdown = n; }

void *pt_malloc(size_t n) { return should_fail() ? NULL : malloc(n ? n : 1); }

void *pt_calloc(size_t n, size_t size) { return should_fail() ? NULL : calloc(n ? n : 1, size ? size : 1); }

void *pt_realloc(void *p, size_t n) { return should_fail() ? NULL : realloc(p, n ? n : 1); }

void pt_free(void *p) { free(p); }
