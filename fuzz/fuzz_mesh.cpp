// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness of the mesh reader feeding the oracle, as `varimp fit`, `sign` and `compare` do:
// read_triangle_soup (CGAL's OFF, OBJ, PLY and STL readers, then the cleaning), Mesh_oracle_3's
// construction (topology, parts and nesting, both hierarchies) and a few queries of each kind.
// The first byte picks the format by its value modulo 4 ('0' OFF, '1' OBJ, '2' PLY, '3' STL: the seed
// files start with that digit); the rest is the file, written under that extension.
#include "fuzz_common.h"

#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // 64 KB: about 1,300 binary STL triangles; the oracle's construction is O(n log n) but with
  // large constants, and bigger meshes find nothing smaller ones would not.
  if(size < 1 || size > (1 << 16)) return 0;
  static const varimp_fuzz::Scratch_file files[4] = {varimp_fuzz::Scratch_file("off"), varimp_fuzz::Scratch_file("obj"),
                                                     varimp_fuzz::Scratch_file("ply"), varimp_fuzz::Scratch_file("stl")};
  const std::string& path = files[data[0] % 4].write(data + 1, size - 1);
  try {
    const VI::Triangle_soup<K> soup = VI::read_triangle_soup<K>(path);
    const VI::Mesh_oracle_3<> oracle(soup);
    const CGAL::Bbox_3& b = oracle.bbox();
    // the box's corners and centre, and the midpoints of a few triangles (on the surface)
    std::vector<Point> q;
    for(int i = 0; i < 8; ++i)
      q.emplace_back(i & 1 ? b.xmax() : b.xmin(), i & 2 ? b.ymax() : b.ymin(), i & 4 ? b.zmax() : b.zmin());
    q.emplace_back((b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2);
    for(std::size_t t = 0; t < oracle.number_of_triangles() && t < 8; ++t)
      q.push_back(CGAL::centroid(oracle.aabb_triangles()[t]));
    for(const Point& p : q) {
      (void)oracle.closest_point(p);
      (void)oracle.signed_distance(p);
      const auto w = oracle.winding_numbers(p);
      // a winding number is a sum of solid angles over 4 pi: finite, whatever the mesh
      if(!std::isfinite(w.first) || !std::isfinite(w.second)) std::abort();
    }
    if(oracle.queries(q).size() != q.size()) std::abort();
  } catch(const VI::Error&) {
  }
  return 0;
}
