// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// The workflow commands of varimp driven as a user would: compare (the judge of results), mesh with
// both meshers and a volume mesh, csg, render and fit --montage.
#include "tool_test.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#ifdef VARIMP_TEST_HAVE_PNG
#  include <png.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

using namespace varimp_test;

namespace {

// The number after "key": in a flat JSON object (NaN if missing).
double json_value(const std::string& json, const std::string& key)
{
  const std::string k = "\"" + key + "\":";
  const std::size_t at = json.find(k);
  if(at == std::string::npos) return std::nan("");
  const std::string rest = json.substr(at + k.size());
  if(rest.find_first_not_of(' ') != std::string::npos && rest.compare(rest.find_first_not_of(' '), 4, "true") == 0) return 1;
  if(rest.find_first_not_of(' ') != std::string::npos && rest.compare(rest.find_first_not_of(' '), 5, "false") == 0) return 0;
  return std::strtod(rest.c_str(), nullptr);
}

class Workflow : public Tool_test
{
protected:
  // compare's JSON, asserting success.
  std::string compare(const std::string& ref, const std::string& other) const
  {
    const Result r = run("compare " + ref + " " + other);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
  }
};

// ---------------------------------------------------------------------------------------------- compare

TEST_F(Workflow, CompareOfAMeshWithItselfIsZeroAndCountsTopology)
{
  const std::string t = off("torus.off", torus(1.0, 0.35, 48, 24));
  const std::string json = compare(t, t);
  for(const char* key : {"diag", "hausdorff_ref_to_other", "hausdorff_other_to_ref", "mean_other_to_ref", "euler_ref",
                         "euler_other", "components_ref", "components_other", "closed_other"})
    EXPECT_FALSE(std::isnan(json_value(json, key))) << key << "\n" << json;
  // The torus' bounding box is 2.7 x 2.7 x 0.7.
  EXPECT_NEAR(json_value(json, "diag"), std::sqrt(2 * 2.7 * 2.7 + 0.7 * 0.7), 1e-3);
  EXPECT_LT(json_value(json, "hausdorff_ref_to_other"), 1e-12);
  EXPECT_LT(json_value(json, "hausdorff_other_to_ref"), 1e-12);
  EXPECT_EQ(json_value(json, "euler_ref"), 0);
  EXPECT_EQ(json_value(json, "components_ref"), 1);
  EXPECT_EQ(json_value(json, "closed_other"), 1);
  EXPECT_NE(json.find("\"topology_kept\": true"), std::string::npos) << json;
}

TEST_F(Workflow, CompareMeasuresKnownDistancesBothWays)
{
  // A unit sphere against one of radius 1.1 plus a far small sphere: ref -> other is 0.1, other -> ref
  // is the far sphere's distance (its nearest point is 3 - 0.2 - 1 = 1.8 away, its farthest 2.2).
  const std::string a = off("a.off", sphere(1.0, 64));
  const std::string b = off("b.off", merged(sphere(1.1, 64), sphere(0.2, 16, Kernel::Point_3(3, 0, 0))));
  const std::string json = compare(a, b);
  const double diag = json_value(json, "diag");
  EXPECT_NEAR(diag, 2 * std::sqrt(3.0), 1e-3);
  EXPECT_NEAR(json_value(json, "hausdorff_ref_to_other") * diag, 0.1, 3e-3);
  EXPECT_NEAR(json_value(json, "hausdorff_other_to_ref") * diag, 2.2, 3e-3);
  const double mean = json_value(json, "mean_other_to_ref") * diag;
  EXPECT_GT(mean, 0.1);
  EXPECT_LT(mean, 0.3);
  EXPECT_EQ(json_value(json, "euler_ref"), 2);
  EXPECT_EQ(json_value(json, "euler_other"), 4);
  EXPECT_EQ(json_value(json, "components_other"), 2);
  EXPECT_NE(json.find("\"topology_kept\": false"), std::string::npos) << json;  // a second component
}

TEST_F(Workflow, CompareReadsBrokenMeshesAsSoups)
{
  // Unwelded (every triangle its own vertices) and with a hole: still measured, counted after welding.
  Soup s = sphere(1.0, 24), loose;
  for(std::size_t t = 1; t < s.triangles.size(); ++t) {  // drop triangle 0: a hole
    for(int k = 0; k < 3; ++k) loose.points.push_back(s.points[s.triangles[t][k]]);
    const std::size_t n = loose.points.size();
    loose.triangles.push_back({{n - 3, n - 2, n - 1}});
  }
  const std::string json = compare(off("s.off", s), off("loose.off", loose));
  EXPECT_EQ(json_value(json, "closed_other"), 0);
  EXPECT_EQ(json_value(json, "components_other"), 1);
  EXPECT_EQ(json_value(json, "euler_other"), 1);  // a disc
  EXPECT_NE(json.find("\"topology_kept\": false"), std::string::npos) << json;  // REF is closed, OTHER a disc
  const std::string reversed_roles = compare(off("loose2.off", loose), off("s2.off", s));
  EXPECT_NE(reversed_roles.find("\"topology_kept\": null"), std::string::npos) << reversed_roles;  // an open REF
  EXPECT_LT(json_value(json, "hausdorff_other_to_ref"), 1e-12);
  // The hole's interior is off the other surface, by less than the triangle's size.
  EXPECT_GT(json_value(json, "hausdorff_ref_to_other"), 1e-4);
  EXPECT_LT(json_value(json, "hausdorff_ref_to_other"), 0.1);
}

TEST_F(Workflow, CompareJudgesCrossingSheetsByTheSolidTheyBound)
{
  // REF: a torus and a ball through its tube in one mesh, two closed surfaces (Euler 0 + 2) that
  // cross; the solid they bound is one ring (Euler 0), which is the topology OTHER must have.
  const std::string ref = off("ring.off", merged(torus(1.0, 0.3, 48, 16), sphere(0.5, 24, Kernel::Point_3(1, 0, 0))));
  const std::string ring = off("torus.off", torus(1.0, 0.3, 48, 16));
  const std::string json = compare(ref, ring);
  EXPECT_EQ(json_value(json, "euler_ref"), 2);
  EXPECT_EQ(json_value(json, "components_ref"), 2);
  EXPECT_EQ(json_value(json, "union_euler_ref"), 0) << json;
  EXPECT_EQ(json_value(json, "union_components_ref"), 1) << json;
  EXPECT_NE(json.find("\"topology_kept\": true"), std::string::npos) << json;
  const std::string itself = compare(ref, ref);  // the crossing sheets are not the solid's surface
  EXPECT_NE(itself.find("\"topology_kept\": false"), std::string::npos) << itself;
  const std::string clean = compare(ring, ring);  // nothing crosses: no union, the surface's own topology
  EXPECT_NE(clean.find("\"union_euler_ref\": null"), std::string::npos) << clean;
  EXPECT_NE(clean.find("\"topology_kept\": true"), std::string::npos) << clean;
}

TEST_F(Workflow, CompareAwayFromHolesLeavesOutTheCapsOverTheReferencesHoles)
{
  // REF: the unit sphere without its top cap (z > 0.6, a hole of radius 0.8); OTHER: a closed sphere
  // of radius 1.01. The cap over the hole is up to ~0.4 from REF (its closest points are on the rim);
  // away from the hole both surfaces are 0.01 apart (plus the tessellation's sag).
  Soup open;
  const Soup full = sphere(1.0, 48);
  open.points = full.points;
  for(const auto& t : full.triangles) {
    const double z = (full.points[t[0]].z() + full.points[t[1]].z() + full.points[t[2]].z()) / 3;
    if(z < 0.6) open.triangles.push_back(t);
  }
  const std::string ref = off("open.off", open), other = off("closed.off", sphere(1.01, 48));
  const Result plain = run("compare " + ref + " " + other);
  const Result r = run("compare " + ref + " " + other + " --away-from-holes 0.05");
  ASSERT_EQ(r.status, 0) << r.err;
  const double diag = json_value(r.out, "diag");
  EXPECT_GT(json_value(r.out, "boundary_edges_ref"), 0);
  EXPECT_GT(json_value(r.out, "hausdorff_other_to_ref") * diag, 0.3);
  EXPECT_LT(json_value(r.out, "hausdorff_other_to_ref_away_from_holes") * diag, 0.02);
  EXPECT_GT(json_value(r.out, "hausdorff_other_to_ref_away_from_holes") * diag, 0.005);
  EXPECT_LT(json_value(r.out, "hausdorff_ref_to_other_away_from_holes") * diag, 0.02);
  // The plain figures are the same with or without the option; without it the extra keys are absent.
  EXPECT_EQ(json_value(plain.out, "hausdorff_other_to_ref"), json_value(r.out, "hausdorff_other_to_ref"));
  EXPECT_TRUE(std::isnan(json_value(plain.out, "hausdorff_other_to_ref_away_from_holes")));
  EXPECT_EQ(run("compare " + ref + " " + other + " --away-from-holes -1").status, 2);
}

// A cap over a wide hole can lie nearer the input's walls than its rim: REF is a unit box without its
// top; OTHER closes it with a top that sinks to a point 0.3 below the rim, 0.5 from every wall and
// 0.58 from the rim. Such a cap is left out as well (it lies nearer a fan over the hole than to
// REF); a bump elsewhere still counts.
TEST_F(Workflow, CompareAwayFromHolesLeavesOutAWideCapNearerTheWallsThanTheRim)
{
  const Soup closed = box(Kernel::Point_3(0, 0, 0), Kernel::Point_3(1, 1, 1), 4);
  Soup open = closed;
  open.triangles.clear();
  for(const auto& t : closed.triangles)
    if(!(closed.points[t[0]].z() == 1 && closed.points[t[1]].z() == 1 && closed.points[t[2]].z() == 1))
      open.triangles.push_back(t);
  // The top's points sink by 0.3 (1 - m), m = 1 on the rim and 0 at the centre; the bottom's centre
  // moves 0.2 down (outward) in the other.
  Soup sunk = closed, bumped = closed;
  for(auto& p : sunk.points)
    if(p.z() == 1) {
      const double m = (std::max)(std::abs(2 * p.x() - 1), std::abs(2 * p.y() - 1));
      p = Kernel::Point_3(p.x(), p.y(), 1 - 0.3 * (1 - m));
    }
  for(auto& p : bumped.points)
    if(p == Kernel::Point_3(0.5, 0.5, 0)) p = Kernel::Point_3(0.5, 0.5, -0.2);
  const std::string ref = off("cup.off", open);
  const Result r = run("compare " + ref + " " + off("sunk.off", sunk) + " --away-from-holes 0.05");
  ASSERT_EQ(r.status, 0) << r.err;
  const double diag = json_value(r.out, "diag");
  EXPECT_NEAR(json_value(r.out, "hausdorff_other_to_ref") * diag, 0.5, 1e-9);  // the sunk top's centre, from the walls
  EXPECT_LT(json_value(r.out, "hausdorff_other_to_ref_away_from_holes") * diag, 1e-9) << r.out;
  EXPECT_LT(json_value(r.out, "hausdorff_ref_to_other_away_from_holes") * diag, 1e-9) << r.out;
  const Result b = run("compare " + ref + " " + off("bumped.off", bumped) + " --away-from-holes 0.05");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NEAR(json_value(b.out, "hausdorff_other_to_ref_away_from_holes") * diag, 0.2, 1e-9) << b.out;
}

TEST_F(Workflow, CompareRefusesBadInputWithOneLine)
{
  const std::string s = off("s.off", sphere(1.0, 8));
  EXPECT_EQ(run("compare " + s).status, 2);
  EXPECT_EQ(run("compare " + s + " " + s + " --samples 0").status, 2);
  expect_clean_failure(run("compare " + s + " " + dir + "/missing.off"), 1, "missing.off");
  expect_clean_failure(run("compare " + file("garbage.off", "not a mesh\n") + " " + s), 1, "garbage.off");
}

// ---------------------------------------------------------------------------------------------- mesh

class Fitted : public Workflow
{
protected:
  // Two separate shapes (a torus and a sphere) fitted coarsely.
  std::string fit_two(std::string& input)
  {
    input = off("two.off", merged(torus(1.0, 0.35, 48, 24), sphere(0.5, 24, Kernel::Point_3(0, 0, 1.5))));
    const std::string model = dir + "/two.vif";
    const Result r = run("fit " + input + " -o " + model + " --tolerance 4e-3 --threads 2 --quiet");
    EXPECT_EQ(r.status, 0) << r.err;
    return model;
  }
};

TEST_F(Fitted, BothMeshersGiveClosedSurfacesWithEveryComponent)
{
  std::string input;
  const std::string model = fit_two(input);
  for(const std::string mesher : {"surface", "mesh3"}) {
    const std::string out = dir + "/" + mesher + ".off";
    const Result r = run("mesh " + model + " -o " + out + " --mesher " + mesher + " --facet-size 0.02");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string json = compare(input, out);
    EXPECT_EQ(json_value(json, "closed_other"), 1) << mesher;
    EXPECT_EQ(json_value(json, "components_other"), 2) << mesher << json;
    EXPECT_EQ(json_value(json, "euler_other"), 2) << mesher << json;  // torus 0 + sphere 2
    // Fit tolerance 0.4% plus the facets' chord error at facet size 2% of the diagonal.
    EXPECT_LT(json_value(json, "hausdorff_ref_to_other"), 0.01) << mesher << json;
    EXPECT_LT(json_value(json, "hausdorff_other_to_ref"), 0.01) << mesher << json;
  }
}

TEST_F(Fitted, VolumeMeshIsMeditWithTetrahedraInside)
{
  std::string input;
  const std::string model = fit_two(input);
  const std::string out = dir + "/s.off", volume = dir + "/v.mesh";
  const Result r = run("mesh " + model + " -o " + out + " --mesher mesh3 --facet-size 0.03 --volume " + volume);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(volume);
  std::string word;
  std::size_t vertices = 0, tetrahedra = 0;
  std::vector<std::array<double, 3>> points;
  std::ostringstream centroids;
  centroids.precision(17);
  while(in >> word) {
    if(word == "Vertices") {
      in >> vertices;
      points.resize(vertices);
      int label;
      for(auto& p : points) in >> p[0] >> p[1] >> p[2] >> label;
    } else if(word == "Tetrahedra") {
      in >> tetrahedra;
      for(std::size_t t = 0; t < tetrahedra; ++t) {
        std::size_t v[4];
        int label;
        in >> v[0] >> v[1] >> v[2] >> v[3] >> label;
        double c[3] = {0, 0, 0};
        for(int k = 0; k < 4; ++k) {
          ASSERT_GE(v[k], 1u);
          ASSERT_LE(v[k], vertices);
          for(int d = 0; d < 3; ++d) c[d] += points[v[k] - 1][d] / 4;
        }
        if(t % 7 == 0) centroids << c[0] << " " << c[1] << " " << c[2] << "\n";
      }
    }
  }
  EXPECT_GT(vertices, 100u);
  EXPECT_GT(tetrahedra, 300u);
  // Every vertex inside or on the zero set (within the facet distance, 1e-3 of the diagonal here),
  // sampled tetrahedra centroids inside.
  std::ostringstream vs;
  vs.precision(17);
  for(const auto& p : points) vs << p[0] << " " << p[1] << " " << p[2] << "\n";
  const Result ev = run("eval " + model + " " + file("v.xyz", vs.str()));
  ASSERT_EQ(ev.status, 0) << ev.err;
  std::istringstream values(ev.out);
  double value, worst = -1e300;
  std::size_t n = 0;
  while(values >> value) { worst = std::max(worst, value); ++n; }
  EXPECT_EQ(n, vertices);
  EXPECT_LT(worst, 0.01);  // diagonal ~3.3: facet distance 1e-3 of it
  const Result ec = run("eval " + model + " " + file("c.xyz", centroids.str()));
  ASSERT_EQ(ec.status, 0) << ec.err;
  std::istringstream cvalues(ec.out);
  while(cvalues >> value) EXPECT_LT(value, 0);
  // The surface written beside it is the volume's closed boundary.
  EXPECT_EQ(json_value(compare(input, out), "components_other"), 2);
}

TEST_F(Workflow, MeshRefusesBadInputWithoutHanging)
{
  // A model for another version of the format.
  expect_clean_failure(run("mesh " + file("v2.vif", "VIF 2\n") + " -o " + dir + "/x.off"), 1, "version");
  // An interpolant that is positive everywhere it is known: nothing to mesh.
  std::ostringstream rows;
  for(int i = 0; i < 8; ++i) rows << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << " 1\n";
  const std::string model = dir + "/pos.vif";
  ASSERT_EQ(run("interpolate " + file("pos.xyzv", rows.str()) + " -o " + model).status, 0);
  for(const std::string mesher : {"surface", "mesh3"})
    expect_clean_failure(run("mesh " + model + " -o " + dir + "/x.off --mesher " + mesher), 1, "");
  EXPECT_FALSE(exists(dir + "/x.off"));
  // Criteria that would never finish.
  std::string input;
  const std::string s = off("s.off", sphere(1.0, 24));
  const std::string fitted = dir + "/s.vif";
  ASSERT_EQ(run("fit " + s + " -o " + fitted + " --tolerance 1e-2 --quiet").status, 0);
  for(const std::string mesher : {"surface", "mesh3"})
    expect_clean_failure(run("mesh " + fitted + " -o " + dir + "/x.off --facet-size 1e-6 --facet-distance 1e-7 --mesher " + mesher), 1, "facets");
  expect_clean_failure(run("mesh " + fitted + " -o " + dir + "/x.off --volume " + dir + "/v.mesh --cell-size 1e-5"), 1, "tetrahedra");
  EXPECT_EQ(run("mesh " + fitted + " -o " + dir + "/x.off --volume " + dir + "/v.txt").status, 2);
  EXPECT_EQ(run("mesh " + fitted + " -o " + dir + "/x.off --mesher marching").status, 2);
  EXPECT_FALSE(exists(dir + "/x.off"));
  EXPECT_FALSE(exists(dir + "/v.mesh"));
}

// ---------------------------------------------------------------------------------------------- csg

TEST_F(Workflow, CsgOfTwoFittedSpheresLiesOnTheInputs)
{
  const Soup a = sphere(1.0, 32), b = sphere(1.0, 32, Kernel::Point_3(1, 0, 0));
  const std::string ma = dir + "/a.vif", mb = dir + "/b.vif";
  ASSERT_EQ(run("fit " + off("a.off", a) + " -o " + ma + " --tolerance 4e-3 --quiet").status, 0);
  ASSERT_EQ(run("fit " + off("b.off", b) + " -o " + mb + " --tolerance 4e-3 --quiet").status, 0);
  const std::string both = off("both.off", merged(a, b));
  for(const std::string op : {"union", "intersection", "difference"}) {
    const std::string out = dir + "/" + op + ".off";
    const Result r = run("csg " + op + " " + ma + " " + mb + " -o " + out + " --facet-size 0.05");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string json = compare(both, out);
    EXPECT_EQ(json_value(json, "closed_other"), 1) << op;
    EXPECT_EQ(json_value(json, "components_other"), 1) << op;
    EXPECT_EQ(json_value(json, "euler_other"), 2) << op;
    // Every point of the result lies on one of the input spheres (diagonal of both: sqrt(17)).
    EXPECT_LT(json_value(json, "hausdorff_other_to_ref"), 0.006) << op << json;
  }
  ASSERT_EQ(run("csg blend " + ma + " " + mb + " -o " + dir + "/blend.off --radius 0.05 --facet-size 0.05 --facet-distance 3e-3").status, 0);
  ASSERT_EQ(run("csg morph " + ma + " " + mb + " -o " + dir + "/morph.off -t 0.5 --facet-size 0.05 --facet-distance 3e-3").status, 0);
  EXPECT_EQ(json_value(compare(both, dir + "/morph.off"), "components_other"), 1);
  EXPECT_EQ(run("csg xor " + ma + " " + mb + " -o " + dir + "/x.off").status, 2);
  EXPECT_EQ(run("csg blend " + ma + " " + mb + " -o " + dir + "/x.off").status, 2);
  expect_clean_failure(run("csg union " + ma + " " + dir + "/missing.vif -o " + dir + "/x.off"), 1, "missing.vif");
  EXPECT_FALSE(exists(dir + "/x.off"));
}

// ---------------------------------------------------------------------------------------------- real mesh

TEST_F(Workflow, SpotFitsMeshesWithBothMeshersAndComparesRight)
{
  const std::string spot = std::string(VARIMP_TEST_MESHES_DIR) + "/spot.obj";
  if(!exists(spot)) GTEST_SKIP() << "the shared test meshes (spot.obj) are not available; procedural shapes cover the rest";
  const std::string model = dir + "/spot.vif";
  ASSERT_EQ(run("fit " + spot + " -o " + model + " --tolerance 5e-3 --threads 2 --quiet").status, 0);
  for(const std::string mesher : {"surface", "mesh3"}) {
    const std::string out = dir + "/spot_" + mesher + ".off";
    const Result r = run("mesh " + model + " -o " + out + " --mesher " + mesher + " --facet-size 0.02");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string json = compare(spot, out);
    EXPECT_EQ(json_value(json, "euler_other"), 2) << mesher << json;  // genus 0, as spot
    EXPECT_EQ(json_value(json, "components_other"), 1) << mesher;
    EXPECT_EQ(json_value(json, "closed_other"), 1) << mesher;
    EXPECT_LT(json_value(json, "hausdorff_ref_to_other"), 0.012) << mesher << json;
    EXPECT_LT(json_value(json, "hausdorff_other_to_ref"), 0.012) << mesher << json;
  }
}

// ---------------------------------------------------------------------------------------------- render

#ifdef VARIMP_TEST_HAVE_PNG
struct Picture
{
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  bool ok = false;
};

Picture read_png(const std::string& path)
{
  Picture p;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if(!png_image_begin_read_from_file(&image, path.c_str())) return p;
  image.format = PNG_FORMAT_RGB;
  p.rgb.resize(PNG_IMAGE_SIZE(image));
  if(!png_image_finish_read(&image, nullptr, p.rgb.data(), 0, nullptr)) return p;
  p.width = int(image.width);
  p.height = int(image.height);
  p.ok = true;
  return p;
}

// The share of pixels that differ from the corner's colour, and the number of distinct greys.
std::pair<double, std::size_t> coverage(const Picture& p)
{
  std::size_t object = 0;
  std::set<int> shades;
  for(std::size_t i = 0; i < p.rgb.size(); i += 3) {
    const int dr = std::abs(int(p.rgb[i]) - int(p.rgb[0])), dg = std::abs(int(p.rgb[i + 1]) - int(p.rgb[1]));
    if(dr + dg > 30) ++object;
    shades.insert(p.rgb[i] + 256 * p.rgb[i + 1]);
  }
  return {double(object) / double(p.rgb.size() / 3), shades.size()};
}

TEST_F(Workflow, RenderDrawsAShadedPictureOfTheRightSize)
{
  const std::string mesh = off("t.off", torus(1.0, 0.35, 48, 24));
  const std::string model = dir + "/t.vif";
  ASSERT_EQ(run("fit " + mesh + " -o " + model + " --tolerance 5e-3 --quiet").status, 0);
  for(const std::string& input : {mesh, model}) {
    const std::string png = dir + "/p.png";
    const Result r = run("render " + input + " -o " + png + " --size 160 120");
    ASSERT_EQ(r.status, 0) << r.err;
    const Picture p = read_png(png);
    ASSERT_TRUE(p.ok) << input;
    EXPECT_EQ(p.width, 160);
    EXPECT_EQ(p.height, 120);
    const auto c = coverage(p);
    EXPECT_GT(c.first, 0.1) << input;   // the torus is there
    EXPECT_LT(c.first, 0.9) << input;   // and the background too
    EXPECT_GT(c.second, 50u) << input;  // shaded, not flat
  }
  EXPECT_EQ(run("render " + mesh + " -o " + dir + "/p.jpg").status, 2);
  EXPECT_EQ(run("render " + mesh + " -o " + dir + "/q.png --size 0 10").status, 2);
  expect_clean_failure(run("render " + file("v9.vif", "VIF 9\n") + " -o " + dir + "/q.png"), 1, "version");
  EXPECT_FALSE(exists(dir + "/q.png"));
}

TEST_F(Workflow, FitMontageShowsTheIterations)
{
  const std::string mesh = off("t.off", torus(1.0, 0.35, 48, 24));
  const std::string png = dir + "/m.png", report = dir + "/r.json";
  const Result r = run("fit " + mesh + " -o " + dir + "/t.vif --tolerance 2e-3 --quiet --report " + report + " --montage " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  const Picture p = read_png(png);
  ASSERT_TRUE(p.ok);
  const std::string json = slurp(report);
  const std::size_t tiles = std::min<std::size_t>(nlohmann::json::parse(json)["iterations"].size(), 6);
  ASSERT_GE(tiles, 1u) << json;
  EXPECT_EQ(p.width, 256 * int(tiles > 4 ? 3 : tiles));  // up to 4 in a row, 5 or 6 in two rows of 3
  EXPECT_EQ(p.height, 256 * (tiles > 4 ? 2 : 1));
  EXPECT_GT(coverage(p).first, 0.05);
  EXPECT_EQ(run("fit " + mesh + " -o " + dir + "/u.vif --montage " + dir + "/m.gif").status, 2);
}
#endif

} // namespace
