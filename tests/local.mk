# Test fragments, one per owner, so they grow independently.
include $(srcdir)/tests/unit/local.mk
include $(srcdir)/tests/lang.mk
include $(srcdir)/tests/render.mk
include $(srcdir)/tests/cli.mk
include $(srcdir)/tests/conformance/local.mk
include $(srcdir)/tests/cgal/local.mk
include $(srcdir)/tests/prims.mk
include $(srcdir)/tests/csg.mk
include $(srcdir)/tests/patch.mk
include $(srcdir)/tests/scene.mk
include $(srcdir)/tests/exporters.mk
include $(srcdir)/tests/atmos.mk
include $(srcdir)/tests/uv.mk
