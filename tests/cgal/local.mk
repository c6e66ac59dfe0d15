# tests/cgal/local.mk — exact-arithmetic checks of the intersection
# routines (C++17, CGAL's GMP rationals and MPFR); built only with CGAL.
if HAVE_CGAL
check_PROGRAMS += tests/cgal/exact_check
TESTS += tests/cgal/exact_check
tests_cgal_exact_check_SOURCES = tests/cgal/exact_check.cpp tests/cgal/exact.h \
	tests/cgal/exact_ref.cpp tests/cgal/exact_rays.cpp
tests_cgal_exact_check_LDADD = $(PT_LIBS) -lmpfr -lgmp
endif
