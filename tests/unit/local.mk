# tests/unit/local.mk — unit tests of math and shapes (owner: render)
check_PROGRAMS += tests/unit/test_vec tests/unit/test_shapes
tests_unit_test_vec_SOURCES = tests/unit/test_vec.c
tests_unit_test_vec_LDADD = $(PT_LIBS)
tests_unit_test_shapes_SOURCES = tests/unit/test_shapes.c tests/unit/shape_check.h
tests_unit_test_shapes_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_vec tests/unit/test_shapes
# the ray-box slab test shared by the BVH, CSG, meshes and patches
check_PROGRAMS += tests/unit/test_raybox
tests_unit_test_raybox_SOURCES = tests/unit/test_raybox.c
tests_unit_test_raybox_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_raybox
EXTRA_DIST += tests/unit/check.h
