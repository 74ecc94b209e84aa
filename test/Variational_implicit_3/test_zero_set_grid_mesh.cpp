// SPDX-License-Identifier: GPL-3.0-or-later
// The fit's grid extraction of a zero set (internal/Fitting/Zero_set_grid_mesh.h): closed, consistently
// oriented 2-manifolds with the zero set's Euler characteristic, vertices on the zero set, and the
// closure that repairs what the slope bound misses.
#include <CGAL/Variational_implicit_3/internal/Fitting/Zero_set_grid_mesh.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace {

namespace VI = CGAL::Variational_implicit_3::internal;
typedef std::array<double, 3> P;

VI::Grid_mesh extract(const std::function<double(const P&)>& f, VI::Grid_mesh_options o = VI::Grid_mesh_options())
{
  return VI::grid_zero_set_mesh(
      [&](const std::vector<P>& points) {
        std::vector<double> v;
        for(const P& p : points) v.push_back(f(p));
        return v;
      },
      o);
}

struct Topology
{
  bool closed = true, oriented = true;
  long euler = 0;
  double volume = 0;  // signed, by the divergence theorem: positive when the triangles face outward
};

Topology topology_of(const VI::Grid_mesh& m)
{
  Topology t;
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for(const auto& tri : m.triangles) {
    for(int k = 0; k < 3; ++k) ++directed[{tri[k], tri[(k + 1) % 3]}];
    const P &a = m.points[tri[0]], &b = m.points[tri[1]], &c = m.points[tri[2]];
    t.volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
  }
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for(const auto& [e, count] : directed) {
    t.oriented = t.oriented && count == 1;
    t.closed = t.closed && directed.count({e.second, e.first}) == 1;
    edges.insert({(std::min)(e.first, e.second), (std::max)(e.first, e.second)});
  }
  std::set<std::size_t> used;
  for(const auto& tri : m.triangles) used.insert(tri.begin(), tri.end());
  t.euler = long(used.size()) - long(edges.size()) + long(m.triangles.size());
  return t;
}

double distance_to_sphere(const P& p, const P& c, double r)
{
  return std::sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2])) - r;
}

TEST(ZeroSetGridMesh, SphereIsAClosedOutwardSphereWithItsVerticesOnTheZeroSet)
{
  const P c{{0.05, -0.02, 0.01}};
  const double r = 0.3;
  VI::Grid_mesh_options o;
  o.precision = 1e-5;
  const VI::Grid_mesh m = extract([&](const P& p) { return distance_to_sphere(p, c, r); }, o);
  ASSERT_FALSE(m.triangles.empty());
  const Topology t = topology_of(m);
  EXPECT_TRUE(t.closed);
  EXPECT_TRUE(t.oriented);
  EXPECT_EQ(t.euler, 2);
  EXPECT_NEAR(t.volume, 4 * M_PI * r * r * r / 3, 0.01 * 4 * M_PI * r * r * r / 3);
  EXPECT_FALSE(m.open);
  EXPECT_LE(m.cell, 1.5 * o.cell);
  for(const P& p : m.points) ASSERT_LE(std::abs(distance_to_sphere(p, c, r)), o.precision);
}

TEST(ZeroSetGridMesh, TorusAndTwoBallsKeepTheirEulerCharacteristics)
{
  auto torus = [](const P& p) {
    const double q = std::sqrt(p[0] * p[0] + p[1] * p[1]) - 0.25;
    return std::sqrt(q * q + p[2] * p[2]) - 0.08;
  };
  const Topology t = topology_of(extract(torus));
  EXPECT_TRUE(t.closed && t.oriented);
  EXPECT_EQ(t.euler, 0);

  const P a{{-0.25, 0, 0}}, b{{0.25, 0, 0}};
  const Topology two = topology_of(
      extract([&](const P& p) { return (std::min)(distance_to_sphere(p, a, 0.1), distance_to_sphere(p, b, 0.05)); }));
  EXPECT_TRUE(two.closed && two.oriented);
  EXPECT_EQ(two.euler, 4);  // two spheres
}

TEST(ZeroSetGridMesh, ClosureAddsTheCellsAWrongSlopeBoundMisses)
{
  // A tilted disc thinner than the coarse cells: with a slope bound a millionth of the truth only
  // cells whose corners differ in sign are refined, so most of the disc passes between the coarse
  // nodes unseen; the closure follows it from the few coarse nodes inside it. Without the closure the
  // mesh would have holes.
  VI::Grid_mesh_options o;
  o.slope_safety = 1e-6;
  o.cell = 0.004;
  auto disc = [](const P& p) {
    return (std::max)(std::abs(p[2] - 0.3 * p[0]) / std::sqrt(1.09) - 0.004, distance_to_sphere(p, P{{0, 0, 0}}, 0.3));
  };
  const VI::Grid_mesh m = extract(disc, o);
  EXPECT_GT(m.closure_cells, 1000u);
  const Topology t = topology_of(m);
  EXPECT_TRUE(t.closed && t.oriented);
  EXPECT_EQ(t.euler, 2);
  EXPECT_GT(t.volume, 0);
}

TEST(ZeroSetGridMesh, NoZeroSetGivesNoTriangles)
{
  const VI::Grid_mesh m = extract([](const P&) { return 1.0; });
  EXPECT_TRUE(m.triangles.empty());
  EXPECT_TRUE(m.points.empty());
}

TEST(ZeroSetGridMesh, FinerCellsStopAtTheCellBudget)
{
  VI::Grid_mesh_options o;
  o.cell = 1e-4;
  o.max_cells = 200000;
  const VI::Grid_mesh m = extract([](const P& p) { return distance_to_sphere(p, P{{0, 0, 0}}, 0.3); }, o);
  EXPECT_GT(m.cell, 4 * o.cell);  // stopped levels early
  const Topology t = topology_of(m);
  EXPECT_TRUE(t.closed && t.oriented);
  EXPECT_EQ(t.euler, 2);
  ASSERT_FALSE(m.kept_cells.empty());
  EXPECT_LE(double(m.kept_cells.back()), double(o.max_cells));
}

} // namespace
