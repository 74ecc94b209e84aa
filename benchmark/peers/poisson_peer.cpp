// SPDX-License-Identifier: GPL-3.0-or-later
// The peer "CGAL's own alternative": Poisson surface reconstruction (Kazhdan et al., CGAL's
// Poisson_surface_reconstruction_3) from the mesh's vertices with area-weighted, consistently oriented
// vertex normals, meshed as the CGAL manual's example does (poisson_surface_reconstruction_delaunay,
// spacing = average distance to the 6 nearest neighbours).
//   poisson_peer MESH OUT.off     prints {"seconds": ..., "faces": ...} on stdout
#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/property_map.h>

#include <chrono>
#include <iostream>
#include <map>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef std::pair<K::Point_3, K::Vector_3> Point_with_normal;
namespace VI = CGAL::Variational_implicit_3;

int main(int argc, char** argv)
{
  if(argc != 3) {
    std::cerr << "usage: poisson_peer MESH OUT.off\n";
    return 2;
  }
  try {
    const auto soup = VI::read_triangle_soup<K>(argv[1]);
    const auto start = std::chrono::steady_clock::now();
    // The oracle's orientation handling gives every triangle an outward sign, as the fit uses.
    const VI::Mesh_oracle_3<VI::Triangle_soup<K>, K> oracle(soup);
    std::map<K::Point_3, K::Vector_3> normal;  // welded vertices
    for(std::size_t t = 0; t < oracle.triangles().size(); ++t) {
      const auto& tri = oracle.triangles()[t];
      const auto& a = oracle.points()[tri[0]];
      const auto& b = oracle.points()[tri[1]];
      const auto& c = oracle.points()[tri[2]];
      const K::Vector_3 n = double(oracle.triangle_signs()[t]) * CGAL::cross_product(b - a, c - a);  // area weighted
      for(const auto& p : {a, b, c}) {
        auto it = normal.emplace(p, CGAL::NULL_VECTOR).first;
        it->second = it->second + n;
      }
    }
    std::vector<Point_with_normal> points;
    for(const auto& [p, n] : normal)
      if(n.squared_length() > 0) points.emplace_back(p, n / std::sqrt(n.squared_length()));
    const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
        points, 6, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>()));
    CGAL::Surface_mesh<K::Point_3> out;
    if(!CGAL::poisson_surface_reconstruction_delaunay(points.begin(), points.end(),
                                                      CGAL::First_of_pair_property_map<Point_with_normal>(),
                                                      CGAL::Second_of_pair_property_map<Point_with_normal>(), out, spacing)) {
      std::cerr << "poisson_peer: reconstruction failed\n";
      return 1;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(!CGAL::IO::write_polygon_mesh(argv[2], out, CGAL::parameters::stream_precision(17))) {
      std::cerr << "poisson_peer: cannot write " << argv[2] << "\n";
      return 1;
    }
    std::cout << "{\"seconds\": " << seconds << ", \"faces\": " << out.number_of_faces() << "}\n";
  } catch(const std::exception& e) {
    std::cerr << "poisson_peer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
