#!/bin/sh
# gamma.sh — end to end: flat ambient-only colours rendered by povtrace and
# by POV-Ray 3.7 must give identical PNG bytes (8 and 16 bits, sRGB and
# numeric File_Gamma, assumed_gamma 1.0 and 2.2).  Skips without povray.
. "${srcdir:-.}/tests/cli/common.sh"
command -v povray >/dev/null 2>&1 || { echo "SKIP: povray not installed"; exit 77; }
command -v idiff >/dev/null 2>&1 || { echo "SKIP: idiff not installed"; exit 77; }
cd "$TMP" || exit 1
for ag in 1.0 2.2; do
    for v in 0.002 0.02 0.2 0.5 0.7 0.9; do
        cat > flat.pov <<POV
#version 3.7;
global_settings { assumed_gamma $ag }
camera { location <0, 0, -1> look_at <0, 0, 0> }
plane { z, 0 pigment { color rgb $v } finish { ambient 1 diffuse 0 } }
POV
        for opts in "" "+FN16" "File_Gamma=1.0" "File_Gamma=2.2"; do
            povray -D -GA +W4 +H4 -A $opts +Iflat.pov +Opov.png >/dev/null 2>&1
            run "$PT" +W4 +H4 -A $opts flat.pov +Opt.png
            if [ $rc -ne 0 ]; then bad "rgb $v ag $ag $opts: rc $rc $(head -1 "$TMP/err")"
            elif idiff -fail 0 -warn 0 pov.png pt.png >/dev/null 2>&1; then
                ok "rgb $v, assumed_gamma $ag, ${opts:-sRGB 8-bit}: same bytes as POV-Ray"
            else bad "rgb $v, assumed_gamma $ag, ${opts:-sRGB 8-bit}: pixels differ from POV-Ray's"; fi
        done
    done
done
finish
