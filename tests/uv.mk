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
# the built-in TGA, GIF and HDR readers, and their corpus (tests/imgfmt)
check_PROGRAMS += tests/unit/test_imgfmt
tests_unit_test_imgfmt_SOURCES = tests/unit/test_imgfmt.c
tests_unit_test_imgfmt_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_imgfmt
EXTRA_DIST += tests/imgfmt/make-corpus.sh \
	tests/imgfmt/corpus/card.gif tests/imgfmt/corpus/card.hdr tests/imgfmt/corpus/card.jpg \
	tests/imgfmt/corpus/card_grey.jpg tests/imgfmt/corpus/card_interlaced.gif \
	tests/imgfmt/corpus/card_oiio.gif tests/imgfmt/corpus/card_oiio.tga \
	tests/imgfmt/corpus/card_raw24.tga tests/imgfmt/corpus/card_raw_cmap.tga \
	tests/imgfmt/corpus/card_raw_grey.tga tests/imgfmt/corpus/card_rle24.tga \
	tests/imgfmt/corpus/card_rle_cmap.tga tests/imgfmt/corpus/card_rle_grey.tga \
	tests/imgfmt/corpus/card_transparent.gif tests/imgfmt/corpus/flat.hdr \
	tests/imgfmt/corpus/noise.gif tests/imgfmt/corpus/noise.hdr \
	tests/imgfmt/corpus/noise444.jpg tests/imgfmt/corpus/noise_interlaced.gif \
	tests/imgfmt/corpus/noise_oiio_rle.tga tests/imgfmt/corpus/noise_progressive.jpg \
	tests/imgfmt/corpus/noise_rle24.tga tests/imgfmt/corpus/oldrle.hdr
EXTRA_DIST += scenes/image_map_card.png scenes/image_map_alpha.png scenes/image_map_palette.png \
	scenes/image_map_card.gif scenes/image_map_card.tga scenes/image_map_card.jpg \
	scenes/image_map_card.tif scenes/image_map_card.exr scenes/image_map_card.hdr
