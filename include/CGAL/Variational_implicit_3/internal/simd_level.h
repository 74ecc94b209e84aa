// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The widest vector instructions this processor runs, found once. The project builds for the
// baseline x86-64 (SSE2), so a portable binary carries its hot loops also compiled for AVX2+FMA and
// AVX-512 (the target attribute) and picks one version at run time with this.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SIMD_LEVEL_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SIMD_LEVEL_H

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && \
    !defined(CGAL_VARIATIONAL_IMPLICIT_3_NO_SIMD)
#  define CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD 1
#  include <immintrin.h>
#endif

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

enum class Simd_level { scalar, avx2_fma, avx512 };

/// The processor's vector level (thread-safe static initialization; `scalar` off x86-64).
inline Simd_level simd_level()
{
  static const Simd_level level = [] {
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD
    __builtin_cpu_init();
    if(__builtin_cpu_supports("avx512f")) return Simd_level::avx512;
    if(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Simd_level::avx2_fma;
#endif
    return Simd_level::scalar;
  }();
  return level;
}

/// One of three versions of a function, by the processor's vector level.
template <class F>
F for_simd_level(F scalar, F avx2_fma, F avx512)
{
  switch(simd_level()) {
  case Simd_level::avx512: return avx512;
  case Simd_level::avx2_fma: return avx2_fma;
  default: return scalar;
  }
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SIMD_LEVEL_H
