# tests/render.mk — tests of the render stage (owner: render)
check_PROGRAMS += tests/unit/test_render
tests_unit_test_render_SOURCES = tests/unit/test_render.c
tests_unit_test_render_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_render
