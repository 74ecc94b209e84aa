// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The options of the mesh oracle (how faces' orientation becomes an inside, the winding number's
// accuracy) and what the oracle says of each part of the input it oriented. Apart from
// Mesh_oracle_3.h so that the fitting options and reports can carry them without the oracle itself.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_MESH_ORACLE_OPTIONS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_MESH_ORACLE_OPTIONS_H

#include <cstddef>
#include <initializer_list>
#include <string>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// How the oracle turns the faces' orientation into an inside. Every mode but `as_given` first turns
/// back the faces that disagree with the (area) majority of their patch (faces connected through
/// two-face edges): a few flipped faces.
enum class Orientation_handling
{
  /// Trust the faces: inside is where the raw winding number is >= 1/2 (an inside-out mesh is all
  /// outside).
  as_given,
  /// Flip every face if the whole mesh encloses negative volume. Keeps intended cavities (inward
  /// inner shells) as cavities, but does not repair one inverted shell among others.
  global,
  /// Flip each connected component that encloses negative volume: inside-out meshes and single
  /// inverted shells are repaired, but an inward inner shell is taken as an orientation mistake and
  /// filled, and nested outward shells are united.
  per_component,
  /// The default, the rule of CGAL's `Polygon_mesh_processing::orient_to_bound_a_volume()` applied to
  /// a soup: each closed shell (faces connected through two-face edges, with no boundary) faces
  /// outward when an even number of other parts contain it and inward when an odd number do, whatever
  /// its faces said. So a hollow solid keeps its cavity, a part loose in a cavity stays a part, and
  /// two outward shells one inside the other become a solid with a cavity (choose `per_component` to
  /// unite them instead). Containment is decided by the other part's generalized winding number
  /// (|w| >= 1/2 at the shell's vertices), so an open container (a scan with a hole in its skin)
  /// counts too. A pair of parts that intersect has no nesting; a shell nested in nothing, and every
  /// part that is not a closed shell, is repaired as `per_component` does.
  nesting
};

/// \ingroup PkgVariationalImplicit3Ref
/// The name of a mode as the `varimp` tool spells it: "as-given", "global", "per-component", "nesting".
inline const char* to_string(Orientation_handling o)
{
  switch(o) {
    case Orientation_handling::as_given: return "as-given";
    case Orientation_handling::global: return "global";
    case Orientation_handling::per_component: return "per-component";
    default: return "nesting";
  }
}

/// \ingroup PkgVariationalImplicit3Ref
/// The mode `name` spells (as `to_string()` does) in `mode`; false, `mode` untouched, if it spells none.
inline bool orientation_from_string(const std::string& name, Orientation_handling& mode)
{
  for(Orientation_handling m : {Orientation_handling::nesting, Orientation_handling::per_component,
                                Orientation_handling::global, Orientation_handling::as_given})
    if(name == to_string(m)) {
      mode = m;
      return true;
    }
  return false;
}

/// \ingroup PkgVariationalImplicit3Ref
/// Options of `Mesh_oracle_3` that CGAL's named parameters do not cover; fluent setters.
class Mesh_oracle_options
{
public:
  /// Orientation handling (default `Orientation_handling::nesting`).
  Mesh_oracle_options& orientation(Orientation_handling o) { orientation_ = o; return *this; }
  /// Far-field acceptance ratio beta of the fast winding number: a tree node is summed by its
  /// expansion when the query is farther than beta times its radius from its centre (default 2;
  /// larger is slower and more accurate). Must be > 1.
  Mesh_oracle_options& winding_number_beta(double b) { beta_ = b; return *this; }
  /// Evaluate winding numbers by the exact sum over all triangles (slow; for checks). Default false.
  Mesh_oracle_options& exact_winding_number(bool e) { exact_ = e; return *this; }

  /// \name Getters
  /// @{
  Orientation_handling orientation() const { return orientation_; } ///< see the setter
  double winding_number_beta() const { return beta_; }               ///< see the setter
  bool exact_winding_number() const { return exact_; }               ///< see the setter
  /// @}

private:
  Orientation_handling orientation_ = Orientation_handling::nesting;
  double beta_ = 2.0;
  bool exact_ = false;
};

/// \ingroup PkgVariationalImplicit3Ref
/// How the oracle oriented one part of its input. The parts are the closed shells (faces connected
/// through two-face edges, with no boundary edge, orientable) and, per connected component, the faces
/// of the component that belong to no closed shell. Nesting is measured whatever the mode.
struct Part_orientation
{
  std::size_t faces = 0;      ///< triangles in the part
  std::size_t component = 0;  ///< the connected component (faces sharing a vertex) it belongs to
  bool closed = false;        ///< a closed shell
  double volume = 0;          ///< signed volume it encloses as its faces give it (after turning back a patch's minority faces)
  std::size_t depth = 0;      ///< closed shells: how many other parts contain it and do not intersect it
  std::size_t crossings = 0;  ///< closed shells: how many parts around it intersect it (no nesting with those)
  bool turned = false;        ///< its faces were reversed as a whole
  std::string reason;         ///< why it faces as it does, in words
};

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_MESH_ORACLE_OPTIONS_H
