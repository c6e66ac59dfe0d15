# cli module: the povtrace program
povtrace_SOURCES = src/cli/main.c
povtrace_LDADD = $(PT_LIBS)
