# tests/lang.mk — tests of the scene language (src/lang).
check_PROGRAMS += tests/unit/parse_driver tests/unit/test_lexer tests/unit/test_expr
tests_unit_parse_driver_SOURCES = tests/unit/parse_driver.c
tests_unit_parse_driver_LDADD = $(PT_LIBS)
tests_unit_test_lexer_SOURCES = tests/unit/test_lexer.c
tests_unit_test_lexer_LDADD = $(PT_LIBS)
tests_unit_test_expr_SOURCES = tests/unit/test_expr.c
tests_unit_test_expr_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_lexer tests/unit/test_expr tests/errors/run.sh tests/errors/sanity.sh \
	tests/errors/camera.sh tests/lang/compare.sh
EXTRA_DIST += tests/lang/compare.sh tests/lang/directives.pov tests/lang/values.pov \
	tests/lang/rand.pov tests/lang/includes.pov tests/lang/syntax.pov tests/lang/scope.pov tests/lang/strings.pov tests/lang/extents.pov reference/make-lang-refs.sh \
	reference/lang/directives.txt reference/lang/values.txt reference/lang/rand.txt \
	reference/lang/includes.txt reference/lang/syntax.txt reference/lang/scope.txt reference/lang/strings.txt reference/lang/extents.txt
EXTRA_DIST += tests/errors/run.sh tests/errors/sanity.sh tests/errors/sanity.pov.in \
	tests/errors/camera.sh tests/errors/camera_check.py
# The user-function compiler and evaluator (hand-derived values).
check_PROGRAMS += tests/unit/test_func
tests_unit_test_func_SOURCES = tests/unit/test_func.c
tests_unit_test_func_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_func
