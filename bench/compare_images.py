#!/usr/bin/env python3
"""Compares float PFM images pairwise: max abs difference and RMSE over all samples.

Usage: compare_images.py A.pfm B.pfm [A2.pfm B2.pfm ...]
Prints one line per pair and exits 1 when any pair differs in size or by more than
--max-rmse (default 1e-6) RMSE. Pure Python (no numpy), for the image-identity check of
bench/image_identity.sh.
"""
import math
import struct
import sys


def read_pfm(path):
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(data[start:pos].decode())
    pos += 1  # the single whitespace byte after the scale
    magic, width, height, scale = tokens[0], int(tokens[1]), int(tokens[2]), float(tokens[3])
    channels = 3 if magic == "PF" else 1
    count = width * height * channels
    endian = "<" if scale < 0 else ">"
    return (width, height, channels), struct.unpack(endian + "%df" % count, data[pos:pos + 4 * count])


def compare(a_path, b_path):
    shape_a, a = read_pfm(a_path)
    shape_b, b = read_pfm(b_path)
    if shape_a != shape_b:
        return None, None
    max_abs, sum_sq = 0.0, 0.0
    for x, y in zip(a, b):
        d = abs(x - y)
        if d > max_abs:
            max_abs = d
        sum_sq += d * d
    return max_abs, math.sqrt(sum_sq / len(a))


def main(argv):
    max_rmse = 1e-6
    args = []
    for arg in argv:
        if arg.startswith("--max-rmse="):
            max_rmse = float(arg.split("=", 1)[1])
        else:
            args.append(arg)
    if not args or len(args) % 2:
        print(__doc__)
        return 2
    failed = False
    for a_path, b_path in zip(args[0::2], args[1::2]):
        max_abs, rmse = compare(a_path, b_path)
        if max_abs is None:
            print("%s: sizes differ" % b_path)
            failed = True
            continue
        ok = rmse <= max_rmse
        failed = failed or not ok
        print("%-40s max_abs %.3g rmse %.3g%s" % (b_path.rsplit("/", 1)[-1], max_abs, rmse, "" if ok else "  DIFFERS"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
