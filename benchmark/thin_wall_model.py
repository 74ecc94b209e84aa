#!/usr/bin/env python3
# Copyright (c) 2026 The Variational_implicit_3 developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""How much of a thin wall an r^3 interpolant keeps between its constraints.

A model of a wall thinner than the constraints' spacing: a flat slab |z| <= t/2, constrained on a
square grid of columns s apart over [-1, 1]^2, solved densely (r^3 kernel plus a linear
polynomial, as the package's interpolant). At each column f is negative inside the slab; the
question is how much of that dip is left midway between four columns (x = y = s/2), where no
constraint holds it. Two kinds of constraints per column:

  offsets  the package's: value 0 on both sheets, the exact signed distance -t/2 at the midplane
           and +delta at delta outside each sheet (5 points a column);
  hermite  value 0 and the unit normal as gradient on both sheets (Hermite-Birkhoff interpolation
           with the same kernel: 2 points of 4 unknowns a column);
  pairs    (--pairs F ...) value 0 on both sheets and -e, +e at e = F t inside and outside each
           sheet: a difference quotient of the normal with value constraints only (6 points a
           column). Printed with the 2-norm condition number of its system, which grows as e
           shrinks: the package's dense Cholesky breaks down where it nears 1e16.

Prints, for each thickness, f at a column and midway between columns on the midplane, their ratio
(1: the wall is kept whole; <= 0: it has a hole there), and f between columns on the top sheet (the
sheet's displacement, to first order). Needs numpy only; a few seconds a line at the default s.
"""
import argparse
import numpy as np


def kernel_parts(d):
    """r^3, its gradient and its Hessian at the differences d (..., 3)."""
    r = np.linalg.norm(d, axis=-1)
    safe = np.where(r > 0, r, 1.0)
    hessian = 3 * (r[..., None, None] * np.eye(3) + d[..., :, None] * d[..., None, :] / safe[..., None, None])
    hessian[r == 0] = 0
    return r ** 3, 3 * r[..., None] * d, hessian


def solve_offsets(points, values, condition=None):
    n = len(points)
    a = kernel_parts(points[:, None, :] - points[None, :, :])[0]
    q = np.hstack([np.ones((n, 1)), points])
    m = np.block([[a, q], [q.T, np.zeros((4, 4))]])
    if condition is not None:
        condition.append(np.linalg.cond(m))
    x = np.linalg.solve(m, np.concatenate([values, np.zeros(4)]))
    return lambda y: kernel_parts(y[:, None, :] - points[None, :, :])[0] @ x[:n] + x[n] + y @ x[n + 1:]


def column_points(columns, layers):
    """Points and values of `layers` (height, value) at every column."""
    pts = np.array([(x, y, z) for x, y in columns for z, _ in layers])
    vals = np.array([v for _ in columns for _, v in layers])
    return pts, vals


def solve_hermite(points, values, normals):
    # f(y) = sum a_j phi(y - p_j) - sum b_j . grad phi(y - p_j) + linear; value and gradient
    # functionals at every point give a symmetric system.
    n = len(points)
    v, g, h = kernel_parts(points[:, None, :] - points[None, :, :])
    a = np.zeros((4 * n, 4 * n))
    a[:n, :n] = v
    a[:n, n:] = -g.reshape(n, 3 * n)
    a[n:, :n] = g.transpose(0, 2, 1).reshape(3 * n, n)
    a[n:, n:] = -h.transpose(0, 2, 1, 3).reshape(3 * n, 3 * n)
    q = np.zeros((4 * n, 4))
    q[:n, 0] = 1
    q[:n, 1:] = points
    for k in range(3):
        q[n + 3 * np.arange(n) + k, 1 + k] = 1
    m = np.block([[a, q], [q.T, np.zeros((4, 4))]])
    x = np.linalg.solve(m, np.concatenate([values, normals.reshape(-1), np.zeros(4)]))
    alpha, beta, c = x[:n], x[n:4 * n].reshape(n, 3), x[4 * n:]

    def f(y):
        vy, gy, _ = kernel_parts(y[:, None, :] - points[None, :, :])
        return vy @ alpha - np.einsum('ijk,jk->i', gy, beta) + c[0] + y @ c[1:]
    return f


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--spacing', type=float, default=0.1, help='columns apart (default 0.1: 21 x 21 columns)')
    ap.add_argument('--delta', type=float, default=0.01, help='outer offset of the offsets kind')
    ap.add_argument('--ratios', type=float, nargs='+', default=[1, 0.5, 0.35, 0.2, 0.15, 0.1, 0.05],
                    help='thicknesses as fractions of the spacing')
    ap.add_argument('--pairs', type=float, nargs='*', default=[],
                    help='also the pairs kind, at these fractions of the thickness (e.g. 0.25 0.125 0.03125)')
    args = ap.parse_args()
    s = args.spacing
    grid = np.arange(-1, 1 + 1e-9, s)
    columns = np.array([(x, y) for x in grid for y in grid])
    kinds = ['offsets'] + [f'pairs at {fr:g} t' for fr in args.pairs] + ['hermite']
    header = ['t / s']
    for k in kinds:
        header += [f'{k}: f at a column', 'between columns', 'kept', 'top sheet between']
        if k.startswith('pairs'):
            header.append('condition')
    print('| ' + ' | '.join(header) + ' |')
    print('|' + '---|' * len(header))
    for ratio in args.ratios:
        t = ratio * s
        probes = np.array([[0, 0, 0], [s / 2, s / 2, 0], [s / 2, s / 2, t / 2]])
        rows = []
        layers = [(t / 2, 0.0), (-t / 2, 0.0), (0, -t / 2), (t / 2 + args.delta, args.delta), (-t / 2 - args.delta, args.delta)]
        rows.append((solve_offsets(*column_points(columns, layers))(probes), None))
        for fr in args.pairs:
            e = fr * t
            layers = [(t / 2, 0.0), (-t / 2, 0.0), (t / 2 - e, -e), (-t / 2 + e, -e), (t / 2 + e, e), (-t / 2 - e, e)]
            condition = []
            rows.append((solve_offsets(*column_points(columns, layers), condition)(probes), condition[0]))
        pts = np.array([(x, y, z) for x, y in columns for z in (t / 2, -t / 2)])
        normals = np.array([(0, 0, sz) for _ in columns for sz in (1.0, -1.0)])
        rows.append((solve_hermite(pts, np.zeros(len(pts)), normals)(probes), None))
        cells = [f'{ratio:g}']
        for f, condition in rows:
            cells += [f'{f[0]:.2e}', f'{f[1]:.2e}', f'{f[1] / f[0]:.2f}', f'{f[2]:.1e}']
            if condition is not None:
                cells.append(f'{condition:.1e}')
        print('| ' + ' | '.join(cells) + ' |', flush=True)


if __name__ == '__main__':
    main()
