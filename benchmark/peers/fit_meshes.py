#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fit every mesh of a folder with `varimp fit`, mesh the result, judge it with `varimp compare`,
and print one Markdown table: centres, stop reason, time split, two-sided Hausdorff distance (as
percentages of the input's diagonal), Euler characteristic and components of input and output.
With --poisson and/or --openvdb the peers run on the same mesh in the same run, are judged by the
same `varimp compare`, and get a second table (time, Hausdorff, Euler, model size). With --baseline
another varimp (say, a build of main) fits each mesh with the same flags just before this one, and a
third table sets the two side by side: fit time without the mesh, centres, rounds, mesh checks,
Hausdorff both ways, Euler, and the ratio of fit times (this / baseline). With --floor BENCH_FLOOR
(build/benchmark/bench_floor) each fitted model's floor is timed after its fit, one fresh iterative
solve of its final constraints and one measurement of it, and the third table adds the floor and
fit time / floor.

    fit_meshes.py --varimp build/src/varimp/varimp --meshes DIR [--names spot.obj horse.ply ...]
                  [--tolerance 1e-3] [--out fit-results] [--threads 2] [--extra "--max-centers 8000"]
                  [--poisson build/benchmark/poisson_peer] [--openvdb [--resolution 512]]
                  [--baseline OTHER_VARIMP] [--floor build/benchmark/bench_floor]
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


def compare(varimp, ref, other, away=0.0):
    c, _ = run([varimp, "compare", ref, other] + (["--away-from-holes", str(away)] if away > 0 else []))
    return json.loads(c.stdout) if c.returncode == 0 else {}


def judged(cmp):
    """H in->out / out->in in % of the diagonal and Euler in / out, as table cells."""
    if not cmp:
        return "? | ? | ?"
    return (f"{100 * cmp['hausdorff_ref_to_other']:.3f} | {100 * cmp['hausdorff_other_to_ref']:.3f} "
            f"| {cmp['euler_ref']} / {cmp['euler_other']}")


def away(cmp):
    """H in->out / out->in away from the input's holes, as one cell ("closed" for an input without)."""
    if "hausdorff_ref_to_other_away_from_holes" not in cmp:
        return "?"
    if cmp.get("boundary_edges_ref", 0) == 0:
        return "closed"
    return (f"{100 * cmp['hausdorff_ref_to_other_away_from_holes']:.3f} / "
            f"{100 * cmp['hausdorff_other_to_ref_away_from_holes']:.3f}")


def fit_and_judge(a, varimp, path, stem):
    """`varimp fit --mesh` and `varimp compare` of one mesh: (report, comparison), or why it failed."""
    cmd = [varimp, "fit", path, "-o", stem + ".vif", "--report", stem + ".json", "--mesh", stem + ".off",
           "--tolerance", a.tolerance, "--threads", a.threads, "--quiet"] + shlex.split(a.extra)
    p, _ = run(cmd)
    if p.returncode != 0:
        return p.stderr.strip()[:120]
    return json.load(open(stem + ".json")), compare(a.varimp, path, stem + ".off", a.away_from_holes)


def fit_seconds(rep):
    """The fit's own time: the whole command less the meshing for --mesh."""
    return rep["seconds"]["total"] - rep["seconds"]["mesh"]


def floor_seconds(a, stem):
    """bench_floor's floor of the model fitted to one mesh (seconds), or None."""
    p, _ = run([a.floor, stem + ".vif", "--threads", a.threads])
    return json.loads(p.stdout)["floor_seconds"] if p.returncode == 0 else None


def side_by_side(result):
    """The cells of one side of the baseline table."""
    if isinstance(result, str):
        return "failed: " + result + " | | | | | |"
    rep, cmp = result
    pct = lambda k: f"{100 * cmp[k]:.3f}" if k in cmp else "?"
    return (f"{fit_seconds(rep):.1f} | {rep['centers']} | {len(rep['iterations'])} | {rep['mesh_checks']} "
            f"| {pct('hausdorff_ref_to_other')} | {pct('hausdorff_other_to_ref')} "
            f"| {cmp.get('euler_ref', '?')} / {cmp.get('euler_other', '?')}")


def peers(a, path, stem, centers):
    """Run the requested peers on one mesh; returns the cells of the peer table's row."""
    cells = []
    if a.poisson:
        p, wall = run([a.poisson, path, stem + ".poisson.off"])
        cells.append(f"{wall:.1f} | {judged(compare(a.varimp, path, stem + '.poisson.off'))}" if p.returncode == 0
                     else "failed | | |")
    if a.openvdb:
        here = os.path.dirname(os.path.abspath(__file__))
        p, _ = run(["/usr/bin/python3", os.path.join(here, "openvdb_peer.py"), path, stem + ".openvdb.off",
                    "--resolution", a.resolution])
        if p.returncode == 0:
            v = json.loads(p.stdout)
            ratio = v["memory_bytes"] / (32.0 * centers) if centers else float("nan")
            cells.append(f"{v['seconds']:.1f} | {judged(compare(a.varimp, path, stem + '.openvdb.off'))} "
                         f"| {v['memory_bytes'] / 1e6:.1f} | {ratio:.0f}x")
        else:
            cells.append("failed: " + p.stderr.strip()[:80] + " | | | | |")
    return " | ".join(cells)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--varimp", required=True)
    ap.add_argument("--meshes", required=True)
    ap.add_argument("--names", nargs="*", help="mesh file names (default: every .obj/.off/.ply/.stl)")
    ap.add_argument("--tolerance", default="1e-3")
    ap.add_argument("--threads", default="2")
    ap.add_argument("--out", default="fit-results")
    ap.add_argument("--extra", default="", help="more flags for varimp fit")
    ap.add_argument("--poisson", help="the poisson_peer program: run CGAL's Poisson reconstruction beside")
    ap.add_argument("--openvdb", action="store_true", help="run OpenVDB's level set beside (openvdb_peer.py)")
    ap.add_argument("--resolution", default="512", help="OpenVDB voxel = diagonal / this (default 512)")
    ap.add_argument("--baseline", help="another varimp to fit each mesh with the same flags, just before this one")
    ap.add_argument("--floor", help="the bench_floor program: time each fitted model's floor (solve + measurement)")
    ap.add_argument("--away-from-holes", type=float, default=0.01,
                    help="also judge our mesh without what lies within this fraction of the diagonal of the "
                         "input's holes (default 0.01; 0: off)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    names = a.names or sorted(f for f in os.listdir(a.meshes) if f.rsplit(".", 1)[-1] in ("obj", "off", "ply", "stl"))
    rows, peer_rows, baseline_rows = [], [], []
    for name in names:
        path = os.path.join(a.meshes, name)
        stem = os.path.join(a.out, name.rsplit(".", 1)[0])
        base = fit_and_judge(a, a.baseline, path, stem + ".baseline") if a.baseline else None
        ours = fit_and_judge(a, a.varimp, path, stem)
        if isinstance(ours, str):
            rows.append(f"| {name} | failed: {ours} |")
            print(rows[-1], file=sys.stderr)
            continue
        rep, cmp = ours
        s = rep["seconds"]
        pct = lambda k: f"{100 * cmp[k]:.3f}" if k in cmp else "?"
        rows.append(
            f"| {name} | {rep['input']['faces']} | {rep['centers']} | {rep['stop_reason']} | {100 * rep['max_error']:.3f} "
            f"| {s['oracle']:.1f} / {s['solve']:.1f} / {s['evaluate']:.1f} | {s['mesh']:.1f} | {s['total']:.1f} "
            f"| {pct('hausdorff_ref_to_other')} | {pct('hausdorff_other_to_ref')} "
            f"| {cmp.get('euler_ref', '?')} / {cmp.get('euler_other', '?')} "
            f"| {cmp.get('components_ref', '?')} / {cmp.get('components_other', '?')} | {cmp.get('closed_other', '?')} "
            f"| {away(cmp)} |")
        print(rows[-1], file=sys.stderr, flush=True)
        if a.baseline:
            cells = [side_by_side(x) for x in (base, ours)]
            ratio = (f"{fit_seconds(rep) / fit_seconds(base[0]):.2f}" if not isinstance(base, str) and fit_seconds(base[0]) > 0
                     else "?")
            tail = ""
            if a.floor:
                floor = floor_seconds(a, stem)
                tail = f" | {floor:.1f} | {fit_seconds(rep) / floor:.1f}" if floor else " | ? | ?"
            baseline_rows.append(f"| {name} | {cells[0]} | {cells[1]} | {ratio}{tail} |")
            print(baseline_rows[-1], file=sys.stderr, flush=True)
        if a.poisson or a.openvdb:
            peer_rows.append(f"| {name} | {s['total']:.1f} | {judged(cmp)} | {32 * rep['centers'] / 1e6:.2f} "
                             f"| {peers(a, path, stem, rep['centers'])} |")
            print(peer_rows[-1], file=sys.stderr, flush=True)
    print(f"tolerance {a.tolerance} of the diagonal, {a.threads} threads, extra flags: '{a.extra}'")
    print("| mesh | faces | centres | stop | fit max error % | oracle / solve / evaluate s | mesh s | total s "
          "| H in→out % | H out→in % | Euler in / out | components in / out | closed out "
          f"| H away from holes ({100 * a.away_from_holes:g}%) in→out / out→in % |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(r)
    if peer_rows:
        head = "| mesh | ours s | ours H in→out % | out→in % | Euler in / out | ours model MB (centres × 32 B) |"
        if a.poisson:
            head += " Poisson s | H in→out % | out→in % | Euler in / out |"
        if a.openvdb:
            head += (f" OpenVDB-{a.resolution} s | H in→out % | out→in % | Euler in / out | grid MB "
                     "| grid / ours |")
        print()
        print(head)
        print("|" + "---|" * (head.count("|") - 1))
        for r in peer_rows:
            print(r)
    if baseline_rows:
        one = "fit s | centres | rounds | checks | H in→out % | H out→in % | Euler in / out"
        print()
        head = f"| mesh | baseline: {one} | this: {one} | fit time this / baseline |"
        head += " floor s | fit / floor |" if a.floor else ""
        print(head)
        print("|" + "---|" * (head.count("|") - 1))
        for r in baseline_rows:
            print(r)


if __name__ == "__main__":
    main()
