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
