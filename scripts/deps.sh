#!/bin/sh
# deps.sh — install the Debian 12 packages povtrace needs to build, test and
# benchmark, if any is missing.  Run as root (or with sudo available).
set -e
# povray and its includes make the reference renders; povray-examples holds
# the teapot sample that tests/patch_teapot.sh renders in place;
# libjpeg62-turbo-dev lets povtrace read JPEG image_maps without the
# OpenImageIO module (optional to configure); netpbm remakes the image
# corpus of tests/imgfmt (make-corpus.sh, not run by the tests).
PKGS="gcc g++ make autoconf automake pkg-config libc6-dev
libpng-dev libjpeg62-turbo-dev libopenimageio-dev openimageio-tools netpbm
libcgal-dev libgmp-dev libmpfr-dev
povray povray-includes povray-examples"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "deps: installing:$missing" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
