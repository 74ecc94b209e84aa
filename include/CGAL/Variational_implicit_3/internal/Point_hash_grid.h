// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A uniform hash grid of points for "is there a point within r of q?" questions: the minimum
// spacing between constraints, nearness to a mesh's holes, and near-duplicate constraints.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_POINT_HASH_GRID_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_POINT_HASH_GRID_H

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Point_hash_grid
{
public:
  /// `cell` should be about the radius of the questions asked.
  explicit Point_hash_grid(double cell) : cell_(cell) {}

  static constexpr std::size_t none = std::size_t(-1);

  /// Inserts `p`, known to closest_within() by `id`.
  void insert(const std::array<double, 3>& p, std::size_t id = 0) { cells_[key(p)].push_back(Entry{p, id}); }

  /// Whether some inserted point lies within `r` (<= cell) of `q`.
  bool has_point_within(const std::array<double, 3>& q, double r) const { return search(q, r, true) != none; }

  /// The id of the inserted point closest to `q` within `r` (<= cell), or `none`.
  std::size_t closest_within(const std::array<double, 3>& q, double r) const { return search(q, r, false); }

  bool empty() const { return cells_.empty(); }

private:
  struct Entry
  {
    std::array<double, 3> p;
    std::size_t id;
  };

  // The closest point's id within r, or with `any` the first found.
  std::size_t search(const std::array<double, 3>& q, double r, bool any) const
  {
    double best = r * r;
    std::size_t id = none;
    const auto c = coordinates(q);
    for(int dx = -1; dx <= 1; ++dx)
      for(int dy = -1; dy <= 1; ++dy)
        for(int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(c[0] + dx, c[1] + dy, c[2] + dz));
          if(it == cells_.end()) continue;
          for(const Entry& e : it->second) {
            const double ex = e.p[0] - q[0], ey = e.p[1] - q[1], ez = e.p[2] - q[2];
            const double d2 = ex * ex + ey * ey + ez * ez;
            if(d2 < best) {
              if(any) return e.id;
              best = d2;
              id = e.id;
            }
          }
        }
    return id;
  }

  std::array<std::int64_t, 3> coordinates(const std::array<double, 3>& p) const
  {
    return {{std::int64_t(std::floor(p[0] / cell_)), std::int64_t(std::floor(p[1] / cell_)),
             std::int64_t(std::floor(p[2] / cell_))}};
  }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z)
  {
    const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return (std::uint64_t(x) & m) | ((std::uint64_t(y) & m) << 21) | ((std::uint64_t(z) & m) << 42);
  }
  std::uint64_t key(const std::array<double, 3>& p) const
  {
    const auto c = coordinates(p);
    return pack(c[0], c[1], c[2]);
  }

  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Entry>> cells_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_POINT_HASH_GRID_H
