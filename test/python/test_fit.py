"""fit() from arrays and files: the same fit as `varimp fit`, the same report fields, every kind of
faces, callbacks, a real mesh, and meshing, CSG and the oracle on the results."""
import json
import os

import numpy as np
import pytest

import shapes
import variational_implicit as vi


def keys_of(value):
    """The nested field names of a report (lists: their first entry's)."""
    if isinstance(value, dict):
        return {k: keys_of(v) for k, v in value.items()}
    if isinstance(value, list):
        return [keys_of(value[0])] if value else []
    return None


def test_fit_of_a_file_is_varimp_fit(varimp, tmp_path):
    v, f = shapes.icosphere(2)
    mesh = shapes.write_off(tmp_path / "sphere.off", v, f)
    model, report_path = tmp_path / "tool.vif", tmp_path / "tool.json"
    varimp("fit", mesh, "-o", model, "--tolerance", "1e-2", "--report", report_path, "--quiet")
    g, report = vi.fit(mesh, tolerance=1e-2)
    g.save(str(tmp_path / "python.vif"))
    assert (tmp_path / "python.vif").read_bytes() == model.read_bytes()  # the same function, to the bit
    tool = json.loads(report_path.read_text())
    assert keys_of(report) == keys_of(tool)
    for field in ("centers", "max_error", "converged", "stop_reason", "outcome", "iterations", "input", "parts", "worst"):
        if field != "iterations":
            assert report[field] == tool[field], field
    assert [{k: it[k] for k in it if k != "seconds"} for it in report["iterations"]] == \
           [{k: it[k] for k in it if k != "seconds"} for it in tool["iterations"]]
    assert report["outcome"] == "converged" and report["max_error"] <= 1e-2


def test_faces_of_every_kind_give_the_same_fit(tmp_path):
    v, f = shapes.cube()
    reference, _ = vi.fit(v, f, tolerance=2e-2)
    points = np.random.default_rng(0).uniform(-0.2, 1.2, size=(300, 3))
    expected = reference.exact(points)
    triangles = np.concatenate([f[:, [0, 1, 2]], f[:, [0, 2, 3]]])
    kinds = [f.astype(np.int64), f.astype(np.uint16), f.tolist(), [list(q) for q in f[:3]] + [np.array(q) for q in f[3:]]]
    for faces in kinds:
        g, report = vi.fit(v, faces, tolerance=2e-2)
        assert report["input"]["faces"] == 12 and np.array_equal(g.exact(points), expected)  # quads triangulated
    g, report = vi.fit(v, triangles, tolerance=2e-2)  # already triangles: another soup, the same cube
    assert report["outcome"] == "converged" and report["input"]["faces"] == 12
    on_faces = np.random.default_rng(1).uniform(0, 1, size=(300, 3))
    on_faces[np.arange(300), np.arange(300) % 3] = np.arange(300) % 2  # on the six faces
    assert np.max(np.abs(g.exact(on_faces))) < 2e-2 * report["input"]["diagonal"] * 1.5
    g, report = vi.fit(shapes.write_off(tmp_path / "cube.off", v, f), tolerance=2e-2)  # path and os.PathLike
    assert np.array_equal(g.exact(points), expected)
    g, _ = vi.fit(tmp_path / "cube.off", tolerance=2e-2)
    assert np.array_equal(g.exact(points), expected)


def test_callback_sees_every_iteration_and_can_stop():
    v, f = shapes.icosphere(2)
    seen = []
    _, report = vi.fit(v, f, tolerance=1e-2, callback=lambda it: seen.append(it))
    assert [it["iteration"] for it in seen] == [it["iteration"] for it in report["iterations"]]
    assert seen[-1]["centers"] == report["centers"]
    _, report = vi.fit(v, f, tolerance=1e-4, callback=lambda it: it["iteration"] < 2)
    assert report["stop_reason"] == "callback" and len(report["iterations"]) == 2
    _, report = vi.fit(v, f, tolerance=1e-4, callback=lambda it: [] if it["iteration"] == 3 else "go on")  # truthiness
    assert report["stop_reason"] == "callback" and len(report["iterations"]) == 3

    class Stop(Exception):
        pass

    def fails(it):
        raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        vi.fit(v, f, tolerance=1e-2, callback=fails)


def test_a_real_mesh():
    path = os.path.join(os.environ.get("VARIMP_TEST_MESHES_DIR", ""), "spot.obj")
    if not os.path.exists(path):
        pytest.skip("the shared test meshes (spot.obj) are not available; procedural shapes cover the rest")
    f, report = vi.fit(path, tolerance=5e-3, threads=2)
    assert report["outcome"] == "converged" and report["max_error"] <= 5e-3
    assert report["input"]["closed"] and report["input"]["components"] == 1
    vertices, faces = f.mesh()
    # The mesh lies on the input: every vertex within the tolerance (and a little for the far field).
    inside, distance = vi.sign(path, None, vertices)[1:]
    assert distance.max() <= 5e-3 * report["input"]["diagonal"] * 1.01
    # A closed genus-0 surface: V - E + F = 2, each edge in two faces.
    edges = {tuple(sorted(e)) for t in faces for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
    assert len(vertices) - len(edges) + len(faces) == 2


def test_meshing_csg_and_morph(sphere_fit):
    f, report = sphere_fit
    for mesher in ("surface", "mesh3"):
        vertices, faces = f.mesh(mesher=mesher, facet_size=0.05)
        assert vertices.dtype == np.float64 and faces.dtype == np.int64 and faces.shape[1] == 3
        radii = np.linalg.norm(vertices, axis=1)
        assert np.all(np.abs(radii - 1) < 0.01 * 1.01 * report["input"]["diagonal"])
        # Outward: the signed volume is positive.
        a, b, c = (vertices[faces[:, k]] for k in range(3))
        assert np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6 > 3.5
    v, t = shapes.icosphere(2, centre=(1.0, 0.0, 0.0))
    g, _ = vi.fit(v, t, tolerance=1e-2)
    probe = np.array([[-0.5, 0, 0], [0.5, 0, 0], [1.5, 0, 0], [3.0, 0, 0]])
    inside = {name: op(f, g)(probe) < 0 for name, op in
              (("union", vi.union), ("intersection", vi.intersection), ("difference", vi.difference))}
    assert inside["union"].tolist() == [True, True, True, False]
    assert inside["intersection"].tolist() == [False, True, False, False]
    assert inside["difference"].tolist() == [True, False, False, False]
    for sugar, name in ((f | g, "union"), (f & g, "intersection"), (f - g, "difference")):
        assert ((sugar(probe) < 0) == inside[name]).all()
    assert np.allclose(vi.morph(f, g, 0.25)(probe), 0.75 * f(probe) + 0.25 * g(probe), atol=1e-12)
    blend = vi.blend(f, g, 0.05)
    assert np.all(blend(probe) <= vi.union(f, g)(probe) + 1e-12)
    vertices, faces = vi.difference(vi.union(f, g), vi.morph(f, g, 0.5)).mesh(facet_size=0.05)
    assert len(faces) > 100 and blend.is_composite and not f.is_composite
    with pytest.raises(TypeError, match="CSG or morph result"):
        blend.gradient([0.0, 0.0, 0.0])
    with pytest.raises(TypeError, match="CSG or morph result"):
        blend.save("never.vif")


def test_volume_mesh(sphere_fit):
    f, report = sphere_fit
    vertices, tetrahedra = f.volume_mesh(facet_size=0.05, cell_size=0.05)
    assert vertices.dtype == np.float64 and tetrahedra.dtype == np.int64 and tetrahedra.shape[1] == 4
    assert tetrahedra.min() == 0 and tetrahedra.max() == len(vertices) - 1  # every vertex used
    a, b, c, d = (vertices[tetrahedra[:, k]] for k in range(4))
    volumes = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6
    assert np.all(volumes > 0)  # positively oriented, none flat
    # The inside of the fit of an icosphere of volume 4.05 (the unit ball's is 4.19), within the fit's
    # 1e-2 of the diagonal over an area of 12.5.
    assert abs(volumes.sum() - 4.05) < 12.5 * 1e-2 * report["input"]["diagonal"]
    assert np.linalg.norm(vertices, axis=1).max() < 1 + 1e-2 * report["input"]["diagonal"]
    with pytest.raises(ValueError, match="cell_size"):
        f.volume_mesh(cell_size=-1)


def test_sign_is_the_oracle():
    v, f = shapes.cube(dtype=np.int16)
    points = np.array([[0.5, 0.5, 0.5], [2.0, 0.5, 0.5], [0.5, 0.5, 1.25]])
    winding, inside, distance = vi.sign(v, f, points)
    assert inside.dtype == bool and inside.tolist() == [True, False, False]
    assert np.allclose(winding, [1, 0, 0], atol=1e-9)
    assert np.allclose(distance, [0.5, 1.0, 0.25])
    winding, inside, _ = vi.sign(v, f[:, ::-1], points, orientation="as-given")  # inside-out, as given
    assert np.allclose(winding, [-1, 0, 0], atol=1e-9) and not inside[0]
    assert vi.sign(v, f[:, ::-1], points)[1].tolist() == [True, False, False]  # oriented by nesting
