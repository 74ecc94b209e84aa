// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fit's options checked before any work: their ranges, and the memory a fit of a given input
// would need against the machine's.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHECK_FITTING_OPTIONS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHECK_FITTING_OPTIONS_H

#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Cubic_rbf_solver.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <unistd.h>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Physical memory in bytes (0 if unknown).
inline double physical_memory_bytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return (pages > 0 && size > 0) ? double(pages) * double(size) : 0.0;
}

/// Peak bytes of a fit of an input of `faces` triangles: the oracle with the loop's samples and grids
/// (measured with `varimp fit` on tori of 40,000 to 1.6 million faces: about 30 MB and 720 bytes a
/// face, benchmark/README.md) and the solver at the centre cap.
inline double fit_bytes_for(std::size_t faces, const Fitting_options& o)
{
  return 3e7 + 720.0 * double(faces) + Cubic_rbf_solver::bytes_for(o.max_centers(), o.dense_limit());
}

/// Refuses options out of range, and a fit that would need more than 80% of the machine's memory
/// for an input of `faces` triangles (0: the solver alone, before the input is read).
inline void check_fitting_options(const Fitting_options& o, std::size_t faces = 0)
{
  auto bad = [](const std::string& m) { throw Invalid_input_error(m); };
  if(!(o.tolerance() > 0 && o.tolerance() < 0.5)) bad("the tolerance must lie in (0, 0.5) (a fraction of the diagonal)");
  if(!(o.offset() > 0 && o.offset() <= 0.25)) bad("the offset must lie in (0, 0.25] (a fraction of the diagonal)");
  if(o.max_centers() < 40) bad("the centre cap must be at least 40");
  if(o.max_iterations() < 1) bad("at least one iteration is needed");
  if(!(o.time_budget() >= 0) || !std::isfinite(o.time_budget())) bad("the time budget must be a non-negative number of seconds");
  const double solver = Cubic_rbf_solver::bytes_for(o.max_centers(), o.dense_limit());
  const double need = faces > 0 ? fit_bytes_for(faces, o) : solver;
  const double have = physical_memory_bytes();
  if(have > 0 && need > 0.8 * have) {
    std::ostringstream s;
    s.precision(3);
    if(faces > 0)
      s << "fitting " << faces << " faces with a centre cap of " << o.max_centers() << " needs about " << need / 1e9
        << " GB (the solver " << solver / 1e9 << " GB, the input's oracle " << (need - solver) / 1e9 << " GB); ";
    else
      s << "a centre cap of " << o.max_centers() << " needs about " << need / 1e9 << " GB for the solver; ";
    s << "this machine has " << have / 1e9 << " GB (lower --max-centers" << (faces > 0 ? " or simplify the mesh)" : ")");
    throw Resource_error(s.str());
  }
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHECK_FITTING_OPTIONS_H
