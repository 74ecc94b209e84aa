// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A symmetric matrix stored as its lower triangle, column by column (LAPACK's packed storage): half
// the memory of a dense one. The iterative solver keeps one per subdomain, and their total is what
// bounds its size (Eigen has no packed storage; its selfadjointView reads one triangle of a full
// matrix but still needs the full matrix's memory).

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PACKED_SYMMETRIC_MATRIX_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PACKED_SYMMETRIC_MATRIX_H

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Packed_symmetric_matrix
{
public:
  Packed_symmetric_matrix() = default;

  /// The lower triangle of `m` (the upper one is not read).
  explicit Packed_symmetric_matrix(const Eigen::MatrixXd& m) : n_(m.rows()), entries_(std::size_t(n_ * (n_ + 1) / 2))
  {
    double* out = entries_.data();
    for(Eigen::Index j = 0; j < n_; ++j) {
      Eigen::Map<Eigen::VectorXd>(out, n_ - j) = m.col(j).tail(n_ - j);
      out += n_ - j;
    }
  }

  std::size_t bytes() const { return entries_.size() * sizeof(double); }

  /// y = M x. Column j's lower part contributes a dot product to y_j and an update to y below j.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const
  {
    y.setZero(n_);
    const double* col = entries_.data();
    for(Eigen::Index j = 0; j < n_; ++j) {
      const Eigen::Index below = n_ - j - 1;
      const Eigen::Map<const Eigen::VectorXd> lower(col + 1, below);
      y[j] += col[0] * x[j] + lower.dot(x.tail(below));
      y.tail(below) += x[j] * lower;
      col += below + 1;
    }
  }

private:
  Eigen::Index n_ = 0;
  std::vector<double> entries_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PACKED_SYMMETRIC_MATRIX_H
