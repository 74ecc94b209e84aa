// SPDX-License-Identifier: GPL-3.0-or-later
// Built against the installed package: interpolates the signed distance of a sphere and checks it.
#include <CGAL/Variational_implicit_function_3.h>

#include <cmath>
#include <iostream>
#include <vector>

int main()
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  std::vector<K::Point_3> points;
  std::vector<double> values;
  for(int i = 0; i < 200; ++i) {
    const double z = 1 - 2 * (i + 0.5) / 200, r = std::sqrt(1 - z * z), t = 2.4 * i;
    for(double s : {0.9, 1.0, 1.1}) {
      points.emplace_back(s * r * std::cos(t), s * r * std::sin(t), s * z);
      values.push_back(s - 1);
    }
  }
  const CGAL::Variational_implicit_function_3<K> f(points, values);
  const double inside = f(K::Point_3(0, 0, 0)), on = f(K::Point_3(1, 0, 0));
  std::cout << "f(centre) = " << inside << ", f(surface) = " << on << "\n";
  return (inside < 0 && std::abs(on) < 1e-2) ? 0 : 1;
}
