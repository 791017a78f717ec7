#!/usr/bin/env bash
# Installs what is missing, builds Release, and opens the workbench (tfwb gui) on the built-in
# default volume (synthetic:phantom) when a display is there. Without one (or when no window can
# be opened) it runs the headless job instead: the volume's info, its 1D and 2D histograms and an
# OSMesa rendering with the phantom's default preset (presets/phantom_head.json), all written
# into out/.
#   ./run.sh [VOLUME]
set -euo pipefail
source "$(dirname "$0")/scripts/setup.sh"
tfwb_install_packages
tfwb_build "$TFWB_ROOT/build"

volume=${1:-synthetic:phantom}
tfwb="$TFWB_ROOT/build/app/tfwb"
out="$TFWB_ROOT/out"
preset=()  # the default volume comes with its default preset
[ "$volume" = synthetic:phantom ] && preset=(--preset "$TFWB_ROOT/presets/phantom_head.json")

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  # tfwb gui exits with 2 when no window can be opened; anything else is the session's own end.
  status=0
  "$tfwb" gui "$volume" "${preset[@]}" || status=$?
  [ "$status" -ne 2 ] && exit "$status"
  echo "run.sh: no window could be opened; running the headless job instead" >&2
fi
mkdir -p "$out"
"$tfwb" info "$volume"
"$tfwb" histogram "$volume" -o "$out/histogram_1d.png" --csv "$out/histogram_1d.csv"
"$tfwb" histogram "$volume" --2d -o "$out/histogram_2d.png" --csv "$out/histogram_2d.csv"
if [ ${#preset[@]} -gt 0 ]; then
  "$tfwb" render "$volume" "${preset[@]}" --zoom 1.6 --size 512x512 -o "$out/render.png"
else
  "$tfwb" render "$volume" --mode preint --shade --size 512x512 -o "$out/render.png"
fi
echo "wrote $out/histogram_1d.png, $out/histogram_2d.png (and their CSV counts) and $out/render.png"
