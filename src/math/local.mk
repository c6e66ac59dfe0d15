libpovtrace_a_SOURCES += src/math/vec.h src/math/matrix.c src/math/matrix.h src/math/raybox.h
# polynomial root solvers (quadratic, cubic, quartic closed form and Sturm)
libpovtrace_a_SOURCES += src/math/poly.c src/math/poly.h
