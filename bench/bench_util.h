/* bench_util.h — bench: the clock, the seeded generator and the sort
 * comparator the C benchmark programs share. */
#ifndef PT_BENCH_UTIL_H
#define PT_BENCH_UTIL_H

#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* xorshift64 (Marsaglia 2003); each program sets its own seed in rs. */
static unsigned long long rs;
static double rnd(void)
{
    rs ^= rs << 13;
    rs ^= rs >> 7;
    rs ^= rs << 17;
    return (double)(rs >> 11) * (1.0 / 9007199254740992.0);
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

#endif
