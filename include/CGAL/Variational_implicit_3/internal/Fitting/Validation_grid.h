// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fit's check of the zero set against the mesh, in the direction surface samples cannot see:
// zero set -> mesh. A regular grid over the input's box (with a margin) carries the oracle's exact
// signed distance at every node, computed once. Each iteration the function is evaluated at the
// nodes; nodes whose sign is wrong (where the oracle's answer is trustworthy) and points where the
// zero set crosses grid edges far from the mesh reveal spurious sheets, bridges across narrow gaps
// and bulges — the defects that change a result's genus or components and that random volume
// samples find only by luck.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_VALIDATION_GRID_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_VALIDATION_GRID_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Validation_grid
{
public:
  /// A node or edge crossing where the function disagrees with the mesh, with the exact signed
  /// distance there (normalized units) and the size of the disagreement.
  struct Disagreement
  {
    Vec3 p;
    double signed_distance;
    double error;
  };

  /// The grid over [lo, hi] (normalized coordinates) with about `resolution` cells along the longest
  /// side. `oracle_at(points, signed_distances, trusted)` fills, for every node, the exact signed
  /// distance and whether its sign can be trusted (far enough from the surface, not ambiguous).
  template <class OracleAt>
  Validation_grid(const Vec3& lo, const Vec3& hi, std::size_t resolution, const OracleAt& oracle_at)
  {
    const double longest = (std::max)({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    h_ = longest / double(resolution);
    for(int k = 0; k < 3; ++k) n_[k] = std::size_t(std::ceil((hi[k] - lo[k]) / h_)) + 1;
    lo_ = lo;
    nodes_.reserve(n_[0] * n_[1] * n_[2]);
    for(std::size_t i = 0; i < n_[0]; ++i)
      for(std::size_t j = 0; j < n_[1]; ++j)
        for(std::size_t k = 0; k < n_[2]; ++k)
          nodes_.push_back({{lo[0] + h_ * double(i), lo[1] + h_ * double(j), lo[2] + h_ * double(k)}});
    oracle_at(nodes_, signed_distance_, trusted_);
  }

  double spacing() const { return h_; }
  const std::vector<Vec3>& nodes() const { return nodes_; }

  /// Nodes whose trusted sign disagrees with `values` (the function at the nodes).
  std::vector<Disagreement> sign_errors(const std::vector<double>& values) const
  {
    std::vector<Disagreement> out;
    for(std::size_t i = 0; i < nodes_.size(); ++i)
      if(trusted_[i] && ((values[i] < 0) != (signed_distance_[i] < 0)))
        out.push_back({nodes_[i], signed_distance_[i], std::abs(signed_distance_[i])});
    return out;
  }

  /// Trusted nodes where f has the right sign but not clearly: sign(d) f < min(|d|, `depth`) / 2 for
  /// the exact signed distance d. Such plateaus of f near 0 away from the surface become spurious
  /// bubbles and tunnels under small changes; pinning them down early keeps the topology right.
  std::vector<Disagreement> weak_nodes(const std::vector<double>& values, double depth) const
  {
    std::vector<Disagreement> out;
    for(std::size_t i = 0; i < nodes_.size(); ++i) {
      if(!trusted_[i]) continue;
      const double d = signed_distance_[i], margin = 0.5 * (std::min)(std::abs(d), depth);
      const double clear = (d < 0 ? -values[i] : values[i]);
      if(clear >= 0 && clear < margin) out.push_back({nodes_[i], d, margin - clear});
    }
    std::stable_sort(out.begin(), out.end(), [](const Disagreement& a, const Disagreement& b) { return a.error > b.error; });
    return out;
  }

  /// A grid edge whose end values differ in sign: the zero set crosses it.
  struct Crossing
  {
    Vec3 a, b;  // f(a) < 0 <= f(b) or the reverse
  };

  /// The grid edges the zero set crosses, judged from `values` (the function at the nodes), at most
  /// `limit` of them (evenly thinned, deterministically).
  std::vector<Crossing> crossings(const std::vector<double>& values, std::size_t limit) const
  {
    std::vector<Crossing> out;
    const std::size_t stride[3] = {n_[1] * n_[2], n_[2], 1};
    for(std::size_t i = 0; i < n_[0]; ++i)
      for(std::size_t j = 0; j < n_[1]; ++j)
        for(std::size_t k = 0; k < n_[2]; ++k) {
          const std::size_t a = i * stride[0] + j * stride[1] + k;
          const std::size_t ijk[3] = {i, j, k};
          for(int d = 0; d < 3; ++d) {
            if(ijk[d] + 1 >= n_[d]) continue;
            const std::size_t b = a + stride[d];
            if((values[a] < 0) != (values[b] < 0)) out.push_back({nodes_[a], nodes_[b]});
          }
        }
    if(out.size() > limit) {
      std::vector<Crossing> thinned;
      const double step = double(out.size()) / double(limit);
      for(std::size_t s = 0; s < limit; ++s) thinned.push_back(out[std::size_t(double(s) * step)]);
      out.swap(thinned);
    }
    return out;
  }

private:
  double h_ = 1;
  std::array<std::size_t, 3> n_{{0, 0, 0}};
  Vec3 lo_{{0, 0, 0}};
  std::vector<Vec3> nodes_;
  std::vector<double> signed_distance_;
  std::vector<char> trusted_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_VALIDATION_GRID_H
