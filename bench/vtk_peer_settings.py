"""bench/vtk_peer.py's scenes and settings: what is rendered, by which tfwb variants, at which
rates and VTK sample distances, and how often."""

import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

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
VTK_THREADS = 2


def log(*args):
    print(*args, file=sys.stderr, flush=True)
