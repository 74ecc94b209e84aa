// SPDX-License-Identifier: GPL-3.0-or-later
// The oracle's flag shared by `fit` and `sign` (--orientation), and the lines that tell the user how
// the oracle oriented the parts of the input.
#ifndef VARIMP_ORACLE_FLAGS_H
#define VARIMP_ORACLE_FLAGS_H

#include "cli.h"

#include <CGAL/Variational_implicit_3/Mesh_oracle_options.h>

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace varimp {

/// The flag and its help line.
inline const char* orientation_flag() { return "--orientation"; }
inline const char* orientation_help()
{
  return "      --orientation nesting|per-component|global|as-given: how faces become an inside (default nesting:\n"
         "      closed shells face outward at even nesting depth, inward at odd, so hollow solids keep their\n"
         "      cavities; per-component: every component encloses positive volume, nested shells unite)\n";
}

/// The oracle's options from --orientation.
inline CGAL::Variational_implicit_3::Mesh_oracle_options oracle_options(const Arguments& a)
{
  namespace VI = CGAL::Variational_implicit_3;
  VI::Mesh_oracle_options o;
  if(!a.has(orientation_flag())) return o;
  const std::string mode = a.text(orientation_flag());
  VI::Orientation_handling m;
  if(VI::orientation_from_string(mode, m)) return o.orientation(m);
  throw Usage_error("--orientation takes nesting, per-component, global or as-given, not '" + mode + "'");
}

/// One line per part that was turned, is nested or crosses a part around it (at most 10, then a
/// count); nothing for an input whose parts all face outward as given, alone.
inline void print_orientation(std::ostream& os, const std::vector<CGAL::Variational_implicit_3::Part_orientation>& parts)
{
  std::size_t shown = 0, more = 0;
  for(std::size_t p = 0; p < parts.size(); ++p) {
    const auto& I = parts[p];
    if(!I.turned && I.depth == 0 && I.crossings == 0) continue;
    if(shown == 10) { ++more; continue; }
    ++shown;
    os << "orientation: " << (I.closed ? "closed shell " : "part ") << p << " (" << I.faces << " faces";
    if(I.crossings) os << ", crosses " << I.crossings << " part" << (I.crossings > 1 ? "s" : "") << " around it";
    os << "): " << I.reason << "\n";
  }
  if(more) os << "orientation: and " << more << " more parts turned or nested (see the report's \"parts\")\n";
}

} // namespace varimp

#endif
