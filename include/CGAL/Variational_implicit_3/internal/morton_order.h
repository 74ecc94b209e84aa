// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Internal: the order of points along a Morton (Z-order) curve, so that consecutive queries touch the
// same parts of a tree (the oracle's hierarchies, the far field's cells) and hit the cache. 21 bits a
// coordinate over the given box grown by its own extent on every side (points outside it, and NaNs,
// are clamped to its faces); ties keep the input order, so the order is deterministic.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MORTON_ORDER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MORTON_ORDER_H

#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Indices 0..n-1 sorted along the Morton curve of the points `coords(i)` (an `std::array<double,3>`),
/// within the box [lo, lo + extent] on every axis (grown as said above).
template <class Coords>
std::vector<std::size_t> morton_order(std::size_t n, const Coords& coords, const std::array<double, 3>& lo, double extent)
{
  const double top = double((1u << 21) - 1);
  const double scale = extent > 0 ? top / (3.0 * extent) : 0.0;
  auto spread = [](std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
  parallel_for_ranges(n, 1024, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) {
      const std::array<double, 3> c = coords(i);
      std::uint64_t code = 0;
      for(int d = 0; d < 3; ++d) {
        double u = (c[d] - lo[d] + extent) * scale;
        u = u > 0 ? (u < top ? u : top) : 0.0;  // clamps NaN to 0 too
        code |= spread(static_cast<std::uint64_t>(u)) << d;
      }
      key[i] = {code, i};
    }
  });
  std::sort(key.begin(), key.end());
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = key[i].second;
  return order;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MORTON_ORDER_H
