// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The value of a tensor Chebyshev series at a point, sum_ijk c_ijk A_i B_j C_k, given the
// polynomials' values A, B, C in the three coordinates: the far field's share of every call (a few
// hundred to a thousand coefficients, besides the few hundred centres of the leaf summed directly).
//
// Why per-processor versions: the project builds for the baseline x86-64 (SSE2: two doubles at a
// time), and this loop, unlike the kernel sums, needs no intrinsics to vectorize (both passes run
// over a contiguous index, no reduction), so the same source is compiled again for AVX2+FMA and for
// AVX-512 and chosen once at run time, as cubic_kernel_sum.h does. Measured on the far field of a
// fitted model (ad hoc harness, one thread, queries in the meshers' coherent order): see
// benchmark/README.md, "Far-field evaluation".

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHEBYSHEV_CONTRACTION_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHEBYSHEV_CONTRACTION_H

#include <CGAL/Variational_implicit_3/internal/simd_level.h>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// The largest number of coefficients per axis the contraction takes (degree 16).
constexpr int chebyshev_contraction_max_terms = 17;

#if defined(__GNUC__) || defined(__clang__)
#  define CGAL_VARIATIONAL_IMPLICIT_3_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#  define CGAL_VARIATIONAL_IMPLICIT_3_ALWAYS_INLINE inline
#endif

// c holds n^3 numbers, c[(i n + j) n + k]. First g_jk = sum_i A_i c_ijk (the long pass, n^3
// multiply-adds over contiguous jk), then u_k = sum_j B_j g_jk, then the n-term dot product with C.
CGAL_VARIATIONAL_IMPLICIT_3_ALWAYS_INLINE double chebyshev_contraction_body(int n, const double* c, const double* A,
                                                                            const double* B, const double* C)
{
  constexpr int m = chebyshev_contraction_max_terms;
  const int nn = n * n;
  double g[m * m], u[m];
  for(int jk = 0; jk < nn; ++jk) g[jk] = A[0] * c[jk];
  for(int i = 1; i < n; ++i) {
    const double a = A[i];
    const double* ci = c + i * nn;
    for(int jk = 0; jk < nn; ++jk) g[jk] += a * ci[jk];
  }
  for(int k = 0; k < n; ++k) u[k] = B[0] * g[k];
  for(int j = 1; j < n; ++j) {
    const double b = B[j];
    const double* gj = g + j * n;
    for(int k = 0; k < n; ++k) u[k] += b * gj[k];
  }
  double v = 0;
  for(int k = 0; k < n; ++k) v += u[k] * C[k];
  return v;
}

inline double chebyshev_contraction_plain(int n, const double* c, const double* A, const double* B, const double* C)
{
  return chebyshev_contraction_body(n, c, A, B, C);
}

#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD
__attribute__((target("avx2,fma"))) inline double chebyshev_contraction_avx2(int n, const double* c, const double* A,
                                                                             const double* B, const double* C)
{
  return chebyshev_contraction_body(n, c, A, B, C);
}

__attribute__((target("avx512f,avx2,fma"))) inline double
chebyshev_contraction_avx512(int n, const double* c, const double* A, const double* B, const double* C)
{
  return chebyshev_contraction_body(n, c, A, B, C);
}
#endif

/// sum_{i,j,k < n} c[(i n + j) n + k] A[i] B[j] C[k], n <= 17, with the machine's widest vectors.
inline double chebyshev_contraction(int n, const double* c, const double* A, const double* B, const double* C)
{
  typedef double (*Contraction)(int, const double*, const double*, const double*, const double*);
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD
  static const Contraction f = for_simd_level(Contraction(&chebyshev_contraction_plain),
                                              Contraction(&chebyshev_contraction_avx2),
                                              Contraction(&chebyshev_contraction_avx512));
#else
  static const Contraction f = &chebyshev_contraction_plain;
#endif
  return f(n, c, A, B, C);
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHEBYSHEV_CONTRACTION_H
