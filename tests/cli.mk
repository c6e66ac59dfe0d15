# tests/cli.mk — tests of the image output module and the povtrace program.
check_PROGRAMS += tests/unit/test_image
tests_unit_test_image_SOURCES = tests/unit/test_image.c
tests_unit_test_image_CFLAGS = $(AM_CFLAGS) $(PNG_CFLAGS)
tests_unit_test_image_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_image
