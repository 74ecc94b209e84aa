// SPDX-License-Identifier: GPL-3.0-or-later
// varimp interpolate POINTS.xyzv -o MODEL.vif: the variational implicit function through scattered
// constraints (Turk & O'Brien), saved as a model.
#include "cli.h"
#include "command.h"
#include "output_file.h"
#include "point_file.h"

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_function_3.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <iostream>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace VI = CGAL::Variational_implicit_3;

int run(const std::vector<std::string>& args)
{
  const varimp::Arguments a(args, {{"-o", 1}, {"--threads", 1}}, {"--quiet"});
  a.expect_positional(1, "one POINTS.xyzv file");
  if(!a.has("-o")) throw varimp::Usage_error("the output model needs -o MODEL.vif");
  varimp::check_output_path(a.text("-o"), "the model");
  const VI::internal::Thread_limit limit(int(a.integer("--threads", 0)));
  std::vector<K::Point_3> points;
  std::vector<double> values;
  for(const auto& r : varimp::read_rows(a.positional()[0], 4)) {
    points.emplace_back(r[0], r[1], r[2]);
    values.push_back(r[3]);
  }
  VI::Interpolation_report report;
  const CGAL::Variational_implicit_function_3<K> f(points, values, &report);
  varimp::write_atomically(a.text("-o"), [&](const std::string& tmp) { VI::write_VIF(tmp, f); });
  if(!a.has("--quiet")) {
    if(report.merged_duplicates > 0)
      std::cerr << "merged " << report.merged_duplicates << " exact duplicate point(s) with equal values\n";
    if(report.merged_near_duplicates > 0)
      std::cerr << "merged " << report.merged_near_duplicates
                << " point(s) closer than 1e-5 of the diagonal to another (values averaged; counted in the residual)\n";
    std::cerr << "interpolated " << report.centers << " constraints; max residual " << report.max_residual
              << (report.lu_fallback ? " (LU fallback)" : "") << "\n";
  }
  return 0;
}

const varimp::Register_command reg("interpolate",
  {"  varimp interpolate POINTS.xyzv -o MODEL.vif [--threads T] [--quiet]\n"
   "      interpolate rows \"x y z value\" with a variational implicit function",
   run});

} // namespace
