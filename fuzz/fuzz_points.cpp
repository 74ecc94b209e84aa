// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness of the tool's point-file readers: the first byte picks .xyz (even: 3 columns,
// what `varimp eval` and `varimp sign` read) or .xyzv (odd: 4 columns, what `varimp interpolate`
// reads); the rest is the file. Accepted .xyzv rows go on, as in `varimp interpolate`, to the
// interpolation (small inputs only: the dense solve is cubic in the rows).
#include "fuzz_common.h"
#include "point_file.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Variational_implicit_function_3.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1 || size > (1 << 16)) return 0;
  const std::size_t columns = (data[0] & 1) ? 4 : 3;
  std::istringstream is(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  std::vector<std::vector<double>> rows;
  try {
    rows = varimp::read_rows(is, columns == 3 ? "fuzz.xyz" : "fuzz.xyzv", columns);
  } catch(const VI::Error&) {
    return 0;
  }
  for(const auto& r : rows) {  // the reader's promise
    if(r.size() != columns) std::abort();
    for(double v : r)
      if(!std::isfinite(v)) std::abort();
  }
  if(columns == 3 || rows.size() > 64) return 0;  // 64 rows: a 68x68 solve, well under a millisecond
  std::vector<K::Point_3> points;
  std::vector<double> values;
  for(const auto& r : rows) {
    points.emplace_back(r[0], r[1], r[2]);
    values.push_back(r[3]);
  }
  try {
    const CGAL::Variational_implicit_function_3<K> f(points, values);
    for(const auto& p : points) (void)f(p);
  } catch(const VI::Error&) {
  }
  return 0;
}
