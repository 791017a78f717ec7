"""bench/vtk_peer.py's reading of a scene that `tfwb render --export-scene` wrote (the field, the
TF, the camera and the reference image), and the error of an image against the reference."""

import json
import os

import numpy as np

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
