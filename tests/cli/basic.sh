#!/bin/sh
# basic.sh — the povtrace program's --version, --help and argument errors.
. "${srcdir:-.}/tests/cli/common.sh"

run "$PT" --version
if [ $rc -eq 0 ] && grep -Eqx 'povtrace [0-9]+\.[0-9]+\.[0-9]+' "$TMP/out"; then
    ok "--version prints '$(cat "$TMP/out")', exit 0"
else bad "--version: rc $rc, '$(cat "$TMP/out")'"; fi

run "$PT" --help
if [ $rc -eq 0 ] && grep -q '^Usage: povtrace' "$TMP/out" && grep -q -- '+Ifile' "$TMP/out"; then
    ok "--help prints usage, exit 0"
else bad "--help: rc $rc"; fi

check_err() { # check_err 'expected message' args...
    want=$1; shift
    run "$PT" "$@"
    if [ $rc -eq 1 ] && [ "$(cat "$TMP/err")" = "$want" ] && [ ! -s "$TMP/out" ]; then
        ok "'$*' -> exit 1, '$want'"
    else bad "'$*': rc $rc, stderr '$(cat "$TMP/err")', want '$want'"; fi
}
check_err "povtrace: error: unknown switch '+Zq'" +Zq x.pov
check_err "povtrace: error: bad value 'abc' for +Wabc" +Wabc x.pov
check_err "povtrace: error: unknown option '--frob'" --frob
check_err "povtrace: error: no input file (give +Iscene.pov or scene.pov; --help lists the options)" +W10
check_err "povtrace: error: cannot read INI file '$TMP/none.ini': No such file or directory" "$TMP/none.ini"
finish
