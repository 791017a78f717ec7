#!/usr/bin/env bash
# The workbench on volumes of the size users have: bench/scale.py's int16 head phantom (written
# once, slab by slab, by bench/scale_volume.py) opened in `tfwb gui` under Xvfb with a 2D preset,
# then a 60-frame orbit drag in the render view and a 30-frame drag of one of the preset's 2D
# widgets (a TF edit on every frame). Prints per volume: the time to the first full frame, the frames
# drawn per second during each drag (completed render-view frames over wall time, from
# dump_state's render.renders and time_s), the UI frames per second, the last reduced frame's
# drawing time, and the peak RSS against 2.5 x the volume's bytes + 300 MiB.
#   bench/workbench_scale.sh [--sizes 256,512] [--big] [--keep DIR] [--tfwb TFWB] [--preset P]
# --big adds the 1024 x 1024 x 512 uint16 volume (1 GiB).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
tfwb="$here/build/app/tfwb"
preset="$here/presets/phantom_head.json"
sizes="256,512"
big=0
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --sizes) sizes="$2"; shift 2 ;;
    --big) big=1; shift ;;
    --keep) keep="$2"; shift 2 ;;
    --tfwb) tfwb="$2"; shift 2 ;;
    --preset) preset="$2"; shift 2 ;;
    *) echo "workbench_scale.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
volumes="${keep:-$dir}"
mkdir -p "$volumes"

cat > "$dir/script.txt" <<'SCRIPT'
wait 400
dump_state open.json
drag 300 400 420 430 60
dump_state orbit.json
wait 400
dump_state settled.json
tf_drag 0.76 0.5 0.8 0.55 30
dump_state edit.json
wait 200
dump_state end.json
SCRIPT

echo "$(lscpu | grep 'Model name' | sed 's/  */ /g'), $(nproc) cores, $(grep MemTotal /proc/meminfo | awk '{printf "%.1f GiB", $2 / 1048576}'), load $(cut -d' ' -f1-3 /proc/loadavg)"
run() {  # X Y Z TYPE
  local name="scale_${1}x${2}x${3}_$4.raw"
  [ -f "$volumes/$name" ] || /usr/bin/python3 "$here/bench/scale_volume.py" "$volumes/$name" "$1,$2,$3" "$4"
  local work="$dir/run_$1_$2_$3"
  mkdir -p "$work"
  cp "$dir/script.txt" "$work/"
  (cd "$work" && XDG_STATE_HOME="$work/state" xvfb-run -a -s '-screen 0 1280x1024x24' "$tfwb" gui "$volumes/$name" \
    --dims "$1,$2,$3" --type "$4" --preset "$preset" --script script.txt >/dev/null 2>"$work/stderr.txt") ||
    { echo "tfwb gui failed on $name:"; cat "$work/stderr.txt"; return 1; }
  /usr/bin/python3 - "$work" "$1x$2x$3 $4" "$(( $1 * $2 * $3 * 2 ))" <<'PY'
import json, sys
work, name, volume_bytes = sys.argv[1], sys.argv[2], int(sys.argv[3])
s = {k: json.load(open(f"{work}/{k}.json")) for k in ("open", "orbit", "settled", "edit", "end")}
def rate(a, b):
    dt = s[b]["time_s"] - s[a]["time_s"]
    return (s[b]["render"]["renders"] - s[a]["render"]["renders"]) / dt, (s[b]["frame"] - s[a]["frame"]) / dt
orbit_fps, orbit_ui = rate("open", "orbit")
edit_fps, edit_ui = rate("settled", "edit")
target = 2.5 * volume_bytes / 2**20 + 300
peak = s["end"]["peak_rss_mib"]
o = s["open"]["render"]
print(f"{name} ({volume_bytes / 2**20:.0f} MiB): opened ({o['renders']} frames, "
      f"{'still drawing' if o['in_steps']['drawing'] else 'idle'}, {o['error'] or 'no error'}); orbit drag {orbit_fps:.1f} frames/s ({orbit_ui:.1f} UI frames/s, "
      f"last reduced frame {s['orbit']['render']['frame_ms']:.0f} ms, {s['orbit']['render']['width']}x{s['orbit']['render']['height']}, "
      f"{s['orbit']['render']['slices']} slices, load {s['orbit']['render'].get('interactive_load', 1):.1f}); "
      f"2D widget drag {edit_fps:.1f} frames/s ({edit_ui:.1f} UI frames/s, last frame {s['edit']['render']['frame_ms']:.0f} ms); "
      f"full frame {s['settled']['render']['frame_ms']:.0f} ms; peak RSS {peak:.0f} MiB, target {target:.0f} MiB "
      f"({'met' if peak <= target else 'missed'})")
PY
}
IFS=',' read -ra list <<< "$sizes"
for n in "${list[@]}"; do run "$n" "$n" "$n" i16; done
if [ "$big" = 1 ]; then run 1024 1024 512 u16; fi
