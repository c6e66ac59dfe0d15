# tests/scene.mk — unit tests of the scene stage (owner: lean)
check_PROGRAMS += tests/unit/test_arena
tests_unit_test_arena_SOURCES = tests/unit/test_arena.c
tests_unit_test_arena_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_arena
check_PROGRAMS += tests/unit/test_texture
tests_unit_test_texture_SOURCES = tests/unit/test_texture.c
tests_unit_test_texture_LDADD = $(PT_LIBS)
TESTS += tests/unit/test_texture
