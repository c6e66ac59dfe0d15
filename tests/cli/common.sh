# common.sh — sourced by the tests/cli/*.sh scripts: locate the built
# program, make a scratch directory, and small check helpers.
PT=${PT:-$PWD/povtrace}
if [ ! -x "$PT" ]; then
    echo "SKIP: $PT not built"
    exit 77
fi
TMP=$(mktemp -d /tmp/pt-cli-test.XXXXXX) || exit 1
trap 'rm -rf "$TMP"' EXIT
fails=0
checks=0
ok() { checks=$((checks + 1)); echo "ok: $*"; }
bad() { checks=$((checks + 1)); fails=$((fails + 1)); echo "FAIL: $*"; }
# expect CMD...: run, keep stdout/stderr/status in $TMP/out $TMP/err $rc
run() { "$@" >"$TMP/out" 2>"$TMP/err"; rc=$?; }
finish() {
    echo "$checks checks, $fails failed"
    [ "$fails" -eq 0 ]
    exit $?
}
# A scene any POV-Ray-compatible renderer can draw.
write_scene() {
    cat >"$1" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <3, 4, -5> color rgb 1 }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0.5, 0.2> } }
POV
}
# is_png FILE: the 8-byte PNG signature
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
