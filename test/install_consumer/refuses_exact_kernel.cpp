// SPDX-License-Identifier: GPL-3.0-or-later
// Must not compile: the functor needs a kernel whose number type has a square root.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Variational_implicit_function_3.h>

int main()
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel K;
  CGAL::Variational_implicit_function_3<K>* f = nullptr;
  return f ? int(f->number_of_centers()) : 0;
}
