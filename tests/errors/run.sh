#!/bin/sh
# tests/errors/run.sh — lang tests: every tests/errors/NAME.pov must fail to
# parse with exactly the diagnostic in NAME.expected (or, for NAME.expected-grep,
# a first line matching that pattern) and exit status 1: through the test
# driver, and through the povtrace program when it has been built.
builddir=$(pwd)
srcdir=${srcdir:-.}
driver="$builddir/tests/unit/parse_driver"
prog="$builddir/povtrace"
cd "$srcdir/tests/errors" || exit 1
[ -x "$driver" ] || { echo "no parse_driver"; exit 77; }
fail=0; n=0
tmp=${TMPDIR:-/tmp}/pt-errors.$$
check() { # name how expected-file command...
    name=$1; how=$2; exp=$3; shift 3
    "$@" > "$tmp.out" 2> "$tmp.err"
    rc=$?
    if [ $rc -ne 1 ]; then
        echo "FAIL $name ($how): exit status $rc, expected 1"; fail=$((fail+1)); return
    fi
    case $exp in
    *.expected-grep)
        if head -n 1 "$tmp.err" | grep -q -x -f "$exp"; then echo "ok   $name ($how)"
        else echo "FAIL $name ($how): got"; cat "$tmp.err"; fail=$((fail+1)); fi ;;
    *)
        if cmp -s "$exp" "$tmp.err"; then echo "ok   $name ($how)"
        else echo "FAIL $name ($how): diff expected got"; diff "$exp" "$tmp.err"; fail=$((fail+1)); fi ;;
    esac
}
for f in *.pov; do
    name=${f%.pov}
    if [ -f "$name.expected" ]; then exp=$name.expected
    elif [ -f "$name.expected-grep" ]; then exp=$name.expected-grep
    else echo "FAIL $name: no expected file"; fail=$((fail+1)); continue; fi
    n=$((n+1))
    check "$name" driver "$exp" "$driver" "$f"
    if [ -x "$prog" ]; then
        check "$name" povtrace "$exp" "$prog" "+I$f" -D -GA +W8 +H8 +O/dev/null
    fi
done
rm -f "$tmp.out" "$tmp.err"
echo "$n error scenes, $fail failures"
[ $fail -eq 0 ]
