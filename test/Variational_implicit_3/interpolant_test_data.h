// SPDX-License-Identifier: GPL-3.0-or-later
// Constraint sets shared by the interpolant suites.
#ifndef VARIMP_TEST_INTERPOLANT_TEST_DATA_H
#define VARIMP_TEST_INTERPOLANT_TEST_DATA_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace varimp_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;

struct Constraints
{
  std::vector<Point> points;
  std::vector<double> values;
};

/// A smooth function's values at n random points of a cube of side `size` centred at `centre`.
inline Constraints smooth_function_samples(std::size_t n, double size, const std::array<double, 3>& centre,
                                           unsigned seed = 1)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Constraints c;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    c.points.emplace_back(centre[0] + size * x, centre[1] + size * y, centre[2] + size * z);
    c.values.push_back(size * (std::sin(3 * x) * std::cos(2 * y) + 0.5 * z * z - 0.3 * x * y));
  }
  return c;
}

/// Points on a sphere (value 0) and at ±delta along the normal (value ±delta: signed distance).
inline Constraints sphere_signed_distance(std::size_t n_surface, double radius, double delta,
                                          const std::array<double, 3>& centre = {{0, 0, 0}})
{
  Constraints c;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for(std::size_t i = 0; i < n_surface; ++i) {  // Fibonacci sphere: evenly spread
    const double z = 1 - 2 * (i + 0.5) / double(n_surface);
    const double r = std::sqrt(1 - z * z), t = golden * double(i);
    const double nx = r * std::cos(t), ny = r * std::sin(t), nz = z;
    for(double off : {0.0, -delta, delta}) {
      const double s = radius + off;
      c.points.emplace_back(centre[0] + s * nx, centre[1] + s * ny, centre[2] + s * nz);
      c.values.push_back(off);
    }
  }
  return c;
}

inline double max_abs(const std::vector<double>& v)
{
  double m = 0;
  for(double x : v) m = std::max(m, std::abs(x));
  return m;
}

} // namespace varimp_test

#endif
