#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the main job on the built-in default volume
# (synthetic:phantom): its info, its 1D and 2D histograms and a headless (OSMesa) rendering
# with its default preset (presets/phantom_head.json), all written into out/.
#   ./run.sh [VOLUME]
set -euo pipefail
source "$(dirname "$0")/scripts/setup.sh"
tfwb_install_packages
tfwb_build "$TFWB_ROOT/build"

volume=${1:-synthetic:phantom}
tfwb="$TFWB_ROOT/build/app/tfwb"
out="$TFWB_ROOT/out"
mkdir -p "$out"
"$tfwb" info "$volume"
"$tfwb" histogram "$volume" -o "$out/histogram_1d.png" --csv "$out/histogram_1d.csv"
"$tfwb" histogram "$volume" --2d -o "$out/histogram_2d.png" --csv "$out/histogram_2d.csv"
if [ "$volume" = synthetic:phantom ]; then
  "$tfwb" render "$volume" --preset "$TFWB_ROOT/presets/phantom_head.json" --zoom 1.6 --size 512x512 -o "$out/render.png"
else
  "$tfwb" render "$volume" --mode preint --shade --size 512x512 -o "$out/render.png"
fi
echo "wrote $out/histogram_1d.png, $out/histogram_2d.png (and their CSV counts) and $out/render.png"
