#!/usr/bin/env bash
# The workbench's frames in steps on a slow scene: the engine CT in preint with shadows switched
# on, off, on again and seen from another view, then switched to preclass (its voxels classified
# on a worker and sent in steps) and its TF edited, then a two-frame shadowed turntable written as
# File > Turntable... writes it (in steps), under Xvfb; prints, after each, how many UI
# frames went by while the view was busy (a frame began or was drawn in steps), how long they took
# (median, 95th percentile, max, how many over 100 ms; cumulative over the session) and the last
# full frame's drawing time and UI frames.
#   bench/frames_in_steps.sh [TFWB] [VOLUME] [PRESET]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
tfwb="${1:-$here/build/app/tfwb}"
volume="${2:-$here/../shared/data/engine/engine.nii.gz}"
preset="${3:-$here/presets/engine_block.json}"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cat > "$dir/script.txt" <<'SCRIPT'
wait 5
set mode preint
wait 100
dump_state start.json
set lighting shadows
wait 400
dump_state shadows.json
set lighting none
wait 200
dump_state none.json
set lighting shadows
wait 400
dump_state shadows_again.json
view 60 20
wait 400
dump_state another_view.json
set mode preclass
wait 150
dump_state preclass.json
tf1d_click 0.5 0.5
wait 150
dump_state preclass_edit.json
set mode preint
set lighting shadows
start_turntable 2 turntable_%d.png
wait 400
dump_state turntable.json
SCRIPT
(cd "$dir" && XDG_STATE_HOME="$dir/state" xvfb-run -a -s '-screen 0 1280x1024x24' "$tfwb" gui "$volume" --preset "$preset" \
  --script script.txt >/dev/null)
echo "$(lscpu | grep 'Model name' | sed 's/  */ /g'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for step in start shadows none shadows_again another_view preclass preclass_edit turntable; do
  /usr/bin/python3 - "$dir/$step.json" "$step" <<'PY'
import json, sys
state = json.load(open(sys.argv[1]))
r, out = state["render"], state["render_output"]
s = r["in_steps"]
print(f"{sys.argv[2]:>13}: {s['ui_frames_while_drawing']:4d} UI frames while busy, median {s['ui_frame_ms_median']:.0f} ms, "
      f"p95 {s['ui_frame_ms_p95']:.0f} ms, max {s['ui_frame_ms_max']:.0f} ms, {s['ui_frames_over_100_ms']} over 100 ms; "
      f"last frame {r['frame_ms']:.0f} ms of drawing over {s['last_frame_ui_frames']} UI frames, {r['slices']} slices"
      + (f"; the turntable {'still drawing' if out['busy'] else 'written'} after {out['ui_frames']} UI frames ({state['status']})"
         if out["ui_frames"] else ""))
PY
done
