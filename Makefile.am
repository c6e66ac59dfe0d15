# Non-recursive build.  Each module keeps its own file list in a local.mk
# fragment beside its sources, so modules can grow without touching this file.
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src \
	-DPT_PKGLIBDIR='"$(pkglibdir)"' \
	-DPT_POVRAY_INCLUDE='"/usr/share/povray-3.7/include"'
AM_CFLAGS = -std=c11 -D_DEFAULT_SOURCE -D_POSIX_C_SOURCE=200809L -fno-math-errno \
	-Wall -Wextra $(PTHREAD_CFLAGS)
AM_CXXFLAGS = -std=c++17 -Wall -Wextra

lib_LIBRARIES = libpovtrace.a
libpovtrace_a_SOURCES =
include_HEADERS = include/povtrace.h
bin_PROGRAMS = povtrace
# The OpenImageIO module is a shared object built as a "program" (see src/image/local.mk).
ptmoddir = $(pkglibdir)
ptmod_PROGRAMS =
check_PROGRAMS =
TESTS =
EXTRA_DIST =
CLEANFILES =

# Every test runs under a time limit, so a hang fails the test instead of
# stalling the suite (the harness applies LOG_COMPILER to tests without a
# registered extension: unit programs and .sh scripts).
TEST_TIMEOUT = timeout -k 10 600
LOG_COMPILER = $(TEST_TIMEOUT)

# Libraries every program linking libpovtrace needs.
PT_LIBS = libpovtrace.a $(PNG_LIBS) $(JPEG_LIBS) $(PTHREAD_LIBS) -ldl -lm

include $(srcdir)/src/util/local.mk
include $(srcdir)/src/math/local.mk
include $(srcdir)/src/scene/local.mk
include $(srcdir)/src/shapes/local.mk
include $(srcdir)/src/lang/local.mk
include $(srcdir)/src/render/local.mk
include $(srcdir)/src/image/local.mk
include $(srcdir)/src/cli/local.mk
include $(srcdir)/tests/local.mk
include $(srcdir)/bench/local.mk

libpovtrace_a_CFLAGS = $(AM_CFLAGS) $(PNG_CFLAGS)

# The tests test.sh runs again under AddressSanitizer: everything but the
# conformance renders (run once, in the optimised build) and the CGAL check.
ASAN_TESTS = $(filter-out %.pov %exact_check,$(TESTS))
print-asan-tests:
	@echo $(ASAN_TESTS)
.PHONY: print-asan-tests
