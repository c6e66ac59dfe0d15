# tests/render.mk — tests of the render stage (owner: render)
check_PROGRAMS += tests/unit/test_render
tests_unit_test_render_SOURCES = tests/unit/test_render.c
tests_unit_test_render_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_render

check_PROGRAMS += tests/unit/test_bvh
tests_unit_test_bvh_SOURCES = tests/unit/test_bvh.c
tests_unit_test_bvh_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_bvh
check_PROGRAMS += tests/unit/test_area
tests_unit_test_area_SOURCES = tests/unit/test_area.c
tests_unit_test_area_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_area
check_PROGRAMS += tests/unit/test_quadric
tests_unit_test_quadric_SOURCES = tests/unit/test_quadric.c
tests_unit_test_quadric_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_quadric
check_PROGRAMS += tests/unit/test_radiosity
tests_unit_test_radiosity_SOURCES = tests/unit/test_radiosity.c
tests_unit_test_radiosity_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_radiosity
