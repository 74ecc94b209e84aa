#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write four procedural open surfaces as OFF files, for `peers/fit_meshes.py --meshes DIR`.

Each is a manifold surface with holes whose result must follow it up to the rims and close each
hole with a disc:
  sphere_hole.off  a unit sphere without its cap above z = 0.93 (one hole, smooth rim)
  bowl.off         the lower unit hemisphere (one hole as wide as the shape)
  tube.off         a cylinder of radius 1 and height 2 without its ends (two holes, the rims turn 90°)
  open_box.off     the cube [-1, 1]^3 without its top face (one hole, a square rim with corners)

    open_shapes.py OUT_DIR
"""
import math
import os
import sys


def write_off(path, vertices, triangles):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(vertices), len(triangles)))
        for v in vertices:
            f.write("%.9f %.9f %.9f\n" % v)
        for t in triangles:
            f.write("3 %d %d %d\n" % t)


class Welder:
    """Vertices by value, so that the faces of a shape share them."""

    def __init__(self):
        self.vertices, self.index = [], {}

    def __call__(self, p):
        key = tuple(round(x, 9) for x in p)
        if key not in self.index:
            self.index[key] = len(self.vertices)
            self.vertices.append(p)
        return self.index[key]


def sphere_part(n, keep):
    """The triangles of an n x 2n UV sphere for which keep(lowest z, highest z) holds, outward."""
    weld, triangles = Welder(), []
    point = lambda i, j: (math.sin(math.pi * i / n) * math.cos(math.pi * j / n),
                          math.sin(math.pi * i / n) * math.sin(math.pi * j / n), math.cos(math.pi * i / n))
    for i in range(n):
        for j in range(2 * n):
            corners = [point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)]
            for a, b, c in ((0, 1, 2), (0, 2, 3)):
                t = (weld(corners[a]), weld(corners[b]), weld(corners[c]))
                zs = [corners[a][2], corners[b][2], corners[c][2]]
                if len(set(t)) == 3 and keep(min(zs), max(zs)):
                    triangles.append(t)
    used = sorted({v for t in triangles for v in t})
    new = {v: k for k, v in enumerate(used)}
    return [weld.vertices[v] for v in used], [tuple(new[v] for v in t) for t in triangles]


def tube(n=48, m=40, height=2.0):
    vertices = [(math.cos(2 * math.pi * j / n), math.sin(2 * math.pi * j / n), height * (i / m - 0.5))
                for i in range(m + 1) for j in range(n)]
    triangles = []
    for i in range(m):
        for j in range(n):
            a, b, c, d = i * n + j, i * n + (j + 1) % n, (i + 1) * n + (j + 1) % n, (i + 1) * n + j
            triangles += [(a, b, c), (a, c, d)]
    return vertices, triangles


def open_box(n=20):
    weld, triangles = Welder(), []

    def face(origin, u, w):  # a grid of n x n quads, outward when u x w points out
        at = lambda a, b: tuple(origin[k] + (u[k] * a + w[k] * b) / n for k in range(3))
        for i in range(n):
            for j in range(n):
                a, b, c, d = weld(at(i, j)), weld(at(i + 1, j)), weld(at(i + 1, j + 1)), weld(at(i, j + 1))
                triangles.extend([(a, b, c), (a, c, d)])

    face((-1, -1, -1), (0, 2, 0), (2, 0, 0))  # bottom
    face((-1, -1, -1), (2, 0, 0), (0, 0, 2))  # y = -1
    face((-1, 1, -1), (0, 0, 2), (2, 0, 0))   # y = 1
    face((-1, -1, -1), (0, 0, 2), (0, 2, 0))  # x = -1
    face((1, -1, -1), (0, 2, 0), (0, 0, 2))   # x = 1
    return weld.vertices, triangles


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    write_off(os.path.join(out, "sphere_hole.off"), *sphere_part(40, lambda lo, hi: lo <= 0.93))
    write_off(os.path.join(out, "bowl.off"), *sphere_part(40, lambda lo, hi: hi <= 1e-9))
    write_off(os.path.join(out, "tube.off"), *tube())
    write_off(os.path.join(out, "open_box.off"), *open_box())


if __name__ == "__main__":
    main()
