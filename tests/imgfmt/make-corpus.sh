#!/bin/sh
# make-corpus.sh — test data stage: remakes the small image files in
# tests/imgfmt/corpus/ that test_imgfmt decodes with the built-in TGA,
# GIF, Radiance HDR and JPEG readers (and, when the OpenImageIO module is
# built, compares with its decode).  Run from anywhere; needs netpbm
# (Debian package netpbm), OpenImageIO's oiiotool and python3.  The
# files are committed: the test does not run this.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out=$here/corpus
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
card=$top/scenes/image_map_card.png
pngtopnm "$card" >"$tmp/card.ppm"
ppmtopgm "$tmp/card.ppm" >"$tmp/card.pgm"
# An 80x80 pattern of many colours, so that LZW fills its 4096-code table
# (and clears it) and run-length coders meet both runs and literals.
python3 - "$tmp/noise.ppm" <<'PY'
import sys
w = h = 80
s = 12345
px = bytearray()
for y in range(h):
    for x in range(w):
        if (x // 10 + y // 10) % 3 == 0:
            px += bytes([200, 40, 40])          # flat patches: runs
        else:
            s = (s * 1103515245 + 12345) & 0x7fffffff
            px += bytes([(s >> 8) & 0xff, (s >> 16) & 0xff, (x * 3 + y) & 0xff])
open(sys.argv[1], 'wb').write(b'P6\n%d %d\n255\n' % (w, h) + bytes(px))
PY
pnmquant 256 "$tmp/noise.ppm" 2>/dev/null >"$tmp/noise256.ppm"
pnmquant 7 "$tmp/card.ppm" 2>/dev/null >"$tmp/card7.ppm"

# GIF: netpbm's encoders (87a, 89a with a transparent colour, interlaced).
ppmtogif "$tmp/card.ppm" 2>/dev/null >"$out/card.gif"
ppmtogif -interlace "$tmp/card.ppm" 2>/dev/null >"$out/card_interlaced.gif"
ppmtogif -transparent rgb:ff/00/00 "$tmp/card7.ppm" 2>/dev/null >"$out/card_transparent.gif"
pamtogif "$tmp/noise256.ppm" 2>/dev/null >"$out/noise.gif"
pamtogif -interlace "$tmp/noise256.ppm" 2>/dev/null >"$out/noise_interlaced.gif"
oiiotool "$tmp/card7.ppm" -o "$out/card_oiio.gif"

# TGA: netpbm (RLE by default) and OpenImageIO (uncompressed and RLE).
ppmtotga -rgb "$tmp/card.ppm" >"$out/card_rle24.tga"
ppmtotga -rgb -norle "$tmp/card.ppm" >"$out/card_raw24.tga"
ppmtotga -cmap "$tmp/card7.ppm" >"$out/card_rle_cmap.tga"
ppmtotga -cmap -norle "$tmp/card7.ppm" >"$out/card_raw_cmap.tga"
ppmtotga -mono "$tmp/card.pgm" >"$out/card_rle_grey.tga"
ppmtotga -mono -norle "$tmp/card.pgm" >"$out/card_raw_grey.tga"
ppmtotga -rgb "$tmp/noise.ppm" >"$out/noise_rle24.tga"
oiiotool "$card" -o "$out/card_oiio.tga"
oiiotool "$tmp/noise.ppm" --compression rle -o "$out/noise_oiio_rle.tga"

# JPEG (read through libjpeg when povtrace is built with it): baseline
# 4:2:0 as the scene's file, grey, 4:4:4, progressive.
oiiotool "$card" -o "$out/card.jpg"
oiiotool "$tmp/card.pgm" -o "$out/card_grey.jpg"
oiiotool "$tmp/noise.ppm" --attrib jpeg:subsampling 4:4:4 --attrib Compression jpeg:90 -o "$out/noise444.jpg"
oiiotool "$tmp/noise.ppm" --attrib jpeg:progressive 1 -o "$out/noise_progressive.jpg"

# Radiance HDR: OpenImageIO writes new-style run-length scanlines (8 to
# 32767 pixels wide); flat and old-style files are written by hand.
oiiotool "$card" -o "$out/card.hdr"
oiiotool "$tmp/noise.ppm" -o "$out/noise.hdr"
python3 - "$out" <<'PY'
import sys
out = sys.argv[1]
head = b'#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=2.0\n\n'
# 5x3, too narrow for the new form: flat pixels.
px = []
for y in range(3):
    for x in range(5):
        px += [40 * x + 10, 60 * y + 5, 128 + x * y, 120 + x + y]
open(out + '/flat.hdr', 'wb').write(head + b'-Y 3 +X 5\n' + bytes(px))
# 12x2 in the old run-length form: a pixel, a repeat of 4, a repeat
# again (4 << 8 would be too many: 3 << 0 then a literal), and a row of
# unnormalised mantissas.
row0 = [200, 100, 50, 130, 1, 1, 1, 4, 10, 20, 30, 129, 1, 1, 1, 3,
        255, 255, 255, 128, 1, 1, 1, 2]
row1 = [64, 32, 0, 131] * 6 + [0, 0, 0, 0] * 6
open(out + '/oldrle.hdr', 'wb').write(head + b'-Y 2 +X 12\n' + bytes(row0 + row1))
PY
ls -l "$out"
