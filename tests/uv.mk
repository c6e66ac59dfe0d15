# tests/uv.mk — uv_mapping and image_map (src/shapes/*_uv, src/render/shade.c,
# src/image): the unit tests.  Their conformance scenes are in
# tests/conformance/local.mk.
check_PROGRAMS += tests/unit/test_uv
tests_unit_test_uv_SOURCES = tests/unit/test_uv.c
tests_unit_test_uv_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_uv
