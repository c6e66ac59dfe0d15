#!/bin/sh
# try-povtrace.sh — exporter scenes stage: run povtrace on every exporter
# scene the way reference/exporters/make.sh runs POV-Ray (same folder copy,
# same arguments from reference/exporters/NAME.switches) and print, per
# scene, either the first error povtrace gives or how its image compares
# with the POV-Ray reference (idiff's summary).  A survey for the issue-7
# work plan, not a test: it always exits 0.
#
# Usage: scenes/exporters/try-povtrace.sh BUILD_DIR [NAME ...]
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$(dirname "$here")")
build=${1:?usage: try-povtrace.sh BUILD_DIR [NAME ...]}
shift
pt="$build/povtrace"
refs="$top/reference/exporters"
if [ $# -eq 0 ]; then
    for f in "$refs"/*.switches; do
        set -- "$@" "$(basename "$f" .switches)"
    done
fi
# compare REF NEW: one line saying how NEW differs from REF (idiff).
compare() {
    if [ ! -f "$1" ]; then
        echo "no reference"
        return
    fi
    out=$(idiff -fail 0.004 -failpercent 0 "$1" "$2" 2>&1)
    if printf '%s\n' "$out" | grep -q 'Max error'; then
        printf '%s\n' "$out" | grep -E 'Mean error|Max error|pixels|dimensions' |
            sed 's/^ *//' | tr '\n' ';' | sed 's/;$//'
    elif printf '%s\n' "$out" | grep -q 'PASS'; then
        echo "pixels identical to the reference"
    else
        printf '%s\n' "$out" | tail -n 1
    fi
}
work=$(mktemp -d /tmp/povtrace-exptry.XXXXXX) || exit 1
trap 'rm -rf "$work"' EXIT
for name in "$@"; do
    sw="$refs/$name.switches"
    dir=$(grep '^dir ' "$sw" | head -n 1 | cut -c5-)
    args=$(grep '^args ' "$sw" | head -n 1 | cut -c6-)
    cp -r "$here/$dir" "$work/$name"
    start=$(date +%s)
    # shellcheck disable=SC2086
    if (cd "$work/$name" && timeout 600 "$pt" $args -D \
            +L/usr/share/povray-3.7/include +FN8 "+O$work/$name.png" \
            >"$work/$name.log" 2>&1); then
        secs=$(( $(date +%s) - start ))
        echo "RENDERS $name ${secs}s: $(compare "$refs/$name.png" "$work/$name.png")"
    else
        echo "ERROR   $name: $(grep -m 1 -i 'error' "$work/$name.log" || head -n 1 "$work/$name.log")"
        # An exporter .ini povtrace refused: try the scene alone as well.
        first=${args%% *}
        case $first in
        *.ini)
            # The .ini's scene, size and antialiasing as switches (the size
            # truncated to whole pixels as POV-Ray does), then the rest of
            # the reference's switches.
            alone=$(python3 - "$work/$name/$first" <<'PY'
import re, sys
kv = {}
for line in open(sys.argv[1]):
    m = re.match(r'\s*([A-Za-z_]+)\s*=\s*(\S+)', line)
    if m:
        kv[m.group(1).lower()] = m.group(2)
out = ['+I' + kv.get('input_file_name', 'missing.pov')]
for k, sw in (('width', '+W'), ('height', '+H')):
    if k in kv:
        out.append(sw + str(int(float(kv[k]))))
if kv.get('antialias', 'off').lower() in ('on', 'true', 'yes', '1'):
    out.append('+A' + kv.get('antialias_threshold', '0.3'))
print(' '.join(out))
PY
)
            rest=${args#* }
            # shellcheck disable=SC2086
            if (cd "$work/$name" && timeout 600 "$pt" $alone $rest -D \
                    +L/usr/share/povray-3.7/include +FN8 \
                    "+O$work/$name-alone.png" >"$work/$name.log" 2>&1); then
                echo "        (as switches, $alone $rest: renders; $(compare "$refs/$name.png" "$work/$name-alone.png"))"
            else
                echo "        (as switches, $alone $rest: $(grep -m 1 -i 'error' "$work/$name.log" || head -n 1 "$work/$name.log"))"
            fi
            ;;
        esac
    fi
done
exit 0
