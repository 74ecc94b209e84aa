// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Direct summation for one point on two cores: the centres split at a fixed index into two halves,
// the second summed by the Pair_worker while the caller sums the first. The split depends only on
// the number of centres, never on which thread ran which half, so the result is the same bits with
// or without the worker; batch evaluation, already parallel over points, calls the same arithmetic
// without it (`parallel` false), and its values equal the single-point ones exactly.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_SUM_IN_HALVES_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_SUM_IN_HALVES_H

#include <CGAL/Variational_implicit_3/internal/Pair_worker.h>
#include <CGAL/Variational_implicit_3/internal/cubic_kernel_sum.h>

#include <cstddef>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Below this many centres a sum is not split: handing half over costs about as much as it saves.
/// The hand-over's latency on a 2-vCPU virtual machine varied between runs (0.35 to 1 us), so the
/// gain of a call alone did too: 1.5x or 1.0x at 8,000 centres, 1.25-1.7x at 16,000, 2x at 50,000
/// (bench_interpolant BM_EvalSingle). Inside Surface_mesher, whose own work between calls stays on
/// one core: 1.10x meshing a 15,109-centre model, 1.24x at 16,034.
constexpr std::size_t cubic_split_min = 12000;

/// Where a sum over n centres is split (n: not split); a multiple of 64, so the first half is
/// whole vectors.
inline std::size_t cubic_split_index(std::size_t n)
{
  return n < cubic_split_min ? n : (n / 2) & ~std::size_t(63);
}

/// Centres [b, e) of `c`.
inline Cubic_centers_view cubic_centers_range(const Cubic_centers_view& c, std::size_t b, std::size_t e)
{
  return {c.x + b, c.y + b, c.z + b, c.w + b, e - b};
}

/// cubic_sum(), the halves on two cores when `parallel` and the worker is free.
inline double cubic_sum_in_halves(const Cubic_centers_view& c, double px, double py, double pz, bool parallel)
{
  const std::size_t h = cubic_split_index(c.n);
  if(h == c.n) return cubic_sum(c, px, py, pz);
  double first = 0, second = 0;
  auto sum_first = [&] { first = cubic_sum(cubic_centers_range(c, 0, h), px, py, pz); };
  auto sum_second = [&] { second = cubic_sum(cubic_centers_range(c, h, c.n), px, py, pz); };
  if(parallel) Pair_worker::run(sum_first, sum_second);
  else { sum_first(); sum_second(); }
  return first + second;
}

/// cubic_sum_and_gradient(), the halves on two cores when `parallel` and the worker is free.
inline Value_and_gradient cubic_sum_and_gradient_in_halves(const Cubic_centers_view& c, double px, double py,
                                                           double pz, bool parallel)
{
  const std::size_t h = cubic_split_index(c.n);
  if(h == c.n) return cubic_sum_and_gradient(c, px, py, pz);
  Value_and_gradient first{0, 0, 0, 0}, second{0, 0, 0, 0};
  auto sum_first = [&] { first = cubic_sum_and_gradient(cubic_centers_range(c, 0, h), px, py, pz); };
  auto sum_second = [&] { second = cubic_sum_and_gradient(cubic_centers_range(c, h, c.n), px, py, pz); };
  if(parallel) Pair_worker::run(sum_first, sum_second);
  else { sum_first(); sum_second(); }
  return {first.value + second.value, first.gx + second.gx, first.gy + second.gy, first.gz + second.gz};
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_SUM_IN_HALVES_H
