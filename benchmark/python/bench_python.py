#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python module against C++ on the same work, alternating A B A B in one session:

  evaluation: f(points) of 1e6 points from Python (conversions included) against the C++ batch
              evaluation of the same points on the same model (Variational_implicit_function_3::
              evaluate(), timed inside the module), both in this process, the far field built first;
  fit:        variational_implicit.fit(MESH) in this process against `varimp fit MESH -o ...` as a
              process of its own (reading, writing and start-up included there).

    python3 bench_python.py --varimp build/src/varimp/varimp MESH [MESH ...] [--runs 5] [--points 1000000]

Run with PYTHONPATH naming the built module (build/python). Prints one JSON line per mesh and test
with the median seconds of each side and the median of the pair-by-pair ratios (Python / C++)."""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import variational_implicit as vi


def median_ratio(pairs):
    return statistics.median(a / b for a, b in pairs)


def bench_evaluation(f, n, runs, seed=0):
    (centre, radius) = f.bounding_sphere
    rng = np.random.default_rng(seed)
    points = np.asarray(centre) + rng.uniform(-radius, radius, size=(n, 3)) / np.sqrt(3)
    f(points)  # builds the far field: both sides then evaluate through it
    pairs = []
    for _ in range(runs):
        start = time.perf_counter()
        f(points)
        python = time.perf_counter() - start
        pairs.append((python, vi._batch_evaluation_seconds(f, points)))
    return pairs


def bench_fit(mesh, varimp, runs, tolerance):
    pairs = []
    with tempfile.TemporaryDirectory() as tmp:
        model = os.path.join(tmp, "model.vif")
        for _ in range(runs):
            start = time.perf_counter()
            vi.fit(mesh, tolerance=tolerance)
            python = time.perf_counter() - start
            start = time.perf_counter()
            subprocess.run([varimp, "fit", mesh, "-o", model, "--tolerance", str(tolerance), "--quiet"], check=True)
            pairs.append((python, time.perf_counter() - start))
    return pairs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--varimp", required=True, help="the varimp executable of the same build")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--points", type=int, default=1000000)
    parser.add_argument("--tolerance", type=float, default=1e-3)
    parser.add_argument("--skip-fit", action="store_true", help="fit once for the model, time evaluation only")
    args = parser.parse_args()
    for mesh in args.meshes:
        name = os.path.splitext(os.path.basename(mesh))[0]
        f, report = vi.fit(mesh, tolerance=args.tolerance)
        pairs = bench_evaluation(f, args.points, args.runs)
        print(json.dumps({"mesh": name, "test": "evaluation", "points": args.points, "centers": report["centers"],
                          "python_seconds": statistics.median(p for p, _ in pairs),
                          "cpp_seconds": statistics.median(c for _, c in pairs), "ratio": median_ratio(pairs)}),
              flush=True)
        if args.skip_fit:
            continue
        pairs = bench_fit(mesh, args.varimp, args.runs, args.tolerance)
        print(json.dumps({"mesh": name, "test": "fit", "tolerance": args.tolerance,
                          "python_seconds": statistics.median(p for p, _ in pairs),
                          "varimp_seconds": statistics.median(c for _, c in pairs), "ratio": median_ratio(pairs)}),
              flush=True)


if __name__ == "__main__":
    main()
