#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The Variational_implicit_3 developers.
"""varimp against scipy's RBFInterpolator(kernel='cubic', degree=1), in one run.

For each N it writes the same constraint file (points in a shell of radius 1 +- 5% around the unit
sphere, value = signed distance to the sphere; seeded, so every run uses the same files) and a query
file of random points in the box, then times
  * `varimp interpolate C.xyzv -o M.vif --threads T --quiet`: wall clock of the whole process
    (start-up, reading the file, validation, the solve with refinement, writing the .vif);
  * scipy's RBFInterpolator construction, timed inside Python (file reading and interpreter start-up
    excluded: that favours scipy);
  * `varimp eval M.vif Q.xyz --threads T`: wall clock of the process (reading the model and the points,
    evaluation, printing every value with 17 digits) against scipy's __call__ on the same points
    (timed inside Python, reading excluded);
and prints a table of times and ratios (scipy / varimp: > 1 means varimp is faster), plus the largest
difference between the two interpolants' values at the query points.

    /usr/bin/python3 compare_interpolation.py --varimp BUILD/src/varimp/varimp [--sizes 1000 2000 4000 8000]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def write_constraints(path, n, seed):
    rng = np.random.default_rng(seed)
    d = rng.standard_normal((n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    r = 1.0 + rng.uniform(-0.05, 0.05, n)
    p = d * r[:, None]
    np.savetxt(path, np.column_stack([p, r - 1.0]), fmt="%.17g")


def write_query(path, n, seed):
    rng = np.random.default_rng(seed)
    np.savetxt(path, rng.uniform(-1.1, 1.1, (n, 3)), fmt="%.17g")


def wall(cmd, stdout=subprocess.DEVNULL):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=stdout)
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--varimp", required=True, help="the varimp executable")
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000, 4000, 8000])
    ap.add_argument("--eval-points", type=int, default=100000)
    ap.add_argument("--threads", type=int, default=2, help="varimp --threads (scipy uses OpenBLAS's default)")
    ap.add_argument("--repeat", type=int, default=1, help="runs per measurement; the fastest is kept")
    ap.add_argument("--workdir", help="where the files go (default: a temporary directory)")
    ap.add_argument("--json", help="also write the results here")
    args = ap.parse_args()

    work = args.workdir or tempfile.mkdtemp(prefix="varimp_compare_")
    os.makedirs(work, exist_ok=True)
    query = os.path.join(work, "query.xyz")
    write_query(query, args.eval_points, 99)
    scipy_script = os.path.join(HERE, "scipy_rbf.py")
    env_note = {k: os.environ[k] for k in sorted(os.environ) if k.startswith(("OPENBLAS_", "OMP_"))}
    print(f"# {os.uname().nodename}, {os.cpu_count()} CPUs; environment {env_note}; files in {work}", flush=True)

    rows = []
    for n in args.sizes:
        cfile = os.path.join(work, f"sphere_{n}.xyzv")
        model = os.path.join(work, f"sphere_{n}.vif")
        vout = os.path.join(work, f"varimp_{n}.txt")
        sout = os.path.join(work, f"scipy_{n}.txt")
        write_constraints(cfile, n, 1000 + n)
        v_solve = min(wall([args.varimp, "interpolate", cfile, "-o", model, "--threads", str(args.threads), "--quiet"])
                      for _ in range(args.repeat))
        v_eval = float("inf")
        for _ in range(args.repeat):
            with open(vout, "w") as f:
                v_eval = min(v_eval, wall([args.varimp, "eval", model, query, "--threads", str(args.threads)], stdout=f))
        s_build, s_eval = float("inf"), float("inf")
        for _ in range(args.repeat):
            res = subprocess.run([sys.executable, scipy_script, cfile, "--query", query, "--values-out", sout],
                                 check=True, capture_output=True, text=True)
            s = json.loads(res.stdout)
            s_build, s_eval = min(s_build, s["build_seconds"]), min(s_eval, s["eval_seconds"])
        diff = float(np.max(np.abs(np.loadtxt(vout) - np.loadtxt(sout))))
        row = dict(N=n, varimp_interpolate_s=v_solve, scipy_build_s=s_build, solve_ratio=s_build / v_solve,
                   varimp_eval_s=v_eval, scipy_eval_s=s_eval, eval_ratio=s_eval / v_eval,
                   eval_points=args.eval_points, max_value_difference=diff)
        rows.append(row)
        print(json.dumps(row), flush=True)

    print()
    print(f"| N | varimp interpolate (s) | scipy build (s) | scipy/varimp | varimp eval {args.eval_points} pts (s) "
          "| scipy eval (s) | scipy/varimp | max abs f_varimp - f_scipy |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['N']} | {r['varimp_interpolate_s']:.3f} | {r['scipy_build_s']:.3f} | {r['solve_ratio']:.2f}x "
              f"| {r['varimp_eval_s']:.3f} | {r['scipy_eval_s']:.3f} | {r['eval_ratio']:.1f}x | {r['max_value_difference']:.1e} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
