// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Direct summation for one point on two cores: the centres split at a fixed index into two halves,
// the second summed by the Pair_worker while the caller sums the first. The split depends only on
// the number of centres, never on which thread ran which half, so the result is the same bits with
// or without the worker; batch evaluation, already parallel over points, runs the same arithmetic
// without it (Pair_worker stays out of parallel loops), and its values equal the single-point ones.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_SUM_IN_HALVES_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_SUM_IN_HALVES_H

#include <CGAL/Variational_implicit_3/internal/Interpolant/Pair_worker.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>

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

/// `sum(c, px, py, pz)` (cubic_sum or cubic_sum_and_gradient) as the sum of its two halves, the
/// second on the Pair_worker when it is free and allowed (it is not inside the package's parallel
/// loops, which are already parallel over points).
template <class Sum>
auto sum_in_halves(const Cubic_centers_view& c, double px, double py, double pz, const Sum& sum)
{
  const std::size_t h = cubic_split_index(c.n);
  if(h == c.n) return sum(c, px, py, pz);
  decltype(sum(c, px, py, pz)) first{}, second{};
  Pair_worker::run([&] { first = sum(c.range(0, h), px, py, pz); },
                   [&] { second = sum(c.range(h, c.n), px, py, pz); });
  return first + second;
}

/// cubic_sum() in two halves.
inline double cubic_sum_in_halves(const Cubic_centers_view& c, double px, double py, double pz)
{
  return sum_in_halves(c, px, py, pz, &cubic_sum);
}

/// cubic_sum_and_gradient() in two halves.
inline Value_and_gradient cubic_sum_and_gradient_in_halves(const Cubic_centers_view& c, double px, double py,
                                                           double pz)
{
  return sum_in_halves(c, px, py, pz, &cubic_sum_and_gradient);
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_SUM_IN_HALVES_H
