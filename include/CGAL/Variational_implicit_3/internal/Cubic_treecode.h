// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Far-field evaluation of g(x) = sum_i w_i |x - c_i|^3 and of its gradient: a treecode (in the
// manner of Barnes-Hut and Lindsay-Krasny) over a kd-tree of the centres.
//
// Expansion. For a node with centre c0 and radius rho (every centre within rho of c0), y = x - c0,
// r = |y|, delta_i = c_i - c0 = rho d_i (|d_i| <= 1):
//
//   |y - delta|^3 = r^3 (1 - 2 t mu + t^2)^{3/2} = r^3 sum_n t^n C_n(mu),   t = |delta| / r,
//
// with C_n the Gegenbauer polynomials of index -3/2 (their generating function). Written with
// z = rho y / r^2 (|z| = rho / r) and s = |z|^2, the terms of degree n <= p in delta are
//
//   g_node(x) ~ r^3 sum_{j + 2m <= p} s^m sum_{|a| = j} z^a Q_{m,a},
//   Q_{m,a} = c_{j+2m,m} (j! / a!) sum_i w_i |d_i|^{2m} d_i^a,
//
// where c_{n,m} are the coefficients of C_n (C_n(mu) = sum_m c_{n,m} mu^{n-2m}). The moments are
// signed, so the large, cancelling weights of a fitted model (surface and off-surface constraints
// side by side) give small coefficients; this is what makes far clusters cheap.
//
// Acceptance. The truncation error of a node at distance r is estimated from the first two neglected
// terms, H_n(u) = sum_i w_i |d_i|^n C_n(u . d_i / |d_i|) for n = p+1, p+2 (homogeneous polynomials
// on the unit sphere, their maxima taken over 512 directions with a safety factor), and a geometric
// tail:  E(r) = r^3 t^{p+1} (Phi_{p+1} + Phi_max t / (1 - t)),  t = rho / r.  The gradient of a term
// of degree n is at most (2n - 3) / r times its value's maximum (Bernstein's inequality on the
// sphere), so the gradient error is estimated as (2p + 1) E(r) / r. Every node gets a share of the
// caller's bound proportional to its number of centres, so the estimates of the disjoint nodes a
// traversal accepts add up to at most the bound. E decreases with r, so each node stores the
// squared radius beyond which it is accepted: the traversal costs one comparison per node visited.
// Nodes of at most `leaf_size` centres, and nodes not accepted whose children are leaves, are summed
// directly with the SIMD kernels of cubic_kernel_sum.h over contiguous ranges (the centres are stored
// in tree order, and neighbouring ranges are merged).

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_TREECODE_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_TREECODE_H

#include <CGAL/Variational_implicit_3/internal/cubic_kernel_sum.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Multi-indices a = (a0, a1, a2) with |a| <= q in graded order (all of degree 0, then 1, ...), so
/// that the indices of degree <= d form the prefix of length count(d); each index knows the one it
/// extends by one factor (parent, axis), which gives the monomials z^a incrementally.
struct Graded_multi_indices
{
  int q;
  std::vector<std::array<int, 3>> a;
  std::vector<int> parent, axis, degree;
  std::vector<double> multinomial;  // |a|! / a!
  std::vector<int> lookup;          // index of (a0, a1, a2), (q+1)^3 entries, -1 if |a| > q

  explicit Graded_multi_indices(int order) : q(order), lookup((order + 1) * (order + 1) * (order + 1), -1)
  {
    auto fact = [](int n) { double f = 1; for(int i = 2; i <= n; ++i) f *= i; return f; };
    for(int d = 0; d <= q; ++d)
      for(int i = d; i >= 0; --i)
        for(int j = d - i; j >= 0; --j) {
          const int k = d - i - j;
          lookup[(i * (q + 1) + j) * (q + 1) + k] = int(a.size());
          a.push_back({{i, j, k}});
          degree.push_back(d);
          multinomial.push_back(fact(d) / (fact(i) * fact(j) * fact(k)));
        }
    parent.assign(a.size(), -1);
    axis.assign(a.size(), -1);
    for(std::size_t t = 1; t < a.size(); ++t) {
      std::array<int, 3> b = a[t];
      const int ax = b[0] > 0 ? 0 : (b[1] > 0 ? 1 : 2);
      --b[ax];
      parent[t] = index(b);
      axis[t] = ax;
    }
  }
  /// The number of indices of degree at most d (0 for d < 0).
  static int count(int d) { return d < 0 ? 0 : (d + 1) * (d + 2) * (d + 3) / 6; }
  int index(const std::array<int, 3>& b) const { return lookup[(b[0] * (q + 1) + b[1]) * (q + 1) + b[2]]; }
  /// Fills mono[0, count(d)) with z^a.
  void monomials(const double* z, int d, double* mono) const
  {
    mono[0] = 1;
    const int n = count(d);
    for(int t = 1; t < n; ++t) mono[t] = mono[parent[t]] * z[axis[t]];
  }
};

/// Coefficients c_{n,m} of the Gegenbauer polynomials C_n^{(lambda)}(mu) = sum_m c_{n,m} mu^{n-2m}.
inline std::vector<std::vector<double>> gegenbauer_coefficients(double lambda, int q)
{
  std::vector<std::vector<double>> c(q + 1);
  for(int n = 0; n <= q; ++n) {
    for(int m = 0; 2 * m <= n; ++m) {
      double poch = 1;  // (lambda)_{n-m}
      for(int i = 0; i < n - m; ++i) poch *= lambda + i;
      double den = 1;
      for(int i = 2; i <= m; ++i) den *= i;
      for(int i = 2; i <= n - 2 * m; ++i) den *= i;
      c[n].push_back(((m % 2) ? -1.0 : 1.0) * poch * std::pow(2.0, n - 2 * m) / den);
    }
  }
  return c;
}

/// Evaluates sum_i w_i |x - c_i|^3 (and its gradient) with far clusters through a truncated expansion
/// and near ones by direct summation. Immutable once built; all members are thread-safe.
class Cubic_treecode
{
public:
  /// Options of the evaluator.
  struct Options
  {
    double error_bound = 1e-7;  ///< the target on |error| of the value and of each gradient's length
    int order = 10;             ///< p: degree of the expansion in the cluster's offsets (2..16)
    std::size_t leaf_size = 64;   ///< nodes of at most this many centres are never split
    /// A node is expanded only if it has at least this many centres per coefficient of its value
    /// expansion (below, direct summation of its centres with SIMD is cheaper than the expansion).
    double centres_per_coefficient = 3;
  };

  /// Builds the hierarchy over the centres of `c` (copied, in tree order).
  Cubic_treecode(const Cubic_centers_view& c, const Options& options)
    : options_(options), p_(std::max(2, std::min(options.order, 16))), idx_(p_ + 2)
  {
    const std::size_t n = c.n;
    std::vector<std::uint32_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0u);
    nodes_.reserve(2 * (n / std::max<std::size_t>(1, options_.leaf_size / 2)) + 2);
    if(n > 0) build(c, perm, 0, std::uint32_t(n));
    x_.resize(n); y_.resize(n); z_.resize(n); w_.resize(n);
    for(std::size_t i = 0; i < n; ++i) {
      x_[i] = c.x[perm[i]]; y_[i] = c.y[perm[i]]; z_[i] = c.z[perm[i]]; w_[i] = c.w[perm[i]];
    }
    total_ = n;
    compute_expansions();
    predict_work();
  }

  /// The number of centres.
  std::size_t size() const { return total_; }
  /// The evaluator's options.
  const Options& options() const { return options_; }
  /// The predicted work of a value evaluation relative to direct summation over all centres (a far
  /// node counts as twice its number of coefficients, as measured by bench_farfield), averaged over
  /// deterministic sample points:
  /// half near centres (1% of the diagonal away), half in the centres' bounding box.
  double predicted_work() const { return predicted_work_; }
  /// The number of nodes of the hierarchy.
  std::size_t number_of_nodes() const { return nodes_.size(); }

  /// sum_i w_i |p - c_i|^3.
  double value(double px, double py, double pz) const
  {
    const Cubic_kernels& k = cubic_kernels();
    double far = 0, near = 0;
    std::uint32_t rb = 0, re = 0;  // the pending run of direct ranges
    int stack[128];
    int top = 0;
    if(!nodes_.empty()) stack[top++] = 0;
    double mono[Graded_multi_indices_max];
    while(top > 0) {
      const Node& nd = nodes_[stack[--top]];
      const double dx = px - nd.c[0], dy = py - nd.c[1], dz = pz - nd.c[2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if(nd.coeff >= 0 && r2 > nd.accept_value2) {
        far += far_value(nd, dx, dy, dz, r2, mono);
      } else if(nd.coeff < 0 || nd.left < 0) {
        if(nd.begin != re) {
          if(re > rb) near += k.sum(view(rb, re), px, py, pz);
          rb = nd.begin;
        }
        re = nd.end;
      } else {
        stack[top++] = nd.right;
        stack[top++] = nd.left;
      }
    }
    if(re > rb) near += k.sum(view(rb, re), px, py, pz);
    return near + far;
  }

  /// sum_i w_i |p - c_i|^3 and its gradient sum_i 3 w_i |p - c_i| (p - c_i).
  Value_and_gradient value_and_gradient(double px, double py, double pz) const
  {
    const Cubic_kernels& k = cubic_kernels();
    Value_and_gradient far{0, 0, 0, 0}, near{0, 0, 0, 0};
    auto flush = [&](std::uint32_t b, std::uint32_t e) {
      const Value_and_gradient g = k.sum_and_gradient(view(b, e), px, py, pz);
      near.value += g.value; near.gx += g.gx; near.gy += g.gy; near.gz += g.gz;
    };
    std::uint32_t rb = 0, re = 0;
    int stack[128];
    int top = 0;
    if(!nodes_.empty()) stack[top++] = 0;
    double mono[Graded_multi_indices_max];
    while(top > 0) {
      const Node& nd = nodes_[stack[--top]];
      const double dx = px - nd.c[0], dy = py - nd.c[1], dz = pz - nd.c[2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if(nd.coeff >= 0 && r2 > nd.accept_gradient2) {
        far_value_and_gradient(nd, dx, dy, dz, r2, mono, far);
      } else if(nd.coeff < 0 || nd.left < 0) {
        if(nd.begin != re) {
          if(re > rb) flush(rb, re);
          rb = nd.begin;
        }
        re = nd.end;
      } else {
        stack[top++] = nd.right;
        stack[top++] = nd.left;
      }
    }
    if(re > rb) flush(rb, re);
    return {near.value + far.value, 3 * near.gx + far.gx, 3 * near.gy + far.gy, 3 * near.gz + far.gz};
  }

  /// What a value evaluation at p does: the number of nodes taken from their expansion and of
  /// centres summed directly (for tests and benchmarks).
  std::pair<std::size_t, std::size_t> traversal_counts(double px, double py, double pz) const
  {
    std::size_t far = 0, near = 0;
    int stack[128];
    int top = 0;
    if(!nodes_.empty()) stack[top++] = 0;
    while(top > 0) {
      const Node& nd = nodes_[stack[--top]];
      const double dx = px - nd.c[0], dy = py - nd.c[1], dz = pz - nd.c[2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if(nd.coeff >= 0 && r2 > nd.accept_value2) ++far;
      else if(nd.coeff < 0 || nd.left < 0) near += nd.end - nd.begin;
      else { stack[top++] = nd.right; stack[top++] = nd.left; }
    }
    return {far, near};
  }
  /// Node i's radius, squared acceptance radius for values, and its estimate's two maxima (for tests).
  std::array<double, 4> node_facts(std::size_t i) const
  {
    const Node& n = nodes_[i];
    return {{n.rho, n.accept_value2, n.phi1, n.phimax}};
  }

  /// Node i's expansion at p and its direct sum (for tests).
  std::pair<double, double> node_expansion_and_direct(std::size_t i, double px, double py, double pz) const
  {
    const Node& nd = nodes_[i];
    double mono[Graded_multi_indices_max];
    const double dx = px - nd.c[0], dy = py - nd.c[1], dz = pz - nd.c[2];
    const double e = nd.coeff >= 0 ? far_value(nd, dx, dy, dz, dx * dx + dy * dy + dz * dz, mono) : 0.0;
    return {e, cubic_kernels().sum(view(nd.begin, nd.end), px, py, pz)};
  }
  /// Node i's centre.
  std::array<double, 3> node_centre(std::size_t i) const { return {{nodes_[i].c[0], nodes_[i].c[1], nodes_[i].c[2]}}; }

  /// The estimated truncation error of the value of node `i` at distance r (for tests).
  double node_error_estimate(std::size_t i, double r) const { return estimate(nodes_[i], r); }

private:
  static constexpr int Graded_multi_indices_max = 969;  // count(16)

  struct Node
  {
    double c[3];
    double rho;
    double accept_value2 = std::numeric_limits<double>::infinity();
    double accept_gradient2 = std::numeric_limits<double>::infinity();
    double phi1 = 0, phimax = 0;  // the estimate's maxima of the first two neglected terms
    std::uint32_t begin, end;
    int left = -1, right = -1;
    std::ptrdiff_t coeff = -1;  // offset of the node's coefficients, -1: never expanded
  };

  Cubic_centers_view view(std::uint32_t b, std::uint32_t e) const
  {
    return Cubic_centers_view{x_.data(), y_.data(), z_.data(), w_.data(), x_.size()}.range(b, e);
  }

  // The kd-tree: split at the median of the longest side of the bounding box.
  int build(const Cubic_centers_view& c, std::vector<std::uint32_t>& perm, std::uint32_t b, std::uint32_t e)
  {
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-lo[0], -lo[1], -lo[2]};
    const double* P[3] = {c.x, c.y, c.z};
    for(std::uint32_t i = b; i < e; ++i)
      for(int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], P[a][perm[i]]);
        hi[a] = std::max(hi[a], P[a][perm[i]]);
      }
    Node nd;
    for(int a = 0; a < 3; ++a) nd.c[a] = (lo[a] + hi[a]) / 2;
    double rho2 = 0;
    for(std::uint32_t i = b; i < e; ++i) {
      const double dx = P[0][perm[i]] - nd.c[0], dy = P[1][perm[i]] - nd.c[1], dz = P[2][perm[i]] - nd.c[2];
      rho2 = std::max(rho2, dx * dx + dy * dy + dz * dz);
    }
    nd.rho = std::sqrt(rho2) * (1 + 1e-12);
    nd.begin = b;
    nd.end = e;
    const int me = int(nodes_.size());
    nodes_.push_back(nd);
    if(e - b > options_.leaf_size) {
      int ax = 0;
      for(int a = 1; a < 3; ++a) if(hi[a] - lo[a] > hi[ax] - lo[ax]) ax = a;
      const std::uint32_t mid = b + (e - b) / 2;
      std::nth_element(perm.begin() + b, perm.begin() + mid, perm.begin() + e,
                       [&](std::uint32_t i, std::uint32_t j) { return P[ax][i] < P[ax][j]; });
      const int l = build(c, perm, b, mid);
      const int r = build(c, perm, mid, e);
      nodes_[me].left = l;
      nodes_[me].right = r;
    }
    return me;
  }

  // Value blocks: for m = 0..p/2, count(p - 2m) coefficients; gradient blocks: for m, for each axis,
  // count(p - 2m - 1) coefficients.
  int value_block_offset(int m) const { int o = 0; for(int i = 0; i < m; ++i) o += Graded_multi_indices::count(p_ - 2 * i); return o; }
  int value_block_size() const { return value_block_offset(p_ / 2 + 1); }
  int gradient_block_offset(int m) const
  {
    int o = value_block_size();
    for(int i = 0; i < m; ++i) o += 3 * Graded_multi_indices::count(p_ - 2 * i - 1);
    return o;
  }
  int coefficients_per_node() const { return gradient_block_offset(p_ / 2 + 1); }

  void compute_expansions()
  {
    const int q = p_ + 2;
    const auto cg = gegenbauer_coefficients(-1.5, q);
    // Moments M[m][a] = sum_i w_i |d_i|^{2m} d_i^a, |a| + 2m <= q.
    std::vector<int> moff(q / 2 + 2, 0);
    for(int m = 0; m <= q / 2; ++m) moff[m + 1] = moff[m] + Graded_multi_indices::count(q - 2 * m);
    // Directions for the maxima of the neglected terms: a Fibonacci sphere.
    const int ndir = 512;
    const int nq = Graded_multi_indices::count(q);
    std::vector<double> dirmono(std::size_t(ndir) * nq);
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for(int k = 0; k < ndir; ++k) {
      const double zc = 1 - 2 * (k + 0.5) / ndir, rr = std::sqrt(1 - zc * zc);
      const double u[3] = {rr * std::cos(golden * k), rr * std::sin(golden * k), zc};
      idx_.monomials(u, q, &dirmono[std::size_t(k) * nq]);
    }
    const int per = coefficients_per_node();
    std::vector<double> M(moff.back()), mono(nq);
    for(Node& nd : nodes_) {
      // Leaves, and nodes too small for their expansion to pay, are always summed directly.
      if(nd.left < 0 || double(nd.end - nd.begin) < options_.centres_per_coefficient * value_block_size()) continue;
      std::fill(M.begin(), M.end(), 0.0);
      const double inv = nd.rho > 0 ? 1 / nd.rho : 0;
      for(std::uint32_t i = nd.begin; i < nd.end; ++i) {
        const double d[3] = {(x_[i] - nd.c[0]) * inv, (y_[i] - nd.c[1]) * inv, (z_[i] - nd.c[2]) * inv};
        const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        idx_.monomials(d, q, mono.data());
        double f = w_[i];
        for(int m = 0; m <= q / 2; ++m, f *= d2) {
          double* Mm = &M[moff[m]];
          const int cnt = Graded_multi_indices::count(q - 2 * m);
          for(int t = 0; t < cnt; ++t) Mm[t] += f * mono[t];
        }
      }
      nd.coeff = std::ptrdiff_t(coeffs_.size());
      coeffs_.resize(coeffs_.size() + per, 0.0);
      double* Q = &coeffs_[nd.coeff];
      for(int m = 0; m <= p_ / 2; ++m) {
        double* Qm = Q + value_block_offset(m);
        for(int t = 0; t < Graded_multi_indices::count(p_ - 2 * m); ++t)
          Qm[t] = cg[idx_.degree[t] + 2 * m][m] * idx_.multinomial[t] * M[moff[m] + t];
        const int cnt = Graded_multi_indices::count(p_ - 2 * m - 1);
        for(int ax = 0; ax < 3; ++ax) {
          double* G = Q + gradient_block_offset(m) + ax * cnt;
          for(int t = 0; t < cnt; ++t) {
            std::array<int, 3> b = idx_.a[t];
            const double f = b[ax] + 1;
            ++b[ax];
            G[t] = f * Qm[idx_.index(b)];
          }
        }
      }
      // The first two neglected terms, n = p+1 and p+2, at each direction.
      double phi[2] = {0, 0};
      for(int k = 0; k < ndir; ++k) {
        const double* dm = &dirmono[std::size_t(k) * nq];
        for(int e = 0; e < 2; ++e) {
          const int n = p_ + 1 + e;
          double h = 0;
          for(int m = 0; 2 * m <= n; ++m) {
            const int j = n - 2 * m;
            double s = 0;
            for(int t = Graded_multi_indices::count(j - 1); t < Graded_multi_indices::count(j); ++t)
              s += idx_.multinomial[t] * dm[t] * M[moff[m] + t];
            h += cg[n][m] * s;
          }
          phi[e] = std::max(phi[e], std::abs(h));
        }
      }
      // Safety for the maxima between the sampled directions.
      nd.phi1 = 2 * phi[0];
      nd.phimax = 2 * std::max(phi[0], phi[1]);
      const double share = options_.error_bound * double(nd.end - nd.begin) / double(total_);
      nd.accept_value2 = acceptance_radius2(nd, share, false);
      nd.accept_gradient2 = std::max(nd.accept_value2, acceptance_radius2(nd, share, true));
    }
  }

  static constexpr double max_ratio = 0.6;  // never expand closer than rho / r = 0.6

  double estimate(const Node& nd, double r) const
  {
    const double t = nd.rho / r;
    if(t >= max_ratio) return std::numeric_limits<double>::infinity();
    return r * r * r * std::pow(t, p_ + 1) * (nd.phi1 + nd.phimax * t / (1 - t));
  }
  double gradient_estimate(const Node& nd, double r) const { return (2 * p_ + 1) * estimate(nd, r) / r; }

  // The smallest squared distance beyond which the node's estimate is within `share`.
  double acceptance_radius2(const Node& nd, double share, bool gradient) const
  {
    if(!(share > 0)) return std::numeric_limits<double>::infinity();
    if(nd.rho == 0) return 0;  // a single point (or duplicates): the expansion is exact for r > 0
    auto err = [&](double r) { return gradient ? gradient_estimate(nd, r) : estimate(nd, r); };
    double lo = nd.rho / max_ratio * (1 + 1e-12), hi = lo;
    if(err(lo) <= share) return lo * lo;
    for(int i = 0; i < 200 && !(err(hi) <= share); ++i) hi *= 2;
    if(!(err(hi) <= share)) return std::numeric_limits<double>::infinity();
    for(int i = 0; i < 60; ++i) {
      const double mid = std::sqrt(lo * hi);
      (err(mid) <= share ? hi : lo) = mid;
    }
    return hi * hi;
  }

  static double dot(const double* a, const double* b, int n)
  {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int i = 0;
    for(; i + 4 <= n; i += 4) {
      s0 += a[i] * b[i];
      s1 += a[i + 1] * b[i + 1];
      s2 += a[i + 2] * b[i + 2];
      s3 += a[i + 3] * b[i + 3];
    }
    for(; i < n; ++i) s0 += a[i] * b[i];
    return (s0 + s1) + (s2 + s3);
  }

  double far_value(const Node& nd, double dx, double dy, double dz, double r2, double* mono) const
  {
    const double inv = 1 / r2;
    const double z[3] = {nd.rho * dx * inv, nd.rho * dy * inv, nd.rho * dz * inv};
    const double s = nd.rho * nd.rho * inv;
    idx_.monomials(z, p_, mono);
    const double* Q = &coeffs_[nd.coeff];
    double F = 0;
    for(int m = p_ / 2; m >= 0; --m)
      F = F * s + dot(Q + value_block_offset(m), mono, Graded_multi_indices::count(p_ - 2 * m));
    return r2 * std::sqrt(r2) * F;
  }

  void far_value_and_gradient(const Node& nd, double dx, double dy, double dz, double r2, double* mono,
                              Value_and_gradient& acc) const
  {
    const double inv = 1 / r2, r = std::sqrt(r2);
    const double z[3] = {nd.rho * dx * inv, nd.rho * dy * inv, nd.rho * dz * inv};
    const double s = nd.rho * nd.rho * inv;
    idx_.monomials(z, p_, mono);
    const double* Q = &coeffs_[nd.coeff];
    // F = sum_m s^m D_m, grad_z F = sum_m (2 m s^{m-1} z D_m + s^m grad D_m).
    double F = 0, Fs = 0, g[3] = {0, 0, 0};
    for(int m = p_ / 2; m >= 0; --m) {
      const double D = dot(Q + value_block_offset(m), mono, Graded_multi_indices::count(p_ - 2 * m));
      const int cnt = Graded_multi_indices::count(p_ - 2 * m - 1);
      const double* G = Q + gradient_block_offset(m);
      Fs = Fs * s + m * D;  // sum_m m s^{m} D_m / s, in Horner form: sum m D_m s^{m-1} after the loop
      F = F * s + D;
      for(int ax = 0; ax < 3; ++ax) g[ax] = g[ax] * s + dot(G + ax * cnt, mono, cnt);
    }
    // Fs holds sum_m m D_m s^m; divide by s (s > 0 here since rho > 0 whenever the term is nonzero).
    const double dFds = s > 0 ? Fs / s : 0;
    for(int ax = 0; ax < 3; ++ax) g[ax] += 2 * dFds * z[ax];
    // x-gradient of r^3 F(z), z = rho y / r^2: 3 r F y + r rho (g - 2 y (y.g) / r^2).
    const double yg = (dx * g[0] + dy * g[1] + dz * g[2]) * inv;
    const double a = 3 * r * F, b = r * nd.rho;
    acc.value += r2 * r * F;
    acc.gx += a * dx + b * (g[0] - 2 * dx * yg);
    acc.gy += a * dy + b * (g[1] - 2 * dy * yg);
    acc.gz += a * dz + b * (g[2] - 2 * dz * yg);
  }

  void predict_work()
  {
    if(total_ == 0 || nodes_.empty()) { predicted_work_ = 1; return; }
    double lo[3], hi[3];
    const std::vector<double>* P[3] = {&x_, &y_, &z_};
    for(int a = 0; a < 3; ++a) {
      lo[a] = *std::min_element(P[a]->begin(), P[a]->end());
      hi[a] = *std::max_element(P[a]->begin(), P[a]->end());
    }
    const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                  (hi[2] - lo[2]) * (hi[2] - lo[2]));
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto uniform = [&state] {  // splitmix64, in [0, 1)
      std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    const int samples = 256;
    double work = 0;
    for(int k = 0; k < samples; ++k) {
      double q[3];
      if(k % 2 == 0) {
        const std::size_t i = std::min(total_ - 1, std::size_t(uniform() * double(total_)));
        for(int a = 0; a < 3; ++a) q[a] = (*P[a])[i] + 0.01 * diag * (2 * uniform() - 1);
      } else {
        for(int a = 0; a < 3; ++a) q[a] = lo[a] + (hi[a] - lo[a]) * uniform();
      }
      const auto c = traversal_counts(q[0], q[1], q[2]);
      work += double(c.second) + double(c.first) * value_block_size() * 2.0;
    }
    predicted_work_ = work / (double(samples) * double(total_));
  }

  Options options_;
  double predicted_work_ = 1;
  int p_;
  Graded_multi_indices idx_;
  std::vector<Node> nodes_;
  std::vector<double> coeffs_;
  std::vector<double> x_, y_, z_, w_;
  std::size_t total_ = 0;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_TREECODE_H
