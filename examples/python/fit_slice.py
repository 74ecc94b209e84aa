#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fits a mesh, evaluates the function on a slice through it and writes the slice as a PNG picture:
red outside (f > 0), blue inside (f < 0), darker with distance, the zero set drawn in black.
Only NumPy and the module (the PNG is written with the standard library's zlib).

    python3 fit_slice.py MESH [OUT.png] [--tolerance REL] [--axis x|y|z] [--size PIXELS]
"""
import argparse
import struct
import zlib

import numpy as np

import variational_implicit as vi


def slice_points(function, axis, size):
    """A size x size grid of points across the bounding sphere, through its centre, normal to axis."""
    (centre, radius) = function.bounding_sphere
    u = np.linspace(-radius, radius, size)
    a, b = np.meshgrid(u, -u)  # rows from top (+) to bottom (-)
    points = np.tile(np.asarray(centre), (size * size, 1))
    other = [k for k in range(3) if k != axis]
    points[:, other[0]] += a.ravel()
    points[:, other[1]] += b.ravel()
    return points


def colours(values, size, scale):
    """RGB pixels: red outside, blue inside, deeper with |f| up to `scale`; black where the zero set
    crosses a pixel (a sign change to a neighbour)."""
    f = values.reshape(size, size)
    light = 0.9 - 0.7 * np.clip(np.abs(f) / scale, 0, 1)
    rgb = np.stack([light, light, light], axis=-1)
    rgb[f > 0, 0] = 1.0   # outside: red
    rgb[f <= 0, 2] = 1.0  # inside: blue
    crossing = np.zeros((size, size), bool)
    crossing[:, 1:] |= (f[:, 1:] > 0) != (f[:, :-1] > 0)
    crossing[1:, :] |= (f[1:, :] > 0) != (f[:-1, :] > 0)
    rgb[crossing] = 0
    return (rgb * 255).round().astype(np.uint8)


def write_png(path, rgb):
    """An 8-bit RGB PNG (no filter, one zlib stream)."""
    height, width, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[row].tobytes() for row in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                  chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh")
    parser.add_argument("out", nargs="?", default="slice.png")
    parser.add_argument("--tolerance", type=float, default=1e-3)
    parser.add_argument("--axis", choices="xyz", default="z")
    parser.add_argument("--size", type=int, default=512)
    args = parser.parse_args()

    function, report = vi.fit(args.mesh, tolerance=args.tolerance)
    print("%s: %s, %d centres, max error %.3g of the diagonal, %.1f s" %
          (args.mesh, report["outcome"], report["centers"], report["max_error"], report["seconds"]["total"]))
    points = slice_points(function, "xyz".index(args.axis), args.size)
    values = function(points)  # one batch: the far field for a large model
    write_png(args.out, colours(values, args.size, 0.1 * function.bounding_sphere[1]))
    print("wrote %s (%d x %d, %d%% of the slice inside)" % (args.out, args.size, args.size, 100 * np.mean(values < 0)))


if __name__ == "__main__":
    main()
