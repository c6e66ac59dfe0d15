# tests/atmos.mk — tests of patterns, colour maps, sky_sphere and fog
# (owner: atmos): the unit test of the pattern and atmosphere modules.
# Their scenes are in tests/conformance/local.mk and their error cases in
# tests/errors/.
check_PROGRAMS += tests/unit/test_pattern
tests_unit_test_pattern_SOURCES = tests/unit/test_pattern.c
tests_unit_test_pattern_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_pattern
# the noise and what is built on it, against values POV-Ray printed
check_PROGRAMS += tests/unit/test_noise
tests_unit_test_noise_SOURCES = tests/unit/test_noise.c
tests_unit_test_noise_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_noise
EXTRA_DIST += tests/unit/noise_povray.inc
