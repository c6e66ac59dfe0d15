# bench: benchmarks against POV-Ray (make bench); never part of make check.
# Bench programs are built only when a bench target asks for them.
EXTRA_PROGRAMS = bench/runcmd
bench_runcmd_SOURCES = bench/runcmd.c
EXTRA_DIST += bench/startup.sh bench/need.sh bench/scenes/one-sphere.pov

bench: povtrace$(EXEEXT) bench/runcmd$(EXEEXT)
	@echo "== start-up =="
	@sh $(srcdir)/bench/startup.sh $(abs_builddir) | tee bench/startup.txt
.PHONY: bench

# Quartic solver chart: speed vs accuracy of the closed-form and Sturm
# quartics (bench/solvers.sh writes bench/out/solvers.{txt,png}).
EXTRA_PROGRAMS += bench/solvers
bench_solvers_SOURCES = bench/solvers.c
bench_solvers_LDADD = $(PT_LIBS)
BENCH_SOLVERS_DEPS = bench/solvers$(EXEEXT)
if HAVE_CGAL
EXTRA_PROGRAMS += bench/solvers_exact
bench_solvers_exact_SOURCES = bench/solvers_exact.cpp
bench_solvers_exact_LDADD = -lmpfr -lgmp
BENCH_SOLVERS_DEPS += bench/solvers_exact$(EXEEXT)
endif
EXTRA_DIST += bench/solvers.sh
bench-solvers: $(BENCH_SOLVERS_DEPS)
	@echo "== quartic solvers =="
	@sh $(srcdir)/bench/solvers.sh $(abs_builddir)
bench: bench-solvers
.PHONY: bench-solvers

# Parse speed and memory against POV-Ray (bench/parse.sh writes
# bench/out/parse.txt): 100k and 1M rand-placed spheres, a macro-heavy
# scene, math.inc/transforms.inc macros.
EXTRA_DIST += bench/parse.sh bench/scenes/parse_spheres.pov bench/scenes/parse_spheres_1m.pov \
	bench/scenes/parse_macros.pov bench/scenes/parse_incs.pov
bench-parse: povtrace$(EXEEXT) bench/runcmd$(EXEEXT)
	@echo "== parse =="
	@sh $(srcdir)/bench/parse.sh $(abs_builddir)
bench: bench-parse
.PHONY: bench-parse

# Render benchmark against POV-Ray (bench/run.sh: bench/out/bench.txt and
# ratios.png), speed against accuracy (bench/accuracy.sh:
# bench/out/speed_accuracy.{txt,png}), the BVH's list/tree crossover
# (bench/bvh_cross) and the BVH against Embree 3 (bench/embree_cmp, built
# here only when Embree's headers are installed; never part of povtrace).
EXTRA_PROGRAMS += bench/bvh_cross
bench_bvh_cross_SOURCES = bench/bvh_cross.c
bench_bvh_cross_LDADD = $(PT_LIBS)
EXTRA_DIST += bench/bench_util.h bench/run.sh bench/accuracy.sh bench/embree_cmp.c bench/scenes/glass_deep.pov
bench/embree_cmp$(EXEEXT): $(srcdir)/bench/embree_cmp.c libpovtrace.a
	$(CC) $(DEFS) $(AM_CPPFLAGS) $(CPPFLAGS) $(AM_CFLAGS) $(CFLAGS) -o $@ \
		$(srcdir)/bench/embree_cmp.c $(PT_LIBS) -lembree3
bench-bvh: bench/bvh_cross$(EXEEXT) libpovtrace.a
	@echo "== BVH: list/tree crossover, Embree 3 =="
	@mkdir -p bench/out
	@./bench/bvh_cross | tee bench/out/bvh_cross.txt
	@if [ ! -f /usr/include/embree3/rtcore.h ]; then \
		. $(srcdir)/bench/need.sh && bench_install libembree-dev || true; fi
	@if [ -f /usr/include/embree3/rtcore.h ]; then \
		$(MAKE) $(AM_MAKEFLAGS) bench/embree_cmp$(EXEEXT) >/dev/null && \
		./bench/embree_cmp | tee bench/out/embree.txt; \
	else echo "Embree 3 not installed: comparison skipped"; fi
bench-render: povtrace$(EXEEXT) bench/runcmd$(EXEEXT)
	@echo "== render: povtrace vs POV-Ray 3.7 =="
	@sh $(srcdir)/bench/run.sh $(abs_builddir)
bench-accuracy: povtrace$(EXEEXT) bench/runcmd$(EXEEXT)
	@echo "== speed against accuracy =="
	@sh $(srcdir)/bench/accuracy.sh $(abs_builddir)
bench: bench-bvh bench-render bench-accuracy
CLEANFILES += bench/embree_cmp$(EXEEXT)
.PHONY: bench-bvh bench-render bench-accuracy

# bicubic_patch speed vs accuracy chart and the 1M-triangle mesh2 figures
# (bench/patch.sh writes bench/out/patch.{txt,png} and bench/out/mesh.txt).
EXTRA_DIST += bench/patch.sh
bench-patch: povtrace$(EXEEXT)
	@echo "== bicubic_patch and mesh =="
	@sh $(srcdir)/bench/patch.sh $(abs_builddir)
bench: bench-patch
.PHONY: bench-patch

# Thread scaling of the trace phase, 1 against 2 threads, with the load
# (bench/threads.sh writes bench/out/threads.txt).
EXTRA_DIST += bench/threads.sh
bench-threads: povtrace$(EXEEXT) bench/runcmd$(EXEEXT)
	@echo "== threads: 1 against 2 =="
	@sh $(srcdir)/bench/threads.sh $(abs_builddir)
bench: bench-threads
.PHONY: bench-threads
