// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A tetrahedral mesh of the inside of a converted mesh with Mesh_3: fit, then make_implicit_mesh_3()
// (Labeled_mesh_domain_3::create_implicit_mesh_domain + make_mesh_3, seeded on every component), and
// write it as Medit .mesh. Usage: volume_mesh_of_converted_mesh [MESH] (default: two procedural
// tori, linked). Checks that every tetrahedron lies inside.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/File_medit.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/mesh_implicit.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/make_variational_implicit.h>

#include <cmath>
#include <fstream>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace VI = CGAL::Variational_implicit_3;

// A torus of radii R, r around the axis through c with the two given in-plane directions.
void add_torus(Mesh& m, double R, double r, const K::Point_3& c, const K::Vector_3& e1, const K::Vector_3& e2)
{
  const int nu = 48, nv = 20;
  const K::Vector_3 n = CGAL::cross_product(e1, e2);
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * CGAL_PI * i / nu, w = 2 * CGAL_PI * j / nv;
      const K::Vector_3 radial = std::cos(u) * e1 + std::sin(u) * e2;
      v.push_back(m.add_vertex(c + (R + r * std::cos(w)) * radial + r * std::sin(w) * n));
    }
  auto id = [&](int i, int j) { return v[((i + nu) % nu) * nv + (j + nv) % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
}

int main(int argc, char** argv)
{
  Mesh input;
  if(argc > 1) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], input) || faces(input).empty()) {
      std::cerr << "cannot read a polygon mesh from " << argv[1] << "\n";
      return 1;
    }
  } else {  // two linked tori: two components, each through the other's hole
    add_torus(input, 1.0, 0.25, K::Point_3(0, 0, 0), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0));
    add_torus(input, 1.0, 0.25, K::Point_3(1, 0, 0), K::Vector_3(1, 0, 0), K::Vector_3(0, 0, 1));
  }
  VI::Fitting_report report;
  const CGAL::Variational_implicit_function_3<K> f =
      CGAL::make_variational_implicit(input, VI::Fitting_options().tolerance(4e-3), &report);
  std::cout << "fit: " << f.number_of_centers() << " centres, " << f.inner_points().size() << " inner points\n";

  // Criteria relative to the diagonal.
  const double diag = report.diagonal;
  const VI::Surface_meshing_options criteria =
      VI::Surface_meshing_options().facet_size(0.03 * diag).facet_distance(1e-3 * diag).cell_size(0.04 * diag);
  const VI::Implicit_c3t3 c3t3 = VI::make_implicit_mesh_3(f, criteria);
  std::ofstream out("volume.mesh");
  CGAL::IO::output_to_medit(out, c3t3);

  // The check: tetrahedra, each with its centroid inside and its vertices inside or on the surface.
  std::size_t cells = 0, outside = 0;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c, ++cells) {
    K::Point_3 p[4];
    for(int k = 0; k < 4; ++k) {
      const auto& w = c3t3.triangulation().point(c, k);
      p[k] = K::Point_3(w.x(), w.y(), w.z());
      if(f(p[k]) > 1e-4 * diag) ++outside;
    }
    if(!(f(CGAL::centroid(p[0], p[1], p[2], p[3])) < 0)) ++outside;
  }
  Mesh boundary;
  VI::boundary_of_mesh_3(c3t3, boundary);
  std::cout << "volume mesh: " << c3t3.triangulation().number_of_vertices() << " vertices, " << cells
            << " tetrahedra, boundary " << num_faces(boundary) << " faces; " << outside << " outside\n";
  const bool ok = cells > 1000 && outside == 0 && CGAL::is_closed(boundary);
  std::cout << (ok ? "OK" : "FAILED") << "\n";
  return ok ? 0 : 1;
}
