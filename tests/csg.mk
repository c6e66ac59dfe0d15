# tests/csg.mk — tests of CSG (csg.c), polygon and triangles (polygon.c,
# triangle.c): unit tests, the exact-arithmetic check, and the feature
# scenes compared with POV-Ray 3.7 (run by tests/conformance/check-scene.sh).
check_PROGRAMS += tests/unit/test_csg tests/unit/test_csg_region tests/unit/test_polytri
tests_unit_test_csg_SOURCES = tests/unit/test_csg.c tests/unit/shape_check.h
tests_unit_test_csg_LDADD = $(PT_LIBS)
tests_unit_test_csg_region_SOURCES = tests/unit/test_csg_region.c tests/unit/shape_check.h
tests_unit_test_csg_region_LDADD = $(PT_LIBS)
tests_unit_test_polytri_SOURCES = tests/unit/test_polytri.c
tests_unit_test_polytri_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_csg tests/unit/test_csg_region tests/unit/test_polytri

CSG_SCENES = \
	scenes/prim_cylinder.pov \
	scenes/prim_cone.pov \
	scenes/prim_torus.pov \
	scenes/prim_disc.pov \
	scenes/prim_polygon.pov \
	scenes/prim_triangle.pov \
	scenes/prim_smooth_triangle.pov \
	scenes/csg_union.pov \
	scenes/csg_intersection.pov \
	scenes/csg_difference.pov \
	scenes/csg_inverse.pov \
	scenes/csg_clipped_by.pov \
	scenes/bounded_by.pov \
	scenes/bounded_by_kept.pov \
	scenes/bounded_by_split.pov \
	scenes/bounded_by_alone.pov \
	scenes/csg_child_flags.pov \
	scenes/csg_merge.pov \
	scenes/csg_nested.pov
TESTS += $(CSG_SCENES)
EXTRA_DIST += $(CSG_SCENES)

# Exact-arithmetic check of triangle, smooth_triangle and polygon (CGAL's
# GMP rationals), only with CGAL.
if HAVE_CGAL
check_PROGRAMS += tests/cgal/exact_polytri
TESTS += tests/cgal/exact_polytri
tests_cgal_exact_polytri_SOURCES = tests/cgal/exact_polytri.cpp
tests_cgal_exact_polytri_LDADD = $(PT_LIBS) -lgmp
# The world boxes of csg_region.c against exact points of the region.
check_PROGRAMS += tests/cgal/exact_region
TESTS += tests/cgal/exact_region
tests_cgal_exact_region_SOURCES = tests/cgal/exact_region.cpp tests/cgal/exact_roots.h
tests_cgal_exact_region_LDADD = $(PT_LIBS) -lmpfr -lgmp
endif
EXTRA_DIST += tests/cgal/exact_polytri.cpp tests/cgal/exact_region.cpp

# Stability scenes (scenes/stability/), against POV-Ray or a ground truth.
TESTS += tests/csg_stability.sh
EXTRA_DIST += tests/csg_stability.sh scenes/stability reference/stability
