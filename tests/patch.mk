# tests/patch.mk — bicubic_patch (src/shapes/bicubic.c, src/lang/patch.c):
# the unit tests
# and the conformance scenes compared with POV-Ray 3.7 (check-scene.sh).
PATCH_SCENES = scenes/patch_type0.pov scenes/patch_type1.pov scenes/mesh_basic.pov \
	scenes/mesh2_basic.pov
TESTS += $(PATCH_SCENES)
EXTRA_DIST += $(PATCH_SCENES)
check_PROGRAMS += tests/unit/test_patch
tests_unit_test_patch_SOURCES = tests/unit/test_patch.c
tests_unit_test_patch_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_patch
check_PROGRAMS += tests/unit/test_patch_flat
tests_unit_test_patch_flat_SOURCES = tests/unit/test_patch_flat.c
tests_unit_test_patch_flat_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_patch_flat
check_PROGRAMS += tests/unit/test_mesh
tests_unit_test_mesh_SOURCES = tests/unit/test_mesh.c
tests_unit_test_mesh_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_mesh
check_PROGRAMS += tests/unit/test_bspline
tests_unit_test_bspline_SOURCES = tests/unit/test_bspline.c
tests_unit_test_bspline_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_bspline
# Exact mode (povtrace extension) against a converged tessellation.
TESTS += tests/patch_exact.sh
EXTRA_DIST += tests/patch_exact.sh scenes/patch_ext/exact.pov
# bspline_patch (povtrace extension) against a converged tessellation.
TESTS += tests/patch_bspline.sh
EXTRA_DIST += tests/patch_bspline.sh scenes/patch_ext/bspline.pov
# POV-Ray's teapot.inc in place (skips without povray-examples).
TESTS += tests/patch_teapot.sh
EXTRA_DIST += tests/patch_teapot.sh scenes/patch_ext/teapot.pov reference/patch_teapot.png
# Exact-arithmetic check of exact-mode hits (GMP rationals), only with CGAL.
if HAVE_CGAL
check_PROGRAMS += tests/cgal/exact_patch
TESTS += tests/cgal/exact_patch
tests_cgal_exact_patch_SOURCES = tests/cgal/exact_patch.cpp
tests_cgal_exact_patch_LDADD = $(PT_LIBS) -lgmp
# Exact mode misses no hit of a dense exact triangulation (CGAL AABB tree).
check_PROGRAMS += tests/cgal/exact_patch_aabb
TESTS += tests/cgal/exact_patch_aabb
tests_cgal_exact_patch_aabb_SOURCES = tests/cgal/exact_patch_aabb.cpp
tests_cgal_exact_patch_aabb_LDADD = $(PT_LIBS) -lmpfr -lgmp
# Rays exactly through a closed mesh's shared edges and vertices never slip.
check_PROGRAMS += tests/cgal/exact_mesh_watertight
TESTS += tests/cgal/exact_mesh_watertight
tests_cgal_exact_mesh_watertight_SOURCES = tests/cgal/exact_mesh_watertight.cpp
tests_cgal_exact_mesh_watertight_LDADD = $(PT_LIBS) -lmpfr -lgmp
endif
EXTRA_DIST += tests/cgal/exact_patch.cpp tests/cgal/exact_patch_aabb.cpp \
	tests/cgal/exact_mesh_watertight.cpp
