// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The plain data of a variational implicit function: what the fitting produces, what the .vif format
// stores, and what Variational_implicit_function_3 evaluates.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_CUBIC_RBF_MODEL_H
#define CGAL_VARIATIONAL_IMPLICIT_3_CUBIC_RBF_MODEL_H

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// The data of f(x) = s · g((x − o) / s) with g(u) = Σᵢ wᵢ‖u − cᵢ‖³ + b + a·u: the centres cᵢ and the
/// polynomial live in normalized coordinates u (the input's bounding box centred at the origin with a
/// unit diagonal, which keeps the linear system well conditioned); the factor s makes f answer in the
/// user's units, so that near the surface f approximates the signed distance (negative inside).
struct Cubic_rbf_model
{
  std::array<double, 3> origin{{0, 0, 0}};  ///< o: the normalization's centre, in user coordinates
  double scale = 1;                          ///< s: the normalization's length (the input's diagonal)
  std::vector<double> cx;                    ///< centres' x in normalized coordinates (structure of arrays)
  std::vector<double> cy;                    ///< centres' y in normalized coordinates
  std::vector<double> cz;                    ///< centres' z in normalized coordinates
  std::vector<double> weights;               ///< wᵢ, in normalized units
  std::array<double, 4> polynomial{{0, 0, 0, 0}};  ///< b, aₓ, a_y, a_z in normalized units
  std::array<double, 4> bounding_sphere{{0, 0, 0, 1}};  ///< centre x, y, z and radius, user coordinates
  std::vector<std::array<double, 3>> inner_points;      ///< points where f < 0, one per part; user coordinates
  double tolerance = 0;  ///< the fit's reached maximum error relative to the diagonal (0: not from a fit)

  /// The number of centres.
  std::size_t size() const { return weights.size(); }
};

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_CUBIC_RBF_MODEL_H
