// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a mesh file (OFF, OBJ, PLY, STL: what CGAL::IO::read_polygon_soup reads, ASCII OFF and PLY
// by the package's own readers) into a cleaned triangle soup, with a short summary of the input's
// facts; conversion to a Surface_mesh or Polyhedron_3 where the soup is a valid polygon mesh.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_READ_TRIANGLE_SOUP_H
#define CGAL_VARIATIONAL_IMPLICIT_3_READ_TRIANGLE_SOUP_H

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Soup_topology.h>
#include <CGAL/Variational_implicit_3/internal/Reading/mesh_file_checks.h>
#include <CGAL/Variational_implicit_3/internal/Reading/read_OFF_soup.h>
#include <CGAL/Variational_implicit_3/internal/Reading/read_PLY_soup.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// How the faces of a mesh are oriented, as the file gives them.
enum class Mesh_orientation
{
  outward,      ///< consistent, and every component encloses positive volume (normals point out)
  inward,       ///< consistent, and every component encloses negative volume (inside-out, like horse.ply)
  mixed,        ///< some edges join faces of opposite orientation, or components disagree
  undetermined, ///< some component encloses no measurable volume (flat or open patches)
  with_cavities ///< consistent, and every closed shell faces as its nesting asks, some inward: a hollow solid (decided by `Mesh_oracle_3`, which knows the nesting; `read_triangle_soup()` alone says `mixed`)
};

/// \ingroup PkgVariationalImplicit3Ref
/// The name of an orientation: "outward", "inward", "mixed", "undetermined" or "with cavities".
inline const char* to_string(Mesh_orientation o)
{
  switch(o) {
    case Mesh_orientation::outward: return "outward";
    case Mesh_orientation::inward: return "inward";
    case Mesh_orientation::mixed: return "mixed";
    case Mesh_orientation::with_cavities: return "with cavities";
    default: return "undetermined";
  }
}

/// \ingroup PkgVariationalImplicit3Ref
/// Facts about a mesh after cleaning. Connectivity counts are taken after welding exactly-coincident
/// vertices (the cleaned soup itself keeps them apart, so that it converts back to the input's polygon
/// mesh when there is one).
struct Mesh_facts
{
  std::size_t input_vertices = 0;        ///< points in the input, referenced or not
  std::size_t input_polygons = 0;        ///< polygons in the input, before triangulation
  std::size_t vertices = 0;              ///< distinct referenced vertices after welding
  std::size_t faces = 0;                 ///< triangles after triangulation and dropping degenerate ones
  std::size_t degenerate_faces = 0;      ///< triangles (or polygons of < 3 distinct vertices) dropped
  std::size_t unreferenced_vertices = 0; ///< input points no face uses (ignored)
  std::size_t duplicate_vertices = 0;    ///< referenced points equal to an earlier one (welded for connectivity)
  std::size_t edges = 0;                 ///< undirected edges
  std::size_t boundary_edges = 0;        ///< edges with one incident face
  std::size_t boundary_loops = 0;        ///< connected sets of boundary edges (holes)
  std::size_t non_manifold_edges = 0;    ///< edges with more than two incident faces
  std::size_t non_manifold_vertices = 0; ///< vertices whose faces form more than one fan
  std::size_t inconsistent_edges = 0;    ///< two-face edges whose faces disagree on orientation
  std::size_t minority_faces = 0;        ///< faces oriented against the (area) majority of their patch
  std::size_t components = 0;            ///< connected components (faces sharing a vertex)
  std::size_t inward_components = 0;     ///< components enclosing negative volume (after minority fix)
  std::size_t cavities = 0;              ///< closed shells inside an odd number of other parts, which the default orientation handling makes cavities (counted by `Mesh_oracle_3`; 0 from `read_triangle_soup()`)
  bool closed = false;                   ///< no boundary edge and no non-manifold edge
  bool polygon_mesh = false;             ///< the cleaned soup is a valid polygon mesh (Surface_mesh-convertible)
  Mesh_orientation orientation = Mesh_orientation::undetermined; ///< as the faces give it
  double signed_volume = 0;              ///< sum of the components' signed volumes as given

  /// One line: `faces F, closed|open, B boundary loops, C components, non-manifold E edges / V vertices,
  /// orientation O` (plus dropped and unreferenced counts when non-zero).
  std::string summary() const
  {
    std::ostringstream s;
    s << faces << " faces, " << (closed ? "closed" : "open") << ", " << boundary_loops << " boundary loops, "
      << components << " components, non-manifold " << non_manifold_edges << " edges / " << non_manifold_vertices
      << " vertices, orientation " << to_string(orientation);
    if(cavities) s << " (" << cavities << (cavities > 1 ? " cavities)" : " cavity)");
    if(degenerate_faces) s << ", " << degenerate_faces << " degenerate faces dropped";
    if(unreferenced_vertices) s << ", " << unreferenced_vertices << " unreferenced vertices ignored";
    return s.str();
  }
  /// The Euler characteristic V - E + F (welded vertices, undirected edges, triangles).
  long euler_characteristic() const { return long(vertices) - long(edges) + long(faces); }
  /// Closed and manifold at its edges and vertices: a surface whose Euler characteristic and
  /// components say what its topology is.
  bool closed_manifold() const { return closed && manifold(); }
  /// Manifold at its edges and vertices, closed or with holes (`boundary_loops`).
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
};

/// \ingroup PkgVariationalImplicit3Ref
/// A cleaned triangle soup: points (only referenced ones), index triples into them, and the facts.
/// \tparam Gt a model of `Kernel` (default `Exact_predicates_inexact_constructions_kernel`).
template <class Gt = CGAL::Exact_predicates_inexact_constructions_kernel>
struct Triangle_soup
{
  typedef Gt Geom_traits;                    ///< the kernel
  typedef typename Gt::Point_3 Point_3;      ///< point type
  typedef std::array<std::size_t, 3> Triangle_indices; ///< one triangle
  std::vector<Point_3> points;               ///< every point is referenced by some triangle
  std::vector<Triangle_indices> triangles;   ///< non-degenerate triangles
  Mesh_facts facts;                          ///< what cleaning found
};

namespace internal {

template <class P>
std::array<double, 3> xyz(const P& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
inline std::array<double, 3> xyz(const std::array<double, 3>& p) { return p; }

// Ear clipping of a planar-ish polygon (given by welded-distinct vertex ids) projected on the plane
// orthogonal to the dominant axis of its Newell normal; falls back to a fan if no ear is found.
template <class Pt>
void triangulate_polygon(const std::vector<std::size_t>& poly, const std::vector<Pt>& pts,
                         std::vector<std::array<std::size_t, 3>>& out)
{
  const std::size_t n = poly.size();
  if(n == 3) { out.push_back({poly[0], poly[1], poly[2]}); return; }
  std::vector<std::array<double, 3>> c(n);
  for(std::size_t i = 0; i < n; ++i) c[i] = xyz(pts[poly[i]]);
  double N[3] = {0, 0, 0};
  for(std::size_t i = 0; i < n; ++i) {
    const auto &a = c[i], &b = c[(i + 1) % n];
    N[0] += (a[1] - b[1]) * (a[2] + b[2]);
    N[1] += (a[2] - b[2]) * (a[0] + b[0]);
    N[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  int ax = 0;
  for(int d = 1; d < 3; ++d) if(std::abs(N[d]) > std::abs(N[ax])) ax = d;
  const int u = (ax + 1) % 3, v = (ax + 2) % 3;
  const double sgn = N[ax] >= 0 ? 1.0 : -1.0;
  auto cross2 = [&](std::size_t i, std::size_t j, std::size_t k) {
    return sgn * ((c[j][u] - c[i][u]) * (c[k][v] - c[i][v]) - (c[j][v] - c[i][v]) * (c[k][u] - c[i][u]));
  };
  if(n == 4) { // split along the diagonal that gives two positive triangles, the shorter one if both do
    auto len = [&](std::size_t i, std::size_t j) {
      double s = 0; for(int d = 0; d < 3; ++d) s += (c[i][d] - c[j][d]) * (c[i][d] - c[j][d]); return s; };
    const bool ok02 = cross2(0, 1, 2) > 0 && cross2(0, 2, 3) > 0;
    const bool ok13 = cross2(1, 2, 3) > 0 && cross2(1, 3, 0) > 0;
    if((ok02 && !ok13) || (ok02 == ok13 && len(0, 2) <= len(1, 3))) {
      out.push_back({poly[0], poly[1], poly[2]}); out.push_back({poly[0], poly[2], poly[3]});
    } else {
      out.push_back({poly[1], poly[2], poly[3]}); out.push_back({poly[1], poly[3], poly[0]});
    }
    return;
  }
  std::vector<std::size_t> idx(n);
  for(std::size_t i = 0; i < n; ++i) idx[i] = i;
  while(idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for(std::size_t i = 0; i < m && !clipped; ++i) {
      const std::size_t a = idx[(i + m - 1) % m], b = idx[i], cc = idx[(i + 1) % m];
      if(cross2(a, b, cc) <= 0) continue;
      bool inside = false;
      for(std::size_t j = 0; j < m && !inside; ++j) {
        const std::size_t p = idx[j];
        if(p == a || p == b || p == cc) continue;
        inside = cross2(a, b, p) >= 0 && cross2(b, cc, p) >= 0 && cross2(cc, a, p) >= 0;
      }
      if(inside) continue;
      out.push_back({poly[a], poly[b], poly[cc]});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if(!clipped) { // not simple: fan the rest
      for(std::size_t i = 1; i + 1 < idx.size(); ++i) out.push_back({poly[idx[0]], poly[idx[i]], poly[idx[i + 1]]});
      return;
    }
  }
  out.push_back({poly[idx[0]], poly[idx[1]], poly[idx[2]]});
}

/// The largest coordinate magnitude a mesh may have. The oracle's hierarchical winding number takes
/// 1/|r|^10 on the way to its order-3 term (Fast_winding_number.h), which underflows, and its volumes
/// and moments multiply up to five lengths, which overflow, for lengths much beyond 1e30; no real
/// mesh comes near it (1e30 m is a thousand times the observable universe).
constexpr double max_coordinate_magnitude = 1e30;

/// The smallest bounding-box diagonal a mesh may have: below it the oracle's diagonal, a square
/// root of squares, would underflow (a tetrahedron 1e-200 across got a diagonal of 0, and a fit of
/// it threw std::length_error). Fits need more (`make_variational_implicit()` refuses a tolerance
/// below 1e-50 in the input's units); the oracle's winding numbers stay finite down to 1e-40.
constexpr double min_mesh_size = 1e-100;

/// Cleaning plus the connectivity analysis, shared by the public reader and the oracle.
template <class Gt, class PointRange, class PolygonRange>
Triangle_soup<Gt> clean_soup(const PointRange& in_points, const PolygonRange& in_polygons, Soup_topology* topology)
{
  typedef typename Gt::Point_3 Point_3;
  Triangle_soup<Gt> soup;
  Mesh_facts& F = soup.facts;
  std::vector<Point_3> pts;
  pts.reserve(in_points.size());
  for(const auto& p : in_points) {
    const auto c = xyz(p);
    pts.emplace_back(c[0], c[1], c[2]);
  }
  const std::size_t np = pts.size();
  F.input_vertices = np;
  F.input_polygons = static_cast<std::size_t>(std::distance(std::begin(in_polygons), std::end(in_polygons)));
  if(F.input_polygons == 0)
    throw Invalid_input_error("the mesh has no faces" + std::string(np ? "" : " and no vertices"));

  std::vector<char> used(np, 0);
  std::size_t polygon_index = 0;
  for(const auto& poly : in_polygons) {
    for(const auto& i : poly) {
      const std::size_t v = static_cast<std::size_t>(i);
      if(v >= np)
        throw Invalid_input_error("face " + std::to_string(polygon_index) + " references vertex " + std::to_string(v) +
                                  ", but there are only " + std::to_string(np) + " vertices");
      if(!used[v]) {
        used[v] = 1;
        const auto c = xyz(pts[v]);
        if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
          throw Invalid_input_error("vertex " + std::to_string(v) + " has a non-finite coordinate");
        // Beyond max_coordinate_magnitude the oracle's products overflow (found by fuzzing: a
        // coordinate of -4.5e279 made the winding number NaN).
        for(int k = 0; k < 3; ++k)
          if(std::abs(c[k]) > max_coordinate_magnitude) {
            std::ostringstream s;
            s << "vertex " << v << " has a coordinate of magnitude " << std::abs(c[k]) << ", beyond "
              << max_coordinate_magnitude << " (the oracle's computations would overflow): rescale the mesh";
            throw Invalid_input_error(s.str());
          }
      }
    }
    ++polygon_index;
  }
  std::vector<std::size_t> welded;
  weld_exact(np, [&](std::size_t i) { return xyz(pts[i]); }, welded);

  // triangulate, dropping repeated (welded) vertices and degenerate triangles
  typename Gt::Collinear_3 collinear = Gt().collinear_3_object();
  std::vector<std::array<std::size_t, 3>> tris;
  std::vector<std::size_t> poly_clean;
  std::vector<std::array<std::size_t, 3>> pieces;
  for(const auto& poly : in_polygons) {
    poly_clean.clear();
    for(const auto& i : poly) {
      const std::size_t v = static_cast<std::size_t>(i);
      if(!poly_clean.empty() && welded[poly_clean.back()] == welded[v]) continue;
      poly_clean.push_back(v);
    }
    while(poly_clean.size() > 1 && welded[poly_clean.front()] == welded[poly_clean.back()]) poly_clean.pop_back();
    if(poly_clean.size() < 3) { ++F.degenerate_faces; continue; }
    pieces.clear();
    triangulate_polygon(poly_clean, pts, pieces);
    for(const auto& t : pieces) {
      if(welded[t[0]] == welded[t[1]] || welded[t[1]] == welded[t[2]] || welded[t[0]] == welded[t[2]] ||
         collinear(pts[t[0]], pts[t[1]], pts[t[2]])) {
        ++F.degenerate_faces;
        continue;
      }
      tris.push_back(t);
    }
  }
  if(tris.empty())
    throw Invalid_input_error("all " + std::to_string(F.input_polygons) + " faces of the mesh are degenerate");
  {
    CGAL::Bbox_3 box;
    for(const auto& t : tris)
      for(std::size_t v : t) box += pts[v].bbox();
    const double diagonal = std::hypot(box.xmax() - box.xmin(), std::hypot(box.ymax() - box.ymin(), box.zmax() - box.zmin()));
    if(!(diagonal >= min_mesh_size)) {
      std::ostringstream s;
      s << "the mesh is only " << diagonal << " across, below " << min_mesh_size
        << " (the oracle's computations would underflow): rescale the mesh";
      throw Invalid_input_error(s.str());
    }
  }

  // keep referenced points only
  std::vector<std::size_t> remap(np, std::size_t(-1));
  for(auto& t : tris)
    for(auto& v : t) {
      if(remap[v] == std::size_t(-1)) { remap[v] = soup.points.size(); soup.points.push_back(pts[v]); }
      v = remap[v];
    }
  std::size_t referenced_input = 0;
  for(std::size_t v = 0; v < np; ++v) referenced_input += used[v] ? 1 : 0;
  F.unreferenced_vertices = np - referenced_input;
  soup.triangles = std::move(tris);

  Soup_topology T = analyze_soup(soup.points.size(), [&](std::size_t i) { return xyz(soup.points[i]); }, soup.triangles);
  F.vertices = T.vertices;
  F.faces = soup.triangles.size();
  F.duplicate_vertices = T.duplicate_vertices;
  F.edges = T.edges;
  F.boundary_edges = T.boundary_edges;
  F.boundary_loops = T.boundary_loops;
  F.non_manifold_edges = T.non_manifold_edges;
  F.non_manifold_vertices = T.non_manifold_vertices;
  F.inconsistent_edges = T.inconsistent_edges;
  F.minority_faces = T.minority_faces;
  F.components = T.number_of_components;
  F.closed = T.boundary_edges == 0 && T.non_manifold_edges == 0;
  std::size_t pos = 0, neg = 0, flat = 0;
  for(std::size_t c = 0; c < T.number_of_components; ++c) {
    const double s = T.component_scale[c], tiny = 1e-9 * s * s * s;
    F.signed_volume += T.component_volume[c];
    if(T.component_volume_fixed[c] < -tiny) ++F.inward_components;
    if(T.component_volume[c] > tiny) ++pos;
    else if(T.component_volume[c] < -tiny) ++neg;
    else ++flat;
  }
  if(flat) F.orientation = Mesh_orientation::undetermined;
  else if(T.inconsistent_edges == 0 && neg == 0) F.orientation = Mesh_orientation::outward;
  else if(T.inconsistent_edges == 0 && pos == 0) F.orientation = Mesh_orientation::inward;
  else F.orientation = Mesh_orientation::mixed;
  F.polygon_mesh = CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.triangles);
  if(topology) *topology = std::move(T);
  return soup;
}

} // namespace internal

/// \ingroup PkgVariationalImplicit3Ref
/// Cleans a polygon soup: polygons are triangulated (ear clipping in their dominant plane, quads along
/// the better diagonal), faces with fewer than three distinct vertices or collinear vertices are dropped,
/// unreferenced points are removed, and the facts are computed.
/// \tparam Gt the kernel of the result
/// \param points a range of points (anything with `x()`, `y()`, `z()`)
/// \param polygons a range of ranges of indices into `points`
/// \throws Invalid_input_error if there are no faces, a face references a missing vertex, a referenced
///         vertex has a non-finite coordinate or one beyond 1e30 in
///         magnitude, every face is degenerate, or the mesh is less than 1e-100 across.
template <class Gt = CGAL::Exact_predicates_inexact_constructions_kernel, class PointRange, class PolygonRange>
Triangle_soup<Gt> clean_triangle_soup(const PointRange& points, const PolygonRange& polygons)
{
  return internal::clean_soup<Gt>(points, polygons, nullptr);
}

/// \ingroup PkgVariationalImplicit3Ref
/// Reads a mesh file (OFF, OBJ, PLY, STL, by extension; OBJ, STL and binary OFF through
/// `CGAL::IO::read_polygon_soup`, ASCII OFF and PLY by the package's own readers of vertices and
/// faces, which bound every count by the file's size) into a cleaned triangle soup; see `clean_triangle_soup()`. Works whether or not the file is a valid polygon
/// mesh (non-manifold, unwelded, inconsistently oriented files are fine).
/// \throws IO_error if the file cannot be opened, its format is unknown, or its content is malformed
/// \throws Invalid_input_error as `clean_triangle_soup()` (no faces, non-finite coordinates, all degenerate)
template <class Gt = CGAL::Exact_predicates_inexact_constructions_kernel>
Triangle_soup<Gt> read_triangle_soup(const std::string& filename)
{
  std::uintmax_t size = 0;
  {
    std::ifstream probe(filename, std::ios::binary);
    if(!probe) throw IO_error("cannot open mesh file '" + filename + "'");
    probe.seekg(0, std::ios::end);
    if(probe.tellg() <= 0) throw IO_error("mesh file '" + filename + "' is empty");
    size = static_cast<std::uintmax_t>(probe.tellg());
  }
  const std::string extension = internal::file_extension(filename);
  // Read by the package where CGAL 5.5's readers trust the file (ASCII OFF, PLY; see their headers)
  auto clean = [&](const auto& points, const auto& polygons) {
    try {
      return clean_triangle_soup<Gt>(points, polygons);
    } catch(const Invalid_input_error& e) {
      throw Invalid_input_error("mesh file '" + filename + "': " + e.what());
    }
  };
  if(extension == "ply") {
    std::ifstream in(filename, std::ios::binary);
    std::vector<std::array<double, 3>> points;
    std::vector<std::vector<std::size_t>> polygons;
    internal::Ply_soup_reader(in, filename, size).read(points, polygons);
    return clean(points, polygons);
  }
  if(extension == "off") {
    internal::check_OFF_counts(filename, size);  // binary OFF goes on to CGAL's reader
    std::vector<std::array<double, 3>> points;
    std::vector<std::vector<std::size_t>> polygons;
    if(internal::read_ASCII_OFF_soup(filename, points, polygons)) return clean(points, polygons);
  }
  std::vector<typename Gt::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(filename, points, polygons);
  } catch(const std::exception& e) {
    throw IO_error("cannot read mesh file '" + filename + "': " + e.what());
  }
  if(!ok) {
    // CGAL's OBJ reader stops at a non-finite coordinate without saying where: find its line
    const std::string where = extension == "obj" ? internal::find_non_finite_OBJ_coordinate(filename) : std::string();
    if(!where.empty()) throw IO_error("cannot read mesh file '" + filename + "': " + where);
    if(points.empty() && polygons.empty())
      throw IO_error("cannot read mesh file '" + filename + "' (unknown format or malformed content; "
                     "OFF, OBJ, PLY and STL are read)");
    throw IO_error("cannot read mesh file '" + filename + "': malformed content");
  }
  try {
    return clean_triangle_soup<Gt>(points, polygons);
  } catch(const Invalid_input_error& e) {
    throw Invalid_input_error("mesh file '" + filename + "': " + e.what());
  }
}

/// \ingroup PkgVariationalImplicit3Ref
/// Builds a polygon mesh (for instance `Surface_mesh` or `Polyhedron_3`) from a cleaned soup when the
/// soup is a valid polygon mesh (`facts.polygon_mesh`); returns `false` and leaves `mesh` untouched
/// otherwise. With `orient = true`, a soup that is not a polygon mesh as given may still be made one by
/// `CGAL::Polygon_mesh_processing::orient_polygon_soup()` (which may flip and duplicate).
template <class PolygonMesh, class Gt>
bool to_polygon_mesh(const Triangle_soup<Gt>& soup, PolygonMesh& mesh, bool orient = false)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(PMP::is_polygon_soup_a_polygon_mesh(soup.triangles)) {
    PMP::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, mesh);
    return true;
  }
  if(!orient) return false;
  std::vector<typename Gt::Point_3> points = soup.points;
  std::vector<std::array<std::size_t, 3>> triangles = soup.triangles;
  PMP::orient_polygon_soup(points, triangles);
  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles)) return false;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return true;
}

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_READ_TRIANGLE_SOUP_H
