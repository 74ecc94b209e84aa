// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the mesh oracle (Mesh_oracle_3) and of reading/cleaning (read_triangle_soup): winding numbers
// against the exact sum, inside/outside against analytic shapes and Side_of_triangle_mesh, distances
// against brute force, orientation handling, bad input. Real meshes from VARIMP_TEST_MESHES_DIR when present.
#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef std::array<std::size_t, 3> Tri;
typedef VI::Mesh_oracle_3<> Oracle;

bool quick() { const char* q = std::getenv("VARIMP_TEST_QUICK"); return q && std::string(q) == "1"; }
std::string mesh_path(const std::string& name) { return std::string(VARIMP_TEST_MESHES_DIR) + "/" + name; }
bool have_mesh(const std::string& name) { return std::ifstream(mesh_path(name)).good(); }

struct Soup { std::vector<Point> points; std::vector<Tri> tris; };

// Icosphere of radius r about c, outward, subdivided s times.
Soup icosphere(int s, double r = 1.0, Point c = Point(0, 0, 0))
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Tri> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for(int k = 0; k < s; ++k) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto m = [&](std::size_t a, std::size_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      v.push_back({(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2});
      return mid[key] = v.size() - 1;
    };
    std::vector<Tri> g;
    for(const Tri& x : f) {
      std::size_t a = m(x[0], x[1]), b = m(x[1], x[2]), c = m(x[2], x[0]);
      g.push_back({x[0], a, c}); g.push_back({x[1], b, a}); g.push_back({x[2], c, b}); g.push_back({a, b, c});
    }
    f = g;
  }
  Soup out;
  for(auto& p : v) {
    double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    out.points.emplace_back(c.x() + r * p[0] / n, c.y() + r * p[1] / n, c.z() + r * p[2] / n);
  }
  out.tris = f;
  return out;
}

// Torus with radii R (ring) and r (tube), outward.
Soup torus(std::size_t nu = 48, std::size_t nv = 24, double R = 1.0, double r = 0.35)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      s.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      s.tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}
bool in_torus(const Point& p, double R = 1.0, double r = 0.35)
{
  double q = std::sqrt(p.x() * p.x() + p.y() * p.y()) - R;
  return q * q + p.z() * p.z() < r * r;
}
double torus_distance(const Point& p, double R = 1.0, double r = 0.35)
{
  double q = std::sqrt(p.x() * p.x() + p.y() * p.y()) - R;
  return std::abs(std::sqrt(q * q + p.z() * p.z()) - r);
}

void invert(Soup& s) { for(Tri& t : s.tris) std::swap(t[1], t[2]); }
void append(Soup& a, const Soup& b)
{
  std::size_t o = a.points.size();
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for(Tri t : b.tris) a.tris.push_back({t[0] + o, t[1] + o, t[2] + o});
}

std::vector<Point> random_points(std::size_t n, const CGAL::Bbox_3& b, double enlarge, unsigned seed)
{
  std::mt19937_64 g(seed);
  std::vector<Point> out;
  out.reserve(n);
  double c[3] = {(b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2};
  double h[3] = {(b.xmax() - b.xmin()) / 2 * enlarge, (b.ymax() - b.ymin()) / 2 * enlarge, (b.zmax() - b.zmin()) / 2 * enlarge};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for(std::size_t i = 0; i < n; ++i) {
    double x = u(g), y = u(g), z = u(g);
    out.emplace_back(c[0] + h[0] * x, c[1] + h[1] * y, c[2] + h[2] * z);
  }
  return out;
}

double brute_distance(const Oracle& o, const Point& p)
{
  double best = HUGE_VAL;
  for(const Tri& t : o.triangles()) {
    K::Triangle_3 tr(o.points()[t[0]], o.points()[t[1]], o.points()[t[2]]);
    best = std::min(best, CGAL::to_double(CGAL::squared_distance(p, tr)));
  }
  return std::sqrt(best);
}

// ---------------------------------------------------------------- reading and cleaning

TEST(Cleaning, FactsOfClosedShapes)
{
  Soup s = icosphere(3);
  auto soup = VI::clean_triangle_soup<K>(s.points, s.tris);
  EXPECT_EQ(soup.facts.faces, 1280u);
  EXPECT_TRUE(soup.facts.closed);
  EXPECT_EQ(soup.facts.boundary_loops, 0u);
  EXPECT_EQ(soup.facts.components, 1u);
  EXPECT_EQ(soup.facts.non_manifold_edges, 0u);
  EXPECT_EQ(soup.facts.non_manifold_vertices, 0u);
  EXPECT_EQ(soup.facts.orientation, VI::Mesh_orientation::outward);
  EXPECT_TRUE(soup.facts.polygon_mesh);
  EXPECT_NEAR(soup.facts.signed_volume, 4.0 / 3.0 * 3.14159265, 0.05);
  invert(s);
  auto inv = VI::clean_triangle_soup<K>(s.points, s.tris);
  EXPECT_EQ(inv.facts.orientation, VI::Mesh_orientation::inward);
  EXPECT_EQ(inv.facts.inward_components, 1u);
  Soup t = torus();
  auto ts = VI::clean_triangle_soup<K>(t.points, t.tris);
  EXPECT_TRUE(ts.facts.closed);
  EXPECT_EQ(ts.facts.vertices + ts.facts.faces - ts.facts.edges, 0u); // Euler characteristic 0
  EXPECT_FALSE(ts.facts.summary().empty());
}

TEST(Cleaning, QuadsUnweldedDegenerateUnreferenced)
{
  // cube: 8 corners duplicated per face (unwelded), 6 quads, plus a degenerate and an unused vertex
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  auto corner = [](int i) { return Point(i & 1, (i >> 1) & 1, (i >> 2) & 1); };
  for(auto& f : faces) {
    std::vector<std::size_t> poly;
    for(int k = 0; k < 4; ++k) { pts.push_back(corner(f[k])); poly.push_back(pts.size() - 1); }
    polys.push_back(poly);
  }
  pts.push_back(Point(5, 5, 5));                       // unreferenced
  polys.push_back({0, 1, 0});                          // repeated vertex
  pts.push_back(Point(0.5, 0, 0));
  polys.push_back({0, pts.size() - 1, 3});             // collinear on an edge (0,0,0)-(1,0,0)? corner(0),(0.5,0,0),corner(1)
  auto soup = VI::clean_triangle_soup<K>(pts, polys);
  EXPECT_EQ(soup.facts.input_polygons, 8u);
  EXPECT_EQ(soup.facts.faces, 12u);
  EXPECT_EQ(soup.facts.degenerate_faces, 2u);
  EXPECT_EQ(soup.facts.unreferenced_vertices, 1u);
  EXPECT_EQ(soup.facts.vertices, 8u);                  // after welding
  EXPECT_EQ(soup.facts.duplicate_vertices, 16u);
  EXPECT_TRUE(soup.facts.closed);
  EXPECT_EQ(soup.facts.components, 1u);
  EXPECT_EQ(soup.facts.orientation, VI::Mesh_orientation::outward);
  Oracle o(soup);
  EXPECT_TRUE(o.is_inside(Point(0.5, 0.5, 0.5)));
  EXPECT_FALSE(o.is_inside(Point(1.5, 0.5, 0.5)));
  EXPECT_NEAR(o.exact_winding_numbers(Point(0.3, 0.6, 0.2)).first, 1.0, 1e-12);
  EXPECT_NEAR(o.winding_number(Point(0.3, 0.6, 0.2)), 1.0, 1e-9);
  EXPECT_NEAR(CGAL::to_double(o.signed_distance(Point(0.5, 0.5, 0.4))), -0.4, 1e-12);
  EXPECT_NEAR(CGAL::to_double(o.signed_distance(Point(0.5, 0.5, 1.25))), 0.25, 1e-12);
  EXPECT_NEAR(CGAL::to_double(o.diagonal()), std::sqrt(3.0), 1e-12);
}

TEST(Cleaning, NonManifoldAndBoundaryCounts)
{
  // three triangles sharing one edge (non-manifold edge), two triangles touching at a vertex only
  std::vector<Point> pts = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, -1, 0), Point(0, 0, 1),
                            Point(5, 5, 5), Point(6, 5, 5), Point(5, 6, 5), Point(4, 5, 5), Point(5, 4, 5)};
  std::vector<Tri> tris = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {5, 6, 7}, {5, 8, 9}};
  auto soup = VI::clean_triangle_soup<K>(pts, tris);
  EXPECT_EQ(soup.facts.non_manifold_edges, 1u);
  EXPECT_EQ(soup.facts.non_manifold_vertices, 1u); // vertex 5 (bow-tie)
  EXPECT_EQ(soup.facts.components, 2u);
  EXPECT_FALSE(soup.facts.closed);
  EXPECT_FALSE(soup.facts.polygon_mesh);
}

// ---------------------------------------------------------------- winding numbers

TEST(WindingNumber, FastMatchesExactSumOnProceduralShapes)
{
  for(int shape = 0; shape < 2; ++shape) {
    Soup s = shape == 0 ? icosphere(4) : torus(96, 48);
    Oracle o(s.points, s.tris);
    auto pts = random_points(quick() ? 300 : 2000, o.bbox(), 1.5, 7 + shape);
    double max_err = 0;
    for(const Point& p : pts) {
      const double fast = o.winding_number(p);
      const double exact = o.exact_winding_numbers(p).first;
      max_err = std::max(max_err, std::abs(fast - exact));
      const bool in = shape == 0 ? (p - CGAL::ORIGIN).squared_length() < 1.0 : in_torus(p);
      const double dist = shape == 0 ? std::abs(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1.0) : torus_distance(p);
      if(dist > 0.02) { // polygonal approximation error of the shapes is below this
        EXPECT_NEAR(exact, in ? 1.0 : 0.0, 1e-6) << p;
        EXPECT_EQ(o.is_inside(p), in) << p;
      }
    }
    EXPECT_LT(max_err, 1e-2) << "shape " << shape;
    std::printf("[ info ] shape %d: %zu faces, %zu nodes, max |fast - exact| = %.3g\n", shape, o.number_of_triangles(),
                std::size_t(0), max_err);
  }
}

// Found by fuzz_mesh: on a mesh of coordinates near 1e-38 the far field formed 1/|r|^10 (inf) and
// gave an infinite winding number where the exact sum gives -0.69. Tiny and huge scales alike.
TEST(WindingNumber, FarFieldStaysFiniteAtExtremeScales)
{
  for(double scale : {1e-40, 1e-20, 1e25}) {
    const Soup s = icosphere(2, scale);
    const Oracle o(s.points, s.tris);
    for(double f : {0.0, 0.5, 0.99, 1.01, 1.5, 3.0}) {
      const Point p(f * scale * 0.6, f * scale * 0.7, f * scale * 0.38);
      const auto fast = o.winding_numbers(p);
      const auto exact = o.exact_winding_numbers(p);
      ASSERT_TRUE(std::isfinite(fast.first) && std::isfinite(fast.second)) << scale << " " << f;
      EXPECT_NEAR(fast.first, exact.first, 2e-2) << scale << " " << f;
    }
  }
}

TEST(WindingNumber, HigherBetaIsMoreAccurate)
{
  Soup s = torus(96, 48);
  Oracle o2(s.points, s.tris), o4(s.points, s.tris, VI::Mesh_oracle_options().winding_number_beta(4.0));
  auto pts = random_points(500, o2.bbox(), 1.5, 3);
  double e2 = 0, e4 = 0;
  for(const Point& p : pts) {
    double ex = o2.exact_winding_numbers(p).first;
    e2 = std::max(e2, std::abs(o2.winding_number(p) - ex));
    e4 = std::max(e4, std::abs(o4.winding_number(p) - ex));
  }
  EXPECT_LT(e4, e2);
  EXPECT_LT(e4, 1e-3);
  EXPECT_THROW(Oracle(s.points, s.tris, VI::Mesh_oracle_options().winding_number_beta(0.5)), VI::Invalid_input_error);
}

TEST(WindingNumber, OpenSurfaceGivesFractionalValues)
{
  // hemisphere (z > 0 part of an icosphere): from far below along the axis, w = -(solid angle)/4pi ~ small;
  // at the centre, w = 1/2 (half of the sphere's faces)
  Soup s = icosphere(3), h;
  h.points = s.points;
  for(const Tri& t : s.tris)
    if(s.points[t[0]].z() + s.points[t[1]].z() + s.points[t[2]].z() > 0) h.tris.push_back(t);
  Oracle o(h.points, h.tris);
  EXPECT_GE(o.facts().boundary_loops, 1u);
  EXPECT_FALSE(o.facts().closed);
  const double w = o.winding_number(Point(0, 0, 0));
  EXPECT_NEAR(w, 0.5, 0.05);
  EXPECT_TRUE(Oracle::is_ambiguous(o.oriented_winding_number(Point(0, 0, 0))));
  EXPECT_FALSE(Oracle::is_ambiguous(o.oriented_winding_number(Point(0, 0, 0.8))));
  // inside the dome at height h the open disk below subtends 2 pi (1 - h / sqrt(1 + h^2))
  const double hz = 0.8, expected = 1.0 - 0.5 * (1.0 - hz / std::sqrt(1.0 + hz * hz));
  EXPECT_NEAR(o.winding_number(Point(0, 0, hz)), expected, 0.03);
}

// ---------------------------------------------------------------- distances

TEST(Distance, MatchesBruteForceAndClosestTriangle)
{
  Soup s = torus(40, 20);
  Oracle o(s.points, s.tris);
  auto pts = random_points(quick() ? 200 : 1000, o.bbox(), 2.0, 11);
  for(const Point& p : pts) {
    const double d = CGAL::to_double(o.distance(p));
    EXPECT_NEAR(d, brute_distance(o, p), 1e-12 * o.diagonal() + 1e-12);
    auto cp = o.closest_point(p);
    ASSERT_LT(cp.second, o.number_of_triangles());
    const Tri& t = o.triangles()[cp.second];
    K::Triangle_3 tr(o.points()[t[0]], o.points()[t[1]], o.points()[t[2]]);
    EXPECT_NEAR(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, tr))), d, 1e-12);
    EXPECT_NEAR(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, cp.first))), d, 1e-12);
    const double sd = CGAL::to_double(o.signed_distance(p));
    EXPECT_EQ(sd < 0, o.is_inside(p));
    EXPECT_NEAR(std::abs(sd), d, 0);
  }
}

TEST(Distance, MatchesCgalAabbTree)
{
  Soup s = icosphere(4);
  append(s, torus(64, 32));
  Oracle o(s.points, s.tris);
  const auto& tree = o.aabb_tree();
  for(const Point& p : random_points(quick() ? 500 : 5000, o.bbox(), 1.5, 12)) {
    auto mine = o.closest_point(p);
    auto cgal = tree.closest_point_and_primitive(p);
    const double dm = CGAL::to_double(o.squared_distance(p)), dc = CGAL::to_double(CGAL::squared_distance(p, cgal.first));
    EXPECT_NEAR(std::sqrt(dm), std::sqrt(dc), 1e-12 * CGAL::to_double(o.diagonal()));
    EXPECT_NEAR(std::sqrt(CGAL::to_double(CGAL::squared_distance(mine.first, p))), std::sqrt(dc), 1e-12 * CGAL::to_double(o.diagonal()));
    const std::size_t ti = static_cast<std::size_t>(cgal.second - o.aabb_triangles().begin());
    EXPECT_LT(ti, o.number_of_triangles());
  }
}

TEST(Batch, EqualsSingleQueries)
{
  Soup s = torus(64, 32);
  Oracle o(s.points, s.tris);
  auto pts = random_points(5000, o.bbox(), 1.3, 5);
  auto d = o.distances(pts);
  auto w = o.winding_numbers(pts);
  auto ow = o.oriented_winding_numbers(pts);
  auto in = o.are_inside(pts);
  auto sd = o.signed_distances(pts);
  auto cp = o.closest_points(pts);
  auto q = o.queries(pts);
  for(std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(d[i], o.distance(pts[i]));
    ASSERT_EQ(w[i], o.winding_number(pts[i]));
    ASSERT_EQ(ow[i], o.oriented_winding_number(pts[i]));
    ASSERT_EQ(in[i] != 0, o.is_inside(pts[i]));
    ASSERT_EQ(sd[i], o.signed_distance(pts[i]));
    ASSERT_EQ(cp[i].second, o.closest_point(pts[i]).second);
    ASSERT_EQ(q[i].winding_number, w[i]);
    ASSERT_EQ(q[i].oriented_winding_number, ow[i]);
    ASSERT_EQ(q[i].distance, d[i]);
    ASSERT_EQ(q[i].inside, in[i] != 0);
  }
  Oracle copy = o; // shared data, same answers
  EXPECT_EQ(copy.winding_number(pts[0]), w[0]);
}

TEST(FaceGraph, SurfaceMeshAndPolyhedronGiveTheSoupAnswers)
{
  Soup s = torus(32, 16);
  typedef CGAL::Surface_mesh<Point> SM;
  typedef CGAL::Polyhedron_3<K> PH;
  auto soup = VI::clean_triangle_soup<K>(s.points, s.tris);
  SM sm; PH ph;
  ASSERT_TRUE(VI::to_polygon_mesh(soup, sm));
  ASSERT_TRUE(VI::to_polygon_mesh(soup, ph));
  Oracle o(soup);
  VI::Mesh_oracle_3<SM> osm(sm);
  VI::Mesh_oracle_3<PH> oph(ph, CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, ph)));
  VI::Mesh_oracle_3<> ogeneric(sm);
  EXPECT_EQ(osm.number_of_triangles(), o.number_of_triangles());
  EXPECT_EQ(oph.number_of_triangles(), o.number_of_triangles());
  for(const Point& p : random_points(300, o.bbox(), 1.3, 9)) {
    EXPECT_NEAR(osm.winding_number(p), o.winding_number(p), 1e-12);
    EXPECT_NEAR(oph.winding_number(p), o.winding_number(p), 1e-12);
    EXPECT_NEAR(ogeneric.winding_number(p), o.winding_number(p), 1e-12);
    EXPECT_EQ(osm.distance(p), o.distance(p));
  }
}

// ---------------------------------------------------------------- orientation

TEST(Orientation, InsideOutMeshKeepsTheRightInside)
{
  Soup s = torus(64, 32);
  invert(s);
  Oracle o(s.points, s.tris);
  Oracle given(s.points, s.tris, VI::Mesh_oracle_options().orientation(VI::Orientation_handling::as_given));
  EXPECT_EQ(o.facts().orientation, VI::Mesh_orientation::inward);
  EXPECT_TRUE(o.is_component_flipped(0));
  EXPECT_FALSE(given.is_component_flipped(0));
  std::size_t checked = 0;
  for(const Point& p : random_points(2000, o.bbox(), 1.3, 13)) {
    if(torus_distance(p) < 0.02) continue;
    ++checked;
    EXPECT_EQ(o.is_inside(p), in_torus(p));
    EXPECT_NEAR(o.winding_number(p), in_torus(p) ? -1.0 : 0.0, 1e-2);
    EXPECT_FALSE(given.is_inside(p)); // -1 or 0: never >= 1/2
  }
  EXPECT_GT(checked, 1000u);
}

TEST(Orientation, PerComponentFillsNestedShellsAndGlobalKeepsThem)
{
  // outward unit sphere with an inward sphere of radius 0.5 inside, and a separate inverted sphere
  Soup outer = icosphere(3), inner = icosphere(3, 0.5), far = icosphere(2, 0.5, Point(3, 0, 0));
  invert(inner);
  invert(far);
  Soup s = outer;
  append(s, inner);
  append(s, far);
  Oracle per(s.points, s.tris, VI::Mesh_oracle_options().orientation(VI::Orientation_handling::per_component));
  Oracle glob(s.points, s.tris, VI::Mesh_oracle_options().orientation(VI::Orientation_handling::global));
  EXPECT_EQ(per.number_of_components(), 3u);
  EXPECT_EQ(per.facts().inward_components, 2u);
  EXPECT_TRUE(per.is_inside(Point(0, 0, 0)));    // each component turned outward: filled
  EXPECT_TRUE(per.is_inside(Point(0.75, 0, 0)));
  EXPECT_TRUE(per.is_inside(Point(3, 0, 0)));
  EXPECT_FALSE(per.is_inside(Point(1.5, 0, 0)));
  // the centre of concentric spheres is the worst case of the far field (all node errors add up)
  EXPECT_NEAR(per.winding_number(Point(0, 0, 0)), 0.0, 5e-2); // raw: 1 - 1
  EXPECT_NEAR(per.oriented_winding_number(Point(0, 0, 0)), 2.0, 5e-2);
  EXPECT_NEAR(per.exact_winding_numbers(Point(0, 0, 0)).second, 2.0, 1e-9);
  EXPECT_FALSE(glob.is_inside(Point(0, 0, 0)));  // global keeps the cavity
  EXPECT_TRUE(glob.is_inside(Point(0.75, 0, 0)));
  // per-triangle component indices cover all three
  std::vector<int> seen(3, 0);
  for(std::size_t c : per.components()) seen.at(c) = 1;
  EXPECT_EQ(seen, std::vector<int>(3, 1));
}

// ---------------------------------------------------------------- orientation by nesting (the default)

// A hollow ball: the unit sphere and a sphere of radius 0.7 inside it, each facing as `outer_out` and
// `inner_out` say.
Soup hollow_ball(bool outer_out = true, bool inner_out = false)
{
  Soup s = icosphere(3), inner = icosphere(3, 0.7);
  if(!outer_out) invert(s);
  if(!inner_out) invert(inner);
  append(s, inner);
  return s;
}

TEST(Nesting, HollowBallKeepsItsCavity)
{
  const Soup s = hollow_ball();
  const Oracle o(s.points, s.tris);
  EXPECT_EQ(o.options().orientation(), VI::Orientation_handling::nesting);
  EXPECT_FALSE(o.is_inside(Point(0, 0, 0)));  // the cavity's centre (today's filling: inside)
  EXPECT_NEAR(o.exact_winding_numbers(Point(0, 0, 0)).second, 0.0, 1e-9);
  EXPECT_TRUE(o.is_inside(Point(0.85, 0, 0)));
  EXPECT_TRUE(o.is_inside(Point(0, -0.85, 0)));
  EXPECT_FALSE(o.is_inside(Point(0.5, 0.2, 0)));
  EXPECT_FALSE(o.is_inside(Point(1.2, 0, 0)));
  EXPECT_LT(o.signed_distance(Point(0.85, 0, 0)), 0);
  EXPECT_GT(o.signed_distance(Point(0.3, 0, 0)), 0);
  ASSERT_EQ(o.parts().size(), 2u);
  EXPECT_TRUE(o.parts()[0].closed);
  EXPECT_EQ(o.parts()[0].depth, 0u);
  EXPECT_EQ(o.parts()[1].depth, 1u);
  EXPECT_FALSE(o.parts()[0].turned);
  EXPECT_FALSE(o.parts()[1].turned);
  EXPECT_NE(o.parts()[1].reason.find("cavity"), std::string::npos) << o.parts()[1].reason;
  EXPECT_EQ(o.facts().orientation, VI::Mesh_orientation::with_cavities);
  EXPECT_EQ(o.facts().cavities, 1u);
  EXPECT_NE(o.facts().summary().find("with cavities (1 cavity)"), std::string::npos) << o.facts().summary();
  // read alone, the facts know no nesting
  EXPECT_EQ(VI::clean_triangle_soup(s.points, s.tris).facts.orientation, VI::Mesh_orientation::mixed);
}

// Whatever way the two spheres face, nesting gives the hollow ball; per component gets it right only
// where each sphere already faced as it should or the cavity was wanted filled.
TEST(Nesting, EveryOrientationOfTheShellsGivesTheHollowBall)
{
  const double gap = 0.03;
  const auto points = random_points(quick() ? 1500 : 6000, CGAL::Bbox_3(-1, -1, -1, 1, 1, 1), 1.3, 23);
  for(int variant = 0; variant < 4; ++variant) {
    const bool outer_out = variant & 1, inner_out = (variant & 2) != 0;
    const Soup s = hollow_ball(outer_out, inner_out);
    const Oracle o(s.points, s.tris);
    std::size_t checked = 0, wrong = 0;
    for(const Point& p : points) {
      const double r = std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()));
      if(std::abs(r - 1.0) < gap || std::abs(r - 0.7) < gap) continue;
      ++checked;
      wrong += o.is_inside(p) != (r > 0.7 && r < 1.0) ? 1 : 0;
    }
    EXPECT_GT(checked, points.size() / 2);
    EXPECT_EQ(wrong, 0u) << "outer " << (outer_out ? "outward" : "inward") << ", inner " << (inner_out ? "outward" : "inward");
    EXPECT_EQ(o.parts()[0].turned, !outer_out);
    EXPECT_EQ(o.parts()[1].turned, inner_out);  // two outward nested shells: the inner one becomes the cavity
    EXPECT_EQ(o.facts().orientation, outer_out && !inner_out ? VI::Mesh_orientation::with_cavities
                                     : outer_out == inner_out ? (outer_out ? VI::Mesh_orientation::outward : VI::Mesh_orientation::inward)
                                                              : VI::Mesh_orientation::mixed);
    EXPECT_EQ(o.facts().cavities, 1u);
  }
  // only the outer sphere inverted: per component turns both outward and fills the cavity
  const Soup s = hollow_ball(false, false);
  const Oracle per(s.points, s.tris, VI::Mesh_oracle_options().orientation(VI::Orientation_handling::per_component));
  EXPECT_TRUE(per.is_inside(Point(0, 0, 0)));
}

// A patch of the cavity's faces inverted: turned back within its shell before nesting decides.
TEST(Nesting, InvertedFacePatchOnTheCavityIsRepaired)
{
  Soup s = hollow_ball();
  const std::size_t first_inner = icosphere(3).tris.size();
  for(std::size_t i = first_inner; i < first_inner + 64; ++i) std::swap(s.tris[i][1], s.tris[i][2]);  // one of the 20 original faces
  const Oracle o(s.points, s.tris);
  EXPECT_EQ(o.facts().minority_faces, 64u);
  EXPECT_FALSE(o.is_inside(Point(0, 0, 0)));
  EXPECT_TRUE(o.is_inside(Point(0.85, 0, 0)));
  for(const Point& p : {Point(0, 0.5, 0), Point(0, 0, -0.5), Point(-0.4, 0.3, 0.1)}) EXPECT_FALSE(o.is_inside(p));
  for(const Point& p : {Point(0, 0.85, 0), Point(0, 0, -0.85), Point(-0.6, 0.5, 0.2)}) EXPECT_TRUE(o.is_inside(p));
  EXPECT_EQ(o.facts().orientation, VI::Mesh_orientation::mixed);  // as given: inconsistent edges
  EXPECT_EQ(o.facts().cavities, 1u);
}

TEST(Nesting, BallLooseInTheCavityStaysABall)
{
  for(bool ball_out : {true, false}) {
    Soup s = hollow_ball(), ball = icosphere(2, 0.3);
    if(!ball_out) invert(ball);
    append(s, ball);
    const Oracle o(s.points, s.tris);
    EXPECT_TRUE(o.is_inside(Point(0, 0, 0))) << "ball " << (ball_out ? "outward" : "inward");
    EXPECT_TRUE(o.is_inside(Point(0.2, 0, 0)));
    EXPECT_FALSE(o.is_inside(Point(0.5, 0, 0)));  // the cavity around the ball
    EXPECT_TRUE(o.is_inside(Point(0.85, 0, 0)));
    ASSERT_EQ(o.parts().size(), 3u);
    EXPECT_EQ(o.parts()[2].depth, 2u);
    EXPECT_EQ(o.parts()[2].turned, !ball_out);
  }
}

// The ball touches its cavity at one vertex: one component (faces sharing a vertex), two shells.
TEST(Nesting, BallTouchingItsCavityAtOneVertexIsItsOwnShell)
{
  Soup s = hollow_ball(), ball = icosphere(1, 0.2);
  const Point contact = s.points[icosphere(3).points.size()];  // the inner sphere's first vertex
  const K::Vector_3 u = (contact - CGAL::ORIGIN) / std::sqrt(CGAL::to_double((contact - CGAL::ORIGIN).squared_length()));
  for(Point& p : ball.points) p = p + 0.5 * u;
  ball.points[0] = contact;  // icosphere's first vertex lies along u too: now exactly the cavity's
  append(s, ball);
  const Oracle o(s.points, s.tris);
  EXPECT_EQ(o.number_of_components(), 2u);
  ASSERT_EQ(o.parts().size(), 3u);
  EXPECT_EQ(o.parts()[2].depth, 2u);
  EXPECT_EQ(o.parts()[2].crossings, 0u);
  EXPECT_TRUE(o.is_inside(CGAL::ORIGIN + 0.5 * u));   // in the ball
  EXPECT_FALSE(o.is_inside(CGAL::ORIGIN - 0.5 * u));  // in the cavity
  EXPECT_TRUE(o.is_inside(CGAL::ORIGIN - 0.85 * u));  // in the wall
  // per component sees one component of negative volume and turns it whole: the cavity fills
  const Oracle per(s.points, s.tris, VI::Mesh_oracle_options().orientation(VI::Orientation_handling::per_component));
  EXPECT_TRUE(per.is_inside(CGAL::ORIGIN - 0.5 * u));
}

// A scan whose skin has a hole still contains what is inside it (the winding number says so).
TEST(Nesting, OpenContainerStillNests)
{
  Soup outer = icosphere(3), inner = icosphere(3, 0.5);
  Soup s;
  s.points = outer.points;
  for(std::size_t i = 0; i < outer.tris.size(); ++i)
    if(i % 200 != 7) s.tris.push_back(outer.tris[i]);  // a few holes in the skin
  append(s, inner);  // outward: nesting makes it the cavity
  const Oracle o(s.points, s.tris);
  ASSERT_EQ(o.parts().size(), 2u);
  EXPECT_FALSE(o.parts()[0].closed);
  EXPECT_EQ(o.parts()[1].depth, 1u);
  EXPECT_TRUE(o.parts()[1].turned);
  EXPECT_FALSE(o.is_inside(Point(0, 0, 0)));
  EXPECT_TRUE(o.is_inside(Point(0.75, 0, 0)));
}

// A bubble inside a torus's tube is a cavity; the same bubble with a spike through the tube's wall
// crosses it: no nesting, so it is turned outward and unites with the torus.
TEST(Nesting, CrossingShellsHaveNoNesting)
{
  for(bool spike : {false, true}) {
    Soup s = torus(48, 24), bubble = icosphere(2, 0.2, Point(1, 0, 0));
    invert(bubble);
    if(spike) {
      std::size_t inmost = 0;
      for(std::size_t i = 1; i < bubble.points.size(); ++i)
        if(bubble.points[i].x() < bubble.points[inmost].x()) inmost = i;
      bubble.points[inmost] = Point(0.55, 0, 0);  // into the torus's hole (the tube's wall is at x = 0.65)
    }
    append(s, bubble);
    const Oracle o(s.points, s.tris);
    ASSERT_EQ(o.parts().size(), 2u);
    EXPECT_EQ(o.parts()[1].depth, spike ? 0u : 1u);
    EXPECT_EQ(o.parts()[1].crossings, spike ? 1u : 0u);
    EXPECT_EQ(o.parts()[1].turned, spike);
    EXPECT_EQ(o.is_inside(Point(1, 0, 0)), spike) << (spike ? "with" : "without") << " the spike";
  }
}

// Many shells in one container are tested against it together: 27 bubbles in a ball, each a cavity,
// and one of them pushed through the ball's skin, which crosses it and so is no cavity.
TEST(Nesting, ManyBubblesInOneSolid)
{
  Soup s = icosphere(4);
  for(int i = 0; i < 27; ++i) {
    const Point c(0.3 * (i % 3 - 1), 0.3 * (i / 3 % 3 - 1), 0.3 * (i / 9 - 1));
    Soup bubble = icosphere(1, 0.08, i == 26 ? Point(0.55, 0.55, 0.55) : c);  // the last one straddles the skin
    invert(bubble);
    append(s, bubble);
  }
  const Oracle o(s.points, s.tris);
  ASSERT_EQ(o.parts().size(), 28u);
  for(std::size_t p = 1; p < 27; ++p) {
    EXPECT_EQ(o.parts()[p].depth, 1u) << p;
    EXPECT_FALSE(o.parts()[p].turned) << p;
  }
  EXPECT_EQ(o.parts()[27].depth, 0u);
  EXPECT_EQ(o.parts()[27].crossings, 1u);
  EXPECT_TRUE(o.parts()[27].turned);
  EXPECT_FALSE(o.is_inside(Point(0, 0, 0)));       // a bubble's centre
  EXPECT_TRUE(o.is_inside(Point(0.15, 0.15, 0)));  // between bubbles
  EXPECT_EQ(o.facts().cavities, 26u);
}

// The shell's exact triangle test, on its own: a sphere pushed through another's wall intersects it;
// one inside it, or touching it at a shared vertex, does not.
TEST(Nesting, PartsIntersectOnlyWhereTrianglesCross)
{
  auto intersect = [](const Soup& s) {
    std::vector<std::array<double, 3>> xyz;
    for(const Point& p : s.points) xyz.push_back({p.x(), p.y(), p.z()});
    VI::internal::Soup_topology T = VI::internal::analyze_soup(xyz.size(), [&](std::size_t i) { return xyz[i]; }, s.tris);
    const VI::internal::Soup_parts parts = VI::internal::split_into_parts(xyz, s.tris, T);
    EXPECT_EQ(parts.info.size(), 2u);
    return VI::internal::parts_intersect<K>(s.points, s.tris, T.welded, parts, {1}, 0)[0] != 0;
  };
  Soup a = icosphere(2), inside = icosphere(2, 0.5), through = icosphere(2, 0.5, Point(0.8, 0, 0));
  Soup s1 = a, s2 = a;
  append(s1, inside);
  append(s2, through);
  EXPECT_FALSE(intersect(s1));
  EXPECT_TRUE(intersect(s2));
}

TEST(Orientation, HolesAndFlippedFacesDegradeGracefully)
{
  Soup s = icosphere(4); // 5120 faces
  Oracle intact(s.points, s.tris);
  Soup broken;
  broken.points = s.points;
  std::mt19937 g(17);
  std::size_t holes = 0, flipped = 0;
  for(std::size_t i = 0; i < s.tris.size(); ++i) {
    Tri t = s.tris[i];
    if(i % 97 == 3) { ++holes; continue; } // punch a hole
    if(i % 53 == 5) { std::swap(t[1], t[2]); ++flipped; }
    broken.tris.push_back(t);
  }
  Oracle o(broken.points, broken.tris);
  EXPECT_GT(o.facts().boundary_loops, 10u);
  EXPECT_EQ(o.facts().minority_faces, flipped);
  EXPECT_EQ(o.facts().orientation, VI::Mesh_orientation::mixed);
  std::size_t n = 0, agree = 0;
  for(const Point& p : random_points(quick() ? 2000 : 20000, intact.bbox(), 1.3, 19)) {
    if(intact.distance(p) < 0.01 * intact.diagonal()) continue;
    ++n;
    agree += o.is_inside(p) == intact.is_inside(p) ? 1 : 0;
  }
  EXPECT_GE(double(agree), 0.999 * double(n)) << agree << " / " << n;
}

// ---------------------------------------------------------------- bad input

TEST(BadInput, SoupsRaiseInvalidInput)
{
  std::vector<Point> none;
  std::vector<Tri> no_tris;
  EXPECT_THROW(Oracle(none, no_tris), VI::Invalid_input_error);
  std::vector<Point> pts = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  EXPECT_THROW(Oracle(pts, no_tris), VI::Invalid_input_error);
  std::vector<Tri> bad_index = {{0, 1, 7}};
  EXPECT_THROW(Oracle(pts, bad_index), VI::Invalid_input_error);
  std::vector<Tri> degenerate = {{0, 0, 1}, {1, 2, 2}};
  EXPECT_THROW(Oracle(pts, degenerate), VI::Invalid_input_error);
  std::vector<Point> collinear = {Point(0, 0, 0), Point(1, 1, 1), Point(2, 2, 2)};
  EXPECT_THROW(Oracle(collinear, std::vector<Tri>{{0, 1, 2}}), VI::Invalid_input_error);
  std::vector<Point> flat = {Point(0, 0, 0), Point(1, 0, 1), Point(0, 1, 0), Point(1, 1, 1)};
  EXPECT_THROW(Oracle(flat, std::vector<Tri>{{0, 1, 2}, {1, 3, 2}}), VI::Invalid_input_error);
  std::vector<Point> nan = pts;
  nan[3] = Point(0, std::nan(""), 1);
  std::vector<Tri> tet = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_THROW(Oracle(nan, tet), VI::Invalid_input_error);
  nan[3] = Point(0, HUGE_VAL, 1);
  EXPECT_THROW(Oracle(nan, tet), VI::Invalid_input_error);
  EXPECT_NO_THROW(Oracle(pts, tet));
  // Too small for doubles: the oracle's diagonal would underflow (a fit of 1e-200 threw std::length_error).
  auto scaled = [&](double k) {
    std::vector<Point> q;
    for(const Point& p : pts) q.push_back(Point(k * p.x(), k * p.y(), k * p.z()));
    return q;
  };
  try {
    Oracle o(scaled(1e-120), tet);
    ADD_FAILURE() << "a tetrahedron 1e-120 across was accepted";
  } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("rescale the mesh"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Oracle(scaled(1e-60), tet));
  try { Oracle o(flat, std::vector<Tri>{{0, 1, 2}, {1, 3, 2}}); } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("flat"), std::string::npos);
  }
}

TEST(BadInput, FilesRaiseIOErrorOrInvalidInput)
{
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(dir + name) << content;
    return dir + name;
  };
  EXPECT_THROW(VI::read_triangle_soup<K>(dir + "does_not_exist.off"), VI::IO_error);
  EXPECT_THROW(VI::read_triangle_soup<K>(write("varimp_empty.off", "")), VI::IO_error);
  EXPECT_THROW(VI::read_triangle_soup<K>(write("varimp_garbage.off", "this is not a mesh\n1 2 3\n")), VI::IO_error);
  EXPECT_THROW(VI::read_triangle_soup<K>(write("varimp_mesh.xyzzy", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
               VI::IO_error);
  EXPECT_ANY_THROW(VI::read_triangle_soup<K>(write("varimp_nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")));
  EXPECT_THROW(VI::read_triangle_soup<K>(write("varimp_degenerate.off", "OFF\n3 1 0\n0 0 0\n1 1 1\n2 2 2\n3 0 1 2\n")),
               VI::Invalid_input_error);
  EXPECT_ANY_THROW(VI::read_triangle_soup<K>(write("varimp_nan.off", "OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n")));
  EXPECT_ANY_THROW(VI::read_triangle_soup<K>(write("varimp_badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")));
  auto flat = VI::read_triangle_soup<K>(write("varimp_flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n"));
  EXPECT_THROW(Oracle o(flat), VI::Invalid_input_error);
  auto ok = VI::read_triangle_soup<K>(write("varimp_tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"));
  EXPECT_EQ(ok.facts.faces, 4u);
  EXPECT_EQ(ok.facts.orientation, VI::Mesh_orientation::outward);
  Oracle o(ok);
  EXPECT_TRUE(o.is_inside(Point(0.1, 0.1, 0.1)));
}

// ---------------------------------------------------------------- real meshes

struct Loaded { VI::Triangle_soup<K> soup; CGAL::Surface_mesh<Point> sm; bool is_mesh = false; };

Loaded load(const std::string& name)
{
  Loaded l;
  l.soup = VI::read_triangle_soup<K>(mesh_path(name));
  l.is_mesh = VI::to_polygon_mesh(l.soup, l.sm);
  return l;
}

void compare_with_side_of_triangle_mesh(const std::string& name, std::size_t n_points, std::size_t n_exact)
{
  if(!have_mesh(name)) GTEST_SKIP() << "no " << mesh_path(name) << " (shared meshes folder missing)";
  Loaded l = load(name);
  ASSERT_TRUE(l.is_mesh) << name;
  EXPECT_TRUE(l.soup.facts.closed) << name;
  EXPECT_EQ(l.soup.facts.orientation, VI::Mesh_orientation::outward) << name;
  Oracle o(l.soup);
  CGAL::Side_of_triangle_mesh<CGAL::Surface_mesh<Point>, K> side(l.sm);
  auto pts = random_points(n_points, o.bbox(), 1.2, 23);
  const double eps = 1e-4 * CGAL::to_double(o.diagonal());
  auto d = o.distances(pts);
  auto in = o.are_inside(pts);
  std::size_t n = 0, agree = 0, inside = 0;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    if(CGAL::to_double(d[i]) < eps) continue;
    ++n;
    const bool ref = side(pts[i]) == CGAL::ON_BOUNDED_SIDE;
    inside += ref ? 1 : 0;
    agree += (in[i] != 0) == ref ? 1 : 0;
    if((in[i] != 0) != ref) ADD_FAILURE() << name << ": disagreement at " << pts[i] << " w=" << o.winding_number(pts[i]);
  }
  EXPECT_EQ(agree, n) << name;
  EXPECT_GT(inside, n / 50) << name << ": too few inside points for a meaningful test";
  double max_err = 0;
  for(std::size_t i = 0; i < n_exact && i < pts.size(); ++i) {
    auto ex = o.exact_winding_numbers(pts[i]);
    max_err = std::max(max_err, std::abs(ex.first - o.winding_number(pts[i])));
    EXPECT_NEAR(CGAL::to_double(d[i]), brute_distance(o, pts[i]), 1e-9 * CGAL::to_double(o.diagonal()));
  }
  EXPECT_LT(max_err, 1e-2);
  std::printf("[ info ] %s: %zu faces, %zu/%zu agree with Side_of_triangle_mesh, max |fast-exact| %.3g on %zu points\n",
              name.c_str(), o.number_of_triangles(), agree, n, max_err, n_exact);
}

TEST(RealMeshes, Spot) { compare_with_side_of_triangle_mesh("spot.obj", quick() ? 3000 : 30000, quick() ? 50 : 500); }
TEST(RealMeshes, Fandisk) { compare_with_side_of_triangle_mesh("fandisk.obj", quick() ? 3000 : 30000, quick() ? 30 : 200); }
TEST(RealMeshes, RockerArm) { compare_with_side_of_triangle_mesh("rocker-arm.obj", quick() ? 3000 : 30000, quick() ? 30 : 200); }
TEST(RealMeshes, Cheburashka) { compare_with_side_of_triangle_mesh("cheburashka.obj", quick() ? 3000 : 30000, quick() ? 30 : 200); }
TEST(RealMeshes, Homer) { compare_with_side_of_triangle_mesh("homer.obj", quick() ? 3000 : 30000, quick() ? 30 : 200); }
TEST(RealMeshes, Nefertiti) { compare_with_side_of_triangle_mesh("nefertiti.obj", quick() ? 3000 : 30000, quick() ? 5 : 40); }

TEST(RealMeshes, HorseInsideOut)
{
  if(!have_mesh("horse.ply")) GTEST_SKIP() << "no horse.ply";
  Loaded l = load("horse.ply");
  EXPECT_TRUE(l.soup.facts.closed);
  EXPECT_EQ(l.soup.facts.orientation, VI::Mesh_orientation::inward);
  EXPECT_EQ(l.soup.facts.faces, 96966u);
  Oracle o(l.soup);
  EXPECT_TRUE(o.is_component_flipped(0));
  ASSERT_TRUE(l.is_mesh);
  CGAL::Side_of_triangle_mesh<CGAL::Surface_mesh<Point>, K> side(l.sm); // ray parity: orientation-free
  auto pts = random_points(quick() ? 2000 : 20000, o.bbox(), 1.2, 29);
  std::size_t n = 0, agree = 0, negative = 0, inside = 0;
  const double eps = 1e-3 * CGAL::to_double(o.diagonal());
  auto q = o.queries(pts);
  for(std::size_t i = 0; i < pts.size(); ++i) {
    if(CGAL::to_double(q[i].distance) < eps) continue;
    ++n;
    const bool ref = side(pts[i]) == CGAL::ON_BOUNDED_SIDE;
    agree += q[i].inside == ref ? 1 : 0;
    if(ref) { ++inside; negative += q[i].winding_number < -0.5 ? 1 : 0; }
  }
  EXPECT_GE(double(agree), 0.999 * double(n)); // 4 self-intersecting pairs: allow a few
  EXPECT_EQ(negative, inside);                // raw winding number ~ -1 inside
  EXPECT_GT(inside, 20u);
}

TEST(RealMeshes, PunchedAndFlippedKeepsTheInside)
{
  if(!have_mesh("homer.obj")) GTEST_SKIP() << "no homer.obj";
  Loaded l = load("homer.obj");
  Oracle intact(l.soup);
  // punch ~30 holes (a face and its neighbours through shared vertices) and flip 1% of the faces
  VI::Triangle_soup<K> broken = l.soup;
  std::vector<char> drop(broken.triangles.size(), 0);
  std::mt19937 g(31);
  for(int h = 0; h < 30; ++h) {
    std::size_t seed = g() % broken.triangles.size();
    std::set<std::size_t> vs(broken.triangles[seed].begin(), broken.triangles[seed].end());
    for(std::size_t t = 0; t < broken.triangles.size(); ++t)
      for(std::size_t v : broken.triangles[t]) if(vs.count(v)) drop[t] = 1;
  }
  std::vector<Tri> tris;
  std::size_t flipped = 0;
  for(std::size_t t = 0; t < broken.triangles.size(); ++t) {
    if(drop[t]) continue;
    Tri x = broken.triangles[t];
    if(g() % 100 == 0) { std::swap(x[1], x[2]); ++flipped; }
    tris.push_back(x);
  }
  broken.triangles = tris;
  Oracle o(broken);
  EXPECT_GE(o.facts().boundary_loops, 20u);
  EXPECT_GT(flipped, 50u);
  std::size_t n = 0, agree = 0;
  auto pts = random_points(quick() ? 3000 : 30000, intact.bbox(), 1.2, 37);
  auto di = intact.distances(pts);
  auto ii = intact.are_inside(pts);
  auto ib = o.are_inside(pts);
  for(std::size_t i = 0; i < pts.size(); ++i) {
    if(CGAL::to_double(di[i]) < 0.01 * CGAL::to_double(intact.diagonal())) continue;
    ++n;
    agree += ii[i] == ib[i] ? 1 : 0;
  }
  EXPECT_GE(double(agree), 0.999 * double(n)) << agree << " / " << n;
}

// Nesting changes an input only where a closed shell lies inside another part: on the shared meshes
// (ogre's 44 crossing parts included) it gives the triangle signs of the per-component repair.
TEST(RealMeshes, NestingChangesNothingWithoutNestedShells)
{
  std::size_t checked = 0;
  for(const char* name : {"ogre.obj", "teapot.obj", "beetle.obj", "horse.ply", "spot.obj", "stanford-bunny.obj"}) {
    if(!have_mesh(name)) continue;
    ++checked;
    const Loaded l = load(name);
    const Oracle nesting(l.soup);
    const Oracle per(l.soup, VI::Mesh_oracle_options().orientation(VI::Orientation_handling::per_component));
    std::size_t nested = 0;
    for(const auto& p : nesting.parts()) nested += p.depth > 0 ? 1 : 0;
    EXPECT_EQ(nested, 0u) << name;
    EXPECT_EQ(nesting.triangle_signs(), per.triangle_signs()) << name;
    EXPECT_EQ(nesting.facts().cavities, 0u) << name;
  }
  if(!checked) GTEST_SKIP() << "shared meshes folder missing";
}

TEST(RealMeshes, FlawedMeshesReadWithTheirFacts)
{
  struct Expect { const char* name; std::size_t faces; std::size_t components; bool closed; };
  const Expect expects[] = {{"stanford-bunny.obj", 69451, 1, false}, {"teapot.obj", 6320, 0, false},
                            {"beetle.obj", 2053, 0, false}, {"ogre.obj", 124008, 0, false}, {"beast.obj", 64618, 1, true}};
  bool any = false;
  for(const Expect& e : expects) {
    if(!have_mesh(e.name)) continue;
    any = true;
    auto soup = VI::read_triangle_soup<K>(mesh_path(e.name));
    std::printf("[ info ] %s: %s; %zu duplicate vertices, %zu inconsistent edges, %zu minority faces\n", e.name,
                soup.facts.summary().c_str(), soup.facts.duplicate_vertices, soup.facts.inconsistent_edges,
                soup.facts.minority_faces);
    EXPECT_EQ(soup.facts.faces + soup.facts.degenerate_faces, e.faces) << e.name;
    if(e.components) EXPECT_EQ(soup.facts.components, e.components) << e.name;
    EXPECT_EQ(soup.facts.closed, e.closed) << e.name;
    Oracle o(soup);
    // every answer is finite and the centre-ish region is not all ambiguous
    std::size_t ambiguous = 0;
    auto pts = random_points(quick() ? 300 : 3000, o.bbox(), 1.2, 41);
    for(const auto& a : o.queries(pts)) {
      ASSERT_TRUE(std::isfinite(a.winding_number) && std::isfinite(a.oriented_winding_number));
      ambiguous += Oracle::is_ambiguous(a.oriented_winding_number) ? 1 : 0;
    }
    std::printf("[ info ] %s: %zu of %zu random points ambiguous\n", e.name, ambiguous, pts.size());
    if(std::string(e.name) != "beetle.obj") EXPECT_LT(ambiguous, pts.size() / 10) << e.name; // beetle: open car body
  }
  if(!any) GTEST_SKIP() << "shared meshes folder missing";
  if(have_mesh("stanford-bunny.obj")) {
    auto b = VI::read_triangle_soup<K>(mesh_path("stanford-bunny.obj"));
    EXPECT_EQ(b.facts.boundary_loops, 5u);
    EXPECT_EQ(b.facts.unreferenced_vertices, 1113u);
  }
  if(have_mesh("ogre.obj")) {
    auto b = VI::read_triangle_soup<K>(mesh_path("ogre.obj"));
    EXPECT_GE(b.facts.components, 40u);
  }
}

} // namespace
