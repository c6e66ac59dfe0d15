# shapes module: one file per primitive family
libpovtrace_a_SOURCES += src/shapes/shapes.h src/shapes/sphere.c src/shapes/plane.c \
	src/shapes/box.c
libpovtrace_a_SOURCES += src/shapes/cylinder.c src/shapes/cone.c src/shapes/torus.c \
	src/shapes/disc.c src/shapes/quadric.c
# CSG, polygon and triangles (and the parser of the issue-3 shapes, which
# lives with the language in src/lang/shapes.c).
libpovtrace_a_SOURCES += src/shapes/csg.h src/shapes/csg.c src/shapes/csg_region.c src/shapes/polytri.h \
	src/shapes/polygon.c src/shapes/triangle.c src/lang/shapes.h src/lang/shapes.c
# bicubic_patch (POV-Ray's tessellation and the exact mode) and mesh/mesh2.
libpovtrace_a_SOURCES += src/shapes/bicubic.h src/shapes/bicubic.c src/shapes/bicubic_tess.c src/shapes/bicubic_exact.c \
	src/lang/patch.h src/lang/patch.c src/shapes/bspline.h src/shapes/bspline.c \
	src/shapes/mesh.h src/shapes/mesh.c src/shapes/mesh_bvh.c \
	src/lang/mesh.h src/lang/mesh.c
