// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness of the path from a read model to answers, as `varimp eval` and `varimp mesh`
// take it: read_VIF, the functor (Variational_implicit_function_3) built from the model, direct and
// batch evaluation, gradients, the bounding sphere and the inner points, and the far field (forced,
// so that small models build it too).
#include "fuzz_common.h"

#include <CGAL/Variational_implicit_3/IO.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Variational_implicit_function_3<K> Function;
typedef K::Point_3 Point;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size > (1 << 14)) return 0;
  std::istringstream is(std::string(reinterpret_cast<const char*>(data), size));
  try {
    VI::Cubic_rbf_model m = VI::read_VIF(is, "fuzz.vif");
    // The far field costs about a millisecond a centre to build: keep each input within a second.
    const bool far = m.size() <= 256;
    const Function f(m);
    const Function g(std::move(m), VI::Evaluation_options().far_field_min_centers(1).force_far_field(far));
    const auto s = f.bounding_sphere();
    const double r = std::sqrt(CGAL::to_double(s.squared_radius()));
    std::vector<Point> q = {s.center(), Point(0, 0, 0)};
    for(int a = 0; a < 3; ++a)
      for(double sign : {-1.0, 1.0}) {
        double c[3] = {CGAL::to_double(s.center().x()), CGAL::to_double(s.center().y()), CGAL::to_double(s.center().z())};
        c[a] += sign * r;
        q.emplace_back(c[0], c[1], c[2]);
      }
    for(const Point& p : f.inner_points()) {
      q.push_back(p);
      if(q.size() > 32) break;
    }
    for(const Point& p : q) {
      (void)f(p);
      (void)f.exact_value(p);
      (void)f.value_and_gradient(p);
      (void)g(p);
    }
    if(f.evaluate(q).size() != q.size() || g.evaluate(q).size() != q.size()) std::abort();
    (void)f.get_inner_point();
  } catch(const VI::Error&) {
  }
  return 0;
}
