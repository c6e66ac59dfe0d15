#!/bin/sh
# formats.sh — non-PNG formats through the OpenImageIO module: each file is
# read back with OpenImageIO's oiiotool, and the 8-bit ones must hold the
# same pixels as the PNG of the same render.
. "${srcdir:-.}/tests/cli/common.sh"
if [ ! -f "$(dirname "$PT")/povtrace_oiio.so" ]; then
    echo "SKIP: povtrace_oiio.so not built (OpenImageIO missing at configure)"
    exit 77
fi
if ! command -v oiiotool >/dev/null 2>&1; then
    echo "SKIP: oiiotool not installed"; exit 77
fi
write_scene "$TMP/ball.pov"
"$PT" +W20 +H10 "$TMP/ball.pov" +O"$TMP/ref.png" || { bad "PNG render"; finish; }
for f in T:tga C:tga B:bmp E:exr H:hdr J:jpg; do
    letter=${f%%:*}; ext=${f#*:}
    run "$PT" +W20 +H10 "$TMP/ball.pov" +F$letter +O"$TMP/img$letter"
    file="$TMP/img$letter.$ext"
    info=$(oiiotool --info "$file" 2>&1)
    if [ $rc -eq 0 ] && echo "$info" | grep -q '20 x  *10'; then
        ok "+F$letter -> $(basename "$file"): $(echo "$info" | head -1 | sed 's/.*: *//')"
    else bad "+F$letter: rc $rc $(cat "$TMP/err") $info"; continue; fi
    case $letter in T|C|B)
        if idiff -q "$TMP/ref.png" "$file" >/dev/null 2>&1; then
            ok "+F$letter pixels equal to the PNG's"
        else bad "+F$letter pixels differ from the PNG's"; fi ;;
    esac
done
run "$PT" +W20 +H10 "$TMP/ball.pov" +O"$TMP/by_ext.tiff"
[ $rc -eq 0 ] && oiiotool --info "$TMP/by_ext.tiff" >/dev/null 2>&1 &&
    ok "format from extension: .tiff" || bad ".tiff by extension: $(cat "$TMP/err")"
finish
