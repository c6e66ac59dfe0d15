/* poly.h — math stage: real roots of polynomials of low degree (quadratic,
 * cubic, quartic by a closed form, any degree up to POLY_MAX_DEGREE by Sturm
 * sequences).  Used by the quadric and quartic primitives (cylinder, cone,
 * torus).
 *
 * Coefficient arrays are highest degree first: c[0] x^n + c[1] x^(n-1) +
 * ... + c[n].  Roots come back sorted in increasing order.  None of these
 * functions allocates, prints or fails: degenerate input (a zero leading
 * coefficient) lowers the degree. */
#ifndef PT_POLY_H
#define PT_POLY_H

#define POLY_MAX_DEGREE 8

/* Horner's value of c (degree n) at x; *deriv (if not NULL) gets p'(x). */
double poly_eval(const double *c, int n, double x, double *deriv);

/* Real roots of a x^2 + b x + c = 0 (any a, b, c), sorted; a double root is
 * returned twice.  Returns the count (0, 1 or 2; 0 when a = b = 0). */
int poly_solve_quadratic(double a, double b, double c, double roots[2]);

/* Real roots of c[0] x^3 + c[1] x^2 + c[2] x + c[3] = 0, sorted, each
 * polished by Newton steps on the cubic itself.  Returns the count (0..3);
 * a multiple root may be returned once or several times. */
int poly_solve_cubic(const double c[4], double roots[3]);

/* Real roots of the quartic c[0..4] in the closed interval [lo, hi], by
 * Ferrari's method on the depressed, rescaled quartic, each root polished
 * by Newton steps on the original polynomial.  Sorted; returns the count.
 * Near a double root the pair may be lost or reported twice (see poly.c). */
int poly_quartic_closed(const double c[5], double lo, double hi, double roots[4]);

/* Real roots of the quartic c[0..4] in (lo, hi], isolated exactly in
 * monotone pieces (between the roots of p', themselves isolated between
 * the roots of p'') and located by safeguarded Newton-bisection: the
 * `sturm` solver.  Sorted, each simple root once, a double root (a
 * tangency) twice; returns the count. */
int poly_quartic_sturm(const double c[5], double lo, double hi, double roots[4]);

/* The same, but only the max (1..4) least roots: the pieces are searched
 * from lo upwards and the search stops there, so the nearest root of a
 * ray costs one location when it is all the caller needs. */
int poly_quartic_first(const double c[5], double lo, double hi, int max, double *roots);

/* The same for any degree n <= POLY_MAX_DEGREE; roots has room for n. */
int poly_sturm_roots(const double *c, int n, double lo, double hi, double *roots);

#endif /* PT_POLY_H */
