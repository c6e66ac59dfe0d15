// solvers_exact.cpp — bench stage: writes quartics of three ray families
// (as torus.c builds and conditions them) with their exact real roots
// (Sturm over CGAL::Gmpq, MPFR refinement: tests/cgal/exact_roots.h), for
// bench/solvers.c to measure the quartic solvers' error against.
// Usage: solvers_exact N > quartics.txt
// Output lines: family c0 c1 c2 c3 c4 nroots root...
#include <cstdio>
#include <cstdlib>
#include <random>

#include "../tests/cgal/exact_roots.h"

extern "C" {
#include "math/vec.h"
}

static std::mt19937_64 rng(4242);
static double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
static Vec3 rand_unit()
{
    for (;;) {
        Vec3 v = v3(U(-1, 1), U(-1, 1), U(-1, 1));
        double l = v3_dot(v, v);
        if (l > 1e-4 && l <= 1)
            return v3_norm(v);
    }
}

// The torus quartic in u as torus.c forms it (R = 1 after scaling).
static void torus_quartic(Vec3 o, Vec3 d, double rho, double c[5])
{
    double dd = v3_len(d);
    Vec3 D = v3_scale(d, 1 / dd);
    Vec3 X = v3_madd(o, d, -v3_dot(o, d) / (dd * dd));
    double f = v3_dot(X, D), e = v3_dot(X, X) + 1 - rho * rho;
    double s = std::hypot(X.x, X.z), g = (s - 1) * (s - 1) + X.y * X.y - rho * rho;
    c[0] = 1;
    c[1] = 4 * f;
    c[2] = 4 * f * f + 2 * e - 4 * (D.x * D.x + D.z * D.z);
    c[3] = 4 * f * e - 8 * (X.x * D.x + X.z * D.z);
    c[4] = g * (g + 4 * s);
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 5000;
    const char *fams[] = {"ordinary", "grazing", "thin"};
    for (int f = 0; f < 3; f++)
        for (long i = 0; i < n; i++) {
            double rho = f == 2 ? std::pow(10, U(-6, -3)) : U(0.05, 0.9);
            double ph = U(0, 2 * M_PI);
            Vec3 core = v3(std::cos(ph), 0, std::sin(ph)), o, target;
            if (f == 1) {
                double th = U(0, 2 * M_PI);
                Vec3 nrm = v3_add(v3_scale(core, std::cos(th)), v3(0, std::sin(th), 0));
                double e = std::pow(10, U(-12, -6)) * (U(0, 1) < 0.5 ? -1 : 1);
                target = v3_madd(core, nrm, rho * (1 + e));
                o = v3_madd(target, v3_norm(v3_cross(nrm, rand_unit())), -U(3, 10));
            } else {
                target = v3_madd(core, rand_unit(), rho * U(0, 1.2));
                o = v3_madd(target, rand_unit(), U(3, 10));
            }
            double c[5];
            torus_quartic(o, v3_sub(target, o), rho, c);
            QPoly p;
            for (int k = 0; k < 5; k++)
                p.push_back(Q(c[k]));
            std::vector<ExactRoot> ex;
            exact_real_roots(p, -3, 3, ex);
            std::vector<double> r;
            for (const ExactRoot &x : ex)
                for (int m = 0; m < x.mult; m++)
                    r.push_back(x.t());
            printf("%s %.17g %.17g %.17g %.17g %.17g %zu", fams[f], c[0], c[1], c[2], c[3], c[4], r.size());
            for (double x : r)
                printf(" %.17g", x);
            printf("\n");
        }
    return 0;
}
