// SPDX-License-Identifier: GPL-3.0-or-later
// varimp eval MODEL.vif POINTS.xyz [--gradient] [--exact]: one line per point, "value [gx gy gz]".
#include "cli.h"
#include "command.h"
#include "point_file.h"

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>
#include <CGAL/Variational_implicit_function_3.h>

#include <cstdio>
#include <string>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace VI = CGAL::Variational_implicit_3;

int run(const std::vector<std::string>& args)
{
  const varimp::Arguments a(args, {{"--threads", 1}}, {"--gradient", "--exact"});
  a.expect_positional(2, "MODEL.vif and POINTS.xyz");
  const VI::internal::Thread_limit limit(int(a.integer("--threads", 0)));
  const auto f = VI::read_VIF<K>(a.positional()[0]);
  const auto points = varimp::read_xyz<K::Point_3>(a.positional()[1]);
  // Without --exact the values are one batch evaluation: a large model asked enough points to earn
  // its far field back uses it (within the functor's error bound, 1e-7 of the diagonal), a smaller
  // batch sums directly; --exact always sums directly over every centre. Gradients sum directly.
  const bool gradient = a.has("--gradient"), exact = a.has("--exact");
  std::vector<double> values;
  if(!exact) values = f.evaluate(points);
  std::vector<std::string> lines(points.size());
  VI::internal::parallel_for_ranges(points.size(), 64, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) {
      if(!gradient) {
        lines[i] = varimp::exact(exact ? f.exact_value(points[i]) : values[i]);
        continue;
      }
      const auto vg = f.exact_value_and_gradient(points[i]);
      const K::Vector_3& g = vg.second;
      lines[i] = varimp::exact(exact ? vg.first : values[i]) + ' ' + varimp::exact(g.x()) + ' ' + varimp::exact(g.y()) + ' ' +
                 varimp::exact(g.z());
    }
  });
  for(const std::string& l : lines) std::fputs((l + '\n').c_str(), stdout);
  if(std::fflush(stdout) != 0) throw VI::IO_error("cannot write the values");
  return 0;
}

const varimp::Register_command reg("eval",
  {"  varimp eval MODEL.vif POINTS.xyz [--gradient] [--exact] [--threads T]\n"
   "      one line per point: value [gx gy gz]; --exact forces direct summation (no far field)",
   run});

} // namespace
