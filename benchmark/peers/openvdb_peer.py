#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""OpenVDB's level set of a mesh, the peer of issues 4, 6 and 7: build a narrow-band signed distance
grid at voxel = diagonal / RESOLUTION (createLevelSetFromPolygons), extract its zero set
(convertToPolygons, adaptivity 0) and write it as OFF, so `varimp compare` judges it like our output.
Prints one JSON object: build and mesh seconds, voxels, the grid's memory and its .vdb file size.

    /usr/bin/python3 openvdb_peer.py MESH OUT.off [--resolution 512] [--half-width 3]

Needs Debian's python3-openvdb and python3-numpy (run with /usr/bin/python3, not a virtualenv's).
Reads OBJ, OFF and PLY (ASCII or binary little-endian); polygons are split into fans.
"""
import argparse
import json
import os
import struct
import sys
import tempfile
import time

import numpy as np

try:
    import pyopenvdb as vdb
except ImportError:
    sys.exit("openvdb_peer.py: needs Debian's python3-openvdb (apt-get install python3-openvdb), "
             "run with /usr/bin/python3")


def fan(poly):
    return [(poly[0], poly[i], poly[i + 1]) for i in range(1, len(poly) - 1)]


def read_obj(path):
    pts, tris = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                pts.append([float(x) for x in w[1:4]])
            elif w[0] == "f":
                idx = [int(t.split("/")[0]) for t in w[1:]]
                idx = [i - 1 if i > 0 else len(pts) + i for i in idx]
                tris += fan(idx)
    return pts, tris


def read_off(path):
    with open(path) as f:
        words = [w for line in f for w in line.split("#", 1)[0].split()]
    if not words[0].endswith("OFF"):
        raise ValueError("not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    at = 4
    pts = [[float(x) for x in words[at + 3 * i: at + 3 * i + 3]] for i in range(nv)]
    at += 3 * nv
    tris = []
    for _ in range(nf):
        k = int(words[at])
        tris += fan([int(x) for x in words[at + 1: at + 1 + k]])
        at += 1 + k
    return pts, tris


PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply(path):
    with open(path, "rb") as f:
        if f.readline().strip() != b"ply":
            raise ValueError("not a PLY file")
        fmt, elements = None, []
        while True:
            w = f.readline().decode("ascii", "replace").split()
            if not w:
                continue
            if w[0] == "format":
                fmt = w[1]
            elif w[0] == "element":
                elements.append((w[1], int(w[2]), []))
            elif w[0] == "property":
                elements[-1][2].append(w[1:])
            elif w[0] == "end_header":
                break
        if fmt not in ("ascii", "binary_little_endian"):
            raise ValueError(f"PLY format {fmt} not read here")
        body = f.read()
    pts, tris = [], []
    tokens = body.split() if fmt == "ascii" else None
    at = 0

    def take(t):
        nonlocal at
        if tokens is not None:
            at += 1
            return float(tokens[at - 1]) if PLY_TYPES[t] in "fd" else int(tokens[at - 1])
        c = PLY_TYPES[t]
        (v,) = struct.unpack_from("<" + c, body, at)
        at += struct.calcsize(c)
        return v

    for name, count, props in elements:
        for _ in range(count):
            row = {}
            for p in props:
                if p[0] == "list":
                    k = take(p[1])
                    row[p[3]] = [take(p[2]) for _ in range(k)]
                else:
                    row[p[1]] = take(p[0])
            if name == "vertex":
                pts.append([row["x"], row["y"], row["z"]])
            elif name == "face":
                tris += fan(row.get("vertex_indices", row.get("vertex_index", [])))
    return pts, tris


def write_off(path, pts, tris, quads):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(pts)} {len(tris) + 2 * len(quads)} 0\n")
        np.savetxt(f, pts, fmt="%.9g")
        faces = [(a, b, c) for a, b, c in tris] + [t for q in quads for t in fan(list(q))]
        np.savetxt(f, np.column_stack([np.full(len(faces), 3), np.asarray(faces, dtype=np.int64)]), fmt="%d")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mesh")
    ap.add_argument("out")
    ap.add_argument("--resolution", type=float, default=512, help="diagonal / voxel size (default 512)")
    ap.add_argument("--half-width", type=float, default=3.0, help="narrow band half width in voxels")
    a = ap.parse_args()
    reader = {"obj": read_obj, "off": read_off, "ply": read_ply}.get(a.mesh.rsplit(".", 1)[-1].lower())
    if reader is None:
        sys.exit(f"openvdb_peer.py: {a.mesh}: only OBJ, OFF and PLY are read")
    start = time.monotonic()
    pts, tris = reader(a.mesh)
    points = np.asarray(pts, dtype=np.float32)
    triangles = np.asarray(tris, dtype=np.int32).reshape(-1, 3)
    if len(points) == 0 or len(triangles) == 0 or not np.isfinite(points).all():
        sys.exit(f"openvdb_peer.py: {a.mesh}: no faces or non-finite coordinates")
    read_s = time.monotonic() - start
    voxel = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) / a.resolution

    start = time.monotonic()
    grid = vdb.FloatGrid.createLevelSetFromPolygons(points, triangles=triangles,
                                                    transform=vdb.createLinearTransform(voxelSize=voxel),
                                                    halfWidth=a.half_width)
    build_s = time.monotonic() - start
    start = time.monotonic()
    out_pts, out_tris, out_quads = grid.convertToPolygons(isovalue=0.0, adaptivity=0.0)
    mesh_s = time.monotonic() - start
    write_off(a.out, out_pts, out_tris, out_quads)

    with tempfile.TemporaryDirectory() as tmp:
        file = os.path.join(tmp, "grid.vdb")
        vdb.write(file, grids=[grid])
        file_bytes = os.path.getsize(file)
    print(json.dumps({"mesh": a.mesh, "resolution": a.resolution, "voxel": voxel, "read_seconds": read_s,
                      "build_seconds": build_s, "mesh_seconds": mesh_s, "seconds": build_s + mesh_s,
                      "active_voxels": grid.activeVoxelCount(), "memory_bytes": grid.memUsage(),
                      "file_bytes": file_bytes, "output_triangles": len(out_tris) + 2 * len(out_quads)}))


if __name__ == "__main__":
    main()
