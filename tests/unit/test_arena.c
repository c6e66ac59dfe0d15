/* test_arena.c — unit tests of the scene stage's bump allocator
 * (src/scene/arena.c): every allocation is zeroed, 8-byte aligned and
 * disjoint from the others, across small blocks, the large blocks placed
 * for huge pages, and requests bigger than any block; running out of
 * memory gives NULL. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "scene/arena.h"
#include "util/alloc.h"

#include "check.h"

static int all_zero(const unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (p[i])
            return 0;
    return 1;
}

/* Many allocations of varying sizes (1..200 bytes, and now and then one
 * of several MiB): each must be zero when handed out, aligned, and keep
 * the byte pattern written into it while all the others are written. */
static void test_many(void)
{
    enum { N = 200000 };
    static unsigned char *ptr[N];
    static uint32_t len[N];
    Arena a;
    arena_init(&a);
    int zero = 1, aligned = 1;
    size_t total = 0;
    for (int i = 0; i < N; i++) {
        size_t n = (i % 5000 == 4999) ? (size_t)(3 + i % 7) * 1024 * 1024 : (size_t)(1 + (i * 37) % 200);
        ptr[i] = arena_alloc(&a, n);
        len[i] = (uint32_t)n;
        if (!ptr[i]) {
            check(0, "arena: allocation failed");
            arena_free(&a);
            return;
        }
        zero &= all_zero(ptr[i], n);
        aligned &= ((uintptr_t)ptr[i] % 8) == 0;
        memset(ptr[i], (i % 251) + 1, n);
        total += (n + 7) & ~(size_t)7;
    }
    check(zero, "arena: fresh allocations are zero");
    check(aligned, "arena: allocations are 8-byte aligned");
    check(a.used_total == total, "arena: used_total counts the rounded sizes");
    int kept = 1;
    for (int i = 0; i < N; i++) {
        unsigned char v = (unsigned char)((i % 251) + 1);
        if (ptr[i][0] != v || ptr[i][len[i] - 1] != v || ptr[i][len[i] / 2] != v)
            kept = 0;
    }
    check(kept, "arena: allocations do not overlap");
    arena_free(&a);
    check(a.head == NULL && a.used_total == 0, "arena: freed");
}

static void test_big_and_dup(void)
{
    Arena a;
    arena_init(&a);
    size_t big = 20u * 1024 * 1024; /* more than the largest block */
    unsigned char *p = arena_alloc(&a, big);
    check(p && all_zero(p, big), "arena: oversized request is zeroed");
    if (p)
        memset(p, 0xab, big);
    char *s = arena_strdup(&a, "sphere");
    check(s && strcmp(s, "sphere") == 0 && (uintptr_t)s % 8 == 0, "arena: strdup");
    check(p && p[big - 1] == 0xab, "arena: oversized block intact after strdup");
    pt_alloc_fail_after(0);
    void *q = arena_alloc(&a, 30u * 1024 * 1024);
    pt_alloc_fail_after(-1);
    check(q == NULL, "arena: out of memory gives NULL");
    arena_free(&a);
}

/* util/alloc.c's large buffers: zeroed, aligned (2 MiB from 512 KiB up,
 * 16 bytes below), writable to the last byte, apart from each other;
 * out of memory gives NULL; freeing NULL does nothing. */
static void test_big_calloc(void)
{
    size_t sizes[] = {1, 100, 4096, (512u << 10) - 1, 512u << 10, 1228800, 2u << 20, (5u << 20) + 3};
    enum { NS = sizeof sizes / sizeof sizes[0] };
    unsigned char *p[NS];
    for (int i = 0; i < NS; i++) {
        size_t n = sizes[i];
        p[i] = pt_big_calloc(n);
        size_t align = n >= (512u << 10) ? (2u << 20) : 16;
        char what[80];
        snprintf(what, sizeof what, "big_calloc: %zu bytes, aligned to %zu and zeroed", n, align);
        check(p[i] && (uintptr_t)p[i] % align == 0 && all_zero(p[i], n), what);
        if (p[i])
            memset(p[i], 0x40 + i, n);
    }
    for (int i = 0; i < NS; i++) {
        size_t n = sizes[i];
        check(p[i] && p[i][0] == 0x40 + i && p[i][n - 1] == 0x40 + i, "big_calloc: contents kept");
        pt_big_free(p[i]);
    }
    pt_big_free(NULL);
    pt_alloc_fail_after(0);
    void *q = pt_big_calloc(3u << 20);
    pt_alloc_fail_after(-1);
    check(q == NULL, "big_calloc: out of memory gives NULL");
    check(pt_big_calloc(SIZE_MAX - 8) == NULL, "big_calloc: a size that cannot be padded gives NULL");
}

int main(void)
{
    test_many();
    test_big_and_dup();
    test_big_calloc();
    printf("test_arena: %d checks, %d failures\n", checks, failures);
    return failures ? 1 : 0;
}
