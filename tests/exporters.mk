# tests/exporters.mk — the exporter scenes of issue 7 (scenes/exporters/,
# see its README.md) that povtrace renders: one test per scene, named by its
# reference/exporters/NAME.switches (the folder and the arguments POV-Ray's
# reference render used), run by tests/exporters/check-exporter.sh against
# reference/exporters/NAME.png; a looser bound than 1 % only in
# tests/exporters/NAME.bound, with its reason.
TEST_EXTENSIONS += .switches
SWITCHES_LOG_COMPILER = $(TEST_TIMEOUT) env POVTRACE=$(abs_top_builddir)/povtrace$(EXEEXT) \
	$(SHELL) $(srcdir)/tests/exporters/check-exporter.sh
EXPORTER_SCENES = \
	reference/exporters/ase_benzene.switches \
	reference/exporters/ase_slab.switches \
	reference/exporters/freecad_radiosity.switches \
	reference/exporters/freecad_std.switches \
	reference/exporters/jmol_caffeine.switches \
	reference/exporters/jmol_pept.switches \
	reference/exporters/leocad_model.switches \
	reference/exporters/mayavi_contours.switches \
	reference/exporters/openbabel_caffeine.switches \
	reference/exporters/openbabel_caffeine_spf.switches \
	reference/exporters/openbabel_chloride_cst.switches \
	reference/exporters/paraview_shapes.switches \
	reference/exporters/pymol_pept_sticks.switches \
	reference/exporters/pymol_pept_surface.switches \
	reference/exporters/rasmol_pept_bs.switches \
	reference/exporters/rasmol_pept_spacefill.switches \
	reference/exporters/vtk_actors.switches \
	reference/exporters/vtk_iso.switches
TESTS += $(EXPORTER_SCENES)
EXTRA_DIST += tests/exporters/check-exporter.sh scenes/exporters
CLEANFILES += exporters/*.png
