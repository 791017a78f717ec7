#!/bin/sh
# Makes the pictures of docs/gui.md's walkthrough ("Your first transfer function in five
# minutes"): runs the workbench on the engine CT with steps.txt under Xvfb, in a scratch folder,
# copies its screenshots here as step_1.png .. step_6.png, and renders the preset the walkthrough
# saved with `tfwb render` as render.png.
#
#   docs/images/walkthrough/make.sh [DATA_DIR]     (DATA_DIR: default ../shared/data)
#
# Run from the repository root after building tfwb (build/app/tfwb, or TFWB=path). Needs
# xvfb-run. Each screenshot is about 250 KB.
set -eu
root=$(pwd)
here="$root/docs/images/walkthrough"
tfwb="${TFWB:-$root/build/app/tfwb}"
data="${1:-$root/../shared/data}"
volume="$(cd "$data/engine" && pwd)/engine.nii.gz"
[ -x "$tfwb" ] || { echo "make.sh: no tfwb at $tfwb (build it, or set TFWB)" >&2; exit 1; }
[ -f "$volume" ] || { echo "make.sh: no engine CT at $volume" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "make.sh: xvfb-run is not installed" >&2; exit 1; }

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir "$scratch/state"
# An empty state folder: no autosave of an earlier session is restored.
(cd "$scratch" && XDG_STATE_HOME="$scratch/state" xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$tfwb" gui "$volume" --width 1280 --height 800 --script "$here/steps.txt")
(cd "$scratch" && "$tfwb" render "$volume" --preset engine_first_tf.json --size 480x480 -o render.png)

for f in step_1 step_2 step_3 step_4 step_5 step_6 render; do
  cp "$scratch/$f.png" "$here/$f.png"
done
cp "$scratch/engine_first_tf.json" "$here/engine_first_tf.json"
echo "make.sh: wrote step_1.png .. step_6.png, render.png and engine_first_tf.json in $here"
