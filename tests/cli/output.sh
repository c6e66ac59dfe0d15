#!/bin/sh
# output.sh — output naming as POV-Ray 3.7 does it, standard output, -F,
# an INI file run, and a scene error reported with exit status 1.
. "${srcdir:-.}/tests/cli/common.sh"

mkdir -p "$TMP/scenes" "$TMP/work" "$TMP/outdir"
write_scene "$TMP/scenes/ball.pov"
cd "$TMP/work" || exit 1

run "$PT" -D +W16 +H12 ../scenes/ball.pov
if [ $rc -eq 0 ] && is_png ../scenes/ball.png && [ -z "$(ls)" ]; then
    ok "default output next to the scene: scenes/ball.png (as POV-Ray)"
else bad "default output: rc $rc $(cat "$TMP/err")"; fi

run "$PT" +W16 +H12 +I../scenes/ball.pov +O../outdir/
[ $rc -eq 0 ] && is_png ../outdir/ball.png && ok "+Odir/ -> dir/ball.png" \
    || bad "+Odir/: rc $rc $(cat "$TMP/err")"

run "$PT" +W16 +H12 ../scenes/ball.pov +FP +Oimg
if [ $rc -eq 0 ] && [ "$(head -c 2 img.ppm)" = "P6" ]; then
    ok "+FP +Oimg -> img.ppm (extension appended)"
else bad "+FP +Oimg: rc $rc $(ls)"; fi

run "$PT" +W16 +H12 ../scenes/ball.pov -O-
if [ $rc -eq 0 ] && is_png "$TMP/out"; then ok "-O- writes the PNG to stdout"
else bad "-O-: rc $rc"; fi

rm -f ./*
run "$PT" +W16 +H12 ../scenes/ball.pov -F +Ono.png
if [ $rc -eq 0 ] && [ ! -e no.png ]; then ok "-F writes no file"
else bad "-F: rc $rc"; fi

cat > run.ini <<INI
; povtrace INI test
Input_File_Name=../scenes/ball.pov
Output_File_Name=fromini.png
Width=24
Height = 10
Antialias=off
[ignored section]
INI
run "$PT" run.ini +H8
if [ $rc -eq 0 ] && is_png fromini.png &&
   [ "$(od -An -j16 -N8 -tx1 fromini.png | tr -d ' \n')" = "0000001800000008" ]; then
    ok "INI file run: fromini.png 24x8 (INI Width, later +H8 wins)"
else bad "INI run: rc $rc $(cat "$TMP/err")"; fi

printf 'sphere { <0,0,0>, 1 pigment { colour rgb <1,0,0> }\n' > broken.pov
run "$PT" +W8 +H8 broken.pov
if [ $rc -eq 1 ] && grep -q 'broken.pov:[0-9]*:[0-9]*: error' "$TMP/err" && [ ! -e broken.png ]; then
    ok "scene error: exit 1, '$(head -1 "$TMP/err")'"
else bad "scene error: rc $rc, '$(cat "$TMP/err")'"; fi
finish
