#!/usr/bin/env bash
# Renders the bench scenes' cases with two tfwb binaries and compares the float images
# (bench/compare_images.py): post, preint and preclass at two rates on every scene, plus
# shading, shadows, translucency, MIP, iso, early termination and perspective on one.
# Usage: bench/image_identity.sh BASELINE_TFWB NEW_TFWB OUT_DIR   (run from the repository root;
# a baseline image already in OUT_DIR/base is reused).
set -euo pipefail
base=$1 new=$2 out=$3
data=${TFWB_DATA:-../shared/data}
mkdir -p "$out/base" "$out/new"
declare -A scene=(
  [ml]="synthetic:marschner-lobb --tf ml-peaks"
  [legendre]="synthetic:legendre --tf ramp"
  [legendre2d]="synthetic:legendre --tf default"
  [engine]="$data/engine/engine.nii.gz --preset presets/engine_block.json"
  [phantom2d]="synthetic:phantom --preset presets/phantom_head.json"
)
cases=()
for s in ml legendre legendre2d engine phantom2d; do
  for m in post preint preclass; do
    for r in 1 2; do cases+=("$s-$m-r$r|${scene[$s]} --mode $m --slices-per-voxel $r"); done
  done
done
cases+=(
  "engine-post-shade|${scene[engine]} --mode post --shade"
  "engine-preint-shade|${scene[engine]} --mode preint --shade"
  "engine-post-shadows|${scene[engine]} --mode post --lighting shadows"
  "engine-preint-shadows|${scene[engine]} --mode preint --lighting shadows"
  "ml-post-translucent|${scene[ml]} --mode post --lighting translucent --shade"
  "ml-mip|${scene[ml]} --mode mip"
  "ml-iso|${scene[ml]} --mode iso --iso 0.5"
  "ml-post-ert|${scene[ml]} --mode post --early-termination"
  "engine-post-ert|${scene[engine]} --mode post --early-termination --skipping on"
  "engine-post-persp|${scene[engine]} --mode post --perspective 40"
  "phantom2d-preint-shade-persp|${scene[phantom2d]} --mode preint --shade --perspective 40"
  "ml-post-s1|${scene[ml]} --mode post --samples-per-slab 1 --skipping off"
  "legendre-preint-s8|${scene[legendre]} --mode preint --samples-per-slab 8 --slices-per-voxel 8"
)
pairs=()
for c in "${cases[@]}"; do
  name=${c%%|*} opts=${c#*|}
  if [[ ! -f $out/base/$name.pfm ]]; then
    # shellcheck disable=SC2086
    "$base" render $opts --size 256x256 -o "$out/base/$name.png" --float "$out/base/$name.pfm" > /dev/null
  fi
  # shellcheck disable=SC2086
  "$new" render $opts --size 256x256 -o "$out/new/$name.png" --float "$out/new/$name.pfm" > /dev/null
  pairs+=("$out/base/$name.pfm" "$out/new/$name.pfm")
done
python3 bench/compare_images.py "${pairs[@]}"
