#!/bin/sh
# tests/lang/compare.sh — lang tests: each tests/lang/NAME.pov prints values
# with #debug; its output through povtrace's parser must equal POV-Ray
# 3.7's, run now on the same file (skipped when povray is not installed).
builddir=$(pwd)
srcdir=${srcdir:-.}
driver="$builddir/tests/unit/parse_driver"
command -v povray >/dev/null 2>&1 || { echo "povray not installed"; exit 77; }
[ -x "$driver" ] || { echo "no parse_driver"; exit 77; }
tmp=${TMPDIR:-/tmp}/pt-lang.$$
fail=0
for f in "$srcdir"/tests/lang/*.pov; do
    name=$(basename "$f" .pov)
    # POV-Ray's messages: between the Parsing banner and its first
    # warning/statistics line.
    povray -D +W320 +H240 "+I$f" +O/dev/null 2>&1 |
        sed -n '/^==== \[Parsing\.\.\.\]/,/Parse Warning\|^Parser Statistics\|Parse Error\|^---------/p' |
        sed '1d;$d' > "$tmp.want"
    "$driver" --messages-stdout "$f" > "$tmp.got" 2>&1
    if cmp -s "$tmp.want" "$tmp.got"; then
        echo "ok   $name ($(wc -l < "$tmp.want") lines equal to povray's)"
    else
        echo "FAIL $name: diff povray povtrace"; diff "$tmp.want" "$tmp.got" | head -20
        fail=$((fail + 1))
    fi
done
rm -f "$tmp.want" "$tmp.got"
[ $fail -eq 0 ]
