#!/bin/sh
# solvers.sh — bench stage: the quartic solver chart.  Generates torus ray
# quartics with exact roots (solvers_exact, CGAL), times and measures both
# solvers (solvers), writes bench/out/solvers.txt and bench/out/solvers.png.
# Usage: solvers.sh BUILDDIR [N per family]
B=${1:-.}
N=${2:-5000}
out="$B/bench/out"
mkdir -p "$out" || exit 1
if [ ! -x "$B/bench/solvers_exact" ]; then
    echo "solvers.sh: bench/solvers_exact not built (needs CGAL); skipped"
    exit 0
fi
"$B/bench/solvers_exact" "$N" > "$out/quartics.txt" || exit 1
(cd "$out" && "$B/bench/solvers" quartics.txt) > "$out/solvers.txt" || exit 1
cat "$out/solvers.txt"
. "$(dirname "$0")/need.sh"
if bench_need gnuplot gnuplot-nox; then
    gnuplot <<GP
set terminal pngcairo size 900,600
set output "$out/solvers.png"
set title "Quartic solvers on torus ray quartics: error vs time"
set xlabel "nanoseconds per call"
set ylabel "root error |u - u(exact)| (units of R; 0 drawn at 1e-18)" noenhanced
set logscale y
set format y "10^{%L}"
set grid
set key outside right
plot "$out/solvers.dat" using 2:3:1 with labels offset 0,1 notitle, \
     "$out/solvers.dat" using 2:3 with points pt 7 ps 1.5 title "median error", \
     "$out/solvers.dat" using 2:4 with points pt 9 ps 1.2 title "99th percentile", \
     "$out/solvers.dat" using 2:5 with points pt 5 ps 1.2 title "max error"
GP
    echo "chart: $out/solvers.png"
else
    echo "gnuplot not found: no chart"
fi
