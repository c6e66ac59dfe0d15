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
check_err "povtrace: error: bad value 'x' for Declare=V (a float is needed)" Declare=V=x x.pov

# Declare=NAME=VALUE on the command line and in an INI file: the scene sees
# a float already declared; the first setting of a name wins; reserved
# words keep their meaning (POV-Ray 3.7's behaviour, measured).
cat >"$TMP/d.pov" <<'POV'
#version 3.7;
#ifdef (V) #debug concat("V=", str(V, 0, 2), "\n") #end
#ifdef (W) #debug concat("W=", str(W, 0, 2), "\n") #end
#debug concat("pi=", str(pi, 0, 2), "\n")
POV
printf 'Declare=W=-2.5\nDeclare=V=9\nInput_File_Name=%s\n' "$TMP/d.pov" >"$TMP/d.ini"
run "$PT" -F Declare=V=4 Declare=V=3 Declare=pi=3 "$TMP/d.ini"
if [ $rc -eq 0 ] && grep -qx 'V=4.00' "$TMP/err" && grep -qx 'W=-2.50' "$TMP/err" &&
   grep -qx 'pi=3.14' "$TMP/err"; then
    ok "Declare= from the command line and an INI file"
else bad "Declare=: rc $rc, stderr '$(cat "$TMP/err")'"; fi

# #write and #read with the commas left out: POV-Ray 3.7 writes "abcd1e"
# here and reads back two values from '"xyz",3,' (measured).
cat >"$TMP/w.pov" <<'POV'
#version 3.7;
#fopen F "w_out.txt" write
#write(F "a")
#write(F "b" "c")
#write(F, "d" 1 "e")
#fclose F
#fopen F "w_in.txt" write
#write(F "\"xyz\",3,")
#fclose F
#fopen G "w_in.txt" read
#read(G S N)
#debug concat("[", S, str(N, 0, 0), "]\n")
POV
run "$PT" -F "$TMP/w.pov"
if [ $rc -eq 0 ] && [ "$(cat "$TMP/w_out.txt")" = abcd1e ] && grep -qx '\[xyz3\]' "$TMP/err"; then
    ok "#write/#read without commas"
else bad "#write/#read without commas: rc $rc, wrote '$(cat "$TMP/w_out.txt" 2>/dev/null)', stderr '$(cat "$TMP/err")'"; fi

# Features read but not rendered yet are named once each on stderr.
printf '#version 3.7;\nsphere { 0, 1 pigment { rgbf 1 } interior { caustics 1 dispersion 1.1 } double_illuminate }\nsphere { 0, 1 interior { caustics 0.5 } }\n' >"$TMP/u.pov"
run "$PT" -F "$TMP/u.pov"
if [ $rc -eq 0 ] && [ "$(grep -c 'is read but not rendered yet' "$TMP/err")" -eq 3 ] &&
   grep -q "u.pov:2:34: warning: 'caustics' is read but not rendered yet" "$TMP/err"; then
    ok "caustics, dispersion and double_illuminate warned about once each"
else bad "unrendered warnings: rc $rc, stderr '$(cat "$TMP/err")'"; fi
finish
