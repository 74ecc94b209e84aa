// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topology a fit's checked meshes must have: the input's where its faces bound the solid, the
// solid's where a closed input's sheets cross (internal/union_topology.h), none elsewhere.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_TOPOLOGY_TO_KEEP_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_TOPOLOGY_TO_KEEP_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/union_topology.h>

#include <optional>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Whether a fit's checked meshes must have a topology, and which (Fitting_topology::kept).
struct Topology_to_keep
{
  bool keep = false;                          ///< the input has a topology to keep
  std::optional<Union_topology> of_union;     ///< the union's of its crossing sheets, in place of the input's
};

/// A manifold input's own topology is kept where its faces all separate its inside from its outside
/// (`no_inner_sheets`); a closed one whose sheets cross keeps the topology of the solid they bound,
/// where CGAL's autorefinement resolves it (union_topology()); other inputs keep none.
template <class Oracle>
Topology_to_keep topology_to_keep(const Fitting_context<Oracle>& c, const Surface_sampler& sampler, bool no_inner_sheets)
{
  Topology_to_keep t;
  const Mesh_facts& input = c.report.input;
  if(!input.manifold()) return t;
  if(!no_inner_sheets && input.closed) {
    const double square = c.diagonal * c.diagonal;  // the sampler's areas are the unit diagonal's
    t.of_union = union_topology(c.oracle.points(), oriented_triangles(c.oracle.triangles(), c.oracle.triangle_signs()),
                                square * sampler.area(), square * sampler.total_area());
  }
  t.keep = no_inner_sheets || t.of_union.has_value();
  return t;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_TOPOLOGY_TO_KEEP_H
