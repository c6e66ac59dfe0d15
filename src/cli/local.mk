# cli module: the povtrace program (switch/INI parsing kept apart from main
# so that tests/unit/test_cli.c can call it directly).
povtrace_SOURCES = src/cli/main.c src/cli/options.c src/cli/options.h \
	src/cli/parse.c src/cli/usage.c src/cli/usage.h
povtrace_LDADD = $(PT_LIBS)
