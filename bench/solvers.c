/* solvers.c — bench stage: speed versus accuracy of the two quartic solvers
 * (poly_quartic_closed, poly_quartic_sturm) on torus ray quartics.
 * Reads the lines of bench/solvers_exact (family, 5 coefficients, the exact
 * roots), times each solver over each family (nanoseconds per call, best of
 * BENCH_REPEATS passes) and measures its roots against the exact ones.
 * Usage: solvers quartics.txt > table.txt; also writes solvers.dat (for
 * gnuplot) in the current directory. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "math/poly.h"

#define BENCH_REPEATS 5
#define MAX_Q 200000

typedef struct Quartic {
    int fam;
    double c[5];
    int nr;
    double r[4];
} Quartic;

static const char *fam_names[] = {"ordinary", "grazing", "thin"};

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: solvers quartics.txt\n");
        return 2;
    }
    FILE *f = fopen(argv[1], "r");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    Quartic *q = malloc(sizeof *q * MAX_Q);
    if (!q)
        return 2;
    int n = 0;
    char fam[32];
    while (n < MAX_Q && fscanf(f, "%31s", fam) == 1) {
        Quartic *x = &q[n];
        x->fam = -1;
        for (int k = 0; k < 3; k++)
            if (!strcmp(fam, fam_names[k]))
                x->fam = k;
        if (fscanf(f, "%lf %lf %lf %lf %lf %d", &x->c[0], &x->c[1], &x->c[2], &x->c[3], &x->c[4], &x->nr) != 6 ||
            x->nr < 0 || x->nr > 4 || x->fam < 0)
            break;
        for (int k = 0; k < x->nr; k++)
            if (fscanf(f, "%lf", &x->r[k]) != 1)
                x->nr = -1;
        if (x->nr >= 0)
            n++;
    }
    fclose(f);
    typedef int (*Fn)(const double *, double, double, double *);
    const Fn fns[2] = {poly_quartic_closed, poly_quartic_sturm};
    const char *mnames[2] = {"closed", "sturm"};
    FILE *dat = fopen("solvers.dat", "w");
    printf("quartic solvers on torus ray quartics (exact roots: CGAL Gmpq Sturm + MPFR)\n");
    printf("%-9s %-7s %6s %9s %12s %12s %12s %7s %7s\n", "family", "method", "polys", "ns/call",
           "median|dr|", "p99|dr|", "max|dr|", "missed", "false");
    double *errs = malloc(sizeof(double) * 4 * (size_t)n);
    volatile double sink = 0;
    for (int fa = 0; fa < 3; fa++)
        for (int m = 0; m < 2; m++) {
            /* timing */
            double best = INFINITY;
            long calls = 0;
            for (int rep = 0; rep < BENCH_REPEATS; rep++) {
                double t0 = now_ns();
                long c = 0;
                for (int i = 0; i < n; i++) {
                    if (q[i].fam != fa)
                        continue;
                    double r[4];
                    int k = fns[m](q[i].c, -3.0, 3.0, r);
                    sink += k ? r[0] : 0.0;
                    c++;
                }
                double dt = now_ns() - t0;
                if (c && dt / c < best)
                    best = dt / c;
                calls = c;
            }
            /* accuracy: absolute error in u (units of the major radius) */
            long ne = 0, missed = 0, falsep = 0;
            for (int i = 0; i < n; i++) {
                if (q[i].fam != fa)
                    continue;
                double r[4];
                int k = fns[m](q[i].c, -3.0, 3.0, r);
                if (k != q[i].nr) {
                    if (k < q[i].nr)
                        missed += q[i].nr - k;
                    else
                        falsep += k - q[i].nr;
                    continue;
                }
                for (int j = 0; j < k; j++)
                    errs[ne++] = fabs(r[j] - q[i].r[j]);
            }
            qsort(errs, ne, sizeof *errs, cmp_d);
            double med = ne ? errs[ne / 2] : 0, p99 = ne ? errs[(long)(0.99 * (ne - 1))] : 0,
                   mx = ne ? errs[ne - 1] : 0;
            printf("%-9s %-7s %6ld %9.1f %12.3e %12.3e %12.3e %7ld %7ld\n", fam_names[fa], mnames[m], calls,
                   best, med, p99, mx, missed, falsep);
            if (dat)
                fprintf(dat, "%s-%s %g %g %g %g\n", fam_names[fa], mnames[m], best, fmax(med, 1e-18),
                        fmax(p99, 1e-18), fmax(mx, 1e-18));
        }
    printf("(errors: |u - u_exact| in units of the major radius; a root count that differs from the\n"
           " exact one counts as missed/false; grazing includes rays within 1e-12..1e-6 of tangency,\n"
           " where the count is decided by rounding)\n");
    if (dat)
        fclose(dat);
    free(errs);
    free(q);
    (void)sink;
    return 0;
}
