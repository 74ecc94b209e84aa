"""Shared fixtures of the Python module's tests. ctest sets PYTHONPATH to the built module,
VARIMP_TOOL to the varimp executable and VARIMP_TEST_MESHES_DIR to the shared test meshes."""
import os
import subprocess

import numpy as np
import pytest

import shapes
import variational_implicit as vi


@pytest.fixture(scope="session")
def varimp():
    """Runs the varimp tool; returns its stdout (text), failing the test on a non-zero exit."""
    tool = os.environ.get("VARIMP_TOOL", "")
    assert tool and os.access(tool, os.X_OK), "VARIMP_TOOL must name the varimp executable"

    def run(*args):
        r = subprocess.run([tool, *map(str, args)], capture_output=True, text=True)
        assert r.returncode == 0, "varimp %s failed (%d): %s" % (" ".join(map(str, args)), r.returncode, r.stderr)
        return r.stdout

    return run


@pytest.fixture(scope="session")
def sphere_fit():
    """A fitted sphere (icosphere of radius 1, tolerance 1e-2) and its report: quick, converged."""
    v, f = shapes.icosphere(2)
    return vi.fit(v, f, tolerance=1e-2)


@pytest.fixture(scope="session")
def large_model(tmp_path_factory):
    """A .vif model of 5,000 centres (interpolated), above the far field's 4,000-centre threshold."""
    rng = np.random.default_rng(7)
    points = rng.uniform(-1, 1, size=(5000, 3))
    values = np.linalg.norm(points, axis=1) - 0.6
    path = tmp_path_factory.mktemp("models") / "large.vif"
    vi.interpolate(points, values).save(str(path))
    return str(path)


def write_points(path, points):
    """An .xyz file of points, every coordinate exactly."""
    with open(path, "w") as out:
        for p in points:
            out.write("%r %r %r\n" % (float(p[0]), float(p[1]), float(p[2])))
    return str(path)


def read_columns(text):
    """varimp's numeric output as an array of rows."""
    return np.array([[float(x) for x in line.split()] for line in text.splitlines() if line.strip()])
