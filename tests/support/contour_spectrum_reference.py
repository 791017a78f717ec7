# The contour spectrum computed independently of tfwb (numpy, and VTK's NIfTI reader for .nii
# files) and compared bin by bin with the CSV tfwb wrote: counts and enclosed volumes exactly,
# areas and mean gradients to 1e-5 relative. Gradients as tfwb defines them: central
# differences inside, one-sided at the borders (numpy.gradient, edge_order 1), over the spacing
# (classify/analysis/gradient.h).
# Run with /usr/bin/python3:
#   contour_spectrum_reference.py CSV BINS LO HI raw FILE NX NY NZ f32|u8 HX HY HZ
#   contour_spectrum_reference.py CSV BINS LO HI nifti FILE
# Prints one line of the largest differences; exits 1 when a bin differs.
import sys

import numpy as np


def load(argv):
    if argv[0] == "raw":
        nx, ny, nz = (int(v) for v in argv[2:5])
        dtype = {"f32": np.float32, "u8": np.uint8}[argv[5]]
        f = np.fromfile(argv[1], dtype=dtype).reshape(nz, ny, nx)
        return f.astype(np.float64), [float(v) for v in argv[6:9]]
    from vtkmodules.vtkIOImage import vtkNIFTIImageReader
    from vtkmodules.util.numpy_support import vtk_to_numpy

    reader = vtkNIFTIImageReader()
    reader.SetFileName(argv[1])
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    f = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx).astype(np.float64)
    f = f * reader.GetRescaleSlope() + reader.GetRescaleIntercept() if reader.GetRescaleSlope() != 0 else f
    return f, list(image.GetSpacing())


def main():
    csv, bins, lo, hi = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
    f, (hx, hy, hz) = load(sys.argv[5:])
    gz, gy, gx = np.gradient(f, hz, hy, hx)
    g = np.sqrt(gx * gx + gy * gy + gz * gz).ravel()
    v = f.ravel()
    width = hi - lo if hi > lo else 1.0
    inside = (v >= lo) & (v <= hi)
    code = np.minimum(np.floor((v[inside] - lo) * bins / width).astype(np.int64), bins - 1)
    count = np.bincount(code, minlength=bins).astype(np.float64)
    gsum = np.bincount(code, weights=g[inside], minlength=bins)
    voxel = hx * hy * hz
    above = np.count_nonzero(v > hi)
    enclosed = (np.cumsum(count[::-1])[::-1] + above) * voxel
    area = gsum * voxel / ((hi - lo) / bins)
    with np.errstate(invalid="ignore"):
        mean = gsum / count
    got = np.genfromtxt(csv, delimiter=",", names=True)
    if len(got) != bins:
        print("rows:", len(got), "bins:", bins)
        return 1

    def rel(a, b):
        ok = np.isfinite(b)
        return float(np.max(np.abs(a[ok] - b[ok]) / np.maximum(np.abs(b[ok]), 1e-12))) if ok.any() else 0.0

    errors = {
        "count": float(np.max(np.abs(got["count"] - count))),
        "enclosed": float(np.max(np.abs(got["enclosed_volume_mm3"] - enclosed))),
        "area_rel": rel(got["area_mm2"], area),
        "mean_gradient_rel": rel(got["mean_gradient"], mean),
    }
    nan_agree = bool(np.array_equal(np.isnan(got["mean_gradient"]), np.isnan(mean)))
    print(" ".join(f"{k} {v:.3g}" for k, v in errors.items()), "nan_agree", nan_agree, "occupied",
          int(np.count_nonzero(count)))
    bad = errors["count"] > 0 or errors["enclosed"] > 1e-9 * enclosed.max() or errors["area_rel"] > 1e-5
    bad = bad or errors["mean_gradient_rel"] > 1e-5 or not nan_agree
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
