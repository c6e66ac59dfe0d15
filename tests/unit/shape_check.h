/* shape_check.h — helpers shared by the shape and CSG unit tests: a check
 * counter and the sorted list of every hit of an object along a ray. */
#ifndef PT_TEST_SHAPE_CHECK_H
#define PT_TEST_SHAPE_CHECK_H

#include <stdio.h>
#include <stdlib.h>

#include "scene/scene.h"

#include "check.h"

static int cmp_hit(const void *a, const void *b)
{
    double x = ((const Hit *)a)->t, y = ((const Hit *)b)->t;
    return x < y ? -1 : x > y;
}

/* All hits of o along (org, dir) in (tmin, tmax), sorted by t, at most cap
 * of them copied to out; the count copied is returned.  The hit list
 * starts on a 4-entry stack buffer on purpose, so growth onto the heap is
 * exercised too. */
static int collect_hits(const Object *o, Vec3 org, Vec3 dir, double tmin, double tmax, Hit *out,
                        int cap)
{
    Hit buf[4];
    HitList hl;
    hitlist_init(&hl, buf, 4);
    Ray r = {org, dir};
    object_intersect(o, &r, tmin, tmax, &hl);
    int n = hl.n < cap ? hl.n : cap;
    for (int i = 0; i < n; i++)
        out[i] = hl.hits[i];
    hitlist_free(&hl);
    qsort(out, (size_t)n, sizeof *out, cmp_hit);
    return n;
}

#endif
