// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A morph between two converted meshes: f_t = (1 - t) f_A + t f_B, meshed at a few t. Usage:
// morph_between_two_meshes [MESH_A MESH_B] (default: a cube and a sphere). Checks that t = 0 and t = 1
// give the two inputs back (within the fit tolerance) and that every frame is closed.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/Implicit_csg.h>
#include <CGAL/Variational_implicit_3/mesh_implicit_surface.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/make_variational_implicit.h>

#include <cmath>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace VI = CGAL::Variational_implicit_3;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  Mesh a, b;
  if(argc > 2) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], a) || !CGAL::IO::read_polygon_mesh(argv[2], b)) {
      std::cerr << "cannot read the two meshes\n";
      return 1;
    }
  } else {
    CGAL::make_hexahedron(K::Point_3(-1, -1, -1), K::Point_3(1, -1, -1), K::Point_3(1, 1, -1), K::Point_3(-1, 1, -1),
                          K::Point_3(-1, 1, 1), K::Point_3(-1, -1, 1), K::Point_3(1, -1, 1), K::Point_3(1, 1, 1), a);
    PMP::triangulate_faces(a);
    CGAL::make_icosahedron(b, K::Point_3(0.3, 0, 0), 1.2);
    CGAL::Subdivision_method_3::Loop_subdivision(b, CGAL::parameters::number_of_iterations(3));
    for(auto v : b.vertices())
      b.point(v) = K::Point_3(0.3, 0, 0) + 1.2 * (b.point(v) - K::Point_3(0.3, 0, 0)) /
                                               std::sqrt(CGAL::squared_distance(b.point(v), K::Point_3(0.3, 0, 0)));
  }
  const double tolerance = 4e-3;
  VI::Fitting_report ra, rb;
  const auto fa = CGAL::make_variational_implicit(a, VI::Fitting_options().tolerance(tolerance), &ra);
  const auto fb = CGAL::make_variational_implicit(b, VI::Fitting_options().tolerance(tolerance), &rb);
  const double diag = std::max(ra.diagonal, rb.diagonal);
  const VI::Surface_meshing_options criteria = VI::Surface_meshing_options().facet_size(0.015 * diag).facet_distance(5e-4 * diag);
  bool ok = true;
  for(int k = 0; k <= 4; ++k) {
    const double t = k / 4.0;
    Mesh m;
    VI::mesh_implicit_surface(VI::make_implicit_morph(fa, fb, t), m, criteria);
    CGAL::IO::write_polygon_mesh("morph_" + std::to_string(k) + ".off", m, CGAL::parameters::stream_precision(17));
    std::cout << "t = " << t << ": " << num_faces(m) << " faces, " << (CGAL::is_closed(m) ? "closed" : "OPEN");
    ok = ok && CGAL::is_closed(m);
    if(k == 0 || k == 4) {  // the ends are the inputs
      const Mesh& input = k == 0 ? a : b;
      const double h = std::max(PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(m, input),
                                PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(input, m)) / diag;
      std::cout << ", Hausdorff to the input " << h << " of the diagonal";
      ok = ok && h < 3 * tolerance;
    }
    std::cout << "\n";
  }
  std::cout << (ok ? "OK" : "FAILED") << "\n";
  return ok ? 0 : 1;
}
