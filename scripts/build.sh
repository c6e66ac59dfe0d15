#!/bin/sh
# build.sh — configure and build povtrace out of tree in $1 (default build/)
# with optional extra configure arguments after it.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-build}
shift 2>/dev/null || true
cd "$top"
if [ ! -x configure ] || [ configure.ac -nt configure ] || [ Makefile.am -nt Makefile.in ]; then
    autoreconf -fi >/dev/null 2>&1 || autoreconf -fi
fi
mkdir -p "$dir"
cd "$dir"
if [ ! -f Makefile ] || [ "$top/configure" -nt Makefile ]; then
    "$top/configure" -q "$@"
fi
make -s -j"$(nproc)"
