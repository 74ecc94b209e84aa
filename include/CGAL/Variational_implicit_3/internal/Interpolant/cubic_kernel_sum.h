// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Direct summation of the cubic radial basis, f(p) = sum_i w_i |p - c_i|^3, and of its gradient, over
// centres stored as structure-of-arrays. These loops are the package's hottest code: the meshers call
// the functor one point at a time, millions of times.
//
// Why intrinsics by hand: GCC vectorizes neither the sqrt (errno semantics, unless the *user* compiles
// with -fno-math-errno) nor the floating-point reduction (without -ffast-math), and target_clones does
// not combine with per-function optimize options. So the AVX-512 and AVX2+FMA loops are written with
// intrinsics, compiled per function with the target attribute, and chosen once at run time from the
// processor's features: a portable binary uses the machine's widest vectors. Elsewhere a plain loop runs.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_KERNEL_SUM_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_KERNEL_SUM_H

#include <CGAL/Variational_implicit_3/internal/simd_level.h>

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Centres and weights as separate contiguous arrays (what the vector loops want).
struct Cubic_centers_view
{
  const double* x;
  const double* y;
  const double* z;
  const double* w;
  std::size_t n;

  /// Centres [b, e).
  Cubic_centers_view range(std::size_t b, std::size_t e) const { return {x + b, y + b, z + b, w + b, e - b}; }
};

/// A value and gradient, summed over centres.
struct Value_and_gradient
{
  double value, gx, gy, gz;

  double gradient_norm() const { return std::sqrt(gx * gx + gy * gy + gz * gz); }

  friend Value_and_gradient operator+(const Value_and_gradient& a, const Value_and_gradient& b)
  {
    return {a.value + b.value, a.gx + b.gx, a.gy + b.gy, a.gz + b.gz};
  }
};

inline double cubic_sum_scalar(const Cubic_centers_view& c, std::size_t begin, double px, double py,
                               double pz)
{
  double s = 0;
  for(std::size_t i = begin; i < c.n; ++i) {
    const double dx = px - c.x[i], dy = py - c.y[i], dz = pz - c.z[i];
    const double r2 = dx * dx + dy * dy + dz * dz;
    s += c.w[i] * (r2 * std::sqrt(r2));
  }
  return s;
}

/// Adds sum_i w_i |p-c_i| (p-c_i) (without the factor 3) and the value for i >= begin to `g`.
inline void cubic_sum_and_gradient_scalar(const Cubic_centers_view& c, std::size_t begin, double px,
                                          double py, double pz, Value_and_gradient& g)
{
  for(std::size_t i = begin; i < c.n; ++i) {
    const double dx = px - c.x[i], dy = py - c.y[i], dz = pz - c.z[i];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double wr = c.w[i] * std::sqrt(r2);
    g.value += wr * r2;
    g.gx += wr * dx;
    g.gy += wr * dy;
    g.gz += wr * dz;
  }
}

#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD

__attribute__((target("avx512f"))) inline double cubic_sum_avx512(const Cubic_centers_view& c, double px,
                                                                  double py, double pz)
{
  const __m512d X = _mm512_set1_pd(px), Y = _mm512_set1_pd(py), Z = _mm512_set1_pd(pz);
  __m512d s0 = _mm512_setzero_pd(), s1 = _mm512_setzero_pd();
  std::size_t i = 0;
  for(; i + 16 <= c.n; i += 16) {  // two independent chains hide the sqrt latency
    __m512d dx = _mm512_sub_pd(X, _mm512_loadu_pd(c.x + i));
    __m512d dy = _mm512_sub_pd(Y, _mm512_loadu_pd(c.y + i));
    __m512d dz = _mm512_sub_pd(Z, _mm512_loadu_pd(c.z + i));
    __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    s0 = _mm512_fmadd_pd(_mm512_loadu_pd(c.w + i), _mm512_mul_pd(r2, _mm512_sqrt_pd(r2)), s0);
    dx = _mm512_sub_pd(X, _mm512_loadu_pd(c.x + i + 8));
    dy = _mm512_sub_pd(Y, _mm512_loadu_pd(c.y + i + 8));
    dz = _mm512_sub_pd(Z, _mm512_loadu_pd(c.z + i + 8));
    r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    s1 = _mm512_fmadd_pd(_mm512_loadu_pd(c.w + i + 8), _mm512_mul_pd(r2, _mm512_sqrt_pd(r2)), s1);
  }
  for(; i + 8 <= c.n; i += 8) {
    const __m512d dx = _mm512_sub_pd(X, _mm512_loadu_pd(c.x + i));
    const __m512d dy = _mm512_sub_pd(Y, _mm512_loadu_pd(c.y + i));
    const __m512d dz = _mm512_sub_pd(Z, _mm512_loadu_pd(c.z + i));
    const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    s0 = _mm512_fmadd_pd(_mm512_loadu_pd(c.w + i), _mm512_mul_pd(r2, _mm512_sqrt_pd(r2)), s0);
  }
  return _mm512_reduce_add_pd(_mm512_add_pd(s0, s1)) + cubic_sum_scalar(c, i, px, py, pz);
}

__attribute__((target("avx512f"))) inline Value_and_gradient
cubic_sum_and_gradient_avx512(const Cubic_centers_view& c, double px, double py, double pz)
{
  const __m512d X = _mm512_set1_pd(px), Y = _mm512_set1_pd(py), Z = _mm512_set1_pd(pz);
  __m512d s = _mm512_setzero_pd(), sx = _mm512_setzero_pd(), sy = _mm512_setzero_pd(),
          sz = _mm512_setzero_pd();
  std::size_t i = 0;
  for(; i + 8 <= c.n; i += 8) {
    const __m512d dx = _mm512_sub_pd(X, _mm512_loadu_pd(c.x + i));
    const __m512d dy = _mm512_sub_pd(Y, _mm512_loadu_pd(c.y + i));
    const __m512d dz = _mm512_sub_pd(Z, _mm512_loadu_pd(c.z + i));
    const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    const __m512d wr = _mm512_mul_pd(_mm512_loadu_pd(c.w + i), _mm512_sqrt_pd(r2));
    s = _mm512_fmadd_pd(wr, r2, s);
    sx = _mm512_fmadd_pd(wr, dx, sx);
    sy = _mm512_fmadd_pd(wr, dy, sy);
    sz = _mm512_fmadd_pd(wr, dz, sz);
  }
  Value_and_gradient g{_mm512_reduce_add_pd(s), _mm512_reduce_add_pd(sx), _mm512_reduce_add_pd(sy),
                       _mm512_reduce_add_pd(sz)};
  cubic_sum_and_gradient_scalar(c, i, px, py, pz, g);
  return g;
}

__attribute__((target("avx2,fma"))) inline double hsum_avx2(__m256d v)
{
  const __m128d lo = _mm256_castpd256_pd128(v), hi = _mm256_extractf128_pd(v, 1);
  const __m128d s = _mm_add_pd(lo, hi);
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

__attribute__((target("avx2,fma"))) inline double cubic_sum_avx2(const Cubic_centers_view& c, double px,
                                                                 double py, double pz)
{
  const __m256d X = _mm256_set1_pd(px), Y = _mm256_set1_pd(py), Z = _mm256_set1_pd(pz);
  __m256d s0 = _mm256_setzero_pd(), s1 = _mm256_setzero_pd();
  std::size_t i = 0;
  for(; i + 8 <= c.n; i += 8) {
    __m256d dx = _mm256_sub_pd(X, _mm256_loadu_pd(c.x + i));
    __m256d dy = _mm256_sub_pd(Y, _mm256_loadu_pd(c.y + i));
    __m256d dz = _mm256_sub_pd(Z, _mm256_loadu_pd(c.z + i));
    __m256d r2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
    s0 = _mm256_fmadd_pd(_mm256_loadu_pd(c.w + i), _mm256_mul_pd(r2, _mm256_sqrt_pd(r2)), s0);
    dx = _mm256_sub_pd(X, _mm256_loadu_pd(c.x + i + 4));
    dy = _mm256_sub_pd(Y, _mm256_loadu_pd(c.y + i + 4));
    dz = _mm256_sub_pd(Z, _mm256_loadu_pd(c.z + i + 4));
    r2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
    s1 = _mm256_fmadd_pd(_mm256_loadu_pd(c.w + i + 4), _mm256_mul_pd(r2, _mm256_sqrt_pd(r2)), s1);
  }
  return hsum_avx2(_mm256_add_pd(s0, s1)) + cubic_sum_scalar(c, i, px, py, pz);
}

__attribute__((target("avx2,fma"))) inline Value_and_gradient
cubic_sum_and_gradient_avx2(const Cubic_centers_view& c, double px, double py, double pz)
{
  const __m256d X = _mm256_set1_pd(px), Y = _mm256_set1_pd(py), Z = _mm256_set1_pd(pz);
  __m256d s = _mm256_setzero_pd(), sx = _mm256_setzero_pd(), sy = _mm256_setzero_pd(),
          sz = _mm256_setzero_pd();
  std::size_t i = 0;
  for(; i + 4 <= c.n; i += 4) {
    const __m256d dx = _mm256_sub_pd(X, _mm256_loadu_pd(c.x + i));
    const __m256d dy = _mm256_sub_pd(Y, _mm256_loadu_pd(c.y + i));
    const __m256d dz = _mm256_sub_pd(Z, _mm256_loadu_pd(c.z + i));
    const __m256d r2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
    const __m256d wr = _mm256_mul_pd(_mm256_loadu_pd(c.w + i), _mm256_sqrt_pd(r2));
    s = _mm256_fmadd_pd(wr, r2, s);
    sx = _mm256_fmadd_pd(wr, dx, sx);
    sy = _mm256_fmadd_pd(wr, dy, sy);
    sz = _mm256_fmadd_pd(wr, dz, sz);
  }
  Value_and_gradient g{hsum_avx2(s), hsum_avx2(sx), hsum_avx2(sy), hsum_avx2(sz)};
  cubic_sum_and_gradient_scalar(c, i, px, py, pz, g);
  return g;
}

#endif // CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD

/// The kernels for this processor, chosen once (thread-safe static initialization).
struct Cubic_kernels
{
  double (*sum)(const Cubic_centers_view&, double, double, double);
  Value_and_gradient (*sum_and_gradient)(const Cubic_centers_view&, double, double, double);
  const char* name;
};

inline double cubic_sum_plain(const Cubic_centers_view& c, double px, double py, double pz)
{
  return cubic_sum_scalar(c, 0, px, py, pz);
}

inline Value_and_gradient cubic_sum_and_gradient_plain(const Cubic_centers_view& c, double px, double py,
                                                       double pz)
{
  Value_and_gradient g{0, 0, 0, 0};
  cubic_sum_and_gradient_scalar(c, 0, px, py, pz, g);
  return g;
}

inline const Cubic_kernels& cubic_kernels()
{
  static const Cubic_kernels k = [] {
    const Cubic_kernels plain{&cubic_sum_plain, &cubic_sum_and_gradient_plain, "scalar"};
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD
    return for_simd_level(plain, Cubic_kernels{&cubic_sum_avx2, &cubic_sum_and_gradient_avx2, "avx2"},
                          Cubic_kernels{&cubic_sum_avx512, &cubic_sum_and_gradient_avx512, "avx512"});
#else
    return plain;
#endif
  }();
  return k;
}

/// sum_i w_i |p - c_i|^3
inline double cubic_sum(const Cubic_centers_view& c, double px, double py, double pz)
{
  return cubic_kernels().sum(c, px, py, pz);
}

/// sum_i w_i |p - c_i|^3 and its gradient sum_i 3 w_i |p - c_i| (p - c_i).
inline Value_and_gradient cubic_sum_and_gradient(const Cubic_centers_view& c, double px, double py, double pz)
{
  Value_and_gradient g = cubic_kernels().sum_and_gradient(c, px, py, pz);
  g.gx *= 3;
  g.gy *= 3;
  g.gz *= 3;
  return g;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_KERNEL_SUM_H
