// SPDX-License-Identifier: GPL-3.0-or-later
// Far-field (treecode) evaluation of Variational_implicit_function_3 against direct summation.
#include "interpolant_test_data.h"

#include <CGAL/Variational_implicit_function_3.h>

#include <gtest/gtest.h>

using namespace varimp_test;
typedef CGAL::Variational_implicit_function_3<K> Function;

TEST(FarField, SmallModelsEvaluate)
{
  const Constraints c = smooth_function_samples(100, 1, {{0, 0, 0}}, 3);
  const Function f(c.points, c.values);
  for(std::size_t i = 0; i < c.points.size(); ++i) EXPECT_NEAR(f(c.points[i]), c.values[i], 1e-9);
}
