#!/usr/bin/env python3
"""tfwb against VTK 9's two volume ray casters on the same scenes.

    xvfb-run -a /usr/bin/python3 bench/vtk_peer.py [--tfwb build/app/tfwb] [-o bench/results] [--tfwb-args "..."]

For each scene, `tfwb render --export-scene` writes the field, the 1D TF, the camera and the CPU
reference (scene/scene_export.h, docs/formats.md "Scene export"). This script builds VTK's pipeline
from those files, matched to tfwb's optical model as far as VTK allows, renders with
vtkFixedPointVolumeRayCastMapper (CPU, 2 threads) and vtkGPUVolumeRayCastMapper (OpenGL, here
Mesa's llvmpipe under Xvfb), and measures frame time (median of --frames renders after a
warm-up: Render() and glFinish) and the error against tfwb's reference (RMSE and max abs over
premultiplied RGBA). First it shows that the matching works: VTK at a fine sample distance
against the reference. Then tfwb renders the same scene with `--error-vs-reference` (post and
preint at rising slice rates, then bisected between the two rates that bracket each VTK error),
and for each VTK setting the script picks tfwb's fastest mode and rate whose RMSE is at most
VTK's.

Writes OUT/vtk_peer.json (every number) and OUT/vtk_peer.md (the tables), and puts the tables
into bench/RESULTS.md between its "vtk-peer" markers.

Needs VTK 9 and NumPy for the system Python (Debian: apt-get install python3-vtk9 python3-numpy,
or ParaView's VTK 9.2, python3-paraview, which replaces python3-vtk9's `vtkmodules`; the report
and the first line of the log say which VTK ran) and an X display for VTK's OpenGL window
(xvfb-run -a, or tests/support/with_xvfb.sh).
"""

import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time

from vtk_peer_report import machine_line, markdown, update_results_md, write_atomic
from vtk_peer_settings import (CHECK_SAMPLE_VOXELS, PAIRED_ROUNDS, REPO, SCENES, TFWB_VARIANTS, VTK_SAMPLE_VOXELS,
                               log)
from vtk_peer_tfwb import best_match, export_scene, refine_runs, tfwb_frame, tfwb_runs

MISSING_MODULES = """bench/vtk_peer.py needs VTK 9's Python module and NumPy for this Python ({python}):
  apt-get install python3-vtk9 python3-numpy
and runs under an X server, e.g.:
  xvfb-run -a /usr/bin/python3 bench/vtk_peer.py
(missing: {missing})"""

try:
    import numpy  # noqa: F401  (the scene's readers and VTK's side need it)
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtk_peer_scene import load_scene
    from vtk_peer_vtk import MAPPERS, VtkScene, gl_renderer
except ImportError as e:  # say what to install rather than a traceback
    print(MISSING_MODULES.format(python=sys.executable, missing=e.name or e), file=sys.stderr)
    sys.exit(2)


def command_line():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tfwb", default=os.path.join(REPO, "build", "app", "tfwb"), help="the tfwb executable")
    parser.add_argument("-o", "--output", default=os.path.join(REPO, "bench", "results"), help="output folder")
    parser.add_argument("--data", default=os.path.join(REPO, "..", "shared", "data"), help="the shared data folder")
    parser.add_argument("--frames", type=int, default=5, help="timed frames per setting (median)")
    parser.add_argument("--scenes", default=",".join(s["name"] for s in SCENES), help="comma-separated scene names")
    parser.add_argument("--results-md", default=os.path.join(REPO, "bench", "RESULTS.md"),
                        help="the file whose vtk-peer section gets the tables ('' for none)")
    parser.add_argument("--keep-scenes", default="", help="keep the exported scenes in this folder")
    parser.add_argument("--tfwb-args", default="", help="more options for tfwb's timed renders, e.g. speed options")
    args = parser.parse_args()
    if not os.path.exists(args.tfwb):
        raise SystemExit("no tfwb at %s: build it (cmake --build build --target tfwb) or pass --tfwb" % args.tfwb)
    if not os.environ.get("DISPLAY"):
        raise SystemExit("VTK's OpenGL window needs an X display: run under xvfb-run -a")
    names = args.scenes.split(",")
    unknown = [n for n in names if n not in [s["name"] for s in SCENES]]
    if unknown:
        raise SystemExit("unknown scene(s) %s; the scenes are %s" % (", ".join(unknown), ", ".join(s["name"] for s in SCENES)))
    return parser, args, names


class Peer:
    """One scene's comparison: its exported reference, VTK's checks and timed settings, tfwb's runs
    and matches, and the paired ratios."""

    def __init__(self, args, tfwb, data_dir, scratch, scene, folder):
        self.args, self.tfwb, self.data_dir, self.scratch = args, tfwb, data_dir, scratch
        self.scene, self.folder = scene, folder
        self.extra = args.tfwb_args.split()

    def tfwb_frame(self, variant, rate):
        return tfwb_frame(self.tfwb, self.scene, self.data_dir, self.folder, variant, rate, self.args.frames,
                          self.scratch, self.extra)

    def vtk_checks(self, vtk_scene, entry, reference):
        scene = self.scene
        checks = [(kind, "sample") for kind in MAPPERS] if scene["check"] else []
        # What the two VTK shortcuts cost (on the scene where they show): its opacity table's,
        # with the unit distance = l0 ...
        if scene["diagnose"]:
            checks.append(("gpu", "l0"))
        for kind, unit in checks:
            result, _ = vtk_scene.measure(kind, CHECK_SAMPLE_VOXELS, 0, reference, unit)
            log("  check %-11s %.1f voxel, unit %-6s: RMSE %.2e, max abs %.3f" % (
                kind, CHECK_SAMPLE_VOXELS, unit, result["rmse"], result["max_abs"]))
            entry["check"].append(result)
        for sample in VTK_SAMPLE_VOXELS:
            for kind in MAPPERS:
                result, _ = vtk_scene.measure(kind, sample, self.args.frames, reference)
                log("  vtk %-11s %.1f voxel: %8.1f ms, RMSE %.2e" % (kind, sample, result["time_ms"], result["rmse"]))
                entry["vtk"].append(result)

    def vtk_box_check(self, camera, tf, field, entry, reference):
        """... and VTK's own box, which ends at the outer voxel centres (no padding, no cropping)."""
        plain = VtkScene(camera, tf, field, exact_box=False)
        result, _ = plain.measure("gpu", CHECK_SAMPLE_VOXELS, 0, reference)
        log("  check gpu %.1f voxel, VTK's box: RMSE %.2e" % (CHECK_SAMPLE_VOXELS, result["rmse"]))
        entry["check"].append(result)
        plain.close()

    def tfwb_matches(self, entry):
        target = min(v["rmse"] for v in entry["vtk"])
        entry["tfwb"] = tfwb_runs(self.tfwb, self.scene, self.data_dir, self.folder, target, self.args.frames,
                                  self.scratch, self.extra)

        def run_at(variant, rate):
            run = self.tfwb_frame(variant, rate)
            log("  tfwb %-9s %6.3f samples/voxel x%d: %8.1f ms, RMSE %.2e" % (variant, rate, run["samples_per_slab"],
                                                                        run["time_ms"], run["rmse"]))
            return run
        refine_runs(entry["tfwb"], [v["rmse"] for v in entry["vtk"]], run_at)
        entry["tfwb"].sort(key=lambda r: (list(TFWB_VARIANTS).index(r["variant"]), r["rate"]))
        for v in entry["vtk"]:
            v["match"] = best_match(entry["tfwb"], v["rmse"])

    def paired_ratios(self, vtk_scene, entry, reference):
        """The ratio: VTK's faster mapper and tfwb's match timed again, back to back, a few rounds,
        so that both see the machine of the same minutes (its speed drifts)."""
        ratios, search_ratios = [], []
        for sample in VTK_SAMPLE_VOXELS:
            at = [v for v in entry["vtk"] if v["sample_voxels"] == sample]
            fastest = min(at, key=lambda v: v["time_ms"])
            match = fastest["match"]
            if not match:
                continue
            search_ratios.append((sample, match["time_ms"] / fastest["time_ms"]))
            pairs = []
            for _ in range(PAIRED_ROUNDS):
                again, _ = vtk_scene.measure(fastest["mapper"], sample, self.args.frames, reference)
                mine = self.tfwb_frame(match["variant"], match["rate"])
                pairs.append({"vtk_ms": again["time_ms"], "tfwb_ms": mine["time_ms"]})
                log("  paired %.1f voxel: vtk %s %.1f ms, tfwb %s %.4g %.1f ms" % (
                    sample, fastest["mapper"], again["time_ms"], match["variant"], match["rate"], mine["time_ms"]))
            fastest["paired"] = pairs
            each = sorted(p["tfwb_ms"] / p["vtk_ms"] for p in pairs)
            ratios.append((sample, statistics.median(each), each[0], each[-1]))
        entry["best_ratio"] = ratios or None
        entry["search_ratio"] = search_ratios or None

    def run(self, report):
        scene = self.scene
        log("%s: exporting the scene and its reference" % scene["name"])
        export_s = export_scene(self.tfwb, scene, self.data_dir, self.folder)
        camera, tf, field, reference = load_scene(self.folder)
        entry = {"name": scene["name"], "about": scene["about"], "export_s": export_s, "check": [], "vtk": []}

        vtk_scene = VtkScene(camera, tf, field, exact_box=True)
        entry["tf_node_error"] = vtk_scene.tf_node_error
        self.vtk_checks(vtk_scene, entry, reference)
        report["vtk_gl"] = gl_renderer(vtk_scene.window)  # once the window has a context
        if scene["diagnose"]:
            self.vtk_box_check(camera, tf, field, entry, reference)
        self.tfwb_matches(entry)
        report["tfwb_gl"] = entry["tfwb"][0]["gl"]
        self.paired_ratios(vtk_scene, entry, reference)
        vtk_scene.close()
        return entry


def main():
    parser, args, names = command_line()
    tfwb = os.path.abspath(args.tfwb)
    data_dir = os.path.abspath(args.data)
    os.makedirs(args.output, exist_ok=True)
    load_before = os.getloadavg()
    started = time.monotonic()
    log("VTK %s (vtkmodules from %s), Python %s" % (vtkVersion.GetVTKVersion(),
                                                     os.path.dirname(sys.modules["vtkmodules"].__file__), sys.version.split()[0]))
    scratch = tempfile.mkdtemp(prefix="tfwb_vtk_peer_")
    scenes_dir = args.keep_scenes or scratch
    report = {"frames": args.frames, "vtk_version": vtkVersion.GetVTKVersion(), "scenes": [],
              "command": "xvfb-run -a /usr/bin/python3 bench/vtk_peer.py" +
                         ("" if args.tfwb == parser.get_default("tfwb") else " --tfwb " + args.tfwb) +
                         ("" if args.output == parser.get_default("output") else " -o " + args.output) +
                         (" --tfwb-args '%s'" % args.tfwb_args if args.tfwb_args else "")}
    try:
        for scene in [s for s in SCENES if s["name"] in names]:
            folder = os.path.join(scenes_dir, scene["name"])
            report["scenes"].append(Peer(args, tfwb, data_dir, scratch, scene, folder).run(report))
    finally:
        if not args.keep_scenes:
            shutil.rmtree(scratch, ignore_errors=True)
    report["machine"] = machine_line(load_before, os.getloadavg())
    report["total_s"] = time.monotonic() - started
    log("done in %.0f s" % report["total_s"])
    table_md = markdown(report)
    write_atomic(os.path.join(args.output, "vtk_peer.json"), json.dumps(report, indent=1) + "\n")
    write_atomic(os.path.join(args.output, "vtk_peer.md"), "# tfwb against VTK's volume ray casters\n\n" + table_md)
    if args.results_md and update_results_md(args.results_md, table_md):
        log("updated " + args.results_md)


if __name__ == "__main__":
    main()
