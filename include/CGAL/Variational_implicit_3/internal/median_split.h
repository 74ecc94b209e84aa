// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The split step shared by the package's bounding-volume hierarchies (closest point, winding number):
// order items [begin, end) so that the first half has the smaller centroids along the axis of
// largest centroid extent. Ties are broken by index, so trees are deterministic.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MEDIAN_SPLIT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MEDIAN_SPLIT_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Partially sorts `order[begin, end)` (indices into `centroid`) around its median along the axis of
/// largest centroid extent; returns the middle position.
inline std::size_t median_split(std::vector<std::size_t>& order, std::size_t begin, std::size_t end,
                                const std::vector<std::array<double, 3>>& centroid)
{
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(std::size_t i = begin; i < end; ++i)
    for(int d = 0; d < 3; ++d) {
      lo[d] = (std::min)(lo[d], centroid[order[i]][d]);
      hi[d] = (std::max)(hi[d], centroid[order[i]][d]);
    }
  int axis = 0;
  for(int d = 1; d < 3; ++d)
    if(hi[d] - lo[d] > hi[axis] - lo[axis]) axis = d;
  const std::size_t mid = (begin + end) / 2;
  std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(mid),
                   order.begin() + static_cast<std::ptrdiff_t>(end), [&](std::size_t x, std::size_t y) {
                     if(centroid[x][axis] != centroid[y][axis]) return centroid[x][axis] < centroid[y][axis];
                     return x < y;
                   });
  return mid;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MEDIAN_SPLIT_H
