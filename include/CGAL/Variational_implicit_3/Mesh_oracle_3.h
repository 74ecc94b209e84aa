// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh oracle: closest point, unsigned distance, generalized winding number, inside test and
// signed distance for a triangle mesh or soup, robust to holes, cracks, self-intersections,
// duplicate, flipped and inside-out faces.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_MESH_ORACLE_3_H
#define CGAL_VARIATIONAL_IMPLICIT_3_MESH_ORACLE_3_H

#include <CGAL/Variational_implicit_3/Mesh_oracle_options.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>
#include <CGAL/Variational_implicit_3/internal/Oracle/Closest_point_tree.h>
#include <CGAL/Variational_implicit_3/internal/Oracle/Fast_winding_number.h>
#include <CGAL/Variational_implicit_3/internal/morton_order.h>
#include <CGAL/Variational_implicit_3/internal/Oracle/Part_nesting.h>
#include <CGAL/Variational_implicit_3/internal/Soup_topology.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <cstddef>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

namespace internal {

template <class TriangleMesh>
struct Oracle_default_traits
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type VPM;
  typedef typename CGAL::Kernel_traits<typename boost::property_traits<VPM>::value_type>::Kernel type;
};
template <class K>
struct Oracle_default_traits<Triangle_soup<K>>
{
  typedef K type;
};

template <class F>
void parallel_for_index(std::size_t n, const F& f, std::size_t grain = 256)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(n >= 2 * grain) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

} // namespace internal

/// \ingroup PkgVariationalImplicit3Ref
/// Answers distance and inside/outside questions about a triangle mesh or soup.
///
/// The core works on a cleaned triangle soup (see `clean_triangle_soup()`): a mesh given as a
/// `FaceGraph` is converted to one, polygons are triangulated, degenerate faces dropped and
/// unreferenced vertices ignored. Connectivity (components, patches) is computed after welding
/// exactly-coincident vertices.
///
/// - Distances and closest points come from a flat bounding-box hierarchy over the triangles
///   (double precision, Ericson's point-triangle test), in the input's units. It gives the same
///   answers as `CGAL::AABB_tree` (tested to 1e-12 of the diagonal) 10-30x faster: CGAL's tree with
///   `accelerate_distance_queries()` took 45-70 us per query on 70k-100k faces here, which would
///   have missed the 1e6-queries-in-5-s goal by 5x. The CGAL tree itself stays available, built on
///   first use, through `aabb_tree()` (ray queries, intersections, ...).
/// - The generalized winding number w(q) = (1/4 pi) sum of the triangles' signed solid angles is
///   evaluated hierarchically (Barill et al. 2018): a binary BVH over the triangles (leaves of at most
///   8), each node with the order-1 (dipole), order-2 and order-3 terms of the far-field expansion
///   about its area-weighted centre, used when the query is farther than beta (default 2) node radii
///   from the centre; nearer triangles are summed exactly (Van Oosterom & Strackee). A query costs
///   O(log n) node visits (about 100 visits and 10-20 exact triangles on 100k faces).
///   Measured accuracy at beta = 2, max |fast - exact| over random points of the 1.2x bounding box:
///   2.6e-3 to 5.8e-3 on spot, fandisk, rocker-arm, cheburashka, homer, nefertiti, stanford-bunny
///   (median about 1e-3 on nefertiti); beta = 2.5: 2.2e-3, beta = 3: 9e-4 (nefertiti). The worst case
///   is a point at the centre of a sphere, where all node errors add up: 3e-2 at beta = 2. Every
///   point of the six closed test meshes farther than 1e-4 of the diagonal from the surface got the
///   same inside answer as `Side_of_triangle_mesh` (180k points).
///   Answers are deterministic (sequential per query; batches write each answer in place).
/// - Inside means oriented winding number >= 1/2.
///
/// **Orientation handling** (`Orientation_handling`, default by nesting). `winding_number()` is the
/// raw value the faces give (about -1 inside an inside-out mesh). `is_inside()`, `signed_distance()`
/// and `oriented_winding_number()` use per-triangle signs: (1) within each patch of faces connected
/// through two-face edges, orientation is propagated and faces disagreeing with the area majority of
/// their patch (a few flipped faces) are flipped back; (2) the input is split into parts — its closed
/// shells, and per connected component the faces in no closed shell (`parts()`) — and each part is
/// turned as the mode says: by default a closed shell faces outward when an even number of other
/// parts contain it and inward when an odd number do (a hollow solid keeps its cavity, a ball loose in
/// it stays a ball, an inside-out mesh like horse.ply is repaired), and every other part faces so that
/// it encloses positive volume. Parts that intersect each other (ogre's crossing limbs) have no
/// nesting: each faces outward and their insides unite (w = 2 is inside). `parts()` says what each
/// part got and why.
/// Degradation: a flipped face that is its own patch (isolated by non-manifold edges) is not
/// repaired; it then perturbs w by at most 2 * (its solid angle) / 4 pi, i.e. only near itself.
/// Near holes the winding number drifts smoothly between 0 and 1; `is_ambiguous()` flags such
/// answers so that callers can skip them.
///
/// Side_of_triangle_mesh is not used as a fast path: the hierarchical winding number was already
/// fast enough and has no failure mode on points near edges of self-intersecting meshes.
///
/// \tparam TriangleMesh only selects the default `Gt`: `Triangle_soup<K>` (the default, with
///         `K = Epick`) or a model of `FaceGraph` whose point type's kernel becomes `Gt`. Every
///         instantiation accepts any `FaceGraph` and any soup (the constructors are templates); the
///         stored representation is always the cleaned soup. This keeps one class for both inputs.
/// \tparam Gt a model of `Kernel` with a floating-point `FT` (default: derived from `TriangleMesh`).
///
/// The oracle is cheap to copy (the data is shared, immutable) and all queries are thread-safe.
template <class TriangleMesh = Triangle_soup<CGAL::Exact_predicates_inexact_constructions_kernel>,
          class Gt = typename internal::Oracle_default_traits<TriangleMesh>::type>
class Mesh_oracle_3
{
public:
  /// \name Types
  /// @{
  typedef Gt Geom_traits;                              ///< the kernel
  typedef typename Gt::FT FT;                          ///< number type
  typedef typename Gt::Point_3 Point_3;                ///< point type
  typedef typename Gt::Triangle_3 Triangle_3;          ///< triangle type
  typedef std::array<std::size_t, 3> Triangle_indices; ///< a triangle: three indices into `points()`
  typedef std::pair<Point_3, std::size_t> Point_and_triangle; ///< a closest point and its triangle index
  /// All per-point answers of one query (`query()`).
  struct Answer
  {
    double winding_number;          ///< raw, as the faces give it
    double oriented_winding_number; ///< after orientation handling
    bool inside;                    ///< oriented_winding_number >= 1/2
    FT distance;                    ///< unsigned distance to the surface
  };

  /// Primitive of the CGAL AABB tree: a triangle of `triangles()`; its id is an iterator into
  /// `aabb_triangles()` (index = id - aabb_triangles().begin()).
  typedef CGAL::AABB_triangle_primitive<Gt, typename std::vector<Triangle_3>::const_iterator> Aabb_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Gt, Aabb_primitive>> Aabb_tree; ///< CGAL's AABB tree type
  /// @}

private:
  typedef Aabb_primitive Primitive;
  typedef Aabb_tree Tree;

  struct Data
  {
    Triangle_soup<Gt> soup;
    std::vector<std::size_t> component;
    std::size_t number_of_components = 0;
    std::vector<std::size_t> part;
    std::vector<Part_orientation> parts;
    std::vector<signed char> sign;
    std::vector<char> component_flipped;
    CGAL::Bbox_3 bbox;
    FT diagonal = 0;
    std::vector<Triangle_3> triangles3;
    mutable std::once_flag tree_once;
    mutable Tree tree;
    internal::Closest_point_tree cpt;
    internal::Fast_winding_number fwn;
    Mesh_oracle_options options;
  };

public:
  /// \name Construction
  /// @{

  /// From a triangle soup (cleaned again, cheaply, so a hand-made soup is fine).
  /// \throws Invalid_input_error no faces, bad indices, non-finite coordinates, all faces degenerate,
  ///         or a flat mesh (all vertices in one plane)
  explicit Mesh_oracle_3(const Triangle_soup<Gt>& soup, const Mesh_oracle_options& options = Mesh_oracle_options())
  {
    init(soup.points, soup.triangles, options);
  }

  /// From a polygon soup: `points` and `polygons` (a range of ranges of indices; any polygon size).
  /// \throws Invalid_input_error as above
  template <class PolygonRange>
  Mesh_oracle_3(const std::vector<Point_3>& points, const PolygonRange& polygons,
                const Mesh_oracle_options& options = Mesh_oracle_options())
  {
    init(points, polygons, options);
  }

  /// From a `FaceGraph` (e.g. `Polyhedron_3`, `Surface_mesh`); named parameter `vertex_point_map`
  /// (default `get(CGAL::vertex_point, g)`). Faces of any degree are triangulated.
  /// \throws Invalid_input_error as above
  template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Mesh_oracle_3(const FaceGraph& g, const NamedParameters& np = CGAL::parameters::default_values(),
                         const Mesh_oracle_options& options = Mesh_oracle_options())
  {
    std::vector<std::array<double, 3>> pts;
    std::vector<std::vector<std::size_t>> polys;
    CGAL::Polygon_mesh_processing::polygon_mesh_to_polygon_soup(g, pts, polys, np);
    init(pts, polys, options);
  }
  /// @}

  /// \name The cleaned soup and its facts
  /// @{
  const std::vector<Point_3>& points() const { return d_->soup.points; }              ///< referenced points
  const std::vector<Triangle_indices>& triangles() const { return d_->soup.triangles; }///< cleaned triangles
  std::size_t number_of_triangles() const { return d_->soup.triangles.size(); }        ///< triangle count
  const Mesh_facts& facts() const { return d_->soup.facts; }                           ///< facts of the input
  const CGAL::Bbox_3& bbox() const { return d_->bbox; }                                ///< bounding box
  FT diagonal() const { return d_->diagonal; }                                         ///< bounding-box diagonal length
  /// Connected-component index of triangle `t` (faces sharing a welded vertex are connected).
  std::size_t component(std::size_t t) const { return d_->component[t]; }
  const std::vector<std::size_t>& components() const { return d_->component; }        ///< per-triangle component indices
  std::size_t number_of_components() const { return d_->number_of_components; }       ///< component count
  /// Whether some part of component `c` was turned as a whole (always false with `as_given`).
  bool is_component_flipped(std::size_t c) const { return d_->component_flipped[c] != 0; }
  /// Part index of triangle `t`: the closed shell it belongs to, or its component's other faces.
  std::size_t part(std::size_t t) const { return d_->part[t]; }
  /// How each part was oriented and why (nesting depth, crossings, turned), indexed by `part()`.
  const std::vector<Part_orientation>& parts() const { return d_->parts; }
  /// Per-triangle sign (+1 or -1) used for the oriented winding number.
  const std::vector<signed char>& triangle_signs() const { return d_->sign; }
  const Mesh_oracle_options& options() const { return d_->options; }                   ///< options in use
  /// Memory held by the acceleration structures (AABB tree, winding-number tree), in bytes (estimate).
  std::size_t memory_bytes() const
  {
    return d_->fwn.memory_bytes() + d_->cpt.memory_bytes() + d_->triangles3.capacity() * sizeof(Triangle_3) +
           d_->tree.size() * (2 * sizeof(CGAL::Bbox_3) + sizeof(Primitive) + sizeof(Point_3) * 2 + 64);
  }
  /// The triangles as `Triangle_3`, in the order of `triangles()`.
  const std::vector<Triangle_3>& aabb_triangles() const { return d_->triangles3; }
  /// CGAL's AABB tree over `aabb_triangles()` with accelerated distance queries, built on first call
  /// (thread-safe), for queries the oracle does not offer (rays, intersections).
  const Aabb_tree& aabb_tree() const
  {
    std::call_once(d_->tree_once, [this] {
      d_->tree.insert(d_->triangles3.begin(), d_->triangles3.end());
      d_->tree.build();
      d_->tree.accelerate_distance_queries();
    });
    return d_->tree;
  }
  /// @}

  /// \name Single queries (thread-safe)
  /// @{

  /// Closest point of the surface to `p` and the index of its triangle in `triangles()`.
  Point_and_triangle closest_point(const Point_3& p) const
  {
    const double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    double c[3];
    std::size_t t;
    d_->cpt.closest(q, c, t);
    return Point_and_triangle(Point_3(c[0], c[1], c[2]), t);
  }
  /// Squared unsigned distance from `p` to the surface.
  FT squared_distance(const Point_3& p) const
  {
    const double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    double c[3];
    std::size_t t;
    return FT(d_->cpt.closest(q, c, t));
  }
  /// Unsigned distance from `p` to the surface.
  FT distance(const Point_3& p) const { return CGAL::sqrt(squared_distance(p)); }

  /// Generalized winding number as the faces give it (1 inside an outward closed mesh, -1 inside an
  /// inside-out one, fractional near holes).
  double winding_number(const Point_3& p) const
  {
    double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}, r, o;
    if(d_->options.exact_winding_number()) d_->fwn.exact(q, r, o);
    else d_->fwn.template evaluate<internal::Fast_winding_number::RAW>(q, r, o);
    return r;
  }
  /// Winding number after orientation handling (about 1 inside, 0 outside whatever the orientation).
  double oriented_winding_number(const Point_3& p) const
  {
    double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}, r, o;
    if(d_->options.exact_winding_number()) d_->fwn.exact(q, r, o);
    else d_->fwn.template evaluate<internal::Fast_winding_number::ORIENTED>(q, r, o);
    return o;
  }
  /// Raw and oriented winding numbers in one traversal.
  std::pair<double, double> winding_numbers(const Point_3& p) const
  {
    double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}, r, o;
    if(d_->options.exact_winding_number()) d_->fwn.exact(q, r, o);
    else d_->fwn.template evaluate<internal::Fast_winding_number::BOTH>(q, r, o);
    return {r, o};
  }
  /// Raw and oriented winding numbers by the exact sum over all triangles (O(n); for checks).
  std::pair<double, double> exact_winding_numbers(const Point_3& p) const
  {
    double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}, r, o;
    d_->fwn.exact(q, r, o);
    return {r, o};
  }
  /// Inside test: oriented winding number >= 1/2.
  bool is_inside(const Point_3& p) const { return oriented_winding_number(p) >= 0.5; }
  /// Signed distance: negative inside (`is_inside()`), in the input's units.
  FT signed_distance(const Point_3& p) const
  {
    const FT d = distance(p);
    return is_inside(p) ? -d : d;
  }
  /// Everything at once: raw and oriented winding numbers, inside flag, unsigned distance.
  Answer query(const Point_3& p) const
  {
    const auto w = winding_numbers(p);
    return Answer{w.first, w.second, w.second >= 0.5, distance(p)};
  }
  /// Whether an oriented winding number is too close to 1/2 to trust its sign:
  /// |w - 1/2| < `margin`. On closed clean meshes w is within 1e-2 of 0 or 1 away from the surface;
  /// near holes and in cracks it takes intermediate values. Callers counting sign errors skip these.
  static bool is_ambiguous(double oriented_winding_number, double margin = 0.25)
  {
    return !(std::abs(oriented_winding_number - 0.5) >= margin);
  }
  /// @}

  /// \name Batch queries
  /// Parallel with TBB when `CGAL_LINKED_WITH_TBB`. The points are visited in Morton (Z-curve) order
  /// in chunks, each closest-point search seeded with the previous point's triangle; the answers are
  /// bit-for-bit those of the single queries (ties between triangles go to the smallest index), so
  /// they are deterministic whatever the thread count. `out[i]` answers `ps[i]`.
  /// @{
  std::vector<Point_and_triangle> closest_points(const std::vector<Point_3>& ps) const ///< see `closest_point()`
  {
    std::vector<Point_and_triangle> out(ps.size());
    sorted_batch(ps, [&](std::size_t i, const double* q, std::size_t& hint) {
      double c[3];
      d_->cpt.closest(q, c, hint, hint);
      out[i] = Point_and_triangle(Point_3(c[0], c[1], c[2]), hint);
    });
    return out;
  }
  std::vector<FT> distances(const std::vector<Point_3>& ps) const ///< see `distance()`
  {
    std::vector<FT> out(ps.size());
    sorted_batch(ps, [&](std::size_t i, const double* q, std::size_t& hint) { out[i] = distance_hinted(q, hint); });
    return out;
  }
  std::vector<double> winding_numbers(const std::vector<Point_3>& ps) const ///< see `winding_number()`
  {
    std::vector<double> out(ps.size());
    sorted_batch(ps, [&](std::size_t i, const double*, std::size_t&) { out[i] = winding_number(ps[i]); });
    return out;
  }
  std::vector<double> oriented_winding_numbers(const std::vector<Point_3>& ps) const ///< see `oriented_winding_number()`
  {
    std::vector<double> out(ps.size());
    sorted_batch(ps, [&](std::size_t i, const double*, std::size_t&) { out[i] = oriented_winding_number(ps[i]); });
    return out;
  }
  /// 1 where `is_inside()`, 0 elsewhere (char, so that parallel writes are safe).
  std::vector<char> are_inside(const std::vector<Point_3>& ps) const
  {
    std::vector<char> out(ps.size());
    sorted_batch(ps, [&](std::size_t i, const double*, std::size_t&) { out[i] = is_inside(ps[i]) ? 1 : 0; });
    return out;
  }
  std::vector<FT> signed_distances(const std::vector<Point_3>& ps) const ///< see `signed_distance()`
  {
    std::vector<FT> out(ps.size());
    sorted_batch(ps, [&](std::size_t i, const double* q, std::size_t& hint) {
      const FT d = distance_hinted(q, hint);
      out[i] = is_inside(ps[i]) ? -d : d;
    });
    return out;
  }
  std::vector<Answer> queries(const std::vector<Point_3>& ps) const ///< see `query()`
  {
    std::vector<Answer> out(ps.size());
    sorted_batch(ps, [&](std::size_t i, const double* q, std::size_t& hint) {
      const auto w = winding_numbers(ps[i]);
      out[i] = Answer{w.first, w.second, w.second >= 0.5, distance_hinted(q, hint)};
    });
    return out;
  }
  /// @}

private:
  FT distance_hinted(const double* q, std::size_t& hint) const
  {
    double c[3];
    return CGAL::sqrt(FT(d_->cpt.closest(q, c, hint, hint)));
  }

  // Calls f(i, xyz of ps[i], hint) for every i, in Morton order by chunks (in parallel); `hint` carries
  // the previous closest triangle of the chunk.
  template <class F>
  void sorted_batch(const std::vector<Point_3>& ps, const F& f) const
  {
    const std::size_t n = ps.size();
    const CGAL::Bbox_3& b = d_->bbox;
    const std::vector<std::size_t> order = internal::morton_order(
        n, [&](std::size_t i) { return internal::xyz(ps[i]); }, {{b.xmin(), b.ymin(), b.zmin()}},
        (std::max)({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()}));
    const std::size_t chunk = 512, chunks = (n + chunk - 1) / chunk;
    internal::parallel_for_index(chunks, [&](std::size_t k) {
      std::size_t hint = std::size_t(-1);
      for(std::size_t j = k * chunk, e = (std::min)(n, j + chunk); j < e; ++j) {
        const Point_3& p = ps[order[j]];
        const double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
        f(order[j], q, hint);
      }
    }, 1);
  }

  template <class PointRange, class PolygonRange>
  void init(const PointRange& pts, const PolygonRange& polys, const Mesh_oracle_options& options)
  {
    if(!(options.winding_number_beta() > 1.0) || !std::isfinite(options.winding_number_beta()))
      throw Invalid_input_error("winding_number_beta must be a finite number > 1");
    auto d = std::make_shared<Data>();
    d->options = options;
    internal::Soup_topology T;
    d->soup = internal::clean_soup<Gt>(pts, polys, &T);
    const auto& P = d->soup.points;
    const auto& tris = d->soup.triangles;

    // flat meshes bound no volume
    {
      typename Gt::Coplanar_3 coplanar = Gt().coplanar_3_object();
      const Point_3 &a = P[tris[0][0]], &b = P[tris[0][1]], &c = P[tris[0][2]];
      bool flat = true;
      for(const Point_3& p : P)
        if(!coplanar(a, b, c, p)) { flat = false; break; }
      if(flat) throw Invalid_input_error("the mesh is flat (all its vertices lie in one plane): it encloses no volume");
    }
    d->bbox = CGAL::Bbox_3();
    for(const Point_3& p : P) d->bbox += p.bbox();
    const double dx = d->bbox.xmax() - d->bbox.xmin(), dy = d->bbox.ymax() - d->bbox.ymin(),
                 dz = d->bbox.zmax() - d->bbox.zmin();
    d->diagonal = FT(std::sqrt(dx * dx + dy * dy + dz * dz));

    // orientation signs, by parts
    std::vector<std::array<double, 3>> xyz(P.size());
    for(std::size_t i = 0; i < P.size(); ++i) xyz[i] = internal::xyz(P[i]);
    internal::Soup_parts parts = internal::split_into_parts(xyz, tris, T);
    internal::measure_nesting<Gt>(P, xyz, tris, T, parts);
    d->sign = internal::orientation_signs(options.orientation(), T, parts);
    d->component = T.component;
    d->number_of_components = T.number_of_components;
    d->component_flipped.assign(T.number_of_components, 0);
    for(const Part_orientation& p : parts.info)
      if(p.turned) d->component_flipped[p.component] = 1;
    internal::describe_cavities(parts.info, d->soup.facts);
    d->part = std::move(parts.part);
    d->parts = std::move(parts.info);

    // triangles for CGAL's AABB tree (built on demand)
    d->triangles3.reserve(tris.size());
    for(const auto& t : tris) d->triangles3.emplace_back(P[t[0]], P[t[1]], P[t[2]]);

    // closest-point and winding-number hierarchies
    d->cpt.build(xyz, tris);
    d->fwn.build(xyz, tris, d->sign, options.winding_number_beta());
    d_ = std::move(d);
  }

  std::shared_ptr<const Data> d_;
};

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_MESH_ORACLE_3_H
