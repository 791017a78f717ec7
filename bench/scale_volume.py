"""Writes bench/scale.py's test volume as a raw file, slab by slab (never the whole volume in
memory): a head-like phantom of nested ellipsoids (skin, bone shell, brain, two ventricles and a
few dense spheres) on a smooth background gradient, in int16 or uint16, little-endian, x fastest.

    /usr/bin/python3 bench/scale_volume.py OUT.raw X,Y,Z i16|u16
"""

import sys

import numpy as np

# (centre, radii) in units of the half extent; value added inside.
ELLIPSOIDS = [
    ((0.0, 0.0, 0.0), (0.90, 0.80, 0.95), 900),     # skin and soft tissue
    ((0.0, 0.0, 0.0), (0.82, 0.72, 0.87), 1100),    # bone shell ...
    ((0.0, 0.0, 0.0), (0.76, 0.66, 0.81), -1150),   # ... and the brain inside it
    ((-0.2, 0.1, 0.1), (0.10, 0.25, 0.15), -200),   # ventricles
    ((0.2, 0.1, 0.1), (0.10, 0.25, 0.15), -200),
    ((0.3, -0.3, -0.4), (0.08, 0.08, 0.08), 800),   # dense spheres
    ((-0.35, -0.2, 0.4), (0.06, 0.06, 0.06), 1200),
]


def slab(z, dims, dtype):
    nx, ny, nz = dims
    y, x = np.mgrid[0:ny, 0:nx].astype(np.float32)
    u = (x + 0.5) / nx * 2 - 1
    v = (y + 0.5) / ny * 2 - 1
    w = np.float32((z + 0.5) / nz * 2 - 1)
    out = np.full((ny, nx), 50.0, dtype=np.float32) + 40.0 * u
    for (cx, cy, cz), (rx, ry, rz), value in ELLIPSOIDS:
        inside = ((u - cx) / rx) ** 2 + ((v - cy) / ry) ** 2 + ((w - cz) / rz) ** 2 <= 1.0
        out[inside] += value
    out += 30.0 * np.sin(9.0 * u) * np.cos(7.0 * v) * np.float32(np.sin(5.0 * w))
    if dtype == np.int16:
        out -= 1000.0  # CT-like: air near -1000
    return np.round(out).astype(dtype)


def main():
    path, dims_text, type_name = sys.argv[1:4]
    dims = [int(d) for d in dims_text.split(",")]
    dtype = {"i16": np.int16, "u16": np.uint16}[type_name]
    with open(path, "wb") as f:
        for z in range(dims[2]):
            f.write(slab(z, dims, dtype).astype(np.dtype(dtype).newbyteorder("<")).tobytes())


if __name__ == "__main__":
    main()
