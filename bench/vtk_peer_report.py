"""bench/vtk_peer.py's report: the machine, the notes on how VTK is matched, the tables in
Markdown, and bench/RESULTS.md's vtk-peer section."""

import os

from vtk_peer_settings import CHECK_SAMPLE_VOXELS, PAIRED_ROUNDS, REFINE_STEPS, TFWB_RATES, VTK_THREADS, variant_label

def machine_line(load_before, load_after):
    model = "?"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return ("nproc %d, CPU %s, load average %.2f / %.2f / %.2f at the start and %.2f / %.2f / %.2f at the end" %
            ((os.cpu_count() or 0, model) + tuple(load_before) + tuple(load_after)))


def fmt_ms(v):
    return "%.0f ms" % v if v >= 10 else "%.1f ms" % v


NOTES = """How VTK is matched to tfwb, and what it cannot match:

- Same field (float s in [0, 1] on tfwb's voxel centres), camera (position, focal point, view up,
  parallel scale = half the image height), image size, background (transparent black), linear
  interpolation, colour and opacity as piecewise-linear functions on tfwb's TF nodes (`tf nodes`
  below: VTK's functions equal tfwb's table at and between the nodes), opacity for l0 corrected to
  the sample distance as tfwb corrects it, 1 - (1 - alpha)^(d / l0). VTK's mappers blend
  premultiplied colour (every covered pixel has colour <= alpha), as tfwb does.
- Opacity is handed to VTK already corrected to the sample distance, with the unit distance = the
  sample distance: VTK's own correction (unit distance = l0) leaves table entries of at most 1e-4
  uncorrected, which makes faint regions up to l0 / d times too opaque at fine sample distances
  (found on a TF rising as t^4: 64x64 test sphere, GPU mapper at 0.05 voxel, RMSE 1.0e-3 with
  unit l0 against 2.0e-4 per sample; on these scenes the `unit l0` row shows what it costs).
- tfwb's box reaches half a voxel beyond the outer voxel centres (values held there); VTK's
  volume ends at them. The field gets one more layer of its edge values and the mappers crop it to
  tfwb's box (the GPU mapper's planes converted for its texture coordinates); the `VTK's box` row
  is VTK without that, on the scene whose TF is opaque at the box faces.
- The images are read back in float from a float framebuffer object (the window has 8 bits).
- Left as VTK does it: the GPU mapper samples from the ray's entry (first-order in the sample
  distance, where tfwb's slabs and reference are midpoint rules); the fixed-point mapper works in
  15-bit fixed point (opacities, colours, positions) and draws its image slightly larger than its
  camera says (by about 0.25 % on 512 pixels, measured on the Marschner-Lobb scene).
- Shading cannot be matched: tfwb blends the Blinn-Phong factor by the surface scalar
  S = 1 - (1 - g)^2 (unshaded where the gradient is weak) and multiplies the specular term by the
  colour; VTK shades every sample fully (normals from its own central differences of s, also in
  homogeneous regions) and adds white specular light. The shaded scene gets the same coefficients
  (ambient, diffuse, specular, shininess) and light direction; its VTK error is mostly this model
  difference, so "equal error" there is not a like-for-like comparison.
"""


def markdown(report):
    lines = []
    lines.append("Machine: %s; VTK %s, %s; tfwb: %s." % (report["machine"], report["vtk_version"], report["vtk_gl"],
                                                        report["tfwb_gl"]))
    lines.append("")
    lines.append("```")
    lines.append(report["command"])
    lines.append("```")
    lines.append("")
    lines.append("Frame times are medians of %d frames after a warm-up frame (VTK: `Render()` + `glFinish`; "
                 "tfwb: draw + `glFinish`), 512x512, azimuth 30, elevation 20, orthographic; errors are RMSE / max "
                 "abs over premultiplied RGBA against tfwb's CPU reference (step 1/16 voxel). VTK's fixed-point "
                 "mapper runs on %d threads with its space leaping and early ray termination; both VTK mappers at a "
                 "fixed sample distance (automatic adjustment off). tfwb: post and preint, each with tfwb "
                 "render's automatic samples per slab, with 8 per slab, and with 8 per slab and early ray "
                 "termination (`--early-termination`), at rising sample rates until its RMSE "
                 "is at most VTK's lowest, then %d geometric bisections of the rate between the two runs that "
                 "bracket each VTK error; the matched run is the fastest with RMSE <= VTK's. The "
                 "whole run took %.0f s." % (report["frames"], VTK_THREADS, REFINE_STEPS, report["total_s"]))
    lines.append("")
    lines.append(NOTES)
    lines.append("**The matching check**: VTK at %g voxel against tfwb's reference (`tf nodes`: the largest "
                 "difference between VTK's colour and opacity functions and tfwb's table, at its nodes and half-way "
                 "between them):" % CHECK_SAMPLE_VOXELS)
    lines.append("")
    lines.append("| scene | mapper | box | opacity | RMSE | max abs | tf nodes |")
    lines.append("|---|---|---|---|---|---|---|")
    for s in report["scenes"]:
        for c in s["check"]:
            lines.append("| %s | %s | %s | %s | %.1e | %.3f | %.0e |" % (
                s["name"], c["mapper"], "tfwb's" if c["exact_box"] else "VTK's",
                "per sample" if c["opacity_unit"] == "sample" else "unit l0", c["rmse"], c["max_abs"],
                s["tf_node_error"]))
    lines.append("")
    for s in report["scenes"]:
        lines.append("**%s**: %s (tfwb's reference: %.0f s for export and integration)" % (s["name"], s["about"],
                                                                                        s["export_s"]))
        lines.append("")
        lines.append("| VTK mapper, sample distance | VTK time | VTK RMSE / max abs | tfwb at RMSE <= VTK's | "
                     "tfwb time | tfwb RMSE / max abs | tfwb / VTK time |")
        lines.append("|---|---|---|---|---|---|---|")
        for v in s["vtk"]:
            m = v["match"]
            if m:
                tfwb_cells = "%s, %g samples/voxel (%d slices of %d) | %s | %.1e / %.3f | %.2f" % (
                    variant_label(m), m["rate"], m.get("slices", 0), m.get("samples_per_slab", 1), fmt_ms(m["time_ms"]),
                    m["rmse"], m["max_abs"], m["time_ms"] / v["time_ms"])
            else:
                tfwb_cells = "none up to %g samples/voxel | | |" % TFWB_RATES[-1]
            lines.append("| %s, %g voxel | %s | %.1e / %.3f | %s |" % (
                v["mapper"], v["sample_voxels"], fmt_ms(v["time_ms"]), v["rmse"], v["max_abs"], tfwb_cells))
        lines.append("")
        if s["best_ratio"]:
            lines.append("Against VTK's faster mapper at each sample distance, tfwb / VTK time, the median of %d "
                         "rounds that time that mapper and tfwb's match back to back (range): %s; in the search "
                         "above: %s." % (PAIRED_ROUNDS,
                                         ", ".join("%g voxel %.2f (%.2f-%.2f)" % r for r in s["best_ratio"]),
                                         ", ".join("%g voxel %.2f" % r for r in s["search_ratio"] or [])))
            lines.append("")
        lines.append("tfwb's runs (mode rate, samples per slab: time, RMSE; et: early ray termination): " +
                     "; ".join("%s %g x%d%s: %s, %.1e" % (r["mode"], r["rate"], r.get("samples_per_slab", 1),
                                                         " et" if variant_label(r) != r["mode"] else "",
                                                         fmt_ms(r["time_ms"]), r["rmse"])
                               for r in s["tfwb"]) + ".")
        lines.append("")
    return "\n".join(lines) + "\n"


def update_results_md(path, table_md):
    begin, end = "<!-- vtk-peer: begin (bench/vtk_peer.py writes this part) -->", "<!-- vtk-peer: end -->"
    if not os.path.exists(path):
        return False
    with open(path) as f:
        text = f.read()
    if begin not in text or end not in text:
        return False
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    write_atomic(path, head + begin + "\n" + table_md + end + tail)
    return True


def write_atomic(path, text):
    temp = path + ".tmp"
    with open(temp, "w") as f:
        f.write(text)
    os.replace(temp, path)
