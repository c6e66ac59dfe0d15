# shapes module: one file per primitive family
libpovtrace_a_SOURCES += src/shapes/shapes.h src/shapes/sphere.c src/shapes/plane.c \
	src/shapes/box.c
