"""The example script examples/python/fit_slice.py runs as documented and draws what it says: blue
inside, red outside, the zero set in black."""
import os
import struct
import subprocess
import sys
import zlib

import numpy as np

import shapes

EXAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "python", "fit_slice.py")


def read_png(path):
    """The RGB pixels of a PNG as the example writes it (8-bit RGB, filter 0 on every row)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height, depth, kind = struct.unpack(">IIBB", data[16:26])
    assert (depth, kind) == (8, 2)
    chunks, at = [], 8
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        if data[at + 4:at + 8] == b"IDAT":
            chunks.append(data[at + 8:at + 8 + length])
        at += 12 + length
    rows = np.frombuffer(zlib.decompress(b"".join(chunks)), np.uint8).reshape(height, 1 + 3 * width)
    assert np.all(rows[:, 0] == 0)
    return rows[:, 1:].reshape(height, width, 3)


def test_the_slice_of_a_sphere(tmp_path):
    v, f = shapes.icosphere(2)
    mesh = shapes.write_off(tmp_path / "sphere.off", v, f)
    out = tmp_path / "slice.png"
    r = subprocess.run([sys.executable, EXAMPLE, mesh, str(out), "--tolerance", "1e-2", "--size", "101"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "converged" in r.stdout and "wrote" in r.stdout
    rgb = read_png(out).astype(int)
    assert rgb.shape == (101, 101, 3)
    centre, corner = rgb[50, 50], rgb[0, 0]
    assert centre[2] == 255 and centre[0] < 200  # blue inside
    assert corner[0] == 255 and corner[2] < 200  # red outside
    black = np.all(rgb == 0, axis=2)
    # The zero set of a sphere through its centre: one ring of black pixels around the middle.
    rows, cols = np.nonzero(black)
    distances = np.hypot(rows - 50, cols - 50)
    assert len(distances) > 100 and distances.std() < 0.05 * distances.mean()
