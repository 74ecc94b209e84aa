// SPDX-License-Identifier: GPL-3.0-or-later
// Variational_implicit_function_3 built from constraints: interpolation accuracy across scales and
// offsets, linear precision, gradients, bad input, thread safety, and meshing through Surface_mesher.
#include "interpolant_test_data.h"

#include <CGAL/Variational_implicit_function_3.h>

#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>

#include <gtest/gtest.h>

#include <limits>
#include <thread>

using namespace varimp_test;
typedef CGAL::Variational_implicit_function_3<K> Function;
namespace VI = CGAL::Variational_implicit_3;

namespace {

double max_residual(const Function& f, const Constraints& c)
{
  double m = 0;
  for(std::size_t i = 0; i < c.points.size(); ++i) m = std::max(m, std::abs(f(c.points[i]) - c.values[i]));
  return m;
}

} // namespace

struct Placement
{
  double size;
  std::array<double, 3> centre;
};

class SmoothDataResidual : public ::testing::TestWithParam<Placement> {};

// The interpolation residual on smooth data stays at 1e-9 of the values, whatever the scale and
// however far from the origin the data sits (the package normalizes internally).
TEST_P(SmoothDataResidual, AtMostOneBillionthOfTheValues)
{
  const Placement p = GetParam();
  for(std::size_t n : {50, 500, 3000}) {
    const Constraints c = smooth_function_samples(n, p.size, p.centre, unsigned(n));
    VI::Interpolation_report report;
    const Function f(c.points, c.values, &report);
    EXPECT_EQ(f.number_of_centers(), n);
    const double residual = max_residual(f, c);
    EXPECT_LE(residual, 1e-9 * max_abs(c.values)) << "n = " << n << ", size " << p.size;
    EXPECT_LE(report.max_residual, 1e-9 * max_abs(c.values));
  }
}

INSTANTIATE_TEST_SUITE_P(Scales, SmoothDataResidual,
                         ::testing::Values(Placement{1, {{0, 0, 0}}}, Placement{1, {{1e6, -1e6, 1e6}}},
                                           Placement{1e-6, {{0, 0, 0}}}, Placement{1e6, {{0, 0, 0}}},
                                           Placement{1e-6, {{1, 2, 3}}}));

TEST(Interpolant, SignedDistanceOfASphereIsInterpolated)
{
  const Constraints c = sphere_signed_distance(800, 2.0, 0.05);
  const Function f(c.points, c.values);
  EXPECT_LE(max_residual(f, c), 1e-9 * max_abs(c.values));
  // Away from the constraints it still approximates the signed distance.
  EXPECT_LT(f(Point(0, 0, 0)), -1.0);
  EXPECT_NEAR(f(Point(2.0, 0, 0)), 0.0, 1e-3);
  EXPECT_NEAR(f(Point(0, 2.02, 0)), 0.02, 2e-3);
}

// Random values are rough data: the system is worse conditioned and the weights large; the
// residual bound is looser (1e-7 of the values) but must still hold.
TEST(Interpolant, RandomValuesAreInterpolatedToLooserBound)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Constraints c;
  for(int i = 0; i < 2000; ++i) {
    c.points.emplace_back(u(rng), u(rng), u(rng));
    c.values.push_back(u(rng));
  }
  const Function f(c.points, c.values);
  EXPECT_LE(max_residual(f, c), 1e-7 * max_abs(c.values));
}

// The polynomial part spans linear functions: they are reproduced everywhere, not just at the
// constraints, with (numerically) zero radial weights.
TEST(Interpolant, LinearFunctionsAreReproducedExactly)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  auto linear = [](const Point& p) { return 0.7 * p.x() - 1.3 * p.y() + 0.2 * p.z() + 4.0; };
  Constraints c;
  for(int i = 0; i < 300; ++i) {
    c.points.emplace_back(u(rng), u(rng), u(rng));
    c.values.push_back(linear(c.points.back()));
  }
  const Function f(c.points, c.values);
  for(int i = 0; i < 200; ++i) {
    const Point q(2 * u(rng), 2 * u(rng), 2 * u(rng));
    EXPECT_NEAR(f(q), linear(q), 1e-9 * 20);
  }
  const auto g = f.gradient(Point(1, 2, 3));
  EXPECT_NEAR(g.x(), 0.7, 1e-9);
  EXPECT_NEAR(g.y(), -1.3, 1e-9);
  EXPECT_NEAR(g.z(), 0.2, 1e-9);
}

TEST(Interpolant, GradientMatchesCentralDifferences)
{
  const Constraints c = smooth_function_samples(400, 10.0, {{100, 0, -50}});
  const Function f(c.points, c.values);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-6, 6);
  for(int i = 0; i < 50; ++i) {
    const Point p(100 + u(rng), u(rng), -50 + u(rng));
    const auto [value, g] = f.value_and_gradient(p);
    EXPECT_NEAR(value, f(p), 1e-12 * (1 + std::abs(value)));  // same sum, another rounding order
    const double h = 1e-4;
    const double dx = (f(Point(p.x() + h, p.y(), p.z())) - f(Point(p.x() - h, p.y(), p.z()))) / (2 * h);
    const double dy = (f(Point(p.x(), p.y() + h, p.z())) - f(Point(p.x(), p.y() - h, p.z()))) / (2 * h);
    const double dz = (f(Point(p.x(), p.y(), p.z() + h)) - f(Point(p.x(), p.y(), p.z() - h))) / (2 * h);
    const double scale = 1 + std::sqrt(g.squared_length());
    EXPECT_NEAR(g.x(), dx, 1e-6 * scale);
    EXPECT_NEAR(g.y(), dy, 1e-6 * scale);
    EXPECT_NEAR(g.z(), dz, 1e-6 * scale);
    EXPECT_DOUBLE_EQ(f.gradient(p).x(), g.x());
  }
}

TEST(Interpolant, BatchEvaluationEqualsSinglePointCalls)
{
  const Constraints c = smooth_function_samples(1000, 1.0, {{0, 0, 0}});
  const Function f(c.points, c.values);
  std::vector<Point> queries;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for(int i = 0; i < 5000; ++i) queries.emplace_back(u(rng), u(rng), u(rng));
  const std::vector<double> batch = f.evaluate(queries);
  ASSERT_EQ(batch.size(), queries.size());
  for(std::size_t i = 0; i < queries.size(); ++i) ASSERT_EQ(batch[i], f(queries[i])) << i;
  std::vector<double> via_iterator;
  f.evaluate(queries, std::back_inserter(via_iterator));
  EXPECT_EQ(via_iterator, batch);
}

TEST(Interpolant, ConcurrentCallsOnCopiesAgree)
{
  const Constraints c = smooth_function_samples(2000, 1.0, {{0, 0, 0}});
  const Function f(c.points, c.values);
  std::vector<Point> queries;
  for(int i = 0; i < 2000; ++i) queries.emplace_back(std::sin(i), std::cos(i * 0.7), std::sin(i * 1.3));
  std::vector<double> expected;
  for(const Point& q : queries) expected.push_back(f(q));
  std::vector<std::vector<double>> got(4);
  std::vector<std::thread> threads;
  for(int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const Function copy = f;  // meshers copy the functor by value
      for(const Point& q : queries) got[t].push_back(copy(q));
    });
  for(auto& t : threads) t.join();
  for(int t = 0; t < 4; ++t) EXPECT_EQ(got[t], expected);
}

TEST(Interpolant, InnerPointAndBoundingSphere)
{
  const Constraints c = sphere_signed_distance(300, 1.0, 0.1, {{10, 20, 30}});
  const Function f(c.points, c.values);
  const Point inner = f.get_inner_point();
  EXPECT_LT(f(inner), 0);
  const auto sphere = f.bounding_sphere();
  for(const Point& p : c.points) EXPECT_LT(CGAL::squared_distance(p, sphere.center()), sphere.squared_radius());
  EXPECT_EQ(f.inner_points().size(), 1u);
}

TEST(Interpolant, NoInsideIsReportedNotInvented)
{
  Constraints c = smooth_function_samples(100, 1.0, {{0, 0, 0}});
  for(double& v : c.values) v = 1.0 + std::abs(v);  // positive everywhere
  const Function f(c.points, c.values);
  EXPECT_THROW(f.get_inner_point(), VI::Invalid_input_error);
}

// --- bad input ---------------------------------------------------------------------------------------

TEST(InterpolantBadInput, FewerThanFourPoints)
{
  std::vector<Point> p{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  std::vector<double> v{0, 1, 2};
  EXPECT_THROW(Function(p, v), VI::Invalid_input_error);
}

TEST(InterpolantBadInput, CoplanarPoints)
{
  std::vector<Point> p;
  std::vector<double> v;
  for(int i = 0; i < 50; ++i) {
    p.emplace_back(std::cos(i), std::sin(i * 1.7), 0.0);
    v.push_back(i);
  }
  try {
    Function f(p, v);
    FAIL() << "coplanar points were accepted";
  } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
  }
}

TEST(InterpolantBadInput, CollinearPoints)
{
  std::vector<Point> p;
  std::vector<double> v;
  for(int i = 0; i < 20; ++i) {
    p.emplace_back(i, 2.0 * i, -1.0 * i);
    v.push_back(i);
  }
  EXPECT_THROW(Function(p, v), VI::Invalid_input_error);
}

TEST(InterpolantBadInput, DuplicatesWithDifferentValues)
{
  Constraints c = smooth_function_samples(30, 1.0, {{0, 0, 0}});
  c.points.push_back(c.points[4]);
  c.values.push_back(c.values[4] + 1.0);
  try {
    Function f(c.points, c.values);
    FAIL() << "contradicting duplicates were accepted";
  } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
}

TEST(InterpolantBadInput, ExactDuplicatesAreMergedAndCounted)
{
  Constraints c = smooth_function_samples(30, 1.0, {{0, 0, 0}});
  for(int i = 0; i < 5; ++i) {
    c.points.push_back(c.points[i]);
    c.values.push_back(c.values[i]);
  }
  VI::Interpolation_report report;
  const Function f(c.points, c.values, &report);
  EXPECT_EQ(report.merged_duplicates, 5u);
  EXPECT_EQ(report.input_points, 35u);
  EXPECT_EQ(f.number_of_centers(), 30u);
  EXPECT_LE(max_residual(f, c), 1e-9 * max_abs(c.values));
}

// Points closer than 1e-5 of the diagonal to another are merged into it at the mean of their values
// (the systems they make cannot be solved in double precision: the iterative solver made no progress
// at 1e-7); points 1e-4 apart are kept. The reported residual covers the merged points' own values.
TEST(InterpolantBadInput, NearDuplicatesAreMergedAndCounted)
{
  Constraints c = smooth_function_samples(300, 2.0, {{1, -1, 3}});
  const std::size_t n = c.points.size();
  const double diagonal = 2.0 * std::sqrt(3.0);  // about: the samples fill the cube of side 2
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  auto moved = [&](const Point& p, double d) {
    const K::Vector_3 v(g(rng), g(rng), g(rng));
    return p + (d * diagonal / std::sqrt(v.squared_length())) * v;
  };
  for(std::size_t i = 0; i < 40; ++i) {
    c.points.push_back(moved(c.points[i], 1e-9));
    c.values.push_back(c.values[i]);
  }
  for(std::size_t i = 40; i < 50; ++i) {
    c.points.push_back(moved(c.points[i], 1e-4));
    c.values.push_back(c.values[i]);
  }
  c.points.push_back(moved(c.points[60], 1e-7));  // and a value 1e-3 off: both are missed by half
  c.values.push_back(c.values[60] + 1e-3);
  VI::Interpolation_report report;
  const Function f(c.points, c.values, &report);
  EXPECT_EQ(report.merged_duplicates, 0u);
  EXPECT_EQ(report.merged_near_duplicates, 41u);
  EXPECT_EQ(f.number_of_centers(), n + 10);
  const double worst = max_residual(f, c);
  EXPECT_NEAR(worst, 5e-4, 1e-5);  // and the slope of f over 1e-7 of the diagonal
  EXPECT_NEAR(report.max_residual, worst, 1e-9);
  double elsewhere = 0;
  for(std::size_t i = 0; i < c.points.size(); ++i)
    if(i != 60 && i + 1 != c.points.size()) elsewhere = std::max(elsewhere, std::abs(f(c.points[i]) - c.values[i]));
  EXPECT_LE(elsewhere, 1e-7 * max_abs(c.values));

  // Four distinct points of which only three are apart: too few.
  const std::vector<Point> few{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 1e-7, 0)};
  try {
    Function g(few, std::vector<double>{0.0, 1.0, 2.0, 3.0});
    FAIL() << "three points apart were accepted";
  } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("farther apart"), std::string::npos) << e.what();
  }
}

TEST(InterpolantBadInput, NonFiniteNumbers)
{
  for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Constraints c = smooth_function_samples(30, 1.0, {{0, 0, 0}});
    c.values[3] = bad;
    EXPECT_THROW(Function(c.points, c.values), VI::Invalid_input_error);
    c = smooth_function_samples(30, 1.0, {{0, 0, 0}});
    c.points[7] = Point(0, bad, 0);
    EXPECT_THROW(Function(c.points, c.values), VI::Invalid_input_error);
  }
}

TEST(InterpolantBadInput, SizeMismatch)
{
  Constraints c = smooth_function_samples(30, 1.0, {{0, 0, 0}});
  c.values.pop_back();
  EXPECT_THROW(Function(c.points, c.values), VI::Invalid_input_error);
}

TEST(InterpolantBadInput, InconsistentModel)
{
  VI::Cubic_rbf_model m;
  m.cx = {0, 1};
  m.cy = {0};
  m.cz = {0, 1};
  m.weights = {1, -1};
  EXPECT_THROW(Function{m}, VI::Invalid_input_error);
  m.cy = {0, 1};
  m.scale = 0;
  EXPECT_THROW(Function{m}, VI::Invalid_input_error);
}

// --- meshing through CGAL's Surface_mesher --------------------------------------------------------

TEST(InterpolantMeshing, SphereFromConstraintsMeshesClosedAndClose)
{
  const double radius = 3.0;
  const Constraints c = sphere_signed_distance(400, radius, 0.1, {{1, -2, 0.5}});
  const Function f(c.points, c.values);
  typedef CGAL::Surface_mesh_default_triangulation_3 Tr;
  typedef CGAL::Complex_2_in_triangulation_3<Tr> C2t3;
  typedef CGAL::Implicit_surface_3<Tr::Geom_traits, Function> Surface;
  Tr tr;
  C2t3 c2t3(tr);
  const K::Point_3 centre(1, -2, 0.5);  // inside, as Implicit_surface_3 requires
  ASSERT_LT(f(centre), 0);
  const Surface surface(f, Tr::Geom_traits::Sphere_3(centre, 4.0 * 4.0), 1e-6);
  const double facet_distance = 0.01;
  CGAL::Surface_mesh_default_criteria_3<Tr> criteria(25.0, 0.3, facet_distance);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag());
  ASSERT_GT(c2t3.number_of_facets(), 100u);
  // Closed: every edge of the complex is regular (two facets).
  for(auto e = c2t3.edges_begin(); e != c2t3.edges_end(); ++e)
    ASSERT_EQ(c2t3.face_status(*e), C2t3::REGULAR);
  // Every vertex lies on the sphere to within the interpolant's error plus the meshing bound.
  for(auto v = c2t3.vertices_begin(); v != c2t3.vertices_end(); ++v) {
    const double d = std::sqrt(CGAL::squared_distance(v->point(), centre));
    EXPECT_NEAR(d, radius, 5e-3);
  }
}
