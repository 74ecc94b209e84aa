#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fit every mesh of a folder with `varimp fit`, mesh the result, judge it with `varimp compare`,
and print one Markdown table: centres, stop reason, time split, two-sided Hausdorff distance (as
percentages of the input's diagonal), Euler characteristic and components of input and output.

    fit_meshes.py --varimp build/src/varimp/varimp --meshes DIR [--names spot horse ...]
                  [--tolerance 1e-3] [--out fit-results] [--threads 2] [--extra "--max-centers 8000"]
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import time


def run(cmd):
    start = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p, time.monotonic() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--varimp", required=True)
    ap.add_argument("--meshes", required=True)
    ap.add_argument("--names", nargs="*", help="mesh file names (default: every .obj/.off/.ply/.stl)")
    ap.add_argument("--tolerance", default="1e-3")
    ap.add_argument("--threads", default="2")
    ap.add_argument("--out", default="fit-results")
    ap.add_argument("--extra", default="", help="more flags for varimp fit")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    names = a.names or sorted(f for f in os.listdir(a.meshes) if f.rsplit(".", 1)[-1] in ("obj", "off", "ply", "stl"))
    rows = []
    for name in names:
        path = os.path.join(a.meshes, name)
        stem = os.path.join(a.out, name.rsplit(".", 1)[0])
        cmd = [a.varimp, "fit", path, "-o", stem + ".vif", "--report", stem + ".json", "--mesh", stem + ".off",
               "--tolerance", a.tolerance, "--threads", a.threads, "--quiet"] + shlex.split(a.extra)
        p, wall = run(cmd)
        if p.returncode != 0:
            rows.append(f"| {name} | failed: {p.stderr.strip()[:120]} |")
            print(rows[-1], file=sys.stderr)
            continue
        rep = json.load(open(stem + ".json"))
        c, _ = run([a.varimp, "compare", path, stem + ".off"])
        cmp = json.loads(c.stdout) if c.returncode == 0 else {}
        s = rep["seconds"]
        pct = lambda k: f"{100 * cmp[k]:.3f}" if k in cmp else "?"
        rows.append(
            f"| {name} | {rep['input']['faces']} | {rep['centers']} | {rep['stop_reason']} | {100 * rep['max_error']:.3f} "
            f"| {s['oracle']:.1f} / {s['solve']:.1f} / {s['evaluate']:.1f} | {s['mesh']:.1f} | {s['total']:.1f} "
            f"| {pct('hausdorff_ref_to_other')} | {pct('hausdorff_other_to_ref')} "
            f"| {cmp.get('euler_ref', '?')} / {cmp.get('euler_other', '?')} "
            f"| {cmp.get('components_ref', '?')} / {cmp.get('components_other', '?')} | {cmp.get('closed_other', '?')} |")
        print(rows[-1], file=sys.stderr, flush=True)
    print(f"tolerance {a.tolerance} of the diagonal, {a.threads} threads, extra flags: '{a.extra}'")
    print("| mesh | faces | centres | stop | fit max error % | oracle / solve / evaluate s | mesh s | total s "
          "| H in→out % | H out→in % | Euler in / out | components in / out | closed out |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
