# shapes module: one file per primitive family
libpovtrace_a_SOURCES += src/shapes/shapes.h src/shapes/sphere.c src/shapes/plane.c \
	src/shapes/box.c
libpovtrace_a_SOURCES += src/shapes/cylinder.c src/shapes/cone.c src/shapes/torus.c \
	src/shapes/disc.c
# CSG, polygon and triangles (and the parser of the issue-3 shapes, which
# lives with the language in src/lang/shapes.c).
libpovtrace_a_SOURCES += src/shapes/csg.h src/shapes/csg.c src/shapes/polytri.h \
	src/shapes/polygon.c src/shapes/triangle.c src/lang/shapes.h src/lang/shapes.c
