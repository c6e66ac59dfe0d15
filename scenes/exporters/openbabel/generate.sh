#!/bin/sh
# generate.sh — exporter scenes stage: write Open Babel's POV-Ray output
# (obabel -opov, Debian's openbabel 3.1.1) for molecules built from SMILES
# with --gen3d, and copy the include file it needs (babel_povray3.inc, from
# the openbabel package) beside them.
#
#   caffeine.pov        ball and stick (the default model), no options
#   caffeine_spf.pov    space fill, with the checkerboard (-xc), the mirror
#                       sphere (-xf) and the cloudy sky (-xs)
#   chloride_cst.pov    capped sticks, transparent textures (-xt)
#
# --gen3d places atoms with a force field, so a new run may move them a
# little: the committed files are the ones the references were made from.
# Usage: scenes/exporters/openbabel/generate.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
caffeine='CN1C=NC2=C1C(=O)N(C(=O)N2C)C caffeine'
obabel -:"$caffeine" --gen3d -O caffeine.pov
obabel -:"$caffeine" --gen3d -O caffeine_spf.pov -xm SPF -xc -xf -xs
obabel -:"CC(=O)Cl acid chloride" --gen3d -O chloride_cst.pov -xm CST -xt
cp /usr/share/openbabel/3.1.1/babel_povray3.inc .
