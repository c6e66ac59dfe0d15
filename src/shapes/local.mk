# shapes module: one file per primitive family
libpovtrace_a_SOURCES += src/shapes/shapes.h src/shapes/sphere.c src/shapes/plane.c \
	src/shapes/box.c
libpovtrace_a_SOURCES += src/shapes/cylinder.c src/shapes/cone.c src/shapes/torus.c \
	src/shapes/disc.c
