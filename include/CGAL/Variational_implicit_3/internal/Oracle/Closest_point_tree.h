// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The oracle part (internal/Oracle/): what Mesh_oracle_3 answers with — closest points
// (Closest_point_tree.h), fast winding numbers (Fast_winding_number.h) and the orientation of closed
// shells by their nesting (Part_nesting.h). It may use internal/ itself and the public soup and
// oracle-option headers, nothing of the interpolant or the fitting loop.
//
// Internal: a flat bounding-box hierarchy over triangles for closest-point queries in double precision
// (Ericson's closest point on a triangle; nearer child first; pruning by box distance). It answers the
// same question as CGAL::AABB_tree::closest_point_and_primitive, about 10-30x faster on random points
// (no per-query allocation, no filtered constructions); the oracle uses it for its distance queries.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CLOSEST_POINT_TREE_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CLOSEST_POINT_TREE_H

#include <CGAL/Variational_implicit_3/internal/median_split.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Closest point to p on triangle (a, b, c), written to out; returns the squared distance.
inline double closest_point_on_triangle(const double* p, const double* a, const double* b, const double* c, double* out)
{
  auto sub = [](const double* x, const double* y, double* r) { r[0] = x[0] - y[0]; r[1] = x[1] - y[1]; r[2] = x[2] - y[2]; };
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  double ab[3], ac[3], ap[3];
  sub(b, a, ab); sub(c, a, ac); sub(p, a, ap);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto finish = [&](double x, double y, double z) {
    out[0] = x; out[1] = y; out[2] = z;
    const double dx = p[0] - x, dy = p[1] - y, dz = p[2] - z;
    return dx * dx + dy * dy + dz * dz;
  };
  if(d1 <= 0 && d2 <= 0) return finish(a[0], a[1], a[2]);
  double bp[3];
  sub(p, b, bp);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if(d3 >= 0 && d4 <= d3) return finish(b[0], b[1], b[2]);
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return finish(a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]);
  }
  double cp[3];
  sub(p, c, cp);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if(d6 >= 0 && d5 <= d6) return finish(c[0], c[1], c[2]);
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return finish(a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]);
  }
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return finish(b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2]));
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return finish(a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w);
}

class Closest_point_tree
{
public:
  void build(const std::vector<std::array<double, 3>>& pts, const std::vector<std::array<std::size_t, 3>>& tris,
             std::size_t leaf_size = 8)
  {
    const std::size_t nt = tris.size();
    nodes_.clear(); xyz_.clear(); id_.clear(); pos_.clear();
    if(nt == 0) return;
    std::vector<std::array<double, 3>> centroid(nt);
    for(std::size_t t = 0; t < nt; ++t)
      for(int d = 0; d < 3; ++d) centroid[t][d] = (pts[tris[t][0]][d] + pts[tris[t][1]][d] + pts[tris[t][2]][d]) / 3.0;
    std::vector<std::size_t> order(nt);
    std::iota(order.begin(), order.end(), std::size_t(0));
    struct Job { std::uint32_t node; std::size_t begin, end; };
    std::vector<Job> jobs;
    nodes_.push_back(Node());
    jobs.push_back({0, 0, nt});
    while(!jobs.empty()) {
      const Job j = jobs.back();
      jobs.pop_back();
      Node nd;
      double blo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, bhi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for(std::size_t i = j.begin; i < j.end; ++i)
        for(int k = 0; k < 3; ++k)
          for(int d = 0; d < 3; ++d) {
            const double x = pts[tris[order[i]][k]][d];
            blo[d] = std::min(blo[d], x); bhi[d] = std::max(bhi[d], x);
          }
      for(int d = 0; d < 3; ++d) { nd.lo[d] = down(blo[d]); nd.hi[d] = up(bhi[d]); }
      if(j.end - j.begin <= leaf_size) {
        nd.first = static_cast<std::uint32_t>(j.begin);
        nd.count = static_cast<std::uint32_t>(j.end - j.begin);
        nodes_[j.node] = nd;
        continue;
      }
      const std::size_t mid = median_split(order, j.begin, j.end, centroid);
      nd.count = 0;
      nd.first = static_cast<std::uint32_t>(nodes_.size());
      nodes_[j.node] = nd;
      nodes_.push_back(Node());
      nodes_.push_back(Node());
      jobs.push_back({nd.first + 1, mid, j.end});
      jobs.push_back({nd.first, j.begin, mid});
    }
    xyz_.resize(9 * nt);
    id_.resize(nt);
    pos_.resize(nt);
    for(std::size_t i = 0; i < nt; ++i) {
      id_[i] = order[i];
      pos_[order[i]] = i;
      for(int k = 0; k < 3; ++k)
        for(int d = 0; d < 3; ++d) xyz_[9 * i + 3 * k + d] = pts[tris[order[i]][k]][d];
    }
  }

  /// Closest point to q (written to out) and its triangle index; returns the squared distance.
  /// `hint` (a triangle index, or -1) only speeds the search up (a close triangle gives an early
  /// bound): among triangles at the same distance the smallest index wins, so the answer does not
  /// depend on the hint or on the traversal order.
  double closest(const double* q, double* out, std::size_t& triangle, std::size_t hint = std::size_t(-1)) const
  {
    double best = HUGE_VAL;
    triangle = std::size_t(-1);
    out[0] = out[1] = out[2] = 0;
    if(nodes_.empty()) return best;
    if(hint < pos_.size()) {
      const double* t = &xyz_[9 * pos_[hint]];
      best = closest_point_on_triangle(q, t, t + 3, t + 6, out);
      triangle = hint;
    }
    std::uint32_t stack[128];
    double sdist[128];
    int top = 0;
    stack[top] = 0; sdist[top] = box_distance2(nodes_[0], q); ++top;
    double tmp[3];
    while(top > 0) {
      --top;
      if(sdist[top] > best) continue;
      const Node& nd = nodes_[stack[top]];
      if(nd.count) {
        for(std::size_t i = nd.first, e = nd.first + nd.count; i < e; ++i) {
          const double* t = &xyz_[9 * i];
          const double d2 = closest_point_on_triangle(q, t, t + 3, t + 6, tmp);
          if(d2 < best || (d2 == best && id_[i] < triangle)) {
            best = d2; out[0] = tmp[0]; out[1] = tmp[1]; out[2] = tmp[2]; triangle = id_[i];
          }
        }
        continue;
      }
      const std::uint32_t left = nd.first;
      const double dl = box_distance2(nodes_[left], q), dr = box_distance2(nodes_[left + 1], q);
      // push the farther first so that the nearer is visited first
      if(dl <= dr) {
        if(dr <= best) { stack[top] = left + 1; sdist[top] = dr; ++top; }
        if(dl <= best) { stack[top] = left; sdist[top] = dl; ++top; }
      } else {
        if(dl <= best) { stack[top] = left; sdist[top] = dl; ++top; }
        if(dr <= best) { stack[top] = left + 1; sdist[top] = dr; ++top; }
      }
    }
    return best;
  }

  std::size_t memory_bytes() const
  {
    return nodes_.capacity() * sizeof(Node) + xyz_.capacity() * sizeof(double) +
           (id_.capacity() + pos_.capacity()) * sizeof(std::size_t);
  }

private:
  // 32 bytes: boxes in float, rounded outward (a box distance is a lower bound, never more).
  struct Node
  {
    float lo[3], hi[3];
    std::uint32_t first = 0;  // leaf: first triangle; inner: left child (right = left + 1)
    std::uint32_t count = 0;  // leaf: triangle count; inner: 0
  };
  static double box_distance2(const Node& n, const double* q)
  {
    const double ex = std::max(std::max(double(n.lo[0]) - q[0], q[0] - double(n.hi[0])), 0.0);
    const double ey = std::max(std::max(double(n.lo[1]) - q[1], q[1] - double(n.hi[1])), 0.0);
    const double ez = std::max(std::max(double(n.lo[2]) - q[2], q[2] - double(n.hi[2])), 0.0);
    return (ex * ex + ey * ey + ez * ez) * (1.0 - 1e-12); // no rounding can make it exceed the truth
  }
  static float down(double x) { float f = static_cast<float>(x); return double(f) > x ? std::nextafter(f, -HUGE_VALF) : f; }
  static float up(double x) { float f = static_cast<float>(x); return double(f) < x ? std::nextafter(f, HUGE_VALF) : f; }
  std::vector<Node> nodes_;
  std::vector<double> xyz_;
  std::vector<std::size_t> id_;  // tree position -> triangle index
  std::vector<std::size_t> pos_; // triangle index -> tree position
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CLOSEST_POINT_TREE_H
