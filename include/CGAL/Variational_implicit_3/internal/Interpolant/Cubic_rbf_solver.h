// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The interpolant part (internal/Interpolant/): the cubic RBF system and its solvers (dense:
// Dense_cubic_rbf_solver.h, Packed_symmetric_matrix.h; iterative: Iterative_cubic_rbf_solver.h with
// Schwarz_preconditioner.h and symmetric_cubic_product.h), the kernel sums that evaluate a function
// (cubic_kernel_sum.h; on two cores for one point: cubic_sum_in_halves.h, Pair_worker.h), the far
// field for batches and meshing (Chebyshev_far_field.h, chebyshev_contraction.h), and interpolation
// of scattered constraints (interpolate_constraints.h). It may use internal/ itself and the public
// data headers (the model, the exceptions, the interpolation report), nothing of the oracle or the
// fitting loop.
//
// The solver the fitting loop and interpolate() use: the dense solver while the constraints are few
// (its factor is extended between solves), the
// iterative one once they exceed `dense_limit`, started from the dense solver's last weights. The
// dense factor is released at the switch, so memory stays O(dense_limit^2 + N).

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_RBF_SOLVER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_RBF_SOLVER_H

#include <CGAL/Variational_implicit_3/internal/Interpolant/Dense_cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Iterative_cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/dense_limit_for_memory.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Cubic_rbf_solver
{
public:
  /// Above this many constraints the iterative solver takes over. A fresh iterative solve beats a
  /// fresh dense one from a few thousand points (4x at 12,000, benchmark/README.md), but the
  /// fitting loop's late iterations add tens of points to thousands, which the dense factor absorbs
  /// in O(n^2 k) while the iteration starts over (measured on nefertiti: solves took 66 s in all with
  /// a limit of 8,000, 22 s with 16,000). So the dense solver runs as long as memory is modest. The
  /// fit's default is higher where the machine's memory allows (dense_limit_for_memory.h); this one
  /// is interpolate()'s, whose single fresh solve the iterative solver does faster.
  static constexpr std::size_t default_dense_limit = least_default_dense_limit;

  explicit Cubic_rbf_solver(std::size_t dense_limit = default_dense_limit) : dense_limit_(dense_limit) {}

  void add_constraints(const std::vector<std::array<double, 3>>& points, const std::vector<double>& values)
  {
    if(iterative_) iterative_->add_constraints(points, values);
    else dense_.add_constraints(points, values);
  }

  /// Announces about `n` constraints in all (the dense solver then allocates its factor once).
  void reserve(std::size_t n) { dense_.reserve((std::min)(n, dense_limit_)); }

  std::size_t size() const { return iterative_ ? iterative_->size() : dense_.size(); }

  /// Peak bytes for `n` constraints: the dense factor up to the limit (with the copy made while it
  /// grows), or the iterative solver's subdomain matrices, whichever is larger.
  static double bytes_for(std::size_t n, std::size_t dense_limit = default_dense_limit)
  {
    const double m = double((std::min)(n, dense_limit)), dense = dense_bytes_per_square * m * m;
    return n > dense_limit ? (std::max)(dense, Iterative_cubic_rbf_solver::bytes_for(n)) : dense;
  }

  /// A flag polled at every iteration of the iterative solver and between blocks of the dense
  /// factor's extension (the LU fallback, one call, is not stopped).
  void set_cancel_flag(const std::atomic<bool>* flag)
  {
    cancel_ = flag;
    dense_.set_cancel_flag(flag);
    if(iterative_) iterative_->set_cancel_flag(flag);
  }

  /// The residual at which the dense solver's refinement may stop (Dense_cubic_rbf_solver::
  /// set_residual_target()); the iterative solver stops at its own tolerance.
  void set_residual_target(double target) { dense_.set_residual_target(target); }

  /// \throws Invalid_input_error, Numerical_error as the dense solver; Interrupted_error once the
  /// cancel flag is raised during a solve.
  void solve()
  {
    if(!iterative_ && dense_.size() > dense_limit_) switch_to_iterative();
    if(iterative_) iterative_->solve();
    else dense_.solve();
  }

  bool iterative() const { return bool(iterative_); }
  /// Whether the dense solver fell back to LU at some point.
  bool lu_fallback() const { return lu_fallback_ || (!iterative_ && dense_.statistics().lu_fallback); }
  /// max_i |h_i - f(x_i)| after the last solve, normalized units.
  double max_residual() const
  {
    return iterative_ ? iterative_->statistics().max_residual : dense_.statistics().max_residual;
  }
  /// Refinement steps of the last dense solve (0 for an iterative one).
  std::size_t refinement_steps() const { return iterative_ ? 0 : dense_.statistics().refinement_steps; }
  /// Conjugate-gradient iterations of the last solve (0 for a dense solve).
  std::size_t iterations() const { return iterative_ ? iterative_->statistics().iterations : 0; }

  const std::vector<double>& weights() const { return iterative_ ? iterative_->weights() : dense_.weights(); }
  const std::array<double, 4>& polynomial() const { return iterative_ ? iterative_->polynomial() : dense_.polynomial(); }
  const std::vector<double>& x() const { return iterative_ ? iterative_->x() : dense_.x(); }
  const std::vector<double>& y() const { return iterative_ ? iterative_->y() : dense_.y(); }
  const std::vector<double>& z() const { return iterative_ ? iterative_->z() : dense_.z(); }

private:
  void switch_to_iterative()
  {
    std::vector<std::array<double, 3>> points(dense_.size());
    for(std::size_t i = 0; i < points.size(); ++i) points[i] = {{dense_.x()[i], dense_.y()[i], dense_.z()[i]}};
    iterative_ = std::make_unique<Iterative_cubic_rbf_solver>();
    iterative_->set_cancel_flag(cancel_);
    iterative_->add_constraints(points, dense_.values());
    iterative_->set_initial_weights(dense_.weights());  // the last solve's: zero for the newer points
    lu_fallback_ = dense_.statistics().lu_fallback;
    dense_ = Dense_cubic_rbf_solver();
  }

  std::size_t dense_limit_;
  Dense_cubic_rbf_solver dense_;
  std::unique_ptr<Iterative_cubic_rbf_solver> iterative_;
  bool lu_fallback_ = false;
  const std::atomic<bool>* cancel_ = nullptr;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CUBIC_RBF_SOLVER_H
