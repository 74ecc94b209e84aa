// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A polygon mesh to a variational implicit surface, and back to a (smooth, closed) surface mesh
// with Surface_mesher. Usage: mesh_to_implicit_to_surface_mesh [MESH] (default: a procedural torus).
// Checks that the result is closed and within the fit tolerance plus the facet distance of the input.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/mesh_implicit_surface.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/make_variational_implicit.h>

#include <cmath>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace VI = CGAL::Variational_implicit_3;
namespace PMP = CGAL::Polygon_mesh_processing;

// A torus around the z axis, as quads split into triangles, outward.
Mesh torus(double R, double r, int nu, int nv)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * CGAL_PI * i / nu, w = 2 * CGAL_PI * j / nv;
      v.push_back(m.add_vertex(K::Point_3((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w))));
    }
  auto id = [&](int i, int j) { return v[((i + nu) % nu) * nv + (j + nv) % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

int main(int argc, char** argv)
{
  Mesh input;
  if(argc > 1) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], input) || faces(input).empty()) {
      std::cerr << "cannot read a polygon mesh from " << argv[1] << "\n";
      return 1;
    }
  } else {
    input = torus(1.0, 0.35, 48, 24);
  }

  // The fit: the paper's iteration, to 0.3% of the bounding-box diagonal.
  const double tolerance = 3e-3;
  VI::Fitting_report report;
  const CGAL::Variational_implicit_function_3<K> f =
      CGAL::make_variational_implicit(input, VI::Fitting_options().tolerance(tolerance), &report);
  std::cout << "fit: " << f.number_of_centers() << " centres, max error " << report.max_error << " ("
            << report.stop_reason << ")\n";

  // Back to a surface mesh: Surface_mesher, facet distance a quarter of the tolerance reached.
  Mesh output;
  VI::mesh_implicit_surface(f, output);
  CGAL::IO::write_polygon_mesh("implicit_surface.off", output, CGAL::parameters::stream_precision(17));

  // The check: closed, and both ways within a small multiple of the tolerance (the fit measures its
  // error to first order, |f| / |grad f|, which underestimates the distance between samples; the mesher
  // adds its facet distance).
  const double diag = report.diagonal;
  const double h1 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(input, output) / diag;
  const double h2 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(output, input) / diag;
  std::cout << "surface mesh: " << num_faces(output) << " faces, Hausdorff " << h1 << " / " << h2 << " of the diagonal\n";
  const bool ok = report.converged && CGAL::is_closed(output) && h1 < 3 * tolerance && h2 < 3 * tolerance;
  std::cout << (ok ? "OK" : "FAILED") << "\n";
  return ok ? 0 : 1;
}
