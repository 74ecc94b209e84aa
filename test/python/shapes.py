"""Procedural meshes for the tests: NumPy arrays of vertices and faces, and OFF files of them."""
import numpy as np


def cube(size=1.0, dtype=np.int32):
    """An axis-aligned cube [0, size]^3 as 6 outward quads."""
    v = np.array([[x, y, z] for x in (0, size) for y in (0, size) for z in (0, size)], dtype=float)
    f = np.array([[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]], dtype=dtype)
    return v, f


def icosphere(subdivisions=2, radius=1.0, centre=(0.0, 0.0, 0.0), dtype=np.int64):
    """A sphere of outward triangles: an icosahedron subdivided `subdivisions` times."""
    t = (1 + 5 ** 0.5) / 2
    v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
         [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6],
         [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10],
         [8, 6, 7], [9, 8, 1]]
    v = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(subdivisions):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = v[a] + v[b]
                v.append(p / np.linalg.norm(p))
                middle[key] = len(v) - 1
            return middle[key]

        f = [g for a, b, c in f for g in ([a, mid(a, b), mid(c, a)], [b, mid(b, c), mid(a, b)],
                                           [c, mid(c, a), mid(b, c)], [mid(a, b), mid(b, c), mid(c, a)])]
    return np.array(v) * radius + np.asarray(centre, float), np.array(f, dtype=dtype)


def write_off(path, vertices, faces):
    """Writes an OFF file (faces of any degree), coordinates exactly."""
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for p in vertices:
            out.write("%r %r %r\n" % tuple(float(c) for c in p))
        for face in faces:
            out.write("%d %s\n" % (len(face), " ".join(str(int(i)) for i in face)))
    return str(path)
