// exact_roots.h — tests stage (CGAL exact checks): every real root of a
// polynomial with rational coefficients, counted exactly and located to
// ~2^-200 relative.  Shared by exact_quartic.cpp and exact_prims.cpp.
//
// Method: the Sturm sequence p, p', -rem(p, p'), ... is built over exact
// rationals (CGAL::Gmpq), so V(a) - V(b), the number of distinct real roots
// in (a, b], is exact (Sturm's theorem).  Bisection at double-valued points
// (exact rationals too) isolates each root; then Newton steps safeguarded by
// the bracket, in MPFR at EXACT_PREC bits on the rational coefficients
// rounded to that precision, locate it.  A root where p does not change
// sign (even multiplicity: an exact tangency) is located as the root of p'
// in its interval and reported with multiplicity 2.
#ifndef PT_EXACT_ROOTS_H
#define PT_EXACT_ROOTS_H

#include <CGAL/Gmpq.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <vector>

typedef CGAL::Gmpq Q;
static const mpfr_prec_t EXACT_PREC = 256;

// A root as a double-double (hi + lo), with its multiplicity (1 or 2).
struct ExactRoot {
    double hi, lo;
    int mult;
    double t() const { return hi + lo; }
};

// Polynomials highest degree first.
typedef std::vector<Q> QPoly;

static inline Q qpoly_eval(const QPoly &p, const Q &x)
{
    Q v = p[0];
    for (size_t i = 1; i < p.size(); i++)
        v = v * x + p[i];
    return v;
}

static inline QPoly qpoly_strip(QPoly p)
{
    size_t k = 0;
    while (k + 1 < p.size() && CGAL::sign(p[k]) == 0)
        k++;
    return QPoly(p.begin() + k, p.end());
}

static inline QPoly qpoly_deriv(const QPoly &p)
{
    size_t n = p.size() - 1;
    QPoly d;
    for (size_t i = 0; i < n; i++)
        d.push_back(p[i] * Q((long)(n - i)));
    if (d.empty())
        d.push_back(Q(0));
    return d;
}

// Remainder of u / v (exact).
static inline QPoly qpoly_rem(QPoly u, const QPoly &v)
{
    while (u.size() >= v.size() && !(u.size() == 1 && CGAL::sign(u[0]) == 0)) {
        Q f = u[0] / v[0];
        for (size_t j = 0; j < v.size(); j++)
            u[j] -= f * v[j];
        u.erase(u.begin()); // leading term is now exactly 0
        if (u.empty()) {
            u.push_back(Q(0));
            break;
        }
    }
    return qpoly_strip(u);
}

static inline bool qpoly_is_zero(const QPoly &p) { return p.size() == 1 && CGAL::sign(p[0]) == 0; }

struct SturmSeq {
    std::vector<QPoly> s;
    explicit SturmSeq(const QPoly &p)
    {
        s.push_back(p);
        s.push_back(qpoly_deriv(p));
        while (s.back().size() > 1) {
            QPoly r = qpoly_rem(s[s.size() - 2], s.back());
            if (qpoly_is_zero(r))
                break;
            for (Q &c : r)
                c = -c;
            s.push_back(r);
        }
    }
    int changes(const Q &x) const
    {
        int ch = 0, last = 0;
        for (const QPoly &p : s) {
            int sg = CGAL::sign(qpoly_eval(p, x));
            if (sg == 0)
                continue;
            if (last != 0 && sg != last)
                ch++;
            last = sg;
        }
        return ch;
    }
};

// MPFR Horner value and derivative of p (coefficients in mc) at x.
static inline void mpoly_eval(const std::vector<mpfr_ptr> &mc, mpfr_t x, mpfr_t v, mpfr_t dv)
{
    mpfr_set(v, mc[0], MPFR_RNDN);
    mpfr_set_zero(dv, 1);
    for (size_t i = 1; i < mc.size(); i++) {
        mpfr_mul(dv, dv, x, MPFR_RNDN);
        mpfr_add(dv, dv, v, MPFR_RNDN);
        mpfr_mul(v, v, x, MPFR_RNDN);
        mpfr_add(v, v, mc[i], MPFR_RNDN);
    }
}

// |r| <= 2^-(EXACT_PREC-8) |x| (r = 0 included; x = 0 only with r = 0).
static inline bool tiny_rel(mpfr_t r, mpfr_t x)
{
    if (mpfr_zero_p(r))
        return true;
    if (mpfr_zero_p(x))
        return false;
    return mpfr_get_exp(r) < mpfr_get_exp(x) - (EXACT_PREC - 8);
}

// Root of p in [a, b] with p(a), p(b) of opposite signs (sa = sign p(a)).
static inline void mpfr_refine(const QPoly &p, double a, double b, int sa, ExactRoot &out)
{
    std::vector<mpfr_ptr> mc;
    for (const Q &c : p) {
        mpfr_ptr m = new __mpfr_struct;
        mpfr_init2(m, EXACT_PREC);
        mpfr_set_q(m, c.mpq(), MPFR_RNDN);
        mc.push_back(m);
    }
    mpfr_t lo, hi, x, v, dv, xn, r;
    mpfr_inits2(EXACT_PREC, lo, hi, x, v, dv, xn, r, (mpfr_ptr)0);
    mpfr_set_d(lo, a, MPFR_RNDN);
    mpfr_set_d(hi, b, MPFR_RNDN);
    for (int it = 0; it < 400; it++) {
        // from the bracket's midpoint (a bisection step), a few Newton steps
        // while they stay inside the bracket
        mpfr_add(x, lo, hi, MPFR_RNDN);
        mpfr_div_2ui(x, x, 1, MPFR_RNDN);
        bool done = false;
        for (int k = 0; k < 8; k++) {
            mpoly_eval(mc, x, v, dv);
            int sv = mpfr_sgn(v);
            if (sv == 0) {
                mpfr_set(lo, x, MPFR_RNDN);
                mpfr_set(hi, x, MPFR_RNDN);
                done = true;
                break;
            }
            if (sv == sa)
                mpfr_set(lo, x, MPFR_RNDN);
            else
                mpfr_set(hi, x, MPFR_RNDN);
            if (mpfr_zero_p(dv))
                break;
            mpfr_div(xn, v, dv, MPFR_RNDN);
            mpfr_sub(xn, x, xn, MPFR_RNDN);
            bool inside = (mpfr_cmp(xn, lo) > 0 && mpfr_cmp(xn, hi) < 0) ||
                          (mpfr_cmp(xn, hi) > 0 && mpfr_cmp(xn, lo) < 0);
            if (!inside)
                break;
            mpfr_sub(r, xn, x, MPFR_RNDN);
            mpfr_set(x, xn, MPFR_RNDN);
            // converged when the step is below 2^-(prec-8) of |x|
            if (tiny_rel(r, x)) {
                mpfr_set(lo, x, MPFR_RNDN);
                mpfr_set(hi, x, MPFR_RNDN);
                done = true;
                break;
            }
        }
        if (done)
            break;
        mpfr_sub(r, hi, lo, MPFR_RNDN);
        if (tiny_rel(r, mpfr_cmpabs(hi, lo) > 0 ? hi : lo))
            break;
    }
    mpfr_add(x, lo, hi, MPFR_RNDN);
    mpfr_div_2ui(x, x, 1, MPFR_RNDN);
    out.hi = mpfr_get_d(x, MPFR_RNDN);
    mpfr_sub_d(r, x, out.hi, MPFR_RNDN);
    out.lo = mpfr_get_d(r, MPFR_RNDN);
    mpfr_clears(lo, hi, x, v, dv, xn, r, (mpfr_ptr)0);
    for (mpfr_ptr m : mc) {
        mpfr_clear(m);
        delete m;
    }
}

// All distinct real roots of p in (a, b] (a < b doubles), sorted; returns
// false if p is the zero polynomial.
static inline bool exact_real_roots(const QPoly &p0, double a, double b, std::vector<ExactRoot> &out)
{
    out.clear();
    QPoly p = qpoly_strip(p0);
    if (qpoly_is_zero(p))
        return false;
    if (p.size() == 1)
        return true;
    SturmSeq S(p);
    QPoly dp = qpoly_deriv(p);
    struct Iv { double a, b; int va, vb; };
    std::vector<Iv> stack;
    stack.push_back({a, b, S.changes(Q(a)), S.changes(Q(b))});
    while (!stack.empty()) {
        Iv iv = stack.back();
        stack.pop_back();
        int cnt = iv.va - iv.vb;
        if (cnt <= 0)
            continue;
        int sa = CGAL::sign(qpoly_eval(p, Q(iv.a))), sb = CGAL::sign(qpoly_eval(p, Q(iv.b)));
        double mid = 0.5 * (iv.a + iv.b);
        bool can_split = mid > iv.a && mid < iv.b;
        if (cnt == 1 || !can_split) {
            ExactRoot r;
            r.mult = 1;
            if (sb == 0) {
                r.hi = iv.b;
                r.lo = 0;
            } else if (sa != 0 && sa != sb) {
                mpfr_refine(p, iv.a, iv.b, sa, r);
            } else {
                // even multiplicity: the root of p' in the interval
                int da = CGAL::sign(qpoly_eval(dp, Q(iv.a)));
                int db = CGAL::sign(qpoly_eval(dp, Q(iv.b)));
                if (da != 0 && db != 0 && da != db)
                    mpfr_refine(dp, iv.a, iv.b, da, r);
                else {
                    r.hi = mid;
                    r.lo = 0;
                }
                r.mult = 2;
            }
            out.push_back(r);
            continue;
        }
        int vm = S.changes(Q(mid));
        stack.push_back({mid, iv.b, vm, iv.vb});
        stack.push_back({iv.a, mid, iv.va, vm});
    }
    std::sort(out.begin(), out.end(), [](const ExactRoot &x, const ExactRoot &y) { return x.t() < y.t(); });
    return true;
}

#endif // PT_EXACT_ROOTS_H
