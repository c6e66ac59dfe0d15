/* check.h — the unit tests' check counter: check(ok, what) counts a check
 * and prints "FAIL: what" when ok is false; each test reports `checks` and
 * `failures` at its end and exits non-zero on any failure. */
#ifndef PT_TEST_CHECK_H
#define PT_TEST_CHECK_H

#include <stdio.h>

static int failures, checks;

static void check(int ok, const char *what)
{
    checks++;
    if (!ok) {
        failures++;
        printf("FAIL: %s\n", what);
    }
}

#endif /* PT_TEST_CHECK_H */
