# bench: benchmarks against POV-Ray (make bench); never part of make check.
# Bench programs are built only when a bench target asks for them.
EXTRA_PROGRAMS = bench/runcmd
bench_runcmd_SOURCES = bench/runcmd.c
EXTRA_DIST += bench/startup.sh bench/scenes/one-sphere.pov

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
