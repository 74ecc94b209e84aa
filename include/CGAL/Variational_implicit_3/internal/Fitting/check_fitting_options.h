// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fit's options checked before any work: their ranges, the memory a fit of a given input would
// need against the machine's, and whether doubles resolve the input at the tolerance where it lies.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHECK_FITTING_OPTIONS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHECK_FITTING_OPTIONS_H

#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/dense_limit_for_memory.h>

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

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
  if(!(o.thickening() >= 0 && o.thickening() < 1)) bad("the thickening must lie in [0, 1) (a fraction of the tolerance)");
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

/// Refuses an input that doubles cannot resolve at the tolerance: the meshes and the oracle's
/// answers are in the input's coordinates. Where it lies far from the origin for its size, the
/// doubles there are too far apart to place the meshers' points: a copy of spot 1e10 from the
/// origin (doubles 1.9e-6 apart there, its tolerance 2.6e-3) stopped with a Surface_mesher
/// assertion, one 1e9 away (1.2e-7 apart) fitted as at the origin; the bound lies between, at 1e-4
/// of the tolerance. Where it is tiny, the meshers' predicates (products of up to five lengths)
/// underflow: a tetrahedron 1e-160 across crashed in GMP, handed a non-finite number by a failed
/// filter; the tolerance must be at least 1e-50 in the input's units.
template <class Oracle>
void check_input_precision(const Oracle& oracle, const Fitting_options& o)
{
  const CGAL::Bbox_3& b = oracle.bbox();
  const double diagonal = CGAL::to_double(oracle.diagonal()), tolerance = o.tolerance() * diagonal;
  const double reach = (std::max)({std::abs(b.xmin()), std::abs(b.xmax()), std::abs(b.ymin()), std::abs(b.ymax()),
                                   std::abs(b.zmin()), std::abs(b.zmax())});
  const double gap = std::nextafter(reach, HUGE_VAL) - reach;
  std::ostringstream s;
  s.precision(3);
  if(!(tolerance >= 1e-50))
    s << "the mesh is only " << diagonal << " across: at its tolerance (" << tolerance
      << ", below 1e-50) the meshers' computations would underflow: rescale the mesh";
  else if(gap > 1e-4 * tolerance)
    s << "the mesh lies " << reach << " from the origin but is only " << diagonal << " across: doubles there are "
      << gap << " apart, too coarse for the tolerance " << tolerance << " (at most 1e-4 of it): translate the mesh nearer the origin";
  else
    return;
  throw Invalid_input_error(s.str());
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHECK_FITTING_OPTIONS_H
