#!/usr/bin/env bash
# Installs what is missing, builds Release, and opens the workbench (tfwb gui) on the built-in
# default volume (synthetic:phantom) when a display is there. Without one (or when no window can
# be opened) it runs the headless job instead: the volume's info, its 1D and 2D histograms and an
# OSMesa rendering, all written into out/.
#   ./run.sh [VOLUME]
set -euo pipefail
source "$(dirname "$0")/scripts/setup.sh"
tfwb_install_packages
tfwb_build "$TFWB_ROOT/build"

volume=${1:-synthetic:phantom}
tfwb="$TFWB_ROOT/build/app/tfwb"
out="$TFWB_ROOT/out"

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  # tfwb gui exits with 2 when no window can be opened; anything else is the session's own end.
  status=0
  "$tfwb" gui "$volume" || status=$?
  [ "$status" -ne 2 ] && exit "$status"
  echo "run.sh: no window could be opened; running the headless job instead" >&2
fi
mkdir -p "$out"
"$tfwb" info "$volume"
"$tfwb" histogram "$volume" -o "$out/histogram_1d.png" --csv "$out/histogram_1d.csv"
"$tfwb" histogram "$volume" --2d -o "$out/histogram_2d.png" --csv "$out/histogram_2d.csv"
"$tfwb" render "$volume" --mode preint --shade --size 512x512 -o "$out/render.png"
echo "wrote $out/histogram_1d.png, $out/histogram_2d.png (and their CSV counts) and $out/render.png"
