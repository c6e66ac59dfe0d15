#!/bin/sh
# gamma.sh — end to end: flat ambient-only colours rendered by povtrace and
# by POV-Ray 3.7 must give identical PNG bytes (8 and 16 bits, sRGB and
# numeric File_Gamma, assumed_gamma 1.0 and 2.2).  The six grey levels are
# six columns of one 6x2 orthographic image, so each setting costs one
# POV-Ray start (0.75 s) instead of six.  Skips without povray.
. "${srcdir:-.}/tests/cli/common.sh"
command -v povray >/dev/null 2>&1 || { echo "SKIP: povray not installed"; exit 77; }
command -v idiff >/dev/null 2>&1 || { echo "SKIP: idiff not installed"; exit 77; }
cd "$TMP" || exit 1
levels="0.002 0.02 0.2 0.5 0.7 0.9"
for ag in 1.0 2.2; do
    {
        echo "#version 3.7;"
        echo "global_settings { assumed_gamma $ag }"
        echo "camera { orthographic location <0, 0, -1> look_at <0, 0, 0> right 6*x up 2*y }"
        i=0
        for v in $levels; do
            echo "box { <$i - 3, -2, 0>, <$i - 2, 2, 1> pigment { color rgb $v } finish { ambient 1 diffuse 0 } }"
            i=$((i + 1))
        done
    } > flat.pov
    for opts in "" "+FN16" "File_Gamma=1.0" "File_Gamma=2.2"; do
        povray -D -GA +W6 +H2 -A $opts +Iflat.pov +Opov.png >/dev/null 2>&1
        run "$PT" +W6 +H2 -A $opts flat.pov +Opt.png
        if [ $rc -ne 0 ]; then bad "assumed_gamma $ag $opts: rc $rc $(head -1 "$TMP/err")"
        elif [ ! -s pov.png ]; then bad "assumed_gamma $ag $opts: POV-Ray wrote no image"
        elif idiff -fail 0 -warn 0 pov.png pt.png >idiff.out 2>&1; then
            ok "rgb $levels, assumed_gamma $ag, ${opts:-sRGB 8-bit}: same bytes as POV-Ray"
        else bad "rgb $levels, assumed_gamma $ag, ${opts:-sRGB 8-bit}: pixels differ from POV-Ray's: $(grep -i 'max error' idiff.out)"; fi
        rm -f pov.png pt.png
    done
done
finish
