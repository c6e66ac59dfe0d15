#!/bin/sh
# imgfmt_module.sh — image_map formats and the OpenImageIO module: a scene
# with only the formats povtrace reads itself (scenes/image_map_formats.pov:
# PNG, GIF, TGA, HDR, and JPEG when built with libjpeg) renders with the
# module out of reach, and the scene of TIFF and EXR
# (scenes/image_map_module.pov) then fails, naming the module.  Out of
# reach: the program copied to a directory without povtrace_oiio.so, and
# POVTRACE_OIIO_MODULE naming a file that does not exist.
. "${srcdir:-.}/tests/cli/common.sh"
scenes=$(cd "${srcdir:-.}/scenes" && pwd)
cp "$PT" "$TMP/povtrace" || { bad "copy povtrace"; finish; }
POVTRACE_OIIO_MODULE=$TMP/absent.so
export POVTRACE_OIIO_MODULE
sw="+W32 +H24 -D -GA +L$scenes"
formats=$scenes/image_map_formats.pov
if ! grep -q "DPT_HAVE_LIBJPEG=1" Makefile 2>/dev/null; then
    # Built without libjpeg: JPEG needs the module, the other boxes must not.
    sed 's/jpeg "image_map_card.jpg"/png "image_map_card.png"/' "$formats" >"$TMP/formats.pov"
    formats=$TMP/formats.pov
fi
# shellcheck disable=SC2086  # word splitting of the switches is wanted
run "$TMP/povtrace" $sw +I"$formats" +O"$TMP/formats.png"
if [ $rc -eq 0 ] && is_png "$TMP/formats.png"; then
    ok "the built-in formats render without the module"
else
    bad "built-in formats without the module: rc $rc: $(cat "$TMP/err")"
fi
# shellcheck disable=SC2086
run "$TMP/povtrace" $sw +I"$scenes/image_map_module.pov" +O"$TMP/module.png"
if [ $rc -eq 0 ]; then
    echo "SKIP: the module was found all the same (installed in the package directory?)"
elif [ $rc -eq 1 ] && grep -q "cannot read image 'image_map_card.tif': this format needs the OpenImageIO module" "$TMP/err"; then
    ok "TIFF without the module: $(head -n 1 "$TMP/err")"
else
    bad "TIFF without the module: rc $rc: $(cat "$TMP/err")"
fi
finish
