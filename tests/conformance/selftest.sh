#!/bin/sh
# selftest.sh — conformance stage: checks check-scene.sh itself.  It builds
# a fake scene tree whose reference is a synthetic PNG, and a fake
# "povtrace" that writes a copy with a known number of pixels changed by
# exactly 2/255 (must not count) and by 3/255 (must count), as RGB and as
# RGBA (alpha must be ignored); then checks the pixel count, the verdict at
# the 1% bound, a .bound file, a size mismatch, and failure when the
# renderer is missing.
set -u
here=$(cd "$(dirname "$0")" && pwd)
check="$here/check-scene.sh"
command -v python3 >/dev/null 2>&1 || { echo "no python3: skip"; exit 77; }
command -v idiff >/dev/null 2>&1 || { echo "no idiff: skip"; exit 77; }
t=$(mktemp -d /tmp/conf-selftest.XXXXXX) || exit 1
trap 'rm -rf "$t"' EXIT
mkdir -p "$t/top/scenes" "$t/top/reference" "$t/run"
echo "+W40 +H30" > "$t/top/reference/SWITCHES"
: > "$t/top/reference/povray.ini"

# mkpng OUT N2 N3 CHANNELS: a 40x30 gradient; the first N2 pixels get +2 on
# green, the next N3 pixels +3 on blue.
cat > "$t/mkpng.py" <<'PY'
import struct, sys, zlib
out, n2, n3, ch = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
w, h = (int(sys.argv[5]) if len(sys.argv) > 5 else 40), 30
rows = []
for y in range(h):
    row = bytearray([0])
    for x in range(w):
        i = y * w + x
        px = [(x * 5) % 250, (y * 7) % 250, (x + y) % 250]
        if i < n2: px[1] += 2
        elif i < n2 + n3: px[2] += 3
        if ch == 4: px.append(255)
        row += bytes(px)
    rows.append(bytes(row))
def chunk(k, d):
    return struct.pack(">I", len(d)) + k + d + struct.pack(">I", zlib.crc32(k + d) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2 if ch == 3 else 6, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(b"".join(rows))) + chunk(b"IEND", b"")
open(out, "wb").write(png)
PY
python3 "$t/mkpng.py" "$t/top/reference/s.png" 0 0 3 || exit 1
echo "// fake" > "$t/top/scenes/s.pov"

status=0
# expect N2 N3 CH VERDICT-EXIT EXPECTED-COUNT
expect() {
    cat > "$t/fake.sh" <<SH
#!/bin/sh
for a in "\$@"; do case \$a in +O*) o=\${a#+O};; esac; done
python3 "$t/mkpng.py" "\$o" $1 $2 $3
SH
    chmod +x "$t/fake.sh"
    res=$(cd "$t/run" && POVTRACE="$t/fake.sh" sh "$check" "$t/top/scenes/s.pov" 2>&1)
    rc=$?
    got=$(echo "$res" | sed -n 's/^\([0-9]*\) of 1200 pixels off.*/\1/p')
    if [ "$rc" = "$4" ] && [ "$got" = "$5" ]; then
        echo "ok: +2 on $1, +3 on $2 px, $3 channels: $got off, exit $rc"
    else
        echo "FAILED: +2 on $1, +3 on $2 px, $3 channels: got $got off, exit $rc; want $5, exit $4"
        echo "$res"
        status=1
    fi
}
expect 0 0 3 0 0
expect 500 0 3 0 0        # 2/255 differences never count
expect 0 12 3 0 12        # 12/1200 = 1% exactly: passes
expect 0 13 3 1 13        # 13/1200 > 1%: fails
expect 300 13 4 1 13      # alpha channel ignored
printf '# synthetic: the test of the .bound mechanism\n2\n' > "$t/top/scenes/s.bound"
expect 0 20 3 0 20        # within a 2% bound
expect 0 25 3 1 25        # beyond it
rm -f "$t/top/scenes/s.bound"
cat > "$t/fake.sh" <<SH
#!/bin/sh
for a in "\$@"; do case \$a in +O*) o=\${a#+O};; esac; done
python3 "$t/mkpng.py" "\$o" 0 0 3 41
SH
res=$(cd "$t/run" && POVTRACE="$t/fake.sh" sh "$check" "$t/top/scenes/s.pov" 2>&1)
case "$?:$res" in
    1:*"FAIL(size)"*) echo "ok: a 41x30 render of a 40x30 reference fails (size)" ;;
    *) echo "FAILED: size mismatch not caught: $res"; status=1 ;;
esac
res=$(cd "$t/run" && POVTRACE="$t/absent" sh "$check" "$t/top/scenes/s.pov" 2>&1)
if [ $? -eq 1 ]; then echo "ok: absent povtrace fails"; else echo "FAILED: absent povtrace did not fail"; status=1; fi
exit $status
