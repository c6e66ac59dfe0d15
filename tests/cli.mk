# tests/cli.mk — tests of the image output module and the povtrace program.
check_PROGRAMS += tests/unit/test_image
tests_unit_test_image_SOURCES = tests/unit/test_image.c
tests_unit_test_image_CFLAGS = $(AM_CFLAGS) $(PNG_CFLAGS)
tests_unit_test_image_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_image

check_PROGRAMS += tests/unit/test_cli
tests_unit_test_cli_SOURCES = tests/unit/test_cli.c src/cli/options.c \
	src/cli/parse.c src/cli/options.h
tests_unit_test_cli_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_cli

# Scripts running the built program (skip, exit 77, if it is not built).
TESTS += tests/cli/basic.sh tests/cli/output.sh tests/cli/formats.sh \
	tests/cli/gamma.sh tests/cli/imgfmt_module.sh
EXTRA_DIST += tests/cli/common.sh tests/cli/basic.sh tests/cli/output.sh \
	tests/cli/formats.sh tests/cli/gamma.sh tests/cli/imgfmt_module.sh
