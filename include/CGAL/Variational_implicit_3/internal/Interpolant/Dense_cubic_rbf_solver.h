// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The dense solver for the cubic RBF interpolation system
//
//     [ A   P ] [w]   [h]        A_ij = |x_i - x_j|^3,   P_i = [1 x_i y_i z_i],
//     [ P^T 0 ] [c] = [0],
//
// which is symmetric but indefinite. phi(r) = r^3 is conditionally positive definite of order 2, so
// A is positive definite on the null space of P^T. We parametrize that null space with a *local*
// basis: four well-spread "base" points b_0..b_3 carry the polynomial, and every other point i gets
// the basis vector e_i - sum_k lambda_ik e_{b_k}, lambda_i being the barycentric coordinates of x_i in
// the base tetrahedron (so that P^T of the vector vanishes). In that basis the reduced matrix
//
//     B_ij = A_ij - lambda_j . a_i - lambda_i . a_j + lambda_i^T A_bb lambda_j,   a_i = (A_{i b_k})_k,
//
// is symmetric positive definite and is factored by Cholesky (half the flops of an LU of the full
// system). Unlike an orthonormal null-space basis (Householder QR of P), this basis does not change
// when points are added: adding k constraints to n extends the factor by a block row,
//
//     L21 = B21 L11^-T,   L22 = chol(B22 - L21 L21^T),
//
// at O(n^2 k) cost instead of a fresh O(n^3) factorization. That is what the fitting loop does between
// iterations. The dense kernels (TRSM, SYRK, POTRF) go to OpenBLAS/LAPACKE through Eigen when the
// build has them.
//
// Accuracy: the solution is refined against the full system (residuals by direct summation, O(N^2))
// until the residual stops improving, or reaches a target the caller may set. Should Cholesky break
// down (numerically coincident points), the solver falls back to a partially pivoted LU of the full
// system, for this and later solves.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DENSE_CUBIC_RBF_SOLVER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DENSE_CUBIC_RBF_SOLVER_H

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/cancel_flag.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <CGAL/assertions.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

// The reduced matrix's entries are filled a column at a time (contiguous in the column-major factor;
// a row at a time strides by the leading dimension and thrashes the TLB at large N). For column s
// and rows r, with the non-base points' data as structure-of-arrays,
//
//     B_rs = phi(x_r, x_s) - lambda_s . a_r + lambda_r . (t_s - a_s).
//
// As in cubic_kernel_sum.h, GCC vectorizes neither the sqrt nor this loop as written, so the
// AVX-512 and AVX2 loops use intrinsics and are chosen once at run time.
struct Reduced_rows
{
  const double* x;
  const double* y;
  const double* z;
  const double* l[4];  // lambda_r, one array per component
  const double* a[4];  // a_r
};

struct Reduced_column
{
  double x, y, z;
  double l[4];  // lambda_s
  double d[4];  // t_s - a_s
};

inline double reduced_entry_scalar(const Reduced_rows& R, std::size_t r, const Reduced_column& c)
{
  const double dx = R.x[r] - c.x, dy = R.y[r] - c.y, dz = R.z[r] - c.z;
  const double d2 = dx * dx + dy * dy + dz * dz;
  const double u = c.l[0] * R.a[0][r] + c.l[1] * R.a[1][r] + c.l[2] * R.a[2][r] + c.l[3] * R.a[3][r];
  const double v = R.l[0][r] * c.d[0] + R.l[1][r] * c.d[1] + R.l[2][r] * c.d[2] + R.l[3][r] * c.d[3];
  return d2 * std::sqrt(d2) - u + v;
}

inline void reduced_column_plain(const Reduced_rows& R, std::size_t begin, std::size_t end, const Reduced_column& c,
                                 double* out)
{
  for(std::size_t r = begin; r < end; ++r) out[r - begin] = reduced_entry_scalar(R, r, c);
}

#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD
__attribute__((target("avx512f"))) inline void reduced_column_avx512(const Reduced_rows& R, std::size_t begin,
                                                                     std::size_t end, const Reduced_column& c,
                                                                     double* out)
{
  const __m512d cx = _mm512_set1_pd(c.x), cy = _mm512_set1_pd(c.y), cz = _mm512_set1_pd(c.z);
  __m512d cl[4], cd[4];
  for(int k = 0; k < 4; ++k) {
    cl[k] = _mm512_set1_pd(c.l[k]);
    cd[k] = _mm512_set1_pd(c.d[k]);
  }
  std::size_t r = begin;
  for(; r + 8 <= end; r += 8) {
    const __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(R.x + r), cx);
    const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(R.y + r), cy);
    const __m512d dz = _mm512_sub_pd(_mm512_loadu_pd(R.z + r), cz);
    const __m512d d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    __m512d u = _mm512_mul_pd(cl[0], _mm512_loadu_pd(R.a[0] + r));
    __m512d v = _mm512_mul_pd(cd[0], _mm512_loadu_pd(R.l[0] + r));
    for(int k = 1; k < 4; ++k) {
      u = _mm512_fmadd_pd(cl[k], _mm512_loadu_pd(R.a[k] + r), u);
      v = _mm512_fmadd_pd(cd[k], _mm512_loadu_pd(R.l[k] + r), v);
    }
    const __m512d phi = _mm512_mul_pd(d2, _mm512_sqrt_pd(d2));
    _mm512_storeu_pd(out + (r - begin), _mm512_add_pd(_mm512_sub_pd(phi, u), v));
  }
  for(; r < end; ++r) out[r - begin] = reduced_entry_scalar(R, r, c);
}

__attribute__((target("avx2,fma"))) inline void reduced_column_avx2(const Reduced_rows& R, std::size_t begin,
                                                                    std::size_t end, const Reduced_column& c,
                                                                    double* out)
{
  const __m256d cx = _mm256_set1_pd(c.x), cy = _mm256_set1_pd(c.y), cz = _mm256_set1_pd(c.z);
  __m256d cl[4], cd[4];
  for(int k = 0; k < 4; ++k) {
    cl[k] = _mm256_set1_pd(c.l[k]);
    cd[k] = _mm256_set1_pd(c.d[k]);
  }
  std::size_t r = begin;
  for(; r + 4 <= end; r += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(R.x + r), cx);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(R.y + r), cy);
    const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(R.z + r), cz);
    const __m256d d2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
    __m256d u = _mm256_mul_pd(cl[0], _mm256_loadu_pd(R.a[0] + r));
    __m256d v = _mm256_mul_pd(cd[0], _mm256_loadu_pd(R.l[0] + r));
    for(int k = 1; k < 4; ++k) {
      u = _mm256_fmadd_pd(cl[k], _mm256_loadu_pd(R.a[k] + r), u);
      v = _mm256_fmadd_pd(cd[k], _mm256_loadu_pd(R.l[k] + r), v);
    }
    const __m256d phi = _mm256_mul_pd(d2, _mm256_sqrt_pd(d2));
    _mm256_storeu_pd(out + (r - begin), _mm256_add_pd(_mm256_sub_pd(phi, u), v));
  }
  for(; r < end; ++r) out[r - begin] = reduced_entry_scalar(R, r, c);
}
#endif

typedef void (*Reduced_column_kernel)(const Reduced_rows&, std::size_t, std::size_t, const Reduced_column&, double*);

inline Reduced_column_kernel reduced_column_kernel()
{
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_X86_SIMD
  static const Reduced_column_kernel k = for_simd_level(Reduced_column_kernel(&reduced_column_plain),
                                                        Reduced_column_kernel(&reduced_column_avx2),
                                                        Reduced_column_kernel(&reduced_column_avx512));
#else
  static const Reduced_column_kernel k = &reduced_column_plain;
#endif
  return k;
}

class Dense_cubic_rbf_solver
{
public:
  /// What the last solve did.
  struct Statistics
  {
    std::size_t refinement_steps = 0;
    bool lu_fallback = false;      ///< the full-system LU was used (Cholesky broke down at some point)
    double max_residual = 0;       ///< max_i |h_i - f(x_i)| after refinement, normalized units
    // Wall-clock split of the last solve (for benchmarks), seconds.
    double seconds_assembly = 0;       ///< filling the new rows of the reduced (or full, for LU) matrix
    double seconds_factorization = 0;  ///< TRSM + SYRK + POTRF of the extension (or the LU)
    double seconds_refinement = 0;     ///< triangular solves, polynomial and iterative refinement
  };

  /// Appends constraints (normalized coordinates, values in normalized units). They take effect at
  /// the next `solve()`.
  void add_constraints(const std::vector<std::array<double, 3>>& points, const std::vector<double>& values)
  {
    CGAL_precondition(points.size() == values.size());
    for(std::size_t i = 0; i < points.size(); ++i) {
      x_.push_back(points[i][0]);
      y_.push_back(points[i][1]);
      z_.push_back(points[i][2]);
      h_.push_back(values[i]);
    }
  }

  /// Announces that about `n` constraints will be added in all; the factor's storage is then
  /// allocated once for them (as address space: only what is used is touched).
  void reserve(std::size_t n) { capacity_hint_ = n; }

  /// The number of constraints added so far.
  std::size_t size() const { return h_.size(); }

  /// A flag polled between blocks of the factor's extension (extension_rows rows each): once raised,
  /// solve() throws Interrupted_error and the factor stays as the last finished solve left it. The
  /// Cholesky of the new rows' own block, one call, is not split (a second for 5,000 new rows).
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_ = flag; }

  /// Refinement stops once the largest residual is at most `target` (normalized units; 0, the
  /// default: only once it stops improving). Each refinement step solves with the whole factor twice
  /// and sums the residuals directly: 0.3 s at 19,000 constraints on one thread.
  void set_residual_target(double target) { residual_target_ = target; }

  /// Bytes the factorization of `n` constraints needs (the dense factor, plus the full system for
  /// the LU fallback's worst case is not counted).
  static double bytes_for(std::size_t n) { return 8.0 * double(n) * double(n); }

  /// Solves with all constraints added so far, extending the previous factorization where it can.
  /// \throws Invalid_input_error if fewer than four constraints, or all are coplanar.
  /// \throws Numerical_error if even the LU fallback finds the system singular.
  /// \throws Interrupted_error once the cancel flag is raised between blocks of the extension.
  void solve()
  {
    const std::size_t N = size();
    if(N < 4) throw Invalid_input_error("at least 4 points are needed, got " + std::to_string(N));
    if(!has_base_) choose_base();
    for(std::size_t i = nonbase_.size() + 4; i < N; ++i) append_nonbase(i);

    seconds_assembly_ = seconds_factorization_ = 0;
    if(!use_lu_ && !extend_cholesky()) use_lu_ = true;
    if(use_lu_) factor_lu();

    const auto t_refine = Clock::now();
    std::vector<double> rhs = h_;
    std::vector<double> w(N, 0.0), dw;
    std::array<double, 4> c{{0, 0, 0, 0}}, dc;
    solve_with_factor(rhs, w, c);
    stats_ = Statistics();
    stats_.lu_fallback = use_lu_;
    stats_.seconds_assembly = seconds_assembly_;
    stats_.seconds_factorization = seconds_factorization_;
    // Iterative refinement against the full system.
    double hmax = 0;
    for(double v : h_) hmax = (std::max)(hmax, std::abs(v));
    double best = residual(w, c, rhs);
    const double good_enough = (std::max)(residual_target_, 1e-15 * (std::max)(hmax, 1e-300));
    for(int step = 0; step < 4 && best > good_enough; ++step) {
      solve_with_factor(rhs, dw, dc);
      std::vector<double> w2(N);
      for(std::size_t i = 0; i < N; ++i) w2[i] = w[i] + dw[i];
      std::array<double, 4> c2;
      for(int k = 0; k < 4; ++k) c2[k] = c[k] + dc[k];
      std::vector<double> rhs2;
      const double r2 = residual(w2, c2, rhs2);
      if(!(r2 < best)) break;
      w.swap(w2);
      c = c2;
      rhs.swap(rhs2);
      best = r2;
      ++stats_.refinement_steps;
    }
    stats_.max_residual = best;
    stats_.seconds_refinement = seconds_since(t_refine);
    weights_.swap(w);
    polynomial_ = c;
  }

  /// The weights, one per constraint in the order added.
  const std::vector<double>& weights() const { return weights_; }
  /// b, a_x, a_y, a_z of the polynomial b + a.x.
  const std::array<double, 4>& polynomial() const { return polynomial_; }
  const Statistics& statistics() const { return stats_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }
  /// The constraints' values, in the order added.
  const std::vector<double>& values() const { return h_; }

private:
  typedef std::chrono::steady_clock Clock;
  static double seconds_since(Clock::time_point t)
  {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }

  static double phi(double ax, double ay, double az, double bx, double by, double bz)
  {
    const double dx = ax - bx, dy = ay - by, dz = az - bz;
    const double r2 = dx * dx + dy * dy + dz * dz;
    return r2 * std::sqrt(r2);
  }
  double phi(std::size_t i, std::size_t j) const { return phi(x_[i], y_[i], z_[i], x_[j], y_[j], z_[j]); }

  // Four points spanning a tetrahedron of large volume (greedy: far apart, far from their line, far
  // from their plane), so the barycentric coordinates of the others stay moderate.
  void choose_base()
  {
    const std::size_t N = size();
    auto point = [&](std::size_t i) { return Eigen::Vector3d(x_[i], y_[i], z_[i]); };
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < N; ++i) centroid += point(i);
    centroid /= double(N);
    auto argmax = [&](auto&& score) {
      std::size_t best = 0;
      double s = -1;
      for(std::size_t i = 0; i < N; ++i) {
        const double v = score(point(i));
        if(v > s) { s = v; best = i; }
      }
      return std::make_pair(best, s);
    };
    const std::size_t b0 = argmax([&](const Eigen::Vector3d& p) { return (p - centroid).squaredNorm(); }).first;
    const auto [b1, d01] = argmax([&](const Eigen::Vector3d& p) { return (p - point(b0)).squaredNorm(); });
    const double extent = std::sqrt(d01);
    if(!(extent > 0)) throw Invalid_input_error("all points coincide");
    const Eigen::Vector3d e = (point(b1) - point(b0)).normalized();
    const auto [b2, dl] = argmax([&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d d = p - point(b0);
      return (d - d.dot(e) * e).squaredNorm();
    });
    if(!(std::sqrt(dl) > 1e-9 * extent)) throw Invalid_input_error("all points are collinear");
    const Eigen::Vector3d n = e.cross(point(b2) - point(b0)).normalized();
    const auto [b3, dp] = argmax([&](const Eigen::Vector3d& p) { return std::abs(n.dot(p - point(b0))); });
    if(!(dp > 1e-9 * extent)) throw Invalid_input_error("all points are coplanar");
    base_ = {{b0, b1, b2, b3}};
    Eigen::Matrix4d M;  // columns [1; b_k]
    for(int k = 0; k < 4; ++k) M.col(k) << 1.0, x_[base_[k]], y_[base_[k]], z_[base_[k]];
    Minv_ = M.inverse();
    for(int k = 0; k < 4; ++k)
      for(int l = 0; l < 4; ++l) Abb_(k, l) = phi(base_[k], base_[l]);
    has_base_ = true;
    for(std::size_t i = 0; i < N; ++i) append_nonbase(i);
  }

  // Registers constraint i as a non-base point (its barycentric coordinates and base-row terms).
  void append_nonbase(std::size_t i)
  {
    if(std::find(base_.begin(), base_.end(), i) != base_.end()) return;
    nonbase_.push_back(i);
    const Eigen::Vector4d lambda = Minv_ * Eigen::Vector4d(1.0, x_[i], y_[i], z_[i]);
    Eigen::Vector4d a;
    for(int k = 0; k < 4; ++k) a[k] = phi(i, base_[k]);
    lambda_.push_back(lambda);
    const Eigen::Vector4d t = Abb_ * lambda;
    nbx_.push_back(x_[i]);
    nby_.push_back(y_[i]);
    nbz_.push_back(z_[i]);
    for(int k = 0; k < 4; ++k) {
      nbl_[k].push_back(lambda[k]);
      nba_[k].push_back(a[k]);
      nbd_[k].push_back(t[k] - a[k]);
    }
  }

  // Fills column s of the reduced matrix, rows [begin, end) (indices into nonbase_), into out.
  void reduced_column(std::size_t s, std::size_t begin, std::size_t end, double* out) const
  {
    const Reduced_rows R{nbx_.data(), nby_.data(), nbz_.data(),
                         {nbl_[0].data(), nbl_[1].data(), nbl_[2].data(), nbl_[3].data()},
                         {nba_[0].data(), nba_[1].data(), nba_[2].data(), nba_[3].data()}};
    Reduced_column c;
    c.x = nbx_[s];
    c.y = nby_[s];
    c.z = nbz_[s];
    for(int k = 0; k < 4; ++k) {
      c.l[k] = nbl_[k][s];
      c.d[k] = nbd_[k][s];
    }
    reduced_column_kernel()(R, begin, end, c, out);
  }

  // Makes room for at least n rows of the factor, keeping its lower triangle: up to the reserved
  // capacity at once, else 1.5 times the current size.
  void grow(Eigen::Index n)
  {
    const Eigen::Index old = Eigen::Index(factored_);
    const Eigen::Index reserved = capacity_hint_ > 4 ? Eigen::Index(capacity_hint_ - 4) : 0;
    const Eigen::Index cap = (std::max)(n, reserved > 0 ? reserved : old + old / 2);
    Eigen::MatrixXd bigger(cap, cap);
    parallel_for_ranges(std::size_t(old), 64, [&](std::size_t b, std::size_t e) {
      for(std::size_t s = b; s < e; ++s) {
        const Eigen::Index c = Eigen::Index(s);
        bigger.col(c).segment(c, old - c) = storage_.col(c).segment(c, old - c);
      }
    });
    storage_.swap(bigger);
  }

  // Extends L from `factored_` rows to all non-base points. False if Cholesky breaks down.
  bool extend_cholesky()
  {
    const Eigen::Index n_old = Eigen::Index(factored_), n = Eigen::Index(nonbase_.size());
    if(n == n_old) return true;
    const Eigen::Index k = n - n_old;
    const auto t_assembly = Clock::now();
    if(n > storage_.rows()) grow(n);
    // The new rows' lower-triangular part, column by column: rows [max(n_old, s), n) of column s.
    parallel_for_ranges(std::size_t(n), 16, [&](std::size_t sb, std::size_t se) {
      for(std::size_t s = sb; s < se; ++s) {
        const std::size_t begin = (std::max)(std::size_t(n_old), s);
        reduced_column(s, begin, std::size_t(n), &storage_(Eigen::Index(begin), Eigen::Index(s)));
      }
    });
    seconds_assembly_ += seconds_since(t_assembly);
    const auto t_factor = Clock::now();
    // L21 = B21 L11^-T row block by row block (its rows are independent), then B22 - L21 L21^T
    // column block by column block (a SYRK on the diagonal, a GEMM below): the same flops and
    // kernels as whole calls, with the cancel flag polled between blocks, so that a stop does not
    // wait for the whole extension (3,000 new rows onto 12,000 took 7 s in one call). A stop leaves
    // factored_ as it was: the next solve() assembles the new rows again.
    if(n_old > 0) {
      const auto L11T = storage_.topLeftCorner(n_old, n_old).transpose().triangularView<Eigen::Upper>();
      for(Eigen::Index r = 0; r < k; r += extension_rows) {
        throw_if_cancelled(cancel_);
        auto rows = storage_.block(n_old + r, 0, (std::min)(extension_rows, k - r), n_old);
        L11T.solveInPlace<Eigen::OnTheRight>(rows);
      }
      const auto L21 = storage_.block(n_old, 0, k, n_old);
      for(Eigen::Index c = 0; c < k; c += extension_rows) {
        throw_if_cancelled(cancel_);
        const Eigen::Index b = (std::min)(extension_rows, k - c), below = k - c - b;
        storage_.block(n_old + c, n_old + c, b, b).selfadjointView<Eigen::Lower>().rankUpdate(L21.middleRows(c, b), -1.0);
        if(below > 0)  // columns [0, n_old) are read, columns [n_old + c, n_old + c + b) written
          storage_.block(n_old + c + b, n_old + c, below, b).noalias() -= L21.middleRows(c + b, below) * L21.middleRows(c, b).transpose();
      }
    }
    throw_if_cancelled(cancel_);
    // The in-place blocked Cholesky that Eigen::LLT calls (LAPACKE dpotrf when EIGEN_USE_LAPACKE is
    // defined), without LLT's extra pass for the matrix's L1 norm: that pass reads rows of a
    // column-major matrix (strided) and costs a sizeable fraction of POTRF at large N.
    Eigen::Ref<Eigen::MatrixXd> L22 = storage_.block(n_old, n_old, k, k);
    const Eigen::Index failed = Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(L22);
    seconds_factorization_ += seconds_since(t_factor);
    if(failed != -1) {
      storage_.resize(0, 0);
      factored_ = 0;
      return false;
    }
    factored_ = std::size_t(n);
    return true;
  }

  void factor_lu()
  {
    const std::size_t N = size();
    if(lu_size_ == N) return;
    const auto t_assembly = Clock::now();
    Eigen::MatrixXd K(N + 4, N + 4);
    parallel_for_ranges(N, 16, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i)
        for(std::size_t j = 0; j < N; ++j) K(Eigen::Index(i), Eigen::Index(j)) = phi(i, j);
    });
    for(std::size_t i = 0; i < N; ++i) {
      const double p[4] = {1.0, x_[i], y_[i], z_[i]};
      for(int k = 0; k < 4; ++k) K(Eigen::Index(i), Eigen::Index(N) + k) = K(Eigen::Index(N) + k, Eigen::Index(i)) = p[k];
    }
    K.bottomRightCorner(4, 4).setZero();
    seconds_assembly_ += seconds_since(t_assembly);
    const auto t_factor = Clock::now();
    lu_.compute(K);
    seconds_factorization_ += seconds_since(t_factor);
    const double rcond = lu_.rcond();
    if(!(rcond > 1e-300) || !std::isfinite(rcond))
      throw Numerical_error("the interpolation system is numerically singular (coincident points?)");
    lu_size_ = N;
  }

  // Solves the full system for right-hand side `h` (size N) with the current factorization.
  void solve_with_factor(const std::vector<double>& h, std::vector<double>& w, std::array<double, 4>& c) const
  {
    const std::size_t N = size();
    w.assign(N, 0.0);
    if(use_lu_) {
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(N) + 4);
      for(std::size_t i = 0; i < N; ++i) rhs[Eigen::Index(i)] = h[i];
      const Eigen::VectorXd sol = lu_.solve(rhs);
      for(std::size_t i = 0; i < N; ++i) w[i] = sol[Eigen::Index(i)];
      for(int k = 0; k < 4; ++k) c[k] = sol[Eigen::Index(N) + k];
      return;
    }
    const Eigen::Index n = Eigen::Index(nonbase_.size());
    Eigen::Vector4d hb;
    for(int k = 0; k < 4; ++k) hb[k] = h[base_[k]];
    Eigen::VectorXd g(n);
    for(Eigen::Index r = 0; r < n; ++r) g[r] = h[nonbase_[std::size_t(r)]] - lambda_[std::size_t(r)].dot(hb);
    const auto L = storage_.topLeftCorner(n, n);
    L.triangularView<Eigen::Lower>().solveInPlace(g);
    L.triangularView<Eigen::Lower>().transpose().solveInPlace(g);
    Eigen::Vector4d wb = Eigen::Vector4d::Zero();
    for(Eigen::Index r = 0; r < n; ++r) {
      w[nonbase_[std::size_t(r)]] = g[r];
      wb -= g[r] * lambda_[std::size_t(r)];
    }
    for(int k = 0; k < 4; ++k) w[base_[k]] = wb[k];
    // The polynomial interpolates what the radial part leaves at the base points: M^T c = h_b - (A w)_b.
    const Cubic_centers_view view{x_.data(), y_.data(), z_.data(), w.data(), N};
    Eigen::Vector4d rb;
    for(int k = 0; k < 4; ++k) rb[k] = hb[k] - cubic_sum(view, x_[base_[k]], y_[base_[k]], z_[base_[k]]);
    const Eigen::Vector4d cc = Minv_.transpose() * rb;
    for(int k = 0; k < 4; ++k) c[k] = cc[k];
  }

  // r = h - f(x) at every constraint; returns max |r|.
  double residual(const std::vector<double>& w, const std::array<double, 4>& c, std::vector<double>& r) const
  {
    const std::size_t N = size();
    r.resize(N);
    const Cubic_centers_view view{x_.data(), y_.data(), z_.data(), w.data(), N};
    parallel_for_ranges(N, 64, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i)
        r[i] = h_[i] - (cubic_sum(view, x_[i], y_[i], z_[i]) + c[0] + c[1] * x_[i] + c[2] * y_[i] + c[3] * z_[i]);
    });
    double m = 0;
    for(double v : r) {
      if(!std::isfinite(v)) return std::numeric_limits<double>::infinity();
      m = (std::max)(m, std::abs(v));
    }
    return m;
  }

  std::vector<double> x_, y_, z_, h_;
  bool has_base_ = false;
  std::array<std::size_t, 4> base_{{0, 0, 0, 0}};
  Eigen::Matrix4d Minv_, Abb_;
  std::vector<std::size_t> nonbase_;
  std::vector<Eigen::Vector4d> lambda_;
  // The non-base points as structure-of-arrays, for the reduced matrix's assembly: coordinates,
  // lambda_r, a_r and t_r - a_r (t_r = A_bb lambda_r).
  std::vector<double> nbx_, nby_, nbz_;
  std::array<std::vector<double>, 4> nbl_, nba_, nbd_;
  // The lower Cholesky factor of B over nonbase_[0, factored_) is the top-left block of storage_,
  // which has room for more rows: extending the factor then moves nothing. Pages of the room that
  // are never written are never touched (first touch costs seconds per GB on virtual machines).
  Eigen::MatrixXd storage_;
  std::size_t capacity_hint_ = 0;
  double residual_target_ = 0;  // set_residual_target()
  std::size_t factored_ = 0;
  static constexpr Eigen::Index extension_rows = 512;
  const std::atomic<bool>* cancel_ = nullptr;
  bool use_lu_ = false;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::size_t lu_size_ = 0;
  std::vector<double> weights_;
  std::array<double, 4> polynomial_{{0, 0, 0, 0}};
  Statistics stats_;
  double seconds_assembly_ = 0, seconds_factorization_ = 0;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DENSE_CUBIC_RBF_SOLVER_H
