#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The Variational_implicit_3 developers.
"""Peer timing: scipy.interpolate.RBFInterpolator(kernel='cubic', degree=1) on a constraint file.

Reads rows "x y z value", times the interpolator's construction (kernel matrix assembly and the LU
solve of the full (N+4)x(N+4) system by LAPACK dgesv, on whatever BLAS numpy/scipy load) and its
evaluation (__call__) on a query file (rows "x y z") or on N random points in the constraints'
bounding box. Prints one JSON object. File reading is timed separately and not included in
build_seconds / eval_seconds.

Run it under the interpreter that has Debian's python3-scipy, e.g.
    /usr/bin/python3 scipy_rbf.py CONSTRAINTS.xyzv --query QUERY.xyz
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import scipy
from scipy.interpolate import RBFInterpolator


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("constraints", help='file of rows "x y z value"')
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--query", help='file of rows "x y z" to evaluate at')
    g.add_argument("--random", type=int, default=0, help="evaluate at this many random points in the box")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--values-out", help="write the evaluated values here, one per line")
    ap.add_argument("--residual", action="store_true",
                    help="also report max |f(x_i) - value_i| over the constraints (not timed)")
    args = ap.parse_args()

    t = time.perf_counter()
    data = np.loadtxt(args.constraints, ndmin=2)
    if data.shape[1] != 4:
        sys.exit(f"{args.constraints}: expected 4 columns, got {data.shape[1]}")
    points, values = np.ascontiguousarray(data[:, :3]), np.ascontiguousarray(data[:, 3])
    query = None
    if args.query:
        query = np.ascontiguousarray(np.loadtxt(args.query, ndmin=2)[:, :3])
    elif args.random > 0:
        rng = np.random.default_rng(args.seed)
        lo, hi = points.min(axis=0), points.max(axis=0)
        query = lo + (hi - lo) * rng.random((args.random, 3))
    load_seconds = time.perf_counter() - t

    t = time.perf_counter()
    interp = RBFInterpolator(points, values, kernel="cubic", degree=1)
    build_seconds = time.perf_counter() - t

    out = {
        "N": int(points.shape[0]),
        "build_seconds": build_seconds,
        "load_seconds": load_seconds,
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "env": {k: os.environ[k] for k in sorted(os.environ) if k.startswith(("OPENBLAS_", "OMP_"))},
    }
    if query is not None:
        t = time.perf_counter()
        f = interp(query)
        out["eval_seconds"] = time.perf_counter() - t
        out["eval_points"] = int(query.shape[0])
        if args.values_out:
            np.savetxt(args.values_out, f, fmt="%.17g")
    if args.residual:
        out["max_residual"] = float(np.max(np.abs(interp(points) - values)))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
