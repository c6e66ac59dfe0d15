# bench: benchmarks against POV-Ray (make bench); never part of make check.
noinst_PROGRAMS = bench/runcmd
bench_runcmd_SOURCES = bench/runcmd.c
EXTRA_DIST += bench/startup.sh bench/scenes/one-sphere.pov

bench: povtrace$(EXEEXT) bench/runcmd$(EXEEXT)
	@echo "== start-up =="
	@sh $(srcdir)/bench/startup.sh $(abs_builddir) | tee bench/startup.txt
.PHONY: bench
