#!/bin/sh
# refs-current.sh — conformance stage: checks that every reference/NAME.png is
# still POV-Ray 3.7's render of scenes/NAME.pov as committed (a scene edited
# without remaking its reference would make the conformance tests compare
# against the wrong picture).  Skips (77) when POV-Ray is not installed.
here=$(cd "$(dirname "$0")" && pwd)
command -v "${POVRAY:-povray}" >/dev/null 2>&1 || { echo "povray not installed: skip"; exit 77; }
command -v idiff >/dev/null 2>&1 || { echo "idiff not installed: skip"; exit 77; }
exec sh "$here/../../reference/make-references.sh" --check
