/* alloc.c — the one allocation path (see alloc.h). */
#include "util/alloc.h"

#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>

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

/* Size of a transparent huge page (x86-64 and arm64 with 4 KiB pages). */
#define PT_HUGE_PAGE ((size_t)2 << 20)
/* Buffers from this size up get huge pages.  Measured on the 2-core VMs
 * this project runs on: a first touch costs ~20-25 us per 4 KiB page and
 * ~130 us per 2 MiB huge page (zeroing included), so a huge page pays for
 * itself once 7 of its 512 small pages would be touched; a 320x240
 * framebuffer (1.2 MB) took 3 ms of a 13 ms trace in small page faults. */
#define PT_BIG_MIN ((size_t)512 << 10)

/* The buffer comes from calloc (fresh pages, zero without being written,
 * and tracked by leak checkers), over-allocated so that an aligned start
 * with the raw pointer stored just before it fits; the madvise is advice
 * only, the buffer works the same without huge pages. */
void *pt_big_calloc(size_t n)
{
    size_t align = n >= PT_BIG_MIN ? PT_HUGE_PAGE : 16;
    size_t len = (n + align - 1) & ~(align - 1);
    if (len < n || len > SIZE_MAX - align - sizeof(void *))
        return NULL;
    unsigned char *raw = pt_calloc(1, len + align + sizeof(void *));
    if (!raw)
        return NULL;
    uintptr_t a = ((uintptr_t)(raw + sizeof(void *)) + align - 1) & ~(uintptr_t)(align - 1);
    ((void **)a)[-1] = raw;
#ifdef MADV_HUGEPAGE
    if (align == PT_HUGE_PAGE)
        (void)madvise((void *)a, len, MADV_HUGEPAGE);
#endif
    return (void *)a;
}

void pt_big_free(void *p)
{
    if (p)
        pt_free(((void **)p)[-1]);
}

void pt_advise_huge(void *p, size_t n)
{
#ifdef MADV_HUGEPAGE
    uintptr_t a = ((uintptr_t)p + PT_HUGE_PAGE - 1) & ~(uintptr_t)(PT_HUGE_PAGE - 1);
    uintptr_t e = ((uintptr_t)p + n) & ~(uintptr_t)(PT_HUGE_PAGE - 1);
    if (e > a)
        (void)madvise((void *)a, e - a, MADV_HUGEPAGE);
#else
    (void)p;
    (void)n;
#endif
}
