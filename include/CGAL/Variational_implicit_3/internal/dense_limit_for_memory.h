// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The machine's memory, and the default dense limit it allows. Up to the dense limit the fit's
// solves extend one Cholesky factor (O(n^2 k) for k new constraints); beyond it every solve is a
// fresh conjugate-gradient iteration of O(n^2) products, and thin pairs (close, nearly opposite
// constraints) make it slow to converge: beast past 16,000 centres took 200-340 iterations, 20-50 s a
// round, where the factor's extension took 3-4 s (benchmark/README.md). So the limit is as high as
// two fifths of the memory allow, by a bound three times what a fit touches.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DENSE_LIMIT_FOR_MEMORY_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DENSE_LIMIT_FOR_MEMORY_H

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <unistd.h>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Physical memory in bytes (0 if unknown).
inline double physical_memory_bytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return (pages > 0 && size > 0) ? double(pages) * double(size) : 0.0;
}

/// Peak bytes of the dense solver's factor at `n` constraints per n^2: 8-byte entries, with the copy
/// made while it grows. A bound: a fit reserves the factor once and touches its lower triangle, about
/// 4 n^2 bytes (beast at 18,700 centres: 1.8 GB for the whole process).
constexpr double dense_bytes_per_square = 8.0 * 1.6;

/// The least and the most default dense limit. The least is the fixed default of earlier versions
/// (its factor 3.3 GB by the bound above, 1 GB touched); the most keeps a default fit's factor
/// within 13 GB by the bound (4 GB touched) however large the machine.
constexpr std::size_t least_default_dense_limit = 16000, most_default_dense_limit = 32000;

/// The share of the machine's memory the default dense limit's factor may take by that bound.
constexpr double dense_memory_share = 0.4;

/// The default dense limit on a machine of `memory` bytes: the largest multiple of 100 whose factor's
/// bound takes at most `dense_memory_share` of it, within [least_default_dense_limit,
/// most_default_dense_limit] (the least where the memory is unknown). A 25 GB machine gets 28,100.
inline std::size_t dense_limit_for_memory(double memory)
{
  const double n = std::floor(std::sqrt((std::max)(memory, 0.0) * dense_memory_share / dense_bytes_per_square) / 100);
  return std::size_t((std::min)((std::max)(100 * n, double(least_default_dense_limit)), double(most_default_dense_limit)));
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DENSE_LIMIT_FOR_MEMORY_H
