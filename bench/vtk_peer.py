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

Needs VTK 9 and NumPy for the system Python (Debian: apt-get install python3-vtk9 python3-numpy)
and an X display for VTK's OpenGL window (xvfb-run -a).
"""

import argparse
import ctypes
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

MISSING_MODULES = """bench/vtk_peer.py needs VTK 9's Python module and NumPy for this Python ({python}):
  apt-get install python3-vtk9 python3-numpy
and runs under an X server, e.g.:
  xvfb-run -a /usr/bin/python3 bench/vtk_peer.py
(missing: {missing})"""

try:
    import numpy as np
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkLight, vtkRenderWindow, vtkRenderer,
                                             vtkVolume, vtkVolumeProperty)
    from vtkmodules.vtkRenderingOpenGL2 import vtkFramebufferPass, vtkRenderStepsPass, vtkTextureObject
    from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper, vtkGPUVolumeRayCastMapper
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the OpenGL implementation of the GPU mapper)
    from vtkmodules.util import numpy_support
except ImportError as e:  # say what to install rather than a traceback
    print(MISSING_MODULES.format(python=sys.executable, missing=e.name or e), file=sys.stderr)
    sys.exit(2)

# The scenes: 512x512, azimuth 30, elevation 20, zoom 1 (tfwb render's default camera).
SCENES = [
    {"name": "engine", "volume": "{data}/engine/engine.nii.gz", "tf": ["--preset", "presets/engine_block.json"],
     "shade": False, "check": True, "diagnose": False,
     "about": "engine CT 256x256x128 (u8) with presets/engine_block.json (1D), unshaded"},
    {"name": "engine-shaded", "volume": "{data}/engine/engine.nii.gz", "tf": ["--preset", "presets/engine_block.json"],
     "shade": True, "check": False, "diagnose": False, "about": "the same, shaded (Blinn-Phong)"},
    {"name": "ml", "volume": "synthetic:marschner-lobb", "tf": ["--tf", "ml-peaks"], "shade": False, "check": True,
     "diagnose": True, "about": "Marschner-Lobb 41^3 (f32) with six narrow TF peaks (tfwb bench render's ml scene), unshaded"},
    {"name": "phantom-256", "volume": "synthetic:phantom:256", "tf": ["--preset", "presets/phantom_head_1d.json"],
     "shade": False, "check": True, "diagnose": False,
     "about": "CT-like phantom 256^3 (i16) with presets/phantom_head_1d.json, unshaded"},
]
SIZE = (512, 512)
CAMERA_ARGS = ["--azimuth", "30", "--elevation", "20", "--zoom", "1"]
VTK_SAMPLE_VOXELS = [1.0, 0.5]     # VTK's usual sample distances, in voxels of the smallest spacing
CHECK_SAMPLE_VOXELS = 0.1          # the matching check
# tfwb's variants, each a mode and options: tfwb render's automatic samples per slab, 8 per slab,
# which also samples each ray's clipped first and last slab eight times (what scenes with
# features at the box's faces gain from), and 8 per slab with early ray termination (opt-in in
# tfwb: it changes the image by up to 0.01 per channel; VTK's fixed-point mapper ends its rays too).
ET = ["--samples-per-slab", "8", "--early-termination"]
TFWB_VARIANTS = {"post": ("post", []), "preint": ("preint", []),
                 "post x8": ("post", ["--samples-per-slab", "8"]), "preint x8": ("preint", ["--samples-per-slab", "8"]),
                 "post x8 et": ("post", ET), "preint x8 et": ("preint", ET)}


def variant_label(run):
    """A run's mode, and whether it terminated rays early."""
    return run["mode"] + (" with early termination" if "--early-termination" in TFWB_VARIANTS[run["variant"]][1] else "")
TFWB_RATES = [0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0]
REFINE_STEPS = 3                   # geometric bisections between the rates that bracket a VTK error
PAIRED_ROUNDS = 3                  # VTK's faster mapper and tfwb's match timed back to back, for the ratio
MAPPERS = {"fixed-point": vtkFixedPointVolumeRayCastMapper, "gpu": vtkGPUVolumeRayCastMapper}
VTK_THREADS = 2

GL_TEXTURE_2D, GL_RGBA, GL_FLOAT = 0x0DE1, 0x1908, 0x1406


def log(*args):
    print(*args, file=sys.stderr, flush=True)


# ---- tfwb -----------------------------------------------------------------------------------------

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


# ---- the exported scene -----------------------------------------------------------------------------

def read_nrrd_float(path):
    """The exported field: NRRD0004, float, raw, 3D, x fastest (classify/io/nrrd_writer.h)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"\n\n")
    fields = {}
    for line in data[:end].decode("ascii").splitlines()[1:]:
        if line.startswith("#") or ":" not in line:
            continue
        key, value = line.split(":", 1)
        fields[key.strip()] = value.strip().lstrip("=").strip()
    if fields.get("type") != "float" or fields.get("encoding") != "raw" or fields.get("dimension") != "3":
        raise SystemExit(path + ": expected a raw 3D float NRRD as tfwb --export-scene writes")
    dims = [int(v) for v in fields["sizes"].split()]
    dtype = np.dtype("<f4" if fields.get("endian", "little") == "little" else ">f4")
    values = np.frombuffer(data[end + 2:], dtype=dtype, count=dims[0] * dims[1] * dims[2])
    return values.reshape(dims[2], dims[1], dims[0]).astype(np.float32)  # [z][y][x]


def read_pfm(path):
    """PFM (colour or grey) as float32 [row from the top][x][channel]."""
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(maxsplit=3)
    magic, width, height = parts[0].decode(), int(parts[1]), int(parts[2])
    scale_text = data.split(b"\n", 3)[2]
    scale = float(scale_text)
    header_len = len(b"\n".join(data.split(b"\n", 3)[:3])) + 1
    channels = 3 if magic == "PF" else 1
    dtype = np.dtype("<f4" if scale < 0 else ">f4")
    image = np.frombuffer(data[header_len:], dtype=dtype, count=width * height * channels)
    return image.reshape(height, width, channels)[::-1].astype(np.float32)  # PFM rows run bottom to top


def load_scene(folder):
    with open(os.path.join(folder, "camera.json")) as f:
        camera = json.load(f)
    with open(os.path.join(folder, "tf.json")) as f:
        tf = json.load(f)
    field = read_nrrd_float(os.path.join(folder, "field.nrrd"))
    rgb = read_pfm(os.path.join(folder, "reference.pfm"))
    alpha = read_pfm(os.path.join(folder, "reference_alpha.pfm"))
    reference = np.concatenate([rgb, alpha], axis=2)
    return camera, tf, field, reference


def image_error(image, reference):
    d = image.astype(np.float64) - reference.astype(np.float64)
    return {"rmse": float(np.sqrt(np.mean(d * d))), "max_abs": float(np.max(np.abs(d)))}


# ---- VTK --------------------------------------------------------------------------------------------

def vtk_image(field, camera, exact_box):
    """The field as vtkImageData on tfwb's voxel centres (tfwb's box is centred at the origin).
    VTK's volume ends at the outer voxel centres; tfwb's box reaches half a voxel further, with the
    outer values held (its sampling clamps there). With exact_box the field gets one more layer of
    its edge values all round (VTK's volume then reaches half a voxel beyond tfwb's box), and the
    mappers crop it to tfwb's box (crop_planes)."""
    spacing = camera["spacing_mm"]
    origin = list(camera["first_voxel_centre_mm"])
    if exact_box:
        field = np.pad(field, 1, mode="edge")
        origin = [o - h for o, h in zip(origin, spacing)]
    image = vtkImageData()
    image.SetDimensions(field.shape[2], field.shape[1], field.shape[0])
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(field).ravel(), deep=1)
    scalars.SetName("s")
    image.GetPointData().SetScalars(scalars)
    return image


def crop_planes(image, box_extent_mm, kind):
    """Cropping planes that cut the padded volume to tfwb's box [-extent/2, extent/2]. The
    fixed-point mapper takes them in world coordinates. VTK 9.1's GPU mapper compares them with
    its samples in texture coordinates, converting the planes over the volume's point extent
    ((n - 1) spacing) while its texture spans the cell extent (n spacing, half a voxel more at
    each end); so the planes are given where that conversion puts them on tfwb's box faces. On a
    homogeneous box both then integrate tfwb's box to within one sample."""
    planes = []
    for a in range(3):
        o, h, n = image.GetOrigin()[a], image.GetSpacing()[a], image.GetDimensions()[a]
        for face in (-0.5 * box_extent_mm[a], 0.5 * box_extent_mm[a]):
            if kind == "gpu":
                planes.append(o + (n - 1) * h * (face - o + 0.5 * h) / (n * h))
            else:
                planes.append(face)
    return planes


def vtk_transfer_functions(tf, unit_mm):
    """Colour and opacity as piecewise-linear functions on tfwb's nodes (midpoint 0.5, sharpness
    0: linear between nodes), the opacity for a length of unit_mm: 1 - (1 - alpha)^(unit / l0)."""
    opacity, color = vtkPiecewiseFunction(), vtkColorTransferFunction()
    color.SetColorSpaceToRGB()
    factor = unit_mm / tf["l0_mm"]
    for s, r, g, b, a in tf["nodes"]:
        opacity.AddPoint(s, a if factor == 1.0 else 1.0 - (1.0 - min(a, 1.0 - 1e-6)) ** factor)
        color.AddRGBPoint(s, r, g, b)
    return opacity, color


def check_transfer_functions(tf, opacity, color):
    """VTK's functions at tfwb's nodes and half-way between them against tfwb's linear table."""
    nodes = np.array(tf["nodes"], dtype=np.float64)
    worst = 0.0
    for i in range(len(nodes)):
        for t in (0.0, 0.5):
            if t > 0.0 and i + 1 == len(nodes):
                continue
            row = nodes[i] if t == 0.0 else 0.5 * (nodes[i] + nodes[i + 1])
            vtk_row = [color.GetColor(row[0])[c] for c in range(3)] + [opacity.GetValue(row[0])]
            worst = max(worst, float(np.max(np.abs(np.array(vtk_row) - row[1:]))))
    return worst


class VtkScene:
    """One exported scene in VTK: a renderer into a float framebuffer object (so that the image is
    read back in float, as tfwb's is, not quantized to the window's 8 bits) and a volume."""

    def __init__(self, camera, tf, field, exact_box=True):
        self.camera, self.tf = camera, tf
        self.width, self.height = camera["width"], camera["height"]
        self.exact_box = exact_box
        self.image = vtk_image(field, camera, exact_box)
        opacity, color = vtk_transfer_functions(tf, tf["l0_mm"])
        self.tf_node_error = check_transfer_functions(tf, opacity, color)

        p = vtkVolumeProperty()
        p.SetColor(color)
        p.SetInterpolationTypeToLinear()
        shading = camera["shading"]
        p.SetShade(1 if shading["enabled"] else 0)
        p.SetAmbient(shading["ambient"])
        p.SetDiffuse(shading["diffuse"])
        p.SetSpecular(shading["specular"])
        p.SetSpecularPower(shading["shininess"])
        self.property = p

        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.renderer.SetBackgroundAlpha(0.0)
        self.renderer.AutomaticLightCreationOff()
        self.renderer.SetTwoSidedLighting(1)  # tfwb's Blinn-Phong is two-sided
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPositional(0)
        focal = camera["focal_point_mm"]
        toward = shading["light_direction_world"]
        light.SetFocalPoint(*focal)
        light.SetPosition(*[f + t for f, t in zip(focal, toward)])
        light.SetColor(1.0, 1.0, 1.0)
        light.SetIntensity(1.0)
        self.renderer.AddLight(light)

        cam = self.renderer.GetActiveCamera()
        cam.SetPosition(*camera["position_mm"])
        cam.SetFocalPoint(*camera["focal_point_mm"])
        cam.SetViewUp(*camera["view_up"])
        if camera["projection"] == "orthographic":
            cam.ParallelProjectionOn()
            cam.SetParallelScale(camera["parallel_scale_mm"])
        else:
            cam.ParallelProjectionOff()
            cam.SetViewAngle(camera["view_angle_deg"])
        cam.SetClippingRange(0.5 * camera["near_mm"], 2.0 * camera["far_mm"])

        self.framebuffer = vtkFramebufferPass()
        self.framebuffer.SetColorFormat(vtkTextureObject.Float32)
        # The depth attachment must match the window's 32-bit depth, which the GPU mapper copies.
        self.framebuffer.SetDepthFormat(vtkTextureObject.Fixed32)
        self.framebuffer.SetDelegatePass(vtkRenderStepsPass())
        self.renderer.SetPass(self.framebuffer)

        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetAlphaBitPlanes(1)
        self.window.SetSize(self.width, self.height)
        self.window.AddRenderer(self.renderer)
        self.gl = ctypes.CDLL("libGL.so.1")
        self.volume = None

    def close(self):
        """Releases the window (an X server takes only so many open ones)."""
        if self.volume is not None:
            self.renderer.RemoveVolume(self.volume)
        self.window.Finalize()

    def set_mapper(self, kind, sample_voxels, opacity_unit="sample"):
        """opacity_unit "l0": the TF's opacities with ScalarOpacityUnitDistance = l0, as a VTK user
        would set it. "sample": the opacities already corrected to the sample distance, with the
        unit distance = the sample distance. The same optical model, but the second keeps VTK
        from a shortcut: its opacity tables leave entries of at most 1e-4 uncorrected (the GPU
        mapper's vtkOpenGLVolumeOpacityTable skips them), so that faint regions are drawn up to
        l0 / sample times too opaque at fine sample distances."""
        sample_mm = sample_voxels * min(self.camera["spacing_mm"])
        unit_mm = sample_mm if opacity_unit == "sample" else self.tf["l0_mm"]
        opacity, _ = vtk_transfer_functions(self.tf, unit_mm)
        self.property.SetScalarOpacity(opacity)
        self.property.SetScalarOpacityUnitDistance(unit_mm)
        mapper = MAPPERS[kind]()
        mapper.SetInputData(self.image)
        mapper.SetBlendModeToComposite()
        mapper.SetAutoAdjustSampleDistances(0)  # a fixed sample distance, whatever the frame rate
        mapper.SetSampleDistance(sample_mm)
        if kind == "fixed-point":
            mapper.SetImageSampleDistance(1.0)
            mapper.SetNumberOfThreads(VTK_THREADS)
        else:
            # No jittering. The TFs stay tabled over the data's range (the default): the NATIVE
            # range type looks the TFs up wrongly in 9.1 when the data do not span [0, 1].
            mapper.SetUseJittering(0)
        if self.exact_box:
            mapper.CroppingOn()
            mapper.SetCroppingRegionPlanes(*crop_planes(self.image, self.camera["box_extent_mm"], kind))
            mapper.SetCroppingRegionFlagsToSubVolume()
        if self.volume is not None:
            self.renderer.RemoveVolume(self.volume)
        self.volume = vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(self.property)
        self.renderer.AddVolume(self.volume)
        self.mapper = mapper

    def render(self):
        self.window.Render()
        self.window.MakeCurrent()
        self.gl.glFinish()

    def read(self):
        """The framebuffer's float RGBA, rows from the top (as tfwb's images)."""
        self.window.MakeCurrent()
        texture = self.framebuffer.GetColorTexture()
        if texture.GetWidth() != self.width or texture.GetHeight() != self.height:
            raise SystemExit("VTK's framebuffer is %dx%d, not %dx%d" % (texture.GetWidth(), texture.GetHeight(),
                                                                        self.width, self.height))
        texture.Bind()
        pixels = np.zeros((self.height, self.width, 4), dtype=np.float32)
        self.gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, pixels.ctypes.data_as(ctypes.c_void_p))
        texture.Deactivate()
        return pixels[::-1].copy()  # GL rows run bottom to top

    def measure(self, kind, sample_voxels, frames, reference, opacity_unit="sample"):
        self.set_mapper(kind, sample_voxels, opacity_unit)
        start = time.perf_counter()
        self.render()  # warm-up: uploads, shader compilation, tables
        first_ms = 1e3 * (time.perf_counter() - start)
        times = []
        for _ in range(frames):
            start = time.perf_counter()
            self.render()
            times.append(1e3 * (time.perf_counter() - start))
        start = time.perf_counter()
        image = self.read()
        read_ms = 1e3 * (time.perf_counter() - start)
        result = {"mapper": kind, "sample_voxels": sample_voxels, "opacity_unit": opacity_unit,
                  "exact_box": self.exact_box,
                  "time_ms": statistics.median(times) if times else None, "first_frame_ms": first_ms,
                  "readback_ms": read_ms, "frames": frames}
        result.update(image_error(image, reference))
        result["premultiplied"] = premultiplied_fraction(image)
        return result, image


def premultiplied_fraction(image):
    """Share of pixels whose colour does not exceed their alpha (true of premultiplied colour
    with channels in [0, 1]; straight colour breaks it wherever alpha is small)."""
    covered = image[..., 3] > 1e-3
    if not covered.any():
        return 1.0
    ok = np.all(image[..., :3] <= image[..., 3:4] + 1e-4, axis=2) & covered
    return float(ok.sum() / covered.sum())


def gl_renderer(window):
    caps = window.ReportCapabilities()
    m = re.search(r"OpenGL renderer string:\s*(.*)", caps)
    v = re.search(r"OpenGL version string:\s*(.*)", caps)
    return "%s; %s" % (m.group(1).strip() if m else "?", v.group(1).strip() if v else "?")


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


# ---- report -----------------------------------------------------------------------------------------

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


# ---- main -------------------------------------------------------------------------------------------

def main():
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
    tfwb = os.path.abspath(args.tfwb)
    data_dir = os.path.abspath(args.data)
    os.makedirs(args.output, exist_ok=True)
    load_before = os.getloadavg()
    started = time.monotonic()
    scratch = tempfile.mkdtemp(prefix="tfwb_vtk_peer_")
    scenes_dir = args.keep_scenes or scratch
    report = {"frames": args.frames, "vtk_version": vtkVersion.GetVTKVersion(), "scenes": [],
              "command": "xvfb-run -a /usr/bin/python3 bench/vtk_peer.py" +
                         ("" if args.tfwb == parser.get_default("tfwb") else " --tfwb " + args.tfwb) +
                         ("" if args.output == parser.get_default("output") else " -o " + args.output) +
                         (" --tfwb-args '%s'" % args.tfwb_args if args.tfwb_args else "")}
    try:
        for scene in [s for s in SCENES if s["name"] in names]:
            log("%s: exporting the scene and its reference" % scene["name"])
            folder = os.path.join(scenes_dir, scene["name"])
            export_s = export_scene(tfwb, scene, data_dir, folder)
            camera, tf, field, reference = load_scene(folder)
            entry = {"name": scene["name"], "about": scene["about"], "export_s": export_s, "check": [], "vtk": []}

            vtk_scene = VtkScene(camera, tf, field, exact_box=True)
            entry["tf_node_error"] = vtk_scene.tf_node_error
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
                    result, _ = vtk_scene.measure(kind, sample, args.frames, reference)
                    log("  vtk %-11s %.1f voxel: %8.1f ms, RMSE %.2e" % (kind, sample, result["time_ms"], result["rmse"]))
                    entry["vtk"].append(result)
            report["vtk_gl"] = gl_renderer(vtk_scene.window)  # once the window has a context
            # ... and VTK's own box, which ends at the outer voxel centres (no padding, no cropping).
            if scene["diagnose"]:
                plain = VtkScene(camera, tf, field, exact_box=False)
                result, _ = plain.measure("gpu", CHECK_SAMPLE_VOXELS, 0, reference)
                log("  check gpu %.1f voxel, VTK's box: RMSE %.2e" % (CHECK_SAMPLE_VOXELS, result["rmse"]))
                entry["check"].append(result)
                plain.close()

            target = min(v["rmse"] for v in entry["vtk"])
            extra = args.tfwb_args.split()
            entry["tfwb"] = tfwb_runs(tfwb, scene, data_dir, folder, target, args.frames, scratch, extra)

            def run_at(variant, rate):
                run = tfwb_frame(tfwb, scene, data_dir, folder, variant, rate, args.frames, scratch, extra)
                log("  tfwb %-9s %6.3f samples/voxel x%d: %8.1f ms, RMSE %.2e" % (variant, rate, run["samples_per_slab"],
                                                                            run["time_ms"], run["rmse"]))
                return run
            refine_runs(entry["tfwb"], [v["rmse"] for v in entry["vtk"]], run_at)
            entry["tfwb"].sort(key=lambda r: (list(TFWB_VARIANTS).index(r["variant"]), r["rate"]))
            report["tfwb_gl"] = entry["tfwb"][0]["gl"]
            for v in entry["vtk"]:
                v["match"] = best_match(entry["tfwb"], v["rmse"])
            # The ratio: VTK's faster mapper and tfwb's match timed again, back to back, a few
            # rounds, so that both see the machine of the same minutes (its speed drifts).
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
                    again, _ = vtk_scene.measure(fastest["mapper"], sample, args.frames, reference)
                    mine = tfwb_frame(tfwb, scene, data_dir, folder, match["variant"], match["rate"], args.frames,
                                      scratch, extra)
                    pairs.append({"vtk_ms": again["time_ms"], "tfwb_ms": mine["time_ms"]})
                    log("  paired %.1f voxel: vtk %s %.1f ms, tfwb %s %.4g %.1f ms" % (
                        sample, fastest["mapper"], again["time_ms"], match["variant"], match["rate"], mine["time_ms"]))
                fastest["paired"] = pairs
                each = sorted(p["tfwb_ms"] / p["vtk_ms"] for p in pairs)
                ratios.append((sample, statistics.median(each), each[0], each[-1]))
            vtk_scene.close()
            entry["best_ratio"] = ratios or None
            entry["search_ratio"] = search_ratios or None
            report["scenes"].append(entry)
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
