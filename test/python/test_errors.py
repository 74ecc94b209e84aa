"""Every way a call can fail: the package's exceptions as Python ones, with the package's messages."""
import numpy as np
import pytest

import shapes
import variational_implicit as vi


def test_exception_classes():
    assert issubclass(vi.NumericalError, vi.Error) and issubclass(vi.Error, RuntimeError)
    # Each C++ exception type, thrown through the module's translator (the Numerical_error of a
    # singular system has no input that reaches it through the public calls: near-duplicates merge).
    for kind, python in (("invalid_input", ValueError), ("io", OSError), ("resource", MemoryError),
                         ("numerical", vi.NumericalError), ("interrupted", KeyboardInterrupt), ("error", vi.Error)):
        with pytest.raises(python, match="message of " + kind):
            vi._throw_for_test(kind, "message of " + kind)


def test_fit_refuses_bad_meshes(tmp_path):
    v, f = shapes.icosphere(1)
    with pytest.raises(ValueError, match="tolerance"):
        vi.fit(v, f, tolerance=-1)
    with pytest.raises(ValueError, match="offset"):
        vi.fit(v, f, offset=0)
    with pytest.raises(MemoryError, match="GB"):
        vi.fit(v, f, max_centers=10000000)
    with pytest.raises(ValueError, match="orientation"):
        vi.fit(v, f, orientation="sideways")
    with pytest.raises(ValueError, match="missing vertex|references"):
        vi.fit(v, np.array([[0, 1, 10 ** 6]]))
    with pytest.raises(ValueError, match="negative"):
        vi.fit(v, np.array([[0, 1, -2]]))
    with pytest.raises(TypeError, match="integer"):
        vi.fit(v, f.astype(float))
    with pytest.raises(TypeError, match="integer"):
        vi.fit(v, [[0, 1, 2.5]])
    with pytest.raises(ValueError, match="fewer than 3"):
        vi.fit(v, [[0, 1]])
    with pytest.raises(ValueError, match=r"\(m, k\)"):
        vi.fit(v, np.array([0, 1, 2]))
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        vi.fit(v[:, :2], f)
    with pytest.raises(TypeError, match="faces"):
        vi.fit(v)
    bad = v.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        vi.fit(bad, f)
    with pytest.raises(ValueError, match="flat"):
        vi.fit(np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]), [[0, 1, 3, 2]])
    with pytest.raises(OSError, match="nowhere.off"):
        vi.fit(str(tmp_path / "nowhere.off"))
    (tmp_path / "broken.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(OSError, match="broken.off"):
        vi.fit(str(tmp_path / "broken.off"))


def test_other_calls_refuse_bad_input(tmp_path):
    with pytest.raises(ValueError, match="coplanar"):
        vi.interpolate(np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0]]), np.zeros(5))
    with pytest.raises(ValueError, match="one value per point"):
        vi.interpolate(np.eye(3), np.zeros(2))
    (tmp_path / "bad.vif").write_text("not a model\n")
    with pytest.raises(OSError, match="bad.vif"):
        vi.load(str(tmp_path / "bad.vif"))
    with pytest.raises(OSError):
        vi.load(str(tmp_path / "missing.vif"))
    rng = np.random.default_rng(0)
    p = rng.uniform(-1, 1, size=(40, 3))
    f = vi.interpolate(p, np.linalg.norm(p, axis=1) - 0.5)
    with pytest.raises(OSError):
        f.save(str(tmp_path / "no" / "such" / "dir.vif"))
    with pytest.raises(ValueError, match="mesher"):
        f.mesh(mesher="marching")
    with pytest.raises(ValueError, match="facet_size"):
        f.mesh(facet_size=-1)
    with pytest.raises(ValueError, match="blend radius"):
        vi.blend(f, f, 0)
    with pytest.raises(ValueError, match="morph"):
        vi.morph(f, f, float("nan"))
    outside = vi.interpolate(p, np.full(40, 1.0) + p[:, 0] * 0.01)  # positive everywhere: nothing inside
    with pytest.raises(ValueError, match="inner point|no inside|f < 0"):
        outside.mesh()
    with pytest.raises(ValueError):
        vi.sign(*shapes.cube(), np.zeros((2, 2)))
