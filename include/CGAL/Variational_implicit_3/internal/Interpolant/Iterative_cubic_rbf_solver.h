// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The iterative solver for the cubic RBF interpolation system (see Dense_cubic_rbf_solver.h), for
// constraint counts where a dense factor no longer fits or pays: memory O(N), time per iteration one
// matrix-vector product.
//
// Conjugate gradients on the constrained space V = { w : P^T w = 0 }, where the cubic kernel is
// positive definite: the iterates w stay in V, and a residual r = h - A w matters only modulo
// range(P) (the polynomial absorbs it), so the polynomial never enters the iteration and is fitted
// at the end. The products A p are direct sums (symmetric_cubic_product.h): exact, SIMD, each
// kernel value computed once for its two symmetric entries.
//
// Preconditioner: two-level overlapping Schwarz (Schwarz_preconditioner.h); its results are
// projected back onto V.
//
// Warm start: solve() starts from the previous weights (zero for new points), and the
// preconditioner keeps the subdomains built before.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ITERATIVE_CUBIC_RBF_SOLVER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ITERATIVE_CUBIC_RBF_SOLVER_H

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Schwarz_preconditioner.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/symmetric_cubic_product.h>
#include <CGAL/Variational_implicit_3/internal/cancel_flag.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Iterative_cubic_rbf_solver
{
public:
  typedef Iterative_solver_parameters Parameters;

  struct Statistics
  {
    std::size_t iterations = 0;   ///< conjugate-gradient iterations of the last solve
    std::size_t rounds = 0;       ///< iterative-refinement rounds that improved the residual
    /// The rounding of f's sum at the worst constraint, eps sum_j |w_j| |x_i - x_j|^3: the solve
    /// stops within twice this, converged or not (normalized units).
    double rounding_floor = 0;
    std::size_t subdomains = 0;   ///< local subdomains in the preconditioner
    double max_residual = 0;      ///< max_i |h_i - f(x_i)| by direct summation, normalized units
    bool converged = false;       ///< max_residual <= tolerance
    bool rebuilt = false;         ///< the preconditioner was rebuilt from scratch for this solve
    double seconds_preconditioner = 0;  ///< building subdomain matrices
    double seconds_iterations = 0;      ///< the conjugate-gradient iterations
  };

  Iterative_cubic_rbf_solver() = default;
  explicit Iterative_cubic_rbf_solver(const Parameters& p) : param_(p), pre_(p) {}

  void add_constraints(const std::vector<std::array<double, 3>>& points, const std::vector<double>& values)
  {
    for(std::size_t i = 0; i < points.size(); ++i) {
      x_.push_back(points[i][0]);
      y_.push_back(points[i][1]);
      z_.push_back(points[i][2]);
      h_.push_back(values[i]);
    }
  }

  /// Starts the next solve from these weights (one per constraint added so far, or fewer: the rest
  /// start at zero), e.g. a dense solver's.
  void set_initial_weights(const std::vector<double>& w) { weights_ = w; }

  std::size_t size() const { return h_.size(); }

  /// Bytes the solver needs for `n` constraints: the subdomain matrices (packed triangles), the
  /// coarse one and its factorization's working copies, and a few vectors per point.
  static double bytes_for(std::size_t n, const Parameters& p = Parameters())
  {
    const double m = double(Schwarz_preconditioner::subdomain_count(n, p));
    const double c = double(Schwarz_preconditioner::coarse_count(n, p));
    // A median split makes 2^ceil(log2(n / core)) cores; kept subdomains add up to half as many.
    const double blocks = std::exp2(std::ceil(std::log2((std::max)(1.0, double(n) / double(p.core_size)))));
    return 1.5 * blocks * (4.0 * m * (m + 1) + 8.0 * m) + 4.0 * c * (c + 1) + 2 * 8.0 * c * c +
           (120.0 + 8.0 * double(symmetric_product_stripes)) * double(n);
  }

  /// \throws Invalid_input_error if fewer than four constraints, or all coplanar.
  void solve()
  {
    const std::size_t N = size();
    if(N < 4) throw Invalid_input_error("at least 4 points are needed, got " + std::to_string(N));
    check_not_coplanar();
    stats_ = Statistics();
    const auto t_pre = Clock::now();
    pre_.set_points(x_.data(), y_.data(), z_.data(), N);
    pre_.update_coarse(preconditioned_);  // one large factorization: BLAS may use every core
    {
      // The rest runs in parallel over subdomains and constraints (TBB): BLAS calls inside those
      // tasks must not start threads of their own.
      const Single_threaded_blas blas;
      pre_.update_blocks(preconditioned_);
      stats_.rebuilt = pre_.rebuilt();
      stats_.seconds_preconditioner = seconds_since(t_pre);
      stats_.subdomains = pre_.subdomains();
      const auto t_it = Clock::now();
      conjugate_gradients();
      stats_.seconds_iterations = seconds_since(t_it);
    }
    preconditioned_ = N;
  }

  const std::vector<double>& weights() const { return weights_; }
  const std::array<double, 4>& polynomial() const { return polynomial_; }
  const Statistics& statistics() const { return stats_; }
  const Parameters& parameters() const { return param_; }
  /// A flag polled at every iteration: once raised, solve() throws Interrupted_error (weights as before).
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_ = flag; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }

private:
  typedef std::chrono::steady_clock Clock;
  typedef std::array<double, 3> Vec3;
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  Vec3 point(std::size_t i) const { return {{x_[i], y_[i], z_[i]}}; }

  void check_not_coplanar() const
  {
    Eigen::MatrixXd P(Eigen::Index(size()), 4);
    for(std::size_t i = 0; i < size(); ++i) P.row(Eigen::Index(i)) << 1.0, x_[i], y_[i], z_[i];
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(P);
    qr.setThreshold(1e-12);
    if(qr.rank() < 4) throw Invalid_input_error("all points are coplanar");
  }

  // z = M^-1 r, projected onto V (the preconditioner's side conditions are its subdomains' own).
  void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
  {
    pre_.apply(r, z);
    project_onto_side_conditions(z);
  }

  // q = A p at every constraint, by direct summation (each root serving both A_ij and A_ji).
  void multiply(const Eigen::VectorXd& p, Eigen::VectorXd& q) const
  {
    q.resize(Eigen::Index(size()));
    symmetric_cubic_product(Cubic_centers_view{x_.data(), y_.data(), z_.data(), p.data(), size()}, q.data());
  }

  // Subtracts from r the linear polynomial closest to it in least squares (the part of a residual
  // the polynomial absorbs; keeping it would swamp the dot products with cancelling terms), adds that
  // polynomial to c, and returns the max of what is left.
  double remove_polynomial(Eigen::VectorXd& r, std::array<double, 4>& c) const
  {
    const Eigen::Index N = r.size();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for(Eigen::Index i = 0; i < N; ++i) rhs += r[i] * centred(std::size_t(i));
    const Eigen::Vector4d a = normal_.solve(rhs);
    double worst = 0;
    for(Eigen::Index i = 0; i < N; ++i) {
      r[i] -= a.dot(centred(std::size_t(i)));
      if(!std::isfinite(r[i])) return std::numeric_limits<double>::infinity();
      worst = (std::max)(worst, std::abs(r[i]));
    }
    // Back from centred coordinates: b + a.(x - mean) = (b - a.mean) + a.x.
    c[0] += a[0] - a[1] * mean_[0] - a[2] * mean_[1] - a[3] * mean_[2];
    for(int k = 1; k < 4; ++k) c[std::size_t(k)] += a[k];
    return worst;
  }

  Eigen::Vector4d centred(std::size_t i) const
  {
    return Eigen::Vector4d(1.0, x_[i] - mean_[0], y_[i] - mean_[1], z_[i] - mean_[2]);
  }

  void prepare_polynomial_fit()
  {
    const std::size_t N = size();
    mean_ = {{0, 0, 0}};
    for(std::size_t i = 0; i < N; ++i)
      for(int d = 0; d < 3; ++d) mean_[d] += point(i)[d] / double(N);
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    for(std::size_t i = 0; i < N; ++i) {
      M += centred(i) * centred(i).transpose();
    }
    normal_.compute(M);
  }

  // Conjugate gradients inside iterative refinement: each round solves A d = r for the true
  // residual r, from d = 0, to a few orders below |r|. Rounding in a CG recurrence is relative to
  // the size of its iterate, and fitted weights are large and cancel (|w| ~ 1e5 for values ~ 1e-2),
  // so a single run stalls near eps |A| |w| (measured: ~1e-7); refinement rounds start over from
  // corrections that are orders of magnitude smaller.
  void conjugate_gradients()
  {
    const std::size_t N = size();
    const Eigen::Index n = Eigen::Index(N);
    prepare_polynomial_fit();
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    for(std::size_t i = 0; i < (std::min)(N, weights_.size()); ++i) w[Eigen::Index(i)] = weights_[i];
    project_onto_side_conditions(w);
    const Eigen::Map<const Eigen::VectorXd> h(h_.data(), n);
    Eigen::VectorXd r, q, z, p, d;
    std::array<double, 4> c{{0, 0, 0, 0}}, dc;
    auto true_residual = [&] {
      multiply(w, q);
      r = h - q;
      c = {{0, 0, 0, 0}};
      return remove_polynomial(r, c);
    };
    const double goal = param_.tolerance * (std::max)(1.0, h.cwiseAbs().maxCoeff());
    double res = true_residual();
    std::size_t it = 0;
    for(int round = 0; round < 12 && res > goal && it < param_.max_iterations; ++round) {
      const double target = (std::max)(0.5 * goal, 1e-5 * res);
      d.setZero(n);
      precondition(r, z);
      p = z;
      double rz = r.dot(z), inner = res, best = res;
      std::size_t since_best = 0;
      while(it < param_.max_iterations && inner > target && since_best < 25) {
        throw_if_cancelled(cancel_);
        ++it;
        multiply(p, q);
        const double pq = p.dot(q);
        if(!(pq > 0)) break;  // positive definiteness lost to rounding
        const double alpha = rz / pq;
        d += alpha * p;
        r -= alpha * q;
        inner = remove_polynomial(r, dc);
        if(inner < 0.5 * best) { best = inner; since_best = 0; }
        else ++since_best;
        if(inner <= target) break;
        precondition(r, z);
        const double rz_new = r.dot(z);
        p = z + (rz_new / rz) * p;
        rz = rz_new;
      }
      const Eigen::VectorXd previous = w;
      const std::array<double, 4> previous_c = c;
      w += d;
      const double refined = true_residual();
      if(!(refined < res)) {  // no progress: keep the better iterate (and its polynomial and residual)
        w = previous;
        c = previous_c;
        break;
      }
      res = refined;
      ++stats_.rounds;
      // Within twice the rounding of the sum that measures it, the residual is noise: further
      // rounds cannot lower it (measured at 200k fitted-like points: a further round of 12
      // iterations gained nothing; the residual was 0.8 times this estimate).
      stats_.rounding_floor = rounding_floor(w, r);
      if(res <= 2 * stats_.rounding_floor) break;
    }
    stats_.max_residual = res;
    stats_.iterations = it;
    stats_.converged = res <= goal;
    weights_.assign(w.data(), w.data() + n);
    polynomial_ = c;
  }

  // eps sum_j |w_j| |x_i - x_j|^3 at the constraint i of the largest residual |r_i|: the rounding of
  // the sum that evaluates f there (fitted weights are large and cancel, ~1e9 in all at 200k).
  double rounding_floor(const Eigen::VectorXd& w, const Eigen::VectorXd& r) const
  {
    Eigen::Index worst = 0;
    r.cwiseAbs().maxCoeff(&worst);
    const Eigen::VectorXd magnitude = w.cwiseAbs();
    const Cubic_centers_view view{x_.data(), y_.data(), z_.data(), magnitude.data(), size()};
    const std::size_t i = std::size_t(worst);
    return std::numeric_limits<double>::epsilon() * cubic_sum(view, x_[i], y_[i], z_[i]);
  }

  // Removes the component of w outside V (warm starts from another solver's or an older solve's
  // weights, and preconditioned residuals, satisfy the side conditions only to rounding).
  void project_onto_side_conditions(Eigen::VectorXd& w) const
  {
    const std::size_t N = size();
    Eigen::Vector4d s = Eigen::Vector4d::Zero();
    for(std::size_t i = 0; i < N; ++i) s += w[Eigen::Index(i)] * centred(i);
    const Eigen::Vector4d a = normal_.solve(s);
    for(std::size_t i = 0; i < N; ++i) w[Eigen::Index(i)] -= a.dot(centred(i));
  }

  Parameters param_;
  const std::atomic<bool>* cancel_ = nullptr;
  std::vector<double> x_, y_, z_, h_;
  Schwarz_preconditioner pre_;
  std::size_t preconditioned_ = 0;
  Vec3 mean_{{0, 0, 0}};
  Eigen::LDLT<Eigen::Matrix4d> normal_;
  std::vector<double> weights_;
  std::array<double, 4> polynomial_{{0, 0, 0, 0}};
  Statistics stats_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ITERATIVE_CUBIC_RBF_SOLVER_H
