// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness of the .vif reader (read_VIF on a stream, the reader behind read_VIF(path)).
// Property: whatever it accepts is a model the writer writes back and the reader reads again to the
// same text (the format is exact), and the functor accepts it (the reader checks what it checks).
#include "fuzz_common.h"

#include <CGAL/Variational_implicit_3/IO.h>

#include <cstdlib>
#include <sstream>
#include <string>

namespace VI = CGAL::Variational_implicit_3;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size > (1 << 16)) return 0;  // larger inputs add lines, not new paths through the reader
  std::istringstream is(std::string(reinterpret_cast<const char*>(data), size));
  VI::Cubic_rbf_model m;
  try {
    m = VI::read_VIF(is, "fuzz.vif");
  } catch(const VI::Error&) {
    return 0;
  }
  std::ostringstream once;
  VI::write_VIF(once, m);
  std::istringstream again(once.str());
  std::ostringstream twice;
  VI::write_VIF(twice, VI::read_VIF(again, "written.vif"));  // throws (a crash here) if the writer wrote what the reader refuses
  if(once.str() != twice.str()) std::abort();
  const CGAL::Variational_implicit_function_3<> f(m);  // the reader accepted it: so must the functor
  return 0;
}
