# tests/patch.mk — bicubic_patch (src/shapes/bicubic.c, src/lang/patch.c):
# the library sources (kept here, with their owner's tests), the unit test,
# and the conformance scenes compared with POV-Ray 3.7 (check-scene.sh).
libpovtrace_a_SOURCES += src/shapes/bicubic.h src/shapes/bicubic.c \
	src/lang/patch.h src/lang/patch.c
PATCH_SCENES = scenes/patch_type0.pov scenes/patch_type1.pov scenes/mesh_basic.pov \
	scenes/mesh2_basic.pov
TESTS += $(PATCH_SCENES)
EXTRA_DIST += $(PATCH_SCENES)
# mesh and mesh2 (src/shapes/mesh*.c, src/lang/mesh.c).
libpovtrace_a_SOURCES += src/shapes/mesh.h src/shapes/mesh.c src/shapes/mesh_bvh.c \
	src/lang/mesh.h src/lang/mesh.c
