#!/bin/sh
# refs-current.sh [K N] — conformance stage: checks that every reference/NAME.png is
# still POV-Ray 3.7's render of scenes/NAME.pov as committed, and that every
# reference/lang/NAME.txt is still what POV-Ray prints for tests/lang/NAME.pov
# (a scene edited without remaking its reference would make the tests compare
# against the wrong result).  Skips (77) when POV-Ray is not installed.
# With K N, only the K-th of N shares of the scenes (every N-th, from the
# K-th; the lang records go with share 1), so that `make check` runs the
# shares side by side (refs-current-K.sh) instead of one long test.
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
command -v "${POVRAY:-povray}" >/dev/null 2>&1 || { echo "povray not installed: skip"; exit 77; }
command -v idiff >/dev/null 2>&1 || { echo "idiff not installed: skip"; exit 77; }
k=${1:-1}
n=${2:-1}
status=0
[ "$k" -eq 1 ] && { sh "$top/reference/make-lang-refs.sh" --check || status=1; }
set --
i=0
for f in "$top"/scenes/*.pov; do
    [ $((i % n + 1)) -eq "$k" ] && set -- "$@" "$f"
    i=$((i + 1))
done
sh "$top/reference/make-references.sh" --check "$@" || status=1
exit $status
