libpovtrace_a_SOURCES += src/util/alloc.c src/util/alloc.h
