// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A zero set as a triangle mesh without a mesher: the zero set of f extracted on a grid that is
// refined only where the zero set can pass, by marching tetrahedra.
//
// - A cube around the domain ball is cut into `coarse` cells a side and f is evaluated at every node;
//   cells that may hold a zero are split in eight, level by level, down to about `cell` (or coarser,
//   if the finest level would exceed `max_cells`). A cell may hold a zero if its corners differ in
//   sign or the smallest |f| at a corner is within L * (the cell's diagonal) of zero, L a local slope
//   bound. No useful bound on |grad f| follows from an r^3 sum's weights (they cancel by seven orders
//   of magnitude in fitted models), so L is measured: `slope_safety` times the steepest difference
//   quotient along the edges of the coarse cell's neighbourhood and of the cell itself, and at least
//   `slope_safety` (f follows a signed distance, whose slope is 1).
// - Whatever the slope bound misses, the closure repairs: a finest cell whose face has corners of
//   both signs has a zero on that face, so the cell across it joins the mesh (its corners evaluated),
//   until no face is left open. The mesh is then closed wherever the zero set stays inside the ball.
// - Kuhn's six tetrahedra per cell, all around the same diagonal, so that neighbouring cells cut
//   their common faces alike; a vertex on every tetrahedron edge whose ends differ in sign (zero
//   counts as positive), shared by every tetrahedron around that edge. The result is a 2-manifold
//   whose Euler characteristic is the zero set's (where its features are larger than the cells).
// - Each vertex is moved onto the zero set by regula falsi (Illinois) inside its edge, all vertices
//   of a step in one batch.
//
// All evaluations go through `values(points)`, one batch per level, closure round and vertex step,
// so that the caller can use the far field and both cores.
//
// Not yet the fit's check (benchmark/README.md, "A grid check in place of Surface_mesher"): at
// cells of four times the tolerance it checks a fitted model in a third to a fifth of a Surface_mesher
// check's time, but lets through handles thinner than its cells that Surface_mesher then meshes
// (cheburashka); at twice the tolerance it costs more than the mesher. The fit's topology check
// counts on the mesh check's own mesh (Surface_mesher's) for the same reason.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_GRID_MESH_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_GRID_MESH_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

struct Grid_mesh_options
{
  std::array<double, 3> centre{{0, 0, 0}};  ///< the domain ball (the meshers' bounding sphere)
  double radius = 0.55;
  std::size_t coarse = 64;             ///< cells along the side of the ball's cube at the first level
  double cell = 4e-3;                  ///< wanted size of the finest cells (the nearest coarse size / 2^k)
  std::size_t max_cells = 1500000;     ///< finest cells allowed before refinement stops a level early
  double slope_safety = 2;             ///< factor on the measured slopes (see the header comment)
  double precision = 1e-4;             ///< vertices stop moving once this close to the zero set (estimated)
  int vertex_steps = 12;               ///< regula falsi steps per vertex at most
};

struct Grid_mesh
{
  std::vector<std::array<double, 3>> points;            ///< on the zero set (to the steps' precision)
  std::vector<std::array<std::size_t, 3>> triangles;    ///< oriented towards f > 0
  double cell = 0;                  ///< size of the finest cells reached
  std::size_t evaluations = 0;      ///< values asked of `values`
  std::size_t closure_cells = 0;    ///< cells the slope bound missed and the closure added
  bool open = false;                ///< the zero set reached the cube's boundary: the mesh has a rim there
  std::vector<std::size_t> kept_cells;  ///< cells that may hold a zero, level by level
};

/// The zero set of f as a triangle mesh (see the header comment). `values(points)` returns f at
/// every point of a `std::vector<std::array<double, 3>>` as a `std::vector<double>`.
template <class BatchValues>
Grid_mesh grid_zero_set_mesh(const BatchValues& values, const Grid_mesh_options& o)
{
  typedef std::array<double, 3> P;
  typedef std::uint64_t Key;
  Grid_mesh out;

  const double side = 2 * o.radius;
  const double coarse_h = side / double(o.coarse);
  int levels = 0;
  while(coarse_h / double(1 << levels) > 1.5 * o.cell && levels < 10) ++levels;  // the nearest power of two
  const std::int64_t S = std::int64_t(o.coarse) << levels;  // finest cells along a side
  const P lo{{o.centre[0] - o.radius, o.centre[1] - o.radius, o.centre[2] - o.radius}};
  const double fine_h = side / double(S);

  auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) { return Key((x * (S + 1) + y) * (S + 1) + z); };
  auto point = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    return P{{lo[0] + fine_h * double(x), lo[1] + fine_h * double(y), lo[2] + fine_h * double(z)}};
  };
  std::unordered_map<Key, double> at;  // f at the nodes evaluated so far (finest-grid coordinates)
  auto batch = [&](const std::vector<P>& points) {
    out.evaluations += points.size();
    return values(points);
  };
  // Evaluates the nodes of `cells` (corner in finest coordinates, step = the cells' size) not yet known.
  auto evaluate_corners = [&](const std::vector<std::array<std::int64_t, 3>>& cells, std::int64_t step) {
    std::vector<Key> keys;
    std::vector<P> points;
    for(const auto& c : cells)
      for(int b = 0; b < 8; ++b) {
        const std::int64_t x = c[0] + ((b & 1) ? step : 0), y = c[1] + ((b & 2) ? step : 0), z = c[2] + ((b & 4) ? step : 0);
        const Key k = key(x, y, z);
        if(at.emplace(k, 0.0).second) {
          keys.push_back(k);
          points.push_back(point(x, y, z));
        }
      }
    const std::vector<double> v = batch(points);
    for(std::size_t i = 0; i < keys.size(); ++i) at[keys[i]] = v[i];
  };
  auto corners = [&](const std::array<std::int64_t, 3>& c, std::int64_t step) {
    std::array<double, 8> v;
    for(int b = 0; b < 8; ++b)
      v[b] = at.at(key(c[0] + ((b & 1) ? step : 0), c[1] + ((b & 2) ? step : 0), c[2] + ((b & 4) ? step : 0)));
    return v;
  };
  auto steepest = [](const std::array<double, 8>& v, double h) {  // over the cell's 12 edges
    double s = 0;
    for(int b = 0; b < 8; ++b)
      for(int axis = 0; axis < 3; ++axis)
        if(!(b & (1 << axis))) s = (std::max)(s, std::abs(v[b | (1 << axis)] - v[b]) / h);
    return s;
  };
  auto crosses = [](const std::array<double, 8>& v) {
    const bool neg = v[0] < 0;
    for(int b = 1; b < 8; ++b)
      if((v[b] < 0) != neg) return true;
    return false;
  };
  auto meets_ball = [&](const std::array<std::int64_t, 3>& c, std::int64_t step) {
    double d2 = 0;
    for(int a = 0; a < 3; ++a) {
      const double l = lo[a] + fine_h * double(c[a]), h = l + fine_h * double(step);
      const double q = (std::max)({l - o.centre[a], 0.0, o.centre[a] - h});
      d2 += q * q;
    }
    return d2 <= o.radius * o.radius;
  };

  // The coarse level: every cell meeting the ball, and its slope.
  const std::int64_t n0 = std::int64_t(o.coarse), step0 = std::int64_t(1) << levels;
  std::vector<std::array<std::int64_t, 3>> cells;
  for(std::int64_t i = 0; i < n0; ++i)
    for(std::int64_t j = 0; j < n0; ++j)
      for(std::int64_t k = 0; k < n0; ++k) {
        const std::array<std::int64_t, 3> c{{i * step0, j * step0, k * step0}};
        if(meets_ball(c, step0)) cells.push_back(c);
      }
  evaluate_corners(cells, step0);
  std::unordered_map<Key, double> coarse_slope;  // by the cell's corner key
  for(const auto& c : cells) coarse_slope[key(c[0], c[1], c[2])] = steepest(corners(c, step0), coarse_h);
  auto slope_near = [&](const std::array<std::int64_t, 3>& c) {  // the coarse neighbourhood of a cell
    std::int64_t a[3];
    for(int d = 0; d < 3; ++d) a[d] = (c[d] / step0) * step0;
    double s = 1;
    for(std::int64_t dx = -1; dx <= 1; ++dx)
      for(std::int64_t dy = -1; dy <= 1; ++dy)
        for(std::int64_t dz = -1; dz <= 1; ++dz) {
          const std::int64_t x = a[0] + dx * step0, y = a[1] + dy * step0, z = a[2] + dz * step0;
          if(x < 0 || y < 0 || z < 0 || x >= S || y >= S || z >= S) continue;
          const auto it = coarse_slope.find(key(x, y, z));
          if(it != coarse_slope.end()) s = (std::max)(s, it->second);
        }
    return s;
  };
  auto may_hold_zero = [&](const std::array<std::int64_t, 3>& c, std::int64_t step) {
    const std::array<double, 8> v = corners(c, step);
    if(crosses(v)) return true;
    double smallest = std::abs(v[0]);
    for(double x : v) smallest = (std::min)(smallest, std::abs(x));
    const double h = fine_h * double(step);
    const double slope = o.slope_safety * (std::max)(slope_near(c), steepest(v, h));
    // A zero in the cell lies within half its diagonal of some corner.
    return smallest <= slope * h * std::sqrt(0.75);
  };

  // Refinement, level by level.
  std::int64_t step = step0;
  for(int level = 0;; ++level) {
    std::vector<std::array<std::int64_t, 3>> kept;
    for(const auto& c : cells)
      if(may_hold_zero(c, step)) kept.push_back(c);
    cells.swap(kept);
    out.kept_cells.push_back(cells.size());
    const int left = levels - level;
    // A surface's cells grow fourfold a level: stop where the finest level would be too many.
    if(left == 0 || double(cells.size()) * std::pow(4.0, left) > double(o.max_cells)) break;
    const std::int64_t half = step / 2;
    std::vector<std::array<std::int64_t, 3>> children;
    children.reserve(8 * cells.size());
    for(const auto& c : cells)
      for(int b = 0; b < 8; ++b)
        children.push_back({{c[0] + ((b & 1) ? half : 0), c[1] + ((b & 2) ? half : 0), c[2] + ((b & 4) ? half : 0)}});
    evaluate_corners(children, half);
    cells.swap(children);
    step = half;
  }
  out.cell = fine_h * double(step);

  // The crossing cells, closed over faces with corners of both signs.
  auto cell_key = [&](const std::array<std::int64_t, 3>& c) { return key(c[0], c[1], c[2]); };
  std::vector<std::array<std::int64_t, 3>> crossing;
  std::unordered_set<Key> in_mesh;
  for(const auto& c : cells)
    if(crosses(corners(c, step)) && in_mesh.insert(cell_key(c)).second) crossing.push_back(c);
  static const int face_corners[6][4] = {{0, 2, 4, 6}, {1, 3, 5, 7}, {0, 1, 4, 5}, {2, 3, 6, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}};
  std::vector<std::array<std::int64_t, 3>> frontier = crossing;
  while(!frontier.empty()) {
    std::vector<std::array<std::int64_t, 3>> added;
    for(const auto& c : frontier) {
      const std::array<double, 8> v = corners(c, step);
      for(int f = 0; f < 6; ++f) {
        bool neg = false, pos = false;
        for(int i = 0; i < 4; ++i) (v[face_corners[f][i]] < 0 ? neg : pos) = true;
        if(!(neg && pos)) continue;
        std::array<std::int64_t, 3> n = c;
        n[f / 2] += (f % 2 ? step : -step);
        if(n[f / 2] < 0 || n[f / 2] >= S) { out.open = true; continue; }
        if(in_mesh.insert(cell_key(n)).second) added.push_back(n);
      }
    }
    evaluate_corners(added, step);
    out.closure_cells += added.size();
    crossing.insert(crossing.end(), added.begin(), added.end());
    frontier.swap(added);
  }

  // Marching tetrahedra: Kuhn's six around the diagonal 0-7 (corner bits: 1 x, 2 y, 4 z).
  static const int tets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  struct Edge_hash
  {
    std::size_t operator()(const std::pair<Key, Key>& e) const { return std::hash<Key>()(e.first * 0x9E3779B97F4A7C15ull ^ e.second); }
  };
  std::unordered_map<std::pair<Key, Key>, std::size_t, Edge_hash> vertex_of;
  std::vector<std::array<std::int64_t, 3>> neg_end, pos_end;  // each vertex's edge, finest coordinates
  auto vertex = [&](const std::array<std::int64_t, 3>& a, const std::array<std::int64_t, 3>& b) {  // a negative, b not
    const Key ka = key(a[0], a[1], a[2]), kb = key(b[0], b[1], b[2]);
    const auto ins = vertex_of.emplace(std::make_pair((std::min)(ka, kb), (std::max)(ka, kb)), neg_end.size());
    if(ins.second) {
      neg_end.push_back(a);
      pos_end.push_back(b);
    }
    return ins.first->second;
  };
  for(const auto& c : crossing) {
    const std::array<double, 8> v = corners(c, step);
    std::array<std::array<std::int64_t, 3>, 8> q;
    for(int b = 0; b < 8; ++b) q[b] = {{c[0] + ((b & 1) ? step : 0), c[1] + ((b & 2) ? step : 0), c[2] + ((b & 4) ? step : 0)}};
    for(const auto& t : tets) {
      int neg[4], pos[4], nn = 0, np = 0;
      for(int i = 0; i < 4; ++i) (v[t[i]] < 0 ? neg[nn++] : pos[np++]) = t[i];
      if(nn == 0 || np == 0) continue;
      // Triangles on the edges' midpoints, turned so that they face the positive corners: the
      // midpoints' geometry decides, exactly (coordinates are small integers and their halves).
      auto add = [&](std::size_t e0, std::size_t e1, std::size_t e2) {
        auto mid = [&](std::size_t e, int d) { return double(neg_end[e][d] + pos_end[e][d]); };
        double u[3], w[3], n[3], to_pos[3];
        for(int d = 0; d < 3; ++d) {
          u[d] = mid(e1, d) - mid(e0, d);
          w[d] = mid(e2, d) - mid(e0, d);
        }
        n[0] = u[1] * w[2] - u[2] * w[1];
        n[1] = u[2] * w[0] - u[0] * w[2];
        n[2] = u[0] * w[1] - u[1] * w[0];
        for(int d = 0; d < 3; ++d) {
          double sp = 0, sn = 0;
          for(int i = 0; i < np; ++i) sp += double(q[pos[i]][d]);
          for(int i = 0; i < nn; ++i) sn += double(q[neg[i]][d]);
          to_pos[d] = sp / np - sn / nn;
        }
        if(n[0] * to_pos[0] + n[1] * to_pos[1] + n[2] * to_pos[2] < 0) std::swap(e1, e2);
        out.triangles.push_back({{e0, e1, e2}});
      };
      if(nn == 1 || np == 1) {
        const bool lone_neg = nn == 1;
        const int lone = lone_neg ? neg[0] : pos[0];
        const int* others = lone_neg ? pos : neg;
        std::size_t e[3];
        for(int i = 0; i < 3; ++i) e[i] = lone_neg ? vertex(q[lone], q[others[i]]) : vertex(q[others[i]], q[lone]);
        add(e[0], e[1], e[2]);
      } else {  // two and two: the quad n0-p0, n0-p1, n1-p1, n1-p0
        const std::size_t e00 = vertex(q[neg[0]], q[pos[0]]), e01 = vertex(q[neg[0]], q[pos[1]]),
                          e11 = vertex(q[neg[1]], q[pos[1]]), e10 = vertex(q[neg[1]], q[pos[0]]);
        add(e00, e01, e11);
        add(e00, e11, e10);
      }
    }
  }

  // The vertices onto the zero set: regula falsi in each edge, Illinois-style (a bracket end kept
  // twice has its value halved), one batch a step.
  const std::size_t V = neg_end.size();
  std::vector<P> a(V), b(V);
  std::vector<double> fa(V), fb(V);
  std::vector<int> kept(V, 0);  // which end was kept the last time: -1 a, +1 b
  for(std::size_t i = 0; i < V; ++i) {
    a[i] = point(neg_end[i][0], neg_end[i][1], neg_end[i][2]);
    b[i] = point(pos_end[i][0], pos_end[i][1], pos_end[i][2]);
    fa[i] = at.at(key(neg_end[i][0], neg_end[i][1], neg_end[i][2]));
    fb[i] = at.at(key(pos_end[i][0], pos_end[i][1], pos_end[i][2]));
  }
  auto interpolate = [&](std::size_t i) {
    const double t = fa[i] / (fa[i] - fb[i]);  // fa < 0 <= fb
    return P{{a[i][0] + t * (b[i][0] - a[i][0]), a[i][1] + t * (b[i][1] - a[i][1]), a[i][2] + t * (b[i][2] - a[i][2])}};
  };
  // A vertex is done when |f| over the secant's slope (its distance to the zero set along the edge,
  // estimated) is within the precision.
  std::vector<std::size_t> todo(V);
  for(std::size_t i = 0; i < V; ++i) todo[i] = i;
  for(int s = 0; s < o.vertex_steps && !todo.empty(); ++s) {
    std::vector<P> x(todo.size());
    for(std::size_t k = 0; k < todo.size(); ++k) x[k] = interpolate(todo[k]);
    const std::vector<double> fx = batch(x);
    std::vector<std::size_t> next;
    for(std::size_t k = 0; k < todo.size(); ++k) {
      const std::size_t i = todo[k];
      const double length = std::sqrt((b[i][0] - a[i][0]) * (b[i][0] - a[i][0]) + (b[i][1] - a[i][1]) * (b[i][1] - a[i][1]) +
                                      (b[i][2] - a[i][2]) * (b[i][2] - a[i][2]));
      const double slope = (fb[i] - fa[i]) / (std::max)(length, 1e-300);
      if(fx[k] < 0) {
        a[i] = x[k];
        fa[i] = fx[k];
        if(kept[i] == 1) fb[i] /= 2;
        kept[i] = 1;
      } else {
        b[i] = x[k];
        fb[i] = fx[k];
        if(kept[i] == -1) fa[i] /= 2;
        kept[i] = -1;
      }
      if(std::abs(fx[k]) > o.precision * slope) next.push_back(i);
    }
    todo.swap(next);
  }
  out.points.resize(V);
  for(std::size_t i = 0; i < V; ++i) out.points[i] = (fb[i] == 0) ? b[i] : interpolate(i);
  return out;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_GRID_MESH_H
