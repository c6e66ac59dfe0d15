#!/bin/sh
# make-lang-refs.sh [--check] — records what POV-Ray 3.7 prints (#debug) for
# each tests/lang/NAME.pov into reference/lang/NAME.txt; tests/lang/compare.sh
# compares povtrace's parser output with these files, so `make check` does
# not depend on a live POV-Ray run.  With --check, re-runs POV-Ray and fails
# when a recorded file is stale.  Switches: -D +W320 +H240 +O/dev/null; the
# messages kept are those between POV-Ray's "[Parsing...]" banner and its
# first warning or statistics line, leaving out the warnings #render and
# #statistics give (compare.sh leaves out povtrace's).
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$here")
povray=${POVRAY:-povray}
check=0
[ "$1" = --check ] && { check=1; shift; }
command -v "$povray" >/dev/null 2>&1 || { echo "make-lang-refs: $povray not installed"; exit 77; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
status=0
# drop_render_warnings: POV-Ray's warning at each #render/#statistics
# (wrapped over several lines; its text is then #debug output, kept).
drop_render_warnings() {
    awk '
    function flush() { t = buf; gsub(/\n ?/, " ", t)
        if (t !~ /#render and #statistics streams are no longer available/) print buf
        inblk = 0 }
    inblk { buf = buf "\n" $0; if ($0 ~ /\.$/) flush(); next }
    /^File / { buf = $0; inblk = 1; if ($0 ~ /\.$/) flush(); next }
    { print }
    END { if (inblk) print buf }'
}
pov_messages() {
    # Retried when POV-Ray gives up at start on a loaded machine.
    for try in 1 2 3; do
        (cd "$tmp" && "$povray" -D +W320 +H240 "+I$1" +O/dev/null >"$tmp/log" 2>&1)
        grep -q 'Timed out waiting for worker thread startup' "$tmp/log" || break
    done
    cat "$tmp/log" | drop_render_warnings |
        sed -n '/^==== \[Parsing\.\.\.\]/,/Parse Warning\|^Parser Statistics\|Parse Error\|^---------/p' |
        sed '1d;$d'
}
for f in "$top"/tests/lang/*.pov; do
    name=$(basename "$f" .pov)
    want="$here/lang/$name.txt"
    pov_messages "$f" > "$tmp/$name.txt"
    if [ $check -eq 1 ]; then
        # POV-Ray's messages for these files are the same every run, but on
        # a loaded machine a run now and then prints nothing at all (seen in
        # CI: every line of values.pov missing): a difference is checked
        # twice more before it counts, which a real change survives.
        for try in 2 3; do
            cmp -s "$tmp/$name.txt" "$want" && break
            echo "make-lang-refs: $name differs on try $((try - 1)); POV-Ray's log ends:" >&2
            tail -n 5 "$tmp/log" >&2
            pov_messages "$f" > "$tmp/$name.txt"
        done
        if cmp -s "$tmp/$name.txt" "$want"; then
            echo "current $name"
        else
            echo "STALE $name: diff recorded povray-now"; diff "$want" "$tmp/$name.txt" | head -20
            status=1
        fi
    else
        cp "$tmp/$name.txt" "$want" && echo "wrote reference/lang/$name.txt ($(wc -l < "$want") lines)"
    fi
done
exit $status
