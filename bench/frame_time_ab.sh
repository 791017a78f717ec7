#!/usr/bin/env bash
# A/B frame time of two tfwb binaries on the engine and Marschner-Lobb bench scenes: the two
# run alternately, ROUNDS times each, each run timing --frames frames (tfwb render prints their
# median, glFinish per frame); prints every run's median and the median of the runs per binary.
# Usage: bench/frame_time_ab.sh A_TFWB B_TFWB [ROUNDS] [-- extra tfwb render options]
#   (from the repository root; TFWB_DATA names the shared data folder, default ../shared/data;
#   SCENES the scenes, default "engine ml")
set -euo pipefail
a=$1 b=$2 rounds=${3:-5}
shift $(( $# >= 3 ? 3 : 2 ))
[[ ${1:-} == -- ]] && shift
extra=("$@")
data=${TFWB_DATA:-../shared/data}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A scene=(
  [engine]="$data/engine/engine.nii.gz --preset presets/engine_block.json"
  [ml]="synthetic:marschner-lobb --tf ml-peaks"
)
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
for s in ${SCENES:-engine ml}; do
  for m in post preint; do
    : > "$out/a" && : > "$out/b"
    for ((r = 0; r < rounds; ++r)); do
      for which in a b; do
        bin=$a && [[ $which == b ]] && bin=$b
        # shellcheck disable=SC2086
        "$bin" render ${scene[$s]} --mode $m --size 512x512 --error-vs-reference --reference-step 1 --frames 9 \
          "${extra[@]}" -o "$out/x.png" 2>/dev/null | sed -n 's/^GPU frame time: \([0-9.]*\) ms.*/\1/p' >> "$out/$which"
      done
    done
    printf '%-7s %-7s %s  A runs: %s  B runs: %s\n' "$s" "$m" "A $(median < "$out/a") ms, B $(median < "$out/b") ms" \
      "$(tr '\n' ' ' < "$out/a")" "$(tr '\n' ' ' < "$out/b")"
  done
done
