#!/bin/sh
# tests/errors/camera.sh — lang tests: camera placement against POV-Ray renders
# (see camera_check.py).  Skipped when povray or python3 is not installed.
builddir=$(pwd)
srcdir=${srcdir:-.}
command -v povray >/dev/null || exit 77
command -v python3 >/dev/null || exit 77
work=${TMPDIR:-/tmp}/pt-camera.$$
mkdir -p "$work" || exit 1
python3 "$srcdir/tests/errors/camera_check.py" "$builddir/tests/unit/parse_driver" "$work"
rc=$?
rm -rf "$work"
exit $rc
