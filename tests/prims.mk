# tests/prims.mk — tests of the polynomial solvers and the cylinder, cone,
# torus and disc primitives.
check_PROGRAMS += tests/unit/test_poly
tests_unit_test_poly_SOURCES = tests/unit/test_poly.c
tests_unit_test_poly_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_poly
check_PROGRAMS += tests/unit/test_prims
tests_unit_test_prims_SOURCES = tests/unit/test_prims.c
tests_unit_test_prims_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_prims

# Exact-arithmetic checks (CGAL's GMP rationals and MPFR), only with CGAL.
if HAVE_CGAL
check_PROGRAMS += tests/cgal/exact_quartic
TESTS += tests/cgal/exact_quartic
tests_cgal_exact_quartic_SOURCES = tests/cgal/exact_quartic.cpp tests/cgal/exact_roots.h
tests_cgal_exact_quartic_LDADD = $(PT_LIBS) -lmpfr -lgmp
check_PROGRAMS += tests/cgal/exact_prims
TESTS += tests/cgal/exact_prims
tests_cgal_exact_prims_SOURCES = tests/cgal/exact_prims.cpp tests/cgal/exact_roots.h
tests_cgal_exact_prims_LDADD = $(PT_LIBS) -lmpfr -lgmp
endif
EXTRA_DIST += tests/cgal/exact_quartic.cpp tests/cgal/exact_prims.cpp tests/cgal/exact_roots.h
# Silhouettes against POV-Ray renders (skips without povray).
TESTS += tests/unit/prims_pov.sh
EXTRA_DIST += tests/unit/prims_pov.sh
