"""Function objects: values equal to the C++ batch evaluation (through `varimp eval`) to the bit,
exact values, gradients, the model's data in user coordinates, .vif round trips, threads and
lifetimes."""
import gc
import threading

import numpy as np
import pytest

import shapes
import variational_implicit as vi
from conftest import read_columns, write_points


def test_values_equal_varimp_eval_to_the_bit(large_model, varimp, tmp_path):
    # Both batch sizes: 2,000 points sum directly; 1,000,000 earn the far field (built first).
    rng = np.random.default_rng(1)
    for n in (2000, 1000000):
        points = rng.uniform(-1.2, 1.2, size=(n, 3))
        f = vi.load(large_model)  # fresh, as the process of `varimp eval` starts
        values = f(points)
        assert values.shape == (n,) and values.dtype == np.float64
        expected = read_columns(varimp("eval", large_model, write_points(tmp_path / "p.xyz", points)))[:, 0]
        assert np.array_equal(values, expected), "largest difference %g" % np.max(np.abs(values - expected))
    # The far field is within its bound (1e-7 of the diagonal) of the direct sum, not equal to it.
    assert not np.array_equal(values[:1000], f.exact(points[:1000]))
    assert np.max(np.abs(values[:1000] - f.exact(points[:1000]))) <= 1e-7 * f.diagonal * 1.0001


def test_exact_and_gradient_equal_varimp_eval(large_model, varimp, tmp_path):
    points = np.random.default_rng(2).uniform(-1, 1, size=(500, 3))
    f = vi.load(large_model)
    path = write_points(tmp_path / "p.xyz", points)
    assert np.array_equal(f.exact(points), read_columns(varimp("eval", large_model, path, "--exact"))[:, 0])
    # With --gradient the tool sums value and gradient in one pass (other roundings of the value).
    assert np.array_equal(f.gradient(points), read_columns(varimp("eval", large_model, path, "--gradient"))[:, 1:4])


def test_one_point_and_shapes(sphere_fit):
    f, _ = sphere_fit
    centre = f([0.0, 0.0, 0.0])
    assert isinstance(centre, float) and centre < 0  # inside
    assert f(np.array([[3.0, 0, 0]]))[0] > 0
    assert f.gradient([1.0, 0, 0]).shape == (3,)
    assert f(np.zeros((0, 3))).shape == (0,)
    # Near the surface f approximates the signed distance to the input and its gradient the normal.
    near = np.array([[1.05, 0.0, 0.0], [0.0, -0.97, 0.0], [0.6, 0.6, 0.5]])
    v, t = shapes.icosphere(2)
    winding, inside, distance = vi.sign(v, t, near)
    assert np.all(np.abs(f(near) - np.where(inside, -distance, distance)) < 1e-2 * f.diagonal)
    g = f.gradient([1.0, 0.0, 0.0])
    assert g[0] > 0.9 and abs(np.linalg.norm(g) - 1) < 0.1
    # Float32 and lists convert; other shapes are refused.
    assert f(np.zeros((2, 3), dtype=np.float32)).shape == (2,)
    assert f([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]]).shape == (2,)
    for bad in (np.zeros((4, 2)), np.zeros(4), np.zeros((2, 3, 1))):
        with pytest.raises(ValueError, match=r"\(n, 3\)"):
            f(bad)


def test_model_data_reproduces_the_function(sphere_fit):
    f, report = sphere_fit
    c, w = f.centers, f.weights
    (a, b) = f.polynomial
    assert c.shape == (report["centers"], 3) and w.shape == (report["centers"],) == (f.number_of_centers,)
    points = np.random.default_rng(3).uniform(-1.5, 1.5, size=(50, 3))
    r = np.linalg.norm(points[:, None, :] - c[None, :, :], axis=2)
    by_hand = (w[None, :] * r ** 3).sum(axis=1) + points @ np.array(a) + b
    magnitude = (np.abs(w)[None, :] * r ** 3).sum(axis=1).max()  # what rounding is relative to
    assert np.max(np.abs(by_hand - f.exact(points))) < 1e-11 * magnitude
    with pytest.raises(ValueError):
        c[0, 0] = 1.0  # read-only
    assert np.shares_memory(f.centers, c)  # a view of the same data, computed once


def test_vif_round_trip(sphere_fit, tmp_path):
    f, _ = sphere_fit
    first, second = tmp_path / "a.vif", tmp_path / "b.vif"
    f.save(str(first))
    g = vi.load(str(first))
    g.save(str(second))
    assert first.read_bytes() == second.read_bytes()
    points = np.random.default_rng(4).uniform(-1, 1, size=(1000, 3))
    assert np.array_equal(f(points), g(points))
    assert g.tolerance == f.tolerance > 0 and g.bounding_sphere == f.bounding_sphere


def test_threads_share_one_function(large_model):
    f = vi.load(large_model)
    points = np.random.default_rng(5).uniform(-1, 1, size=(20000, 3))
    expected = f.exact(points)
    results, errors = [None] * 6, []

    def work(k):
        try:
            results[k] = f(points) if k % 2 else f.exact(points)
        except Exception as e:  # reported below: a thread's exception would otherwise be lost
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for r in results:  # batches this small sum directly: the same bits as exact()
        assert np.array_equal(r, expected)


def test_functions_outlive_their_arrays_and_views_outlive_functions():
    rng = np.random.default_rng(6)
    points = rng.uniform(-1, 1, size=(200, 3))
    values = np.linalg.norm(points, axis=1) - 0.5
    f = vi.interpolate(points, values)
    probe = points[:10].copy()
    expected = values[:10].copy()
    del points, values
    gc.collect()
    assert np.max(np.abs(f(probe) - expected)) < 1e-9
    centres = f.centers
    weights = f.weights
    del f
    gc.collect()
    assert centres.shape == (200, 3) and np.all(np.isfinite(centres)) and np.all(np.isfinite(weights))
    assert np.max(np.abs(centres)) <= 1.0  # still the data, not freed memory
