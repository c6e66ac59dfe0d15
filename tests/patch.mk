# tests/patch.mk — bicubic_patch (src/shapes/bicubic.c, src/lang/patch.c):
# the library sources (kept here, with their owner's tests), the unit test,
# and the conformance scenes compared with POV-Ray 3.7 (check-scene.sh).
libpovtrace_a_SOURCES += src/shapes/bicubic.h src/shapes/bicubic.c \
	src/lang/patch.h src/lang/patch.c
PATCH_SCENES = scenes/patch_type0.pov scenes/patch_type1.pov
TESTS += $(PATCH_SCENES)
EXTRA_DIST += $(PATCH_SCENES)
