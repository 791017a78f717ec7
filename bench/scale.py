"""Wall time and peak RSS of tfwb's commands on volumes of the size users have, beside VTK 9.1's
fixed-point ray caster on the same files.

    /usr/bin/python3 bench/scale.py [--tfwb build/app/tfwb] [--sizes 128,256,512] [--big] [--runs 3]
                                    [--vtk-path DIST_PACKAGES] [--keep DIR] [--only NAME] [--steps]

Writes int16 phantoms (bench/scale_volume.py) of 128^3, 256^3 and 512^3 once into a temporary
folder (with --big also a 1024 x 1024 x 512 uint16, 1 GiB), then runs each command under
/usr/bin/time -v and prints a markdown table: size, command, wall s, peak RSS MiB, RSS / volume
bytes, and whether the peak meets the target 2.5 x volume + 300 MiB. Medians of --runs runs for
volumes under 512^3, one run for 512^3 and larger (the table says which).

--steps prints instead the cost of each step of `render --tf default --shade --mode preint`
(`tfwb render --timings`: loading, g_max, tables, textures, the first frame's drawing) per volume,
in seconds and nanoseconds per voxel (medians of --runs runs at every size), to show how each
grows with the voxel count.

The VTK peer (bench/vtk_scale_peer.py) runs under xvfb-run with --vtk-path first on PYTHONPATH:
VTK 9.1 from Debian's python3-vtk9, which conflicts with the installed ParaView, so it is
unpacked beside it:
    mkdir -p /tmp/vtk91 && cd /tmp/vtk91 && apt-get download python3-vtk9 && dpkg -x python3-vtk9_*.deb root
    --vtk-path /tmp/vtk91/root/usr/lib/python3/dist-packages
"""

import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TYPES = {"i16": 2, "u16": 2}
COMMANDS = [
    ("info", ["info"]),
    ("histogram --2d", ["histogram", "--2d", "-o", "{out}.png"]),
    ("render --tf ramp --no-shade --mode post", ["render", "--tf", "ramp", "--no-shade", "--mode", "post", "-o", "{out}.png"]),
    ("render --tf default", ["render", "--tf", "default", "-o", "{out}.png"]),
    ("render --tf default --shade --mode preint",
     ["render", "--tf", "default", "--shade", "--mode", "preint", "-o", "{out}.png"]),
    ("render --tf default --shade --mode preint --lighting shadows",
     ["render", "--tf", "default", "--shade", "--mode", "preint", "--lighting", "shadows", "-o", "{out}.png"]),
    ("render --tf default --mode preclass", ["render", "--tf", "default", "--mode", "preclass", "-o", "{out}.png"]),
    ("render --mode mip", ["render", "--mode", "mip", "-o", "{out}.png"]),
    ("render --mode iso", ["render", "--mode", "iso", "--iso", "0.5", "-o", "{out}.png"]),
]


def machine_line():
    model = "?"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    with open("/proc/meminfo") as f:
        ram_kib = int(f.readline().split()[1])
    return f"nproc {os.cpu_count()}, {model}, RAM {ram_kib / 2**20:.1f} GiB, {platform.platform()}"


def timed(cmd, env=None):
    """(wall s, peak RSS MiB, stdout) of one run under /usr/bin/time -v."""
    proc = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        raise SystemExit(f"failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr[-2000:]}")
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", proc.stderr)
    h, m, s = wall.groups()
    seconds = (int(h) if h else 0) * 3600 + int(m) * 60 + float(s)
    rss_kib = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1))
    return seconds, rss_kib / 1024.0, proc.stdout, proc.stderr


def volumes(args):
    out = [((n, n, n), "i16") for n in args.sizes]
    if args.big:
        out.append(((1024, 1024, 512), "u16"))
    return out


def prepare_volume(folder, dims, type_name):
    """The phantom's raw file in `folder` (written once) and its bytes."""
    path = os.path.join(folder, f"scale_{'x'.join(map(str, dims))}_{type_name}.raw")
    volume_bytes = dims[0] * dims[1] * dims[2] * TYPES[type_name]
    if not os.path.exists(path) or os.path.getsize(path) != volume_bytes:
        subprocess.run(["/usr/bin/python3", os.path.join(HERE, "scale_volume.py"), path, ",".join(map(str, dims)),
                        type_name], check=True)
    return path, volume_bytes


def row(size_text, command, walls, rss, volume_bytes, runs):
    wall = statistics.median(walls)
    peak = statistics.median(rss)
    target = 2.5 * volume_bytes / 2**20 + 300
    ok = "yes" if peak <= target else f"no (target {target:.0f})"
    return f"| {size_text} | `{command}` | {wall:.2f} | {peak:.0f} | {peak * 2**20 / volume_bytes:.1f}x | {ok} | {runs} |"


STEPS_COMMAND = ["render", "--tf", "default", "--shade", "--mode", "preint", "--timings", "-o", "{out}.png"]


def stage_times(stdout):
    """{stage: seconds} from the `timings:` line of tfwb render --timings ("loading PATH" as "loading")."""
    line = next(l for l in stdout.splitlines() if l.startswith("timings:"))
    times = {}
    for part in line[len("timings:"):].split(";"):
        m = re.match(r"\s*(.+?) ([\d.e+-]+) s$", part.strip())
        if m:
            name = "loading" if m.group(1).startswith("loading ") else m.group(1)
            times[name] = times.get(name, 0.0) + float(m.group(2))
    return times


def steps_table(args, prepared):
    """The per-step table: one column per volume, s and ns per voxel."""
    columns, order = [], []
    for path, dims, type_name, size_text in prepared:
        full = [args.tfwb] + [c.replace("{out}", os.path.join(os.path.dirname(path), "out")) for c in STEPS_COMMAND]
        full += [path, "--dims", ",".join(map(str, dims)), "--type", type_name]
        runs = [stage_times(timed(full)[2]) for _ in range(args.runs)]
        medians = {k: statistics.median(r.get(k, 0.0) for r in runs) for k in runs[0]}
        for k in medians:
            if k not in order:
                order.append(k)
        columns.append((size_text, dims[0] * dims[1] * dims[2], medians))
    print(f"`{' '.join(STEPS_COMMAND[:-2])}`, medians of {args.runs} runs: s (ns per voxel)\n")
    print("| step | " + " | ".join(c[0] for c in columns) + " |")
    print("|---|" + "---|" * len(columns))
    for k in order:
        cells = [f"{m[k]:.2f} ({m[k] * 1e9 / voxels:.1f})" if k in m else "-" for _, voxels, m in columns]
        print(f"| {k} | " + " | ".join(cells) + " |")
    sums = [sum(v for k, v in m.items() if k not in ("drawing", "total", "loading")) for _, _, m in columns]
    print("| gradients, tables and textures (all but loading and drawing) | " +
          " | ".join(f"{t:.2f} ({t * 1e9 / c[1]:.1f})" for t, c in zip(sums, columns)) + " |")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tfwb", default="build/app/tfwb")
    parser.add_argument("--sizes", default="128,256,512", type=lambda t: [int(v) for v in t.split(",")])
    parser.add_argument("--big", action="store_true")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--vtk-path", default="")
    parser.add_argument("--only", default="", help="run only the commands whose name contains this (and no VTK peer)")
    parser.add_argument("--keep", default="", help="folder for the volumes (kept and reused); default a temporary one")
    parser.add_argument("--steps", action="store_true", help="the per-step table instead (tfwb render --timings)")
    args = parser.parse_args()

    folder = args.keep or tempfile.mkdtemp(prefix="tfwb_scale_")
    os.makedirs(folder, exist_ok=True)
    print(f"Machine: {machine_line()}")
    print(f"tfwb: {args.tfwb}; volumes in {folder}\n")
    if args.steps:
        prepared = []
        for dims, type_name in volumes(args):
            path, volume_bytes = prepare_volume(folder, dims, type_name)
            prepared.append((path, dims, type_name, f"{'x'.join(map(str, dims))} {type_name}"))
        return steps_table(args, prepared)
    print("| volume | command | wall s | peak RSS MiB | RSS / volume | <= 2.5x + 300 MiB | runs |")
    print("|---|---|---|---|---|---|---|")
    vtk_env = dict(os.environ)
    if args.vtk_path:
        vtk_env["PYTHONPATH"] = args.vtk_path + os.pathsep + vtk_env.get("PYTHONPATH", "")
    for dims, type_name in volumes(args):
        dims_text = ",".join(str(d) for d in dims)
        path, volume_bytes = prepare_volume(folder, dims, type_name)
        runs = args.runs if dims[0] * dims[1] * dims[2] < 512**3 else 1
        size_text = f"{'x'.join(map(str, dims))} {type_name} ({volume_bytes / 2**20:.0f} MiB)"
        for name, cmd in COMMANDS:
            if args.only and args.only not in name:
                continue
            full = [args.tfwb] + [c.replace("{out}", os.path.join(folder, "out")) for c in cmd]
            full += [path, "--dims", dims_text, "--type", type_name]
            results = [timed(full) for _ in range(runs)]
            print(row(size_text, name, [r[0] for r in results], [r[1] for r in results], volume_bytes, runs))
            for line in results[-1][3].splitlines():  # the last run's progress lines, for the record
                if re.match(r"^\S.*: [\d.]+ s$", line.strip()):
                    print(f"|  | &nbsp;&nbsp;{line.strip()} |  |  |  |  |  |")
            sys.stdout.flush()
        if args.only:
            continue
        peer = [os.path.join(HERE, "vtk_scale_peer.py"), path, dims_text, type_name]
        results = [timed(["xvfb-run", "-a", "/usr/bin/python3"] + peer, env=vtk_env) for _ in range(runs)]
        info = [json.loads(r[2].strip().splitlines()[-1]) for r in results]
        name = (f"VTK {info[0]['vtk']} fixed-point, read {statistics.median(i['read_s'] for i in info):.2f} s"
                f" + first frame {statistics.median(i['first_frame_s'] for i in info):.2f} s")
        print(row(size_text, name, [r[0] for r in results], [r[1] for r in results], volume_bytes, runs))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
