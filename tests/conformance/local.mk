# tests/conformance/local.mk — each feature scene is one test, run by
# check-scene.sh against reference/NAME.png (see that script).
TEST_EXTENSIONS = .pov
# The povtrace under test is passed in the environment (not through
# AM_TESTS_ENVIRONMENT, which other fragments may want to set).
POV_LOG_COMPILER = $(TEST_TIMEOUT) env POVTRACE=$(abs_top_builddir)/povtrace$(EXEEXT) \
	$(SHELL) $(srcdir)/tests/conformance/check-scene.sh
CONFORMANCE_SCENES = \
	scenes/ambient.pov \
	scenes/array_objects.pov \
	scenes/antialias.pov \
	scenes/antialias_am2.pov \
	scenes/background.pov \
	scenes/basics.pov \
	scenes/brilliance.pov \
	scenes/camera.pov \
	scenes/camera_direction.pov \
	scenes/camera_ortho_angle.pov \
	scenes/camera_v31.pov \
	scenes/checker.pov \
	scenes/coincident_faces.pov \
	scenes/conserve_energy.pov \
	scenes/colors_inc.pov \
	scenes/colour_map_unordered.pov \
	scenes/default_csg.pov \
	scenes/default_finish.pov \
	scenes/expressions.pov \
	scenes/filter_unversioned.pov \
	scenes/filtered_shadows.pov \
	scenes/finish_crand.pov \
	scenes/fog.pov \
	scenes/fog_ground.pov \
	scenes/fog_turbulence.pov \
	scenes/gamma_36.pov \
	scenes/gamma_assumed22.pov \
	scenes/gamma_default.pov \
	scenes/interior_fade.pov \
	scenes/lights.pov \
	scenes/light_area.pov \
	scenes/light_area_adaptive.pov \
	scenes/light_area_jitter.pov \
	scenes/light_parallel.pov \
	scenes/light_spot.pov \
	scenes/material.pov \
	scenes/max_trace_level.pov \
	scenes/mesh_textures.pov \
	scenes/no_shadow.pov \
	scenes/image_map_formats.pov \
	scenes/image_map_module.pov \
	scenes/image_map_types.pov \
	scenes/patch_flatness_both.pov \
	scenes/patch_flatness_one.pov \
	scenes/patch_flatness_teapot.pov \
	scenes/pattern_agate.pov \
	scenes/pattern_agate_turb.pov \
	scenes/pattern_default_maps.pov \
	scenes/pattern_gradient.pov \
	scenes/pattern_noise.pov \
	scenes/pattern_shapes.pov \
	scenes/phong.pov \
	scenes/quadric.pov \
	scenes/radiosity_room.pov \
	scenes/radiosity_sky.pov \
	scenes/reflection.pov \
	scenes/scale_1e-4.pov \
	scenes/scale_1e6.pov \
	scenes/refraction.pov \
	scenes/refraction_tir_reflection.pov \
	scenes/showcase.pov \
	scenes/sky_sphere.pov \
	scenes/specular.pov \
	scenes/syntax_commas.pov \
	scenes/texture_compact.pov \
	scenes/transforms.pov \
	scenes/uv_shapes.pov \
	scenes/image_map.pov
TESTS += $(CONFORMANCE_SCENES)
EXTRA_DIST += $(CONFORMANCE_SCENES) tests/conformance/check-scene.sh \
	tests/conformance/table.sh tests/conformance/README.md reference
conformance-table:
	@$(SHELL) $(srcdir)/tests/conformance/table.sh .
.PHONY: conformance-table
# The harness's own test (synthetic images with known differences).
TESTS += tests/conformance/selftest.sh
EXTRA_DIST += tests/conformance/selftest.sh
# The references must still be POV-Ray's renders of the scenes as committed
# (in three shares run side by side: one test took up to 447 s under load).
TESTS += tests/conformance/refs-current-1.sh tests/conformance/refs-current-2.sh \
	tests/conformance/refs-current-3.sh
EXTRA_DIST += tests/conformance/refs-current.sh tests/conformance/refs-current-1.sh \
	tests/conformance/refs-current-2.sh tests/conformance/refs-current-3.sh
# povtrace's renders and the difference images, kept for debugging.
CLEANFILES += conformance/*.png
