#!/bin/sh
# tests/lang/compare.sh — lang tests: each tests/lang/NAME.pov prints values
# with #debug; its output through povtrace's parser must equal POV-Ray
# 3.7's, recorded in reference/lang/NAME.txt by reference/make-lang-refs.sh
# (tests/conformance/refs-current.sh checks those records are current).
builddir=$(pwd)
srcdir=${srcdir:-.}
driver="$builddir/tests/unit/parse_driver"
[ -x "$driver" ] || { echo "no parse_driver"; exit 77; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail=0
n=0
for f in "$srcdir"/tests/lang/*.pov; do
    name=$(basename "$f" .pov)
    want="$srcdir/reference/lang/$name.txt"
    n=$((n + 1))
    if [ ! -f "$want" ]; then
        echo "FAIL $name: no recorded POV-Ray output $want (run reference/make-lang-refs.sh)"
        fail=$((fail + 1)); continue
    fi
    # povtrace's warning at each #render/#statistics (POV-Ray's is left out
    # of the records too).
    "$driver" --messages-stdout "$f" 2>&1 |
        grep -v 'warning: #render and #statistics streams are deprecated' > "$tmp/got"
    if cmp -s "$want" "$tmp/got"; then
        echo "ok   $name ($(wc -l < "$want") lines equal to povray's)"
    else
        echo "FAIL $name: diff povray povtrace"; diff "$want" "$tmp/got" | head -20
        fail=$((fail + 1))
    fi
done
echo "$((n - fail)) of $n lang tests equal povray's output"
[ $fail -eq 0 ]
