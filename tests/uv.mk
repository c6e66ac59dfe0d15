# tests/uv.mk — uv_mapping and image_map (src/shapes/*_uv, src/render/shade.c,
# src/image): the unit tests.  Their conformance scenes are in
# tests/conformance/local.mk.
check_PROGRAMS += tests/unit/test_uv
tests_unit_test_uv_SOURCES = tests/unit/test_uv.c
tests_unit_test_uv_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_uv
check_PROGRAMS += tests/unit/test_imagemap
tests_unit_test_imagemap_SOURCES = tests/unit/test_imagemap.c
tests_unit_test_imagemap_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_imagemap
EXTRA_DIST += scenes/image_map_card.png scenes/image_map_alpha.png scenes/image_map_palette.png \
	scenes/image_map_card.gif scenes/image_map_card.tga scenes/image_map_card.jpg \
	scenes/image_map_card.tif scenes/image_map_card.exr scenes/image_map_card.hdr
