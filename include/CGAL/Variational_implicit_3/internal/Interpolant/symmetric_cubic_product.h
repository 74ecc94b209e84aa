// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// q = A p for the cubic kernel matrix of a point set with itself, A_ij = |x_i - x_j|^3: the iterative
// solver's product, once per conjugate-gradient iteration. The sums are bound by the square root
// (benchmark/README.md, "Far-field evaluation"), and A is symmetric, so each root here serves both
// of its entries: the points are cut into tiles of `symmetric_product_tile` and every pair of tiles
// (a < b) is visited once, adding A_ab p_b to q_a and A_ab^T p_a to q_b. That halves the roots
// against row-by-row sums (cubic_kernel_sum.h).
//
// Deterministic on any number of threads: the tile pairs are dealt, in a fixed order, to a fixed
// number of stripes, each of which sums into its own vector serially; the stripes run in parallel and
// are added in their order at the end.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SYMMETRIC_CUBIC_PRODUCT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SYMMETRIC_CUBIC_PRODUCT_H

#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>
#include <CGAL/Variational_implicit_3/internal/simd_level.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

constexpr std::size_t symmetric_product_tile = 256;
constexpr std::size_t symmetric_product_stripes = 16;

// Adds A_ab p_b to qa and A_ab^T p_a to qb for two disjoint tiles a = [0, na), b = [0, nb).
inline void cubic_tile_pair_scalar(const Cubic_centers_view& a, const Cubic_centers_view& b, std::size_t j0,
                                   double* qa, double* qb)
{
  for(std::size_t i = 0; i < a.n; ++i) {
    double s = 0;
    for(std::size_t j = j0; j < b.n; ++j) {
      const double dx = a.x[i] - b.x[j], dy = a.y[i] - b.y[j], dz = a.z[i] - b.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double k = r2 * std::sqrt(r2);
      s += k * b.w[j];
      qb[j] += k * a.w[i];
    }
    qa[i] += s;
  }
}

inline void cubic_tile_pair_plain(const Cubic_centers_view& a, const Cubic_centers_view& b, double* qa, double* qb)
{
  cubic_tile_pair_scalar(a, b, 0, qa, qb);
}

#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD

__attribute__((target("avx512f"))) inline void cubic_tile_pair_avx512(const Cubic_centers_view& a,
                                                                      const Cubic_centers_view& b, double* qa,
                                                                      double* qb)
{
  const std::size_t nb = b.n - b.n % 8;
  for(std::size_t i = 0; i < a.n; ++i) {
    const __m512d X = _mm512_set1_pd(a.x[i]), Y = _mm512_set1_pd(a.y[i]), Z = _mm512_set1_pd(a.z[i]);
    const __m512d P = _mm512_set1_pd(a.w[i]);
    __m512d s = _mm512_setzero_pd();
    for(std::size_t j = 0; j < nb; j += 8) {
      const __m512d dx = _mm512_sub_pd(X, _mm512_loadu_pd(b.x + j));
      const __m512d dy = _mm512_sub_pd(Y, _mm512_loadu_pd(b.y + j));
      const __m512d dz = _mm512_sub_pd(Z, _mm512_loadu_pd(b.z + j));
      const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
      const __m512d k = _mm512_mul_pd(r2, _mm512_sqrt_pd(r2));
      s = _mm512_fmadd_pd(k, _mm512_loadu_pd(b.w + j), s);
      _mm512_storeu_pd(qb + j, _mm512_fmadd_pd(k, P, _mm512_loadu_pd(qb + j)));
    }
    qa[i] += _mm512_reduce_add_pd(s);
  }
  cubic_tile_pair_scalar(a, b, nb, qa, qb);
}

__attribute__((target("avx2,fma"))) inline void cubic_tile_pair_avx2(const Cubic_centers_view& a,
                                                                     const Cubic_centers_view& b, double* qa,
                                                                     double* qb)
{
  const std::size_t nb = b.n - b.n % 4;
  for(std::size_t i = 0; i < a.n; ++i) {
    const __m256d X = _mm256_set1_pd(a.x[i]), Y = _mm256_set1_pd(a.y[i]), Z = _mm256_set1_pd(a.z[i]);
    const __m256d P = _mm256_set1_pd(a.w[i]);
    __m256d s = _mm256_setzero_pd();
    for(std::size_t j = 0; j < nb; j += 4) {
      const __m256d dx = _mm256_sub_pd(X, _mm256_loadu_pd(b.x + j));
      const __m256d dy = _mm256_sub_pd(Y, _mm256_loadu_pd(b.y + j));
      const __m256d dz = _mm256_sub_pd(Z, _mm256_loadu_pd(b.z + j));
      const __m256d r2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
      const __m256d k = _mm256_mul_pd(r2, _mm256_sqrt_pd(r2));
      s = _mm256_fmadd_pd(k, _mm256_loadu_pd(b.w + j), s);
      _mm256_storeu_pd(qb + j, _mm256_fmadd_pd(k, P, _mm256_loadu_pd(qb + j)));
    }
    qa[i] += hsum_avx2(s);
  }
  cubic_tile_pair_scalar(a, b, nb, qa, qb);
}

#endif // CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD

typedef void (*Cubic_tile_pair_kernel)(const Cubic_centers_view&, const Cubic_centers_view&, double*, double*);

inline Cubic_tile_pair_kernel cubic_tile_pair_kernel()
{
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD
  static const Cubic_tile_pair_kernel k = for_simd_level(Cubic_tile_pair_kernel(&cubic_tile_pair_plain),
                                                         Cubic_tile_pair_kernel(&cubic_tile_pair_avx2),
                                                         Cubic_tile_pair_kernel(&cubic_tile_pair_avx512));
#else
  static const Cubic_tile_pair_kernel k = &cubic_tile_pair_plain;
#endif
  return k;
}

/// q_i = sum_j p_j |c_i - c_j|^3 for the points and weights p of `c`; q holds c.n numbers.
inline void symmetric_cubic_product(const Cubic_centers_view& c, double* q)
{
  const std::size_t n = c.n, T = symmetric_product_tile;
  const std::size_t tiles = (n + T - 1) / T;
  if(tiles < 2) {  // too small to share roots: row sums
    for(std::size_t i = 0; i < n; ++i) q[i] = cubic_sum(c, c.x[i], c.y[i], c.z[i]);
    return;
  }
  auto tile = [&](std::size_t t) { return c.range(t * T, (std::min)(n, (t + 1) * T)); };
  const std::size_t S = symmetric_product_stripes;
  std::vector<double> stripes(S * n, 0.0);
  const Cubic_tile_pair_kernel pair_kernel = cubic_tile_pair_kernel();
  parallel_for_ranges(S, 1, [&](std::size_t sb, std::size_t se) {
    for(std::size_t s = sb; s < se; ++s) {
      double* out = stripes.data() + s * n;
      // Tile pairs a <= b, numbered row by row; pair number k goes to stripe k mod S.
      std::size_t k = 0;
      for(std::size_t a = 0; a < tiles; ++a)
        for(std::size_t b = a; b < tiles; ++b, ++k) {
          if(k % S != s) continue;
          const Cubic_centers_view A = tile(a);
          if(a == b) {  // within a tile: row sums (a tile's own pairs are 1/tiles of the work)
            for(std::size_t i = 0; i < A.n; ++i) out[a * T + i] += cubic_sum(A, A.x[i], A.y[i], A.z[i]);
          } else {
            pair_kernel(A, tile(b), out + a * T, out + b * T);
          }
        }
    }
  });
  parallel_for_ranges(n, 4096, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) {
      double sum = 0;
      for(std::size_t s = 0; s < S; ++s) sum += stripes[s * n + i];
      q[i] = sum;
    }
  });
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SYMMETRIC_CUBIC_PRODUCT_H
