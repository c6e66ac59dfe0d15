#!/bin/sh
# refs-current.sh — conformance stage: checks that every reference/NAME.png is
# still POV-Ray 3.7's render of scenes/NAME.pov as committed, and that every
# reference/lang/NAME.txt is still what POV-Ray prints for tests/lang/NAME.pov
# (a scene edited without remaking its reference would make the tests compare
# against the wrong result).  Skips (77) when POV-Ray is not installed.
here=$(cd "$(dirname "$0")" && pwd)
command -v "${POVRAY:-povray}" >/dev/null 2>&1 || { echo "povray not installed: skip"; exit 77; }
command -v idiff >/dev/null 2>&1 || { echo "idiff not installed: skip"; exit 77; }
status=0
sh "$here/../../reference/make-lang-refs.sh" --check || status=1
sh "$here/../../reference/make-references.sh" --check || status=1
exit $status
