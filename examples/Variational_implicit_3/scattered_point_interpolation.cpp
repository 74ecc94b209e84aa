// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scattered point interpolation (Turk and O'Brien's variational implicit surfaces): points with
// values, the interpolating f(x) = sum w_i |x - c_i|^3 + a.x + b, and its zero set as a mesh. Here:
// points on a bumpy closed curve-swept shape (value 0) and points pushed inside / outside along
// the normal (values -d / +d). Checks that f interpolates every value and meshes to a closed surface.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/mesh_implicit_surface.h>
#include <CGAL/Variational_implicit_function_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace VI = CGAL::Variational_implicit_3;

int main()
{
  // A sphere whose radius varies with the direction: 1 + 0.2 cos(3 theta) sin(2 phi).
  std::vector<K::Point_3> points;
  std::vector<double> values;
  const double d = 0.1;
  const int n = 300;
  for(int i = 0; i < n; ++i) {  // a Fibonacci spiral of directions
    const double z = 1 - 2 * (i + 0.5) / n, s = std::sqrt(1 - z * z), a = i * CGAL_PI * (3 - std::sqrt(5.0));
    const K::Vector_3 u(s * std::cos(a), s * std::sin(a), z);
    const double r = 1 + 0.2 * std::cos(3 * a) * s * s;
    points.push_back(CGAL::ORIGIN + r * u);
    values.push_back(0);
    if(i % 3 == 0) {
      points.push_back(CGAL::ORIGIN + (r - d) * u);
      values.push_back(-d);
      points.push_back(CGAL::ORIGIN + (r + d) * u);
      values.push_back(d);
    }
  }
  VI::Interpolation_report report;
  const CGAL::Variational_implicit_function_3<K> f(points, values, &report);

  double worst = 0;
  for(std::size_t i = 0; i < points.size(); ++i) worst = std::max(worst, std::abs(f(points[i]) - values[i]));
  std::cout << f.number_of_centers() << " centres, worst interpolation residual " << worst << "\n";

  Mesh m;
  VI::mesh_implicit_surface(f, m, VI::Surface_meshing_options().facet_size(0.03).facet_distance(1e-3));
  CGAL::IO::write_polygon_mesh("interpolated.off", m, CGAL::parameters::stream_precision(17));
  std::cout << "zero set: " << num_faces(m) << " faces, " << (CGAL::is_closed(m) ? "closed" : "OPEN") << "\n";
  const bool ok = worst < 1e-8 && CGAL::is_closed(m) && num_faces(m) > 500;
  std::cout << (ok ? "OK" : "FAILED") << "\n";
  return ok ? 0 : 1;
}
