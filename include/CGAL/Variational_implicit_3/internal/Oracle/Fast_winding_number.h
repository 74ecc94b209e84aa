// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Internal: the generalized winding number of a triangle soup (Jacobson et al. 2013) evaluated
// hierarchically in the manner of Barill et al. 2018 ("Fast winding numbers for soups and clouds"):
// a bounding-volume hierarchy over the triangles, each node carrying the order-1 (dipole), order-2 and
// order-3 terms of the Taylor expansion of sum_t sign_t * area_t n_t . (x - q) / |x - q|^3 about its
// area-weighted centre (order 3 uses each triangle's exact second moment); a node whose centre is farther than beta * radius from the query is summed
// with its expansion, every other triangle exactly (Van Oosterom & Strackee solid angle).
// Two sets of signs are carried: +1 for every face ("raw", as the faces give it) and the oriented
// signs chosen by the oracle; one traversal can evaluate either or both.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FAST_WINDING_NUMBER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FAST_WINDING_NUMBER_H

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

/// Solid angle (steradians) of triangle (a, b, c) seen from q, positive when q is behind the
/// triangle (on the side opposite to (b - a) x (c - a)). Van Oosterom & Strackee 1983.
inline double triangle_solid_angle(const double* a, const double* b, const double* c, const double* q)
{
  const double ax = a[0] - q[0], ay = a[1] - q[1], az = a[2] - q[2];
  const double bx = b[0] - q[0], by = b[1] - q[1], bz = b[2] - q[2];
  const double cx = c[0] - q[0], cy = c[1] - q[1], cz = c[2] - q[2];
  const double la = std::sqrt(ax * ax + ay * ay + az * az);
  const double lb = std::sqrt(bx * bx + by * by + bz * bz);
  const double lc = std::sqrt(cx * cx + cy * cy + cz * cz);
  const double det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  const double den = la * lb * lc + (ax * bx + ay * by + az * bz) * lc + (ax * cx + ay * cy + az * cz) * lb +
                     (bx * cx + by * cy + bz * cz) * la;
  return 2.0 * std::atan2(det, den);
}

class Fast_winding_number
{
public:
  static constexpr double inv_4pi = 0.079577471545947667884441881686257181; // 1 / (4 pi)

  /// Which sums one traversal computes.
  enum Mode { RAW = 1, ORIENTED = 2, BOTH = 3 };

  Fast_winding_number() = default;

  /// Builds the hierarchy. `pts` are xyz triples, `sign` the oriented sign (+1/-1) per triangle;
  /// `beta` the far-field acceptance ratio (distance to node centre / node radius), `leaf_size` the
  /// largest number of triangles in a leaf.
  void build(const std::vector<std::array<double, 3>>& pts, const std::vector<std::array<std::size_t, 3>>& tris,
             const std::vector<signed char>& sign, double beta = 2.0, std::size_t leaf_size = 8)
  {
    beta_ = beta;
    const std::size_t nt = tris.size();
    nodes_.clear(); raw_.clear(); ori_.clear(); xyz_.clear(); sgn_.clear(); order_.clear();
    same_signs_ = std::all_of(sign.begin(), sign.end(), [](signed char s) { return s > 0; });
    if(nt == 0) return;
    std::vector<std::array<double, 3>> centroid(nt);
    std::vector<std::array<double, 3>> vecarea(nt);
    for(std::size_t t = 0; t < nt; ++t) {
      const auto &a = pts[tris[t][0]], &b = pts[tris[t][1]], &c = pts[tris[t][2]];
      for(int d = 0; d < 3; ++d) centroid[t][d] = (a[d] + b[d] + c[d]) / 3.0;
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      vecarea[t] = {0.5 * (u[1] * v[2] - u[2] * v[1]), 0.5 * (u[2] * v[0] - u[0] * v[2]), 0.5 * (u[0] * v[1] - u[1] * v[0])};
    }
    order_.resize(nt);
    std::iota(order_.begin(), order_.end(), std::size_t(0));
    nodes_.reserve(2 * (nt / std::max<std::size_t>(1, leaf_size / 2) + 1));
    // iterative top-down build: split on the longest axis of the centroid box at the median
    struct Job { std::uint32_t node; std::size_t begin, end; };
    std::vector<Job> jobs;
    nodes_.push_back(Node());
    jobs.push_back({0, 0, nt});
    while(!jobs.empty()) {
      const Job j = jobs.back();
      jobs.pop_back();
      Node& nd = nodes_[j.node];
      nd.first = static_cast<std::uint32_t>(j.begin);
      nd.count = static_cast<std::uint32_t>(j.end - j.begin);
      if(j.end - j.begin <= leaf_size) { nd.leaf = 1; continue; }
      const std::size_t mid = median_split(order_, j.begin, j.end, centroid);
      nd.leaf = 0;
      const std::uint32_t left = static_cast<std::uint32_t>(nodes_.size());
      nodes_[j.node].left = left;   // nd may dangle after push_back
      nodes_.push_back(Node());
      nodes_.push_back(Node());
      jobs.push_back({left + 1, mid, j.end});
      jobs.push_back({left, j.begin, mid});
    }
    // leaf triangle storage in tree order
    xyz_.resize(9 * nt);
    sgn_.resize(nt);
    for(std::size_t i = 0; i < nt; ++i) {
      const std::size_t t = order_[i];
      for(int k = 0; k < 3; ++k)
        for(int d = 0; d < 3; ++d) xyz_[9 * i + 3 * k + d] = pts[tris[t][k]][d];
      sgn_[i] = sign.empty() ? 1.0 : double(sign[t]);
    }
    // per node: centre, radius and moments (bottom-up would be cheaper; a node's range is contiguous)
    raw_.assign(nodes_.size(), Moments());
    ori_.assign(same_signs_ ? 0 : nodes_.size(), Moments());
    for(std::size_t n = 0; n < nodes_.size(); ++n) {
      Node& nd = nodes_[n];
      double area = 0, c[3] = {0, 0, 0};
      for(std::size_t i = nd.first; i < nd.first + nd.count; ++i) {
        const auto& N = vecarea[order_[i]];
        const double A = std::sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
        area += A;
        for(int d = 0; d < 3; ++d) c[d] += A * centroid[order_[i]][d];
      }
      if(area > 0) for(int d = 0; d < 3; ++d) c[d] /= area;
      else {
        for(int d = 0; d < 3; ++d) c[d] = 0;
        for(std::size_t i = nd.first; i < nd.first + nd.count; ++i)
          for(int d = 0; d < 3; ++d) c[d] += centroid[order_[i]][d] / nd.count;
      }
      double r2 = 0;
      for(std::size_t i = nd.first; i < nd.first + nd.count; ++i)
        for(int k = 0; k < 3; ++k) {
          const double* p = &xyz_[9 * i + 3 * k];
          r2 = std::max(r2, (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]));
        }
      for(int d = 0; d < 3; ++d) nd.c[d] = c[d];
      nd.far2 = beta * beta * r2;
      for(int set = 0; set < (same_signs_ ? 1 : 2); ++set) {
        Moments& M = set == 0 ? raw_[n] : ori_[n];
        for(std::size_t i = nd.first; i < nd.first + nd.count; ++i) {
          const double s = set == 0 ? 1.0 : sgn_[i];
          const auto& N = vecarea[order_[i]];
          const auto& ct = centroid[order_[i]];
          // second moment of the triangle about c: (1/12) (sum_v v v^T + S S^T), v = vertex - c, S = sum_v v
          const double* P = &xyz_[9 * i];
          double v[3][3], S[3] = {0, 0, 0};
          for(int k = 0; k < 3; ++k)
            for(int dd = 0; dd < 3; ++dd) { v[k][dd] = P[3 * k + dd] - c[dd]; S[dd] += v[k][dd]; }
          double C[6]; // xx xy xz yy yz zz
          const int jj[6] = {0, 0, 0, 1, 1, 2}, kk[6] = {0, 1, 2, 1, 2, 2};
          for(int e = 0; e < 6; ++e)
            C[e] = (v[0][jj[e]] * v[0][kk[e]] + v[1][jj[e]] * v[1][kk[e]] + v[2][jj[e]] * v[2][kk[e]] + S[jj[e]] * S[kk[e]]) / 12.0;
          for(int a = 0; a < 3; ++a) {
            M.m1[a] += s * N[a];
            for(int b = 0; b < 3; ++b) M.m2[3 * a + b] += s * N[a] * (ct[b] - c[b]);
            for(int e = 0; e < 6; ++e) M.m3[6 * a + e] += s * N[a] * C[e];
          }
        }
        // L_k = 2 sum_i M3_iik + sum_j M3_kjj (the linear part of the order-3 term)
        const int sym[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
        for(int k = 0; k < 3; ++k) {
          double l = 0;
          for(int ii = 0; ii < 3; ++ii) l += 2.0 * M.m3[6 * ii + sym[ii][k]];
          l += M.m3[6 * k + 0] + M.m3[6 * k + 3] + M.m3[6 * k + 5];
          M.l3[k] = l;
        }
      }
    }
  }

  /// Winding number of the raw (+1) or oriented signs at q, or both (written to raw / oriented).
  template <int M>
  void evaluate(const double* q, double& raw, double& oriented) const
  {
    raw = 0; oriented = 0;
    if(nodes_.empty()) return;
    constexpr bool want_raw = (M & RAW) != 0;
    const bool want_ori = (M & ORIENTED) != 0 && !same_signs_;
    double sr = 0, so = 0;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while(top > 0) {
      const Node& nd = nodes_[stack[--top]];
      const double rx = nd.c[0] - q[0], ry = nd.c[1] - q[1], rz = nd.c[2] - q[2];
      const double d2 = rx * rx + ry * ry + rz * rz;
      if(d2 > nd.far2) {
        const std::size_t n = static_cast<std::size_t>(&nd - nodes_.data());
        const double inv = 1.0 / std::sqrt(d2);
        if(want_raw || !want_ori) sr += far_field(raw_[n], rx, ry, rz, inv);
        if(want_ori) so += far_field(ori_[n], rx, ry, rz, inv);
      } else if(nd.leaf) {
        for(std::size_t i = nd.first, e = nd.first + nd.count; i < e; ++i) {
          const double* t = &xyz_[9 * i];
          const double w = triangle_solid_angle(t, t + 3, t + 6, q);
          sr += w;
          so += sgn_[i] * w;
        }
      } else {
        stack[top++] = nd.left + 1;
        stack[top++] = nd.left;
      }
    }
    raw = sr * inv_4pi;
    oriented = (want_ori ? so : sr) * inv_4pi;
  }

  double raw(const double* q) const { double r, o; evaluate<RAW>(q, r, o); return r; }
  double oriented(const double* q) const { double r, o; evaluate<ORIENTED>(q, r, o); return o; }

  /// Brute-force exact sum over every triangle (for tests and benchmarks).
  void exact(const double* q, double& raw, double& oriented) const
  {
    double sr = 0, so = 0;
    for(std::size_t i = 0; i < sgn_.size(); ++i) {
      const double* t = &xyz_[9 * i];
      const double w = triangle_solid_angle(t, t + 3, t + 6, q);
      sr += w; so += sgn_[i] * w;
    }
    raw = sr * inv_4pi; oriented = so * inv_4pi;
  }

  double beta() const { return beta_; }
  std::size_t number_of_nodes() const { return nodes_.size(); }
  std::size_t memory_bytes() const
  {
    return nodes_.capacity() * sizeof(Node) + (raw_.capacity() + ori_.capacity()) * sizeof(Moments) +
           xyz_.capacity() * sizeof(double) + sgn_.capacity() * sizeof(double) + order_.capacity() * sizeof(std::size_t);
  }

private:
  struct Node
  {
    double c[3] = {0, 0, 0};  // area-weighted centre
    double far2 = 0;          // (beta * radius)^2
    std::uint32_t first = 0, count = 0, left = 0, leaf = 0;
  };
  struct Moments
  {
    double m1[3] = {0, 0, 0}; // sum s N
    double m2[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0}; // sum s N_a (centroid - c)_b
    double m3[18] = {};  // sum s N_a C_jk, C the triangle's second moment about c per unit area (jk symmetric: 6)
    double l3[3] = {0, 0, 0};
  };
  // r = c - q; order 1: m1 . r / |r|^3; order 2: tr(m2) / |r|^3 - 3 r^T m2 r / |r|^5;
  // order 3: (1/2) H_ijk M3_ijk, H_ijk = -3 (d_ij r_k + d_ik r_j + d_jk r_i) / |r|^5 + 15 r_i r_j r_k / |r|^7.
  // Evaluated in the direction u = r / |r| with powers of 1/|r| up to the 4th (`inv` = 1/|r|): the
  // same terms, but 1/|r|^7 and 1/|r|^10 are never formed, which overflowed for |r| below 1e-30 and
  // multiplied inf by an underflowed moment (NaN; found by fuzzing a mesh of float coordinates).
  static double far_field(const Moments& M, double rx, double ry, double rz, double inv)
  {
    const double ux = rx * inv, uy = ry * inv, uz = rz * inv;
    const double inv2 = inv * inv, inv3 = inv2 * inv, inv4 = inv2 * inv2;
    const double* m = M.m2;
    const double t1 = M.m1[0] * ux + M.m1[1] * uy + M.m1[2] * uz;
    const double tr = m[0] + m[4] + m[8];
    const double quad = ux * (m[0] * ux + m[1] * uy + m[2] * uz) + uy * (m[3] * ux + m[4] * uy + m[5] * uz) +
                        uz * (m[6] * ux + m[7] * uy + m[8] * uz);
    const double* c3 = M.m3;
    double cubic = 0;
    for(int a = 0; a < 3; ++a) {
      const double* q = c3 + 6 * a;
      const double qf = q[0] * ux * ux + q[3] * uy * uy + q[5] * uz * uz +
                        2.0 * (q[1] * ux * uy + q[2] * ux * uz + q[4] * uy * uz);
      cubic += (a == 0 ? ux : a == 1 ? uy : uz) * qf;
    }
    const double lin = M.l3[0] * ux + M.l3[1] * uy + M.l3[2] * uz;
    return t1 * inv2 + (tr - 3.0 * quad) * inv3 + (7.5 * cubic - 1.5 * lin) * inv4;
  }

  double beta_ = 2.0;
  bool same_signs_ = true;
  std::vector<Node> nodes_;
  std::vector<Moments> raw_, ori_;
  std::vector<double> xyz_, sgn_;
  std::vector<std::size_t> order_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FAST_WINDING_NUMBER_H
