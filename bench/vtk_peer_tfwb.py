"""bench/vtk_peer.py's tfwb side: the scene exported with its CPU reference, timed renders with
their error against it, and the search for tfwb's fastest run at each VTK error."""

import math
import os
import re
import subprocess
import time

from vtk_peer_settings import CAMERA_ARGS, REFINE_STEPS, REPO, SIZE, TFWB_RATES, TFWB_VARIANTS, log

def run_tfwb(tfwb, args):
    result = subprocess.run([tfwb] + args, cwd=REPO, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit("tfwb failed (" + " ".join(args) + "):\n" + result.stdout + result.stderr)
    return result.stdout


def scene_args(scene, data_dir, mode="post"):
    volume = scene["volume"].format(data=data_dir)
    return (["render", volume] + scene["tf"] + ["--mode", mode, "--shade" if scene["shade"] else "--no-shade",
                                       "--lighting", "none", "--size", "%dx%d" % SIZE] + CAMERA_ARGS)


def export_scene(tfwb, scene, data_dir, folder):
    png = os.path.join(os.path.dirname(folder), scene["name"] + "_reference.png")
    start = time.monotonic()
    run_tfwb(tfwb, scene_args(scene, data_dir) + ["--reference", "--export-scene", folder, "-o", png])
    return time.monotonic() - start


def number_after(text, label):
    m = re.search(re.escape(label) + r"\s*([-+0-9.eE]+)", text)
    if not m:
        raise SystemExit("tfwb's report has no '" + label + "':\n" + text)
    return float(m.group(1))


def tfwb_frame(tfwb, scene, data_dir, folder, variant, rate, frames, scratch, extra):
    """One `tfwb render --error-vs-reference` of a variant (TFWB_VARIANTS) against the exported
    reference."""
    mode, options = TFWB_VARIANTS[variant]
    out = run_tfwb(tfwb, scene_args(scene, data_dir, mode) + options + extra + [
        "--slices-per-voxel", repr(rate), "--error-vs-reference", "--frames", str(frames),
        "--reference-from", folder, "-o", os.path.join(scratch, "tfwb.png")])
    # tfwb prints the median of `frames` timed frames, each draw + glFinish, after one untimed frame.
    if "median of %d frames, glFinish" % frames not in out:
        raise SystemExit("tfwb's frame time is not the median of the frames with glFinish:\n" + out)
    gl = re.search(r"^GL: (.*)$", out, re.M)
    # "N slices of M samples" when tfwb drew several samples to a slice (--samples-per-slab).
    grouped = re.search(r"(\d+) slices of (\d+) samples", out)
    slices = re.search(r"(\d+) slices", out)
    return {"mode": mode, "variant": variant, "rate": rate, "time_ms": number_after(out, "GPU frame time:"),
            "rmse": number_after(out, "RMSE "), "max_abs": number_after(out, "max abs "),
            "slices": int(slices.group(1)) if slices else 0,
            "samples_per_slab": int(grouped.group(2)) if grouped else 1,
            "gl": gl.group(1) if gl else ""}


# ---- tfwb's match for each VTK setting --------------------------------------------------------------

def tfwb_runs(tfwb, scene, data_dir, folder, target_rmse, frames, scratch, extra):
    """Per mode, rising slice rates until the RMSE is at most the lowest of VTK's (or the rates
    run out): the runs that bracket every VTK setting's error."""
    runs = []
    for variant in TFWB_VARIANTS:
        for rate in TFWB_RATES:
            run = tfwb_frame(tfwb, scene, data_dir, folder, variant, rate, frames, scratch, extra)
            log("  tfwb %-9s %5.2f samples/voxel x%d: %8.1f ms, RMSE %.2e" % (variant, rate, run["samples_per_slab"],
                                                                           run["time_ms"], run["rmse"]))
            runs.append(run)
            if run["rmse"] <= target_rmse:
                break
    return runs


def refine_runs(runs, targets, run_at):
    """For each VTK error and mode, bisects the slice rate (geometrically, REFINE_STEPS times)
    between the highest rate above the error and the lowest at or below it, below which tfwb's
    error rises, so that the match is within 2^(1/8) of the lowest rate that meets the error."""
    for target in sorted(set(targets)):
        for variant in TFWB_VARIANTS:
            for _ in range(REFINE_STEPS):
                mine = [r for r in runs if r["variant"] == variant]
                passing = [r for r in mine if r["rmse"] <= target]
                if not passing:
                    break
                low_pass = min(passing, key=lambda r: r["rate"])
                failing = [r for r in mine if r["rmse"] > target and r["rate"] < low_pass["rate"]]
                if not failing:
                    break
                high_fail = max(failing, key=lambda r: r["rate"])
                rate = round(math.sqrt(high_fail["rate"] * low_pass["rate"]), 4)
                if any(r["rate"] == rate for r in mine):
                    break
                runs.append(run_at(variant, rate))
    return runs


def best_match(runs, rmse):
    fits = [r for r in runs if r["rmse"] <= rmse]
    return min(fits, key=lambda r: r["time_ms"]) if fits else None
