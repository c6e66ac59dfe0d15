#!/bin/sh
# Quick start, command 1: install what is needed (Debian 12 packages), build
# povtrace in build/, and render scenes/showcase.pov to showcase.png.
set -e
cd "$(dirname "$0")"
sh scripts/deps.sh
sh scripts/build.sh build
./build/povtrace +Iscenes/showcase.pov +Oshowcase.png +W640 +H480 +A0.3
echo "quickstart: wrote $(pwd)/showcase.png"
