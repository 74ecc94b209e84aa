// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// CSG of two converted meshes: fit each, combine the functions (union, difference, a smooth blend)
// and mesh the results. Usage: csg_of_two_meshes [MESH_A MESH_B] (default: a sphere and a torus
// through it). Checks that each result is closed and that its points lie on the inputs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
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

Mesh sphere(const K::Point_3& c, double r)  // a subdivided icosahedron
{
  Mesh m;
  CGAL::make_icosahedron(m, c, r);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(3));
  for(auto v : m.vertices()) m.point(v) = c + r * (m.point(v) - c) / std::sqrt(CGAL::squared_distance(m.point(v), c));
  return m;
}

Mesh torus(double R, double r, const K::Vector_3& shift)
{
  Mesh m;
  const int nu = 48, nv = 20;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * CGAL_PI * i / nu, w = 2 * CGAL_PI * j / nv;
      v.push_back(m.add_vertex(K::Point_3((R + r * std::cos(w)) * std::cos(u), r * std::sin(w), (R + r * std::cos(w)) * std::sin(u)) + shift));
    }
  auto id = [&](int i, int j) { return v[((i + nu) % nu) * nv + (j + nv) % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(id(i, j), id(i + 1, j + 1), id(i + 1, j));
      m.add_face(id(i, j), id(i, j + 1), id(i + 1, j + 1));
    }
  return m;
}

int main(int argc, char** argv)
{
  Mesh a, b;
  if(argc > 2) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], a) || !CGAL::IO::read_polygon_mesh(argv[2], b)) {
      std::cerr << "cannot read the two meshes\n";
      return 1;
    }
  } else {
    a = sphere(K::Point_3(0, 0, 0), 1.0);
    b = torus(1.0, 0.3, K::Vector_3(0.9, 0, 0));
  }
  const double tolerance = 4e-3;
  VI::Fitting_report ra, rb;
  const auto fa = CGAL::make_variational_implicit(a, VI::Fitting_options().tolerance(tolerance), &ra);
  const auto fb = CGAL::make_variational_implicit(b, VI::Fitting_options().tolerance(tolerance), &rb);

  // Every point of a union or difference lies on one of the two input surfaces.
  Mesh both = a;
  CGAL::copy_face_graph(b, both);
  const double diag = std::max(ra.diagonal, rb.diagonal);
  const VI::Surface_meshing_options criteria = VI::Surface_meshing_options().facet_size(0.015 * diag).facet_distance(5e-4 * diag);
  bool ok = true;
  auto check = [&](const char* name, const auto& f) {
    Mesh m;
    VI::mesh_implicit_surface(f, m, criteria);
    CGAL::IO::write_polygon_mesh(std::string(name) + ".off", m, CGAL::parameters::stream_precision(17));
    const double h = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(m, both) / diag;
    const bool good = CGAL::is_closed(m) && h < 3 * tolerance;
    std::cout << name << ": " << num_faces(m) << " faces, " << (CGAL::is_closed(m) ? "closed" : "OPEN")
              << ", farthest from the inputs " << h << " of the diagonal" << (good ? "" : "  FAILED") << "\n";
    ok = ok && good;
  };
  check("union", VI::make_implicit_union(fa, fb));
  check("difference", VI::make_implicit_difference(fa, fb));
  check("intersection", VI::make_implicit_intersection(fa, fb));
  // A smooth blend leaves the inputs near the seam (by design); it only has to be closed.
  Mesh blended;
  VI::mesh_implicit_surface(VI::make_implicit_blend(fa, fb, 0.05 * diag), blended, criteria);
  CGAL::IO::write_polygon_mesh("blend.off", blended, CGAL::parameters::stream_precision(17));
  std::cout << "blend: " << num_faces(blended) << " faces\n";
  ok = ok && CGAL::is_closed(blended);
  std::cout << (ok ? "OK" : "FAILED") << "\n";
  return ok ? 0 : 1;
}
