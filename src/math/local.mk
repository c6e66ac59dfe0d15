libpovtrace_a_SOURCES += src/math/vec.h src/math/matrix.c src/math/matrix.h
