# tests/cgal/local.mk — exact-arithmetic checks of the intersection
# routines (C++17, CGAL's GMP rationals and MPFR); built only with CGAL.
if HAVE_CGAL
check_PROGRAMS += tests/cgal/exact_check
TESTS += tests/cgal/exact_check
tests_cgal_exact_check_SOURCES = tests/cgal/exact_check.cpp tests/cgal/exact.h \
	tests/cgal/exact_ref.cpp tests/cgal/exact_rays.cpp
tests_cgal_exact_check_LDADD = $(PT_LIBS) -lmpfr -lgmp
endif

# The scene BVH's 4-wide float slab test (src/accel/box4.h) against exact
# rational slab tests: it never misses a box the segment meets.
if HAVE_CGAL
check_PROGRAMS += tests/cgal/exact_box4
TESTS += tests/cgal/exact_box4
tests_cgal_exact_box4_SOURCES = tests/cgal/exact_box4.cpp
tests_cgal_exact_box4_LDADD = $(PT_LIBS) -lmpfr -lgmp
endif
