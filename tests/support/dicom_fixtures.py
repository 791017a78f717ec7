#!/usr/bin/python3
"""DICOM test inputs and an independent reading of DICOM series, made with pydicom.

  dicom_fixtures.py dump SRC OUT           SRC's image files, read by pydicom, ordered by their
                                           position along the slice normal: OUT.raw (float64 data
                                           values after rescale, x fastest) and OUT.json (dims,
                                           spacing, origin, axes, the order of the file names).
  dicom_fixtures.py make KIND SRC OUT      writes a variant of the series in folder SRC into the
                                           new folder OUT (KIND below).

Kinds: preambleless (the first image as a raw implicit little-endian dataset, no preamble, no
meta header), monochrome1, slope-half (rescale slope 0.5), slope-per-slice (slope 1 + k/4),
missing-slice (the middle slice removed), duplicate (the first slice twice, a second UID),
shuffled-numbers (InstanceNumber reversed and file names scrambled), two-sizes (SRC plus one
384x384 image given SRC's series UID), two-types (the fourth image signed),
corrupt-stream (FILE=SRC/7.dcm: its JPEG-LS stream cut).
"""
import json
import os
import shutil
import sys

import numpy as np
import pydicom
from pydicom.uid import ImplicitVRLittleEndian, generate_uid


def images(src):
    out = []
    for name in sorted(os.listdir(src)):
        try:
            ds = pydicom.dcmread(os.path.join(src, name))
        except Exception:
            continue
        if "PixelData" in ds and "ImagePositionPatient" in ds:
            out.append((name, ds))
    return out


def normal_of(ds):
    o = np.array([float(v) for v in ds.ImageOrientationPatient])
    return o[:3], o[3:], np.cross(o[:3], o[3:])


def dump(src, out):
    files = images(src)
    row, col, normal = normal_of(files[0][1])
    files.sort(key=lambda f: float(np.dot(normal, [float(v) for v in f[1].ImagePositionPatient])))
    depth = [float(np.dot(normal, [float(v) for v in ds.ImagePositionPatient])) for _, ds in files]
    volume = []
    for _, ds in files:
        pixels = ds.pixel_array.astype(np.float64)
        volume.append(pixels * float(ds.get("RescaleSlope", 1)) + float(ds.get("RescaleIntercept", 0)))
    np.stack(volume).astype(np.float64).tofile(out + ".raw")
    first = files[0][1]
    spacing = [float(first.PixelSpacing[1]), float(first.PixelSpacing[0]),
               (depth[-1] - depth[0]) / (len(depth) - 1) if len(depth) > 1 else 0.0]
    json.dump({"dims": [int(first.Columns), int(first.Rows), len(files)], "spacing": spacing,
               "origin": [float(v) for v in first.ImagePositionPatient],
               "axes": [list(row), list(col), list(normal)], "order": [n for n, _ in files]},
              open(out + ".json", "w"))


def copy_series(src, out, change):
    os.makedirs(out)
    for k, (name, ds) in enumerate(images(src)):
        change(k, ds)
        ds.save_as(os.path.join(out, name))


def make(kind, src, out):
    if kind == "preambleless":
        name, ds = images(src)[0]
        ds = pydicom.dcmread(os.path.join(src, name))
        os.makedirs(out)
        ds.preamble = None
        ds.file_meta = pydicom.dataset.FileMetaDataset()
        ds.is_little_endian, ds.is_implicit_VR = True, True
        pydicom.dcmwrite(os.path.join(out, "IM0001"), ds, write_like_original=True)
    elif kind == "monochrome1":
        copy_series(src, out, lambda k, ds: setattr(ds, "PhotometricInterpretation", "MONOCHROME1"))
    elif kind == "slope-half":
        copy_series(src, out, lambda k, ds: setattr(ds, "RescaleSlope", "0.5"))
    elif kind == "slope-per-slice":
        copy_series(src, out, lambda k, ds: setattr(ds, "RescaleSlope", str(1 + k / 4)))
    elif kind == "missing-slice":
        files = images(src)
        files.sort(key=lambda f: float(f[1].ImagePositionPatient[2]))
        os.makedirs(out)
        for k, (name, ds) in enumerate(files):
            if k != len(files) // 2:
                ds.save_as(os.path.join(out, name))
    elif kind == "duplicate":
        copy_series(src, out, lambda k, ds: None)
        name, ds = images(src)[0]
        ds.SOPInstanceUID = generate_uid()
        ds.save_as(os.path.join(out, name + "_copy"))
    elif kind == "shuffled-numbers":
        files = images(src)
        os.makedirs(out)
        for k, (name, ds) in enumerate(files):
            ds.InstanceNumber = len(files) - k if k % 2 else k + 1
            ds.save_as(os.path.join(out, "slice_%03d" % ((k * 11) % len(files))))
    elif kind == "two-sizes":
        copy_series(src, out, lambda k, ds: None)
        _, first = images(src)[0]
        other = pydicom.dcmread(os.path.join(os.path.dirname(os.path.abspath(src)), "dicom_transfer_syntaxes", "1.dcm"))
        other.SeriesInstanceUID, other.SeriesNumber = first.SeriesInstanceUID, first.SeriesNumber
        other.save_as(os.path.join(out, "small.dcm"))
    elif kind == "two-types":
        copy_series(src, out, lambda k, ds: setattr(ds, "PixelRepresentation", 1) if k == 3 else None)
    elif kind == "corrupt-stream":
        os.makedirs(out)
        data = bytearray(open(src, "rb").read())
        cut = len(data) - (len(data) // 3)
        open(os.path.join(out, "broken.dcm"), "wb").write(bytes(data[:cut]))
    else:
        sys.exit("unknown kind " + kind)


if __name__ == "__main__":
    if sys.argv[1] == "dump":
        dump(sys.argv[2], sys.argv[3])
    else:
        make(sys.argv[2], sys.argv[3], sys.argv[4])
