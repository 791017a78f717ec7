"""Compares an image `tfwb export paraview`'s render.py saved (an 8-bit RGBA PNG with a
transparent background; ParaView writes it with straight colour, which is premultiplied here) with tfwb's CPU reference from `tfwb render --export-scene`
(reference.pfm and reference_alpha.pfm), or with the reference as two PFMs from `tfwb render
--reference --float`, over black and over white (premultiplied colour C = the one over black,
alpha = 1 - (white - black)), or with another such PNG, and prints one JSON line: RMSE and max
abs error over premultiplied RGBA, and the covered pixels of each.

  python3 paraview_compare.py IMAGE.png (EXPORT_DIR | OVER_BLACK.pfm OVER_WHITE.pfm | OTHER.png)
"""
import json
import os
import sys

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader


def read_png(path):
    if not os.path.isfile(path):
        raise SystemExit("no image at " + path)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    channels = values.shape[1] if values.ndim == 2 else 1
    if channels != 4:
        raise SystemExit(path + ": expected an RGBA PNG, got %d channels" % channels)
    scale = 65535.0 if values.dtype == np.uint16 else 255.0
    rgba = (values.reshape(height, width, 4).astype(np.float64) / scale)[::-1]  # VTK's rows run bottom to top
    rgba[..., :3] *= rgba[..., 3:]
    return rgba


def read_pfm(path):
    with open(path, "rb") as f:
        data = f.read()
    lines = data.split(b"\n", 3)
    magic, (width, height), scale = lines[0].decode(), map(int, lines[1].split()), float(lines[2])
    channels = 3 if magic == "PF" else 1
    values = np.frombuffer(lines[3], dtype="<f4" if scale < 0 else ">f4", count=width * height * channels)
    return values.reshape(height, width, channels)[::-1].astype(np.float64)  # PFM rows run bottom to top


def main():
    image = read_png(sys.argv[1])
    other = sys.argv[2]
    if other.endswith(".pfm"):
        black, white = read_pfm(other), read_pfm(sys.argv[3])
        alpha = np.clip(1.0 - np.mean(white - black, axis=2, keepdims=True), 0.0, 1.0)
        reference = np.concatenate([black, alpha], axis=2)
    elif os.path.isdir(other):
        reference = np.concatenate([read_pfm(os.path.join(other, "reference.pfm")),
                                    read_pfm(os.path.join(other, "reference_alpha.pfm"))], axis=2)
    else:
        reference = read_png(other)
    if image.shape != reference.shape:
        raise SystemExit("the images differ in size: %s and %s" % (image.shape, reference.shape))
    d = image - reference
    print(json.dumps({"rmse": float(np.sqrt(np.mean(d * d))), "max_abs": float(np.max(np.abs(d))),
                      "covered": int(np.count_nonzero(image[..., 3] > 0)),
                      "covered_reference": int(np.count_nonzero(reference[..., 3] > 0))}))


if __name__ == "__main__":
    main()
