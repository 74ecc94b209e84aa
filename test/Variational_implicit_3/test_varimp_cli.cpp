// SPDX-License-Identifier: GPL-3.0-or-later
// The varimp tool driven as a user would: the contract's commands, their outputs and exit codes,
// and one clear line on stderr for each kind of bad input, with no partial output left behind.
#include "tool_test.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

using namespace varimp_test;

typedef Tool_test Cli;

TEST_F(Cli, InterpolateThenEvalReproducesTheValues)
{
  std::ostringstream rows;
  rows.precision(17);
  rows << "# x y z value\n";
  std::vector<std::array<double, 4>> c;
  for(int i = 0; i < 200; ++i) {
    const double x = std::sin(i * 1.1), y = std::cos(i * 0.7), z = std::sin(i * 0.3 + 1);
    c.push_back({{x, y, z, x * x + y - z}});
    rows << x << " " << y << " " << z << " " << c.back()[3] << "\n";
  }
  const std::string model = dir + "/m.vif";
  const Result r = run("interpolate " + file("c.xyzv", rows.str()) + " -o " + model);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ostringstream q;
  q.precision(17);
  for(const auto& v : c) q << v[0] << " " << v[1] << " " << v[2] << "\n";
  const std::string points = file("q.xyz", q.str());
  const Result e = run("eval " + model + " " + points);
  ASSERT_EQ(e.status, 0) << e.err;
  std::istringstream values(e.out);
  for(const auto& v : c) {
    double f;
    ASSERT_TRUE(values >> f);
    EXPECT_NEAR(f, v[3], 1e-9);
  }
  const Result g = run("eval " + model + " " + points + " --gradient");
  ASSERT_EQ(g.status, 0) << g.err;
  std::istringstream lines(g.out);
  std::string first;
  std::getline(lines, first);
  std::istringstream fields(first);
  double f0, gx, gy, gz;
  ASSERT_TRUE(fields >> f0 >> gx >> gy >> gz);
  EXPECT_NEAR(f0, c[0][3], 1e-9);
}

TEST_F(Cli, UsageErrorsExitTwo)
{
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("interpolate a.xyzv").status, 2);  // no -o
  EXPECT_EQ(run("fit x.off -o m.vif --tolerance abc").status, 2);
  EXPECT_EQ(run("fit x.off -o m.vif --no-such-flag").status, 2);
}

TEST_F(Cli, EveryCommandAnswersHelpWithItsOwnUsage)
{
  for(const char* command : {"fit", "mesh", "eval", "interpolate", "compare", "csg", "sign", "render"}) {
    for(const char* flag : {" --help", " -h", " x.off --help"}) {
      const Result r = run(std::string(command) + flag);
      EXPECT_EQ(r.status, 0) << command << flag << "\n" << r.err;
      EXPECT_EQ(r.out.rfind("usage:\n  varimp " + std::string(command) + " ", 0), 0u) << command << flag << "\n" << r.out;
      EXPECT_TRUE(r.err.empty()) << command << flag << "\n" << r.err;
    }
  }
}

TEST_F(Cli, BadPointFilesNameTheLineAndLeaveNoOutput)
{
  const std::string model = dir + "/m.vif";
  expect_clean_failure(run("interpolate " + dir + "/missing.xyzv -o " + model), 1, "cannot open");
  expect_clean_failure(run("interpolate " + file("bad.xyzv", "0 0 0 1\n1 0 0 oops\n") + " -o " + model), 1, "bad.xyzv:2");
  expect_clean_failure(run("interpolate " + file("short.xyzv", "0 0 0 1\n1 0 0\n") + " -o " + model), 1, "short.xyzv:2");
  expect_clean_failure(run("interpolate " + file("nan.xyzv", "0 0 0 nan\n") + " -o " + model), 1, "nan.xyzv:1");
  expect_clean_failure(run("interpolate " + file("few.xyzv", "0 0 0 1\n1 0 0 1\n0 1 0 1\n") + " -o " + model), 1, "at least 4");
  expect_clean_failure(run("interpolate " + file("flat.xyzv", "0 0 0 1\n1 0 0 1\n0 1 0 1\n1 1 0 2\n") + " -o " + model), 1, "coplanar");
  expect_clean_failure(run("interpolate " + file("dup.xyzv", "0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 2\n0 0 0 3\n") + " -o " + model), 1, "twice");
  EXPECT_FALSE(exists(model));
  expect_clean_failure(run("eval " + file("v2.vif", "VIF 2\n") + " " + file("p.xyz", "0 0 0\n")), 1, "version");
}

TEST_F(Cli, FitWritesModelReportAndClosedMesh)
{
  const std::string mesh = off("torus.off", torus(1.0, 0.35, 48, 24));
  const std::string model = dir + "/t.vif", report = dir + "/t.json", surface = dir + "/t.off";
  const Result r = run("fit " + mesh + " -o " + model + " --tolerance 3e-3 --report " + report + " --mesh " + surface +
                       " --require-convergence --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = slurp(report);
  const nlohmann::json j = nlohmann::json::parse(json);  // throws (and fails the test) unless valid JSON
  for(const char* key : {"vertices", "faces", "closed", "components", "diagonal"}) EXPECT_TRUE(j["input"].contains(key)) << key;
  for(const char* key : {"iterations", "centers", "max_error", "mean_error", "sign_errors"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["stop_reason"], "converged");
  for(const char* key : {"oracle", "solve", "evaluate", "mesh", "total"}) EXPECT_TRUE(j["seconds"][key].is_number()) << key;
  // The torus's topology, kept by the checked mesh of the last iteration.
  EXPECT_EQ(j["topology"], nlohmann::json::parse(R"({"input_euler": 0, "input_components": 1, "input_holes": 0, "union_euler": null,
                                                      "union_components": null, "result_euler": 0, "result_components": 1,
                                                      "kept": true, "places": []})"));
  EXPECT_EQ(j["iterations"].back()["mesh_checked"], true);
  EXPECT_EQ(j["iterations"].back()["topology_kept"], true);
  // The keys come in the order the report writes them, the input's facts first.
  EXPECT_EQ(json.find("\"input\""), json.find('"'));
  const std::string off_text = slurp(surface);
  EXPECT_EQ(off_text.rfind("OFF", 0), 0u);
  // The written mesh's vertices were measured against the input: the checked mesh of a converged
  // fit lies within the tolerance (and not at 0: it is a mesh of f, not of the input).
  const double distance = j["mesh"]["max_distance"];
  EXPECT_GT(distance, 0);
  EXPECT_LE(distance, 3e-3);
  EXPECT_EQ(j["mesh"]["checked_mesh"], true);
  EXPECT_NE(r.err.find("every vertex within"), std::string::npos) << r.err;
  // Its topology as the report states it, and as the file gives it (V - E + F over its triangles).
  std::istringstream off(off_text);
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  off >> header >> nv >> nf >> ne;
  for(std::size_t i = 0; i < nv; ++i) off >> header >> header >> header;
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for(std::size_t i = 0; i < nf; ++i) {
    std::size_t k = 0, a = 0, b = 0, c = 0;
    off >> k >> a >> b >> c;
    ASSERT_EQ(k, 3u);
    for(const auto& [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) edges.insert({(std::min)(u, v), (std::max)(u, v)});
  }
  EXPECT_EQ(j["mesh"]["euler"], long(nv) - long(edges.size()) + long(nf));
  EXPECT_EQ(j["mesh"]["euler"], 0);  // a torus
  EXPECT_EQ(j["mesh"]["components"], 1);
  EXPECT_NE(r.err.find("Euler characteristic 0, 1 component,"), std::string::npos) << r.err;
  // ... and the input was measured against it: within 1.25 tolerances (the mesh lies up to its facet
  // distance, a quarter tolerance, from the zero set).
  const double input_to_mesh = j["input_to_mesh"];
  EXPECT_GT(input_to_mesh, 0);
  EXPECT_LE(input_to_mesh, 1.25 * 3e-3);
  EXPECT_NE(r.err.find("the input's samples and vertices within"), std::string::npos) << r.err;
  // The model evaluates: inside the tube negative, in the hole positive.
  const Result e = run("eval " + model + " " + file("q.xyz", "1 0 0\n0 0 0\n"));
  ASSERT_EQ(e.status, 0) << e.err;
  std::istringstream v(e.out);
  double a, b;
  ASSERT_TRUE(v >> a >> b);
  EXPECT_LT(a, 0);
  EXPECT_GT(b, 0);
  // Re-meshing the saved model works too.
  const Result m = run("mesh " + model + " -o " + dir + "/again.obj --facet-distance 1e-3");
  EXPECT_EQ(m.status, 0) << m.err;
  EXPECT_TRUE(exists(dir + "/again.obj"));
}

TEST_F(Cli, UnreachableToleranceIsReportedAndOnlyFailsWhenRequired)
{
  const std::string mesh = off("torus.off", torus(1.0, 0.2, 48, 16));
  const std::string model = dir + "/t.vif", report = dir + "/t.json";
  const std::string args = "fit " + mesh + " -o " + model + " --tolerance 1e-4 --max-centers 150 --report " + report;
  const Result lenient = run(args);
  EXPECT_EQ(lenient.status, 0) << lenient.err;
  EXPECT_NE(slurp(report).find("\"stop_reason\": \"max_centers\""), std::string::npos);
  const Result strict = run(args + " --require-convergence");
  EXPECT_EQ(strict.status, 3) << strict.err;
  EXPECT_TRUE(exists(model));  // the best model reached is still written
}

// sign keeps its three columns on stdout; how the parts were oriented goes to stderr. The cavity of a
// hollow ball is outside by default and filled with --orientation per-component.
TEST_F(Cli, SignKeepsCavitiesAndTellsWhyOnStderr)
{
  const std::string mesh = off("hollow.off", merged(sphere(1.0, 16), reversed(sphere(0.7, 12))));
  const std::string points = file("q.xyz", "0 0 0\n0.85 0 0\n2 0 0\n");
  auto inside_flags = [](const std::string& out) {
    std::istringstream in(out);
    std::string flags;
    double w, d;
    int inside;
    while(in >> w >> inside >> d) flags += char('0' + inside);
    return flags;
  };
  const Result r = run("sign " + mesh + " " + points);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(inside_flags(r.out), "010");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3);
  EXPECT_NE(r.err.find("closed shell 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cavity"), std::string::npos) << r.err;
  const Result per = run("sign " + mesh + " " + points + " --orientation per-component");
  ASSERT_EQ(per.status, 0) << per.err;
  EXPECT_EQ(inside_flags(per.out), "110");
  EXPECT_NE(per.err.find("turned"), std::string::npos) << per.err;
  expect_clean_failure(run("sign " + mesh + " " + points + " --orientation sideways"), 2, "--orientation");
}

TEST_F(Cli, FitReportsHowThePartsWereOriented)
{
  const std::string mesh = off("hollow.off", merged(sphere(1.0, 16), reversed(sphere(0.7, 12))));
  const std::string model = dir + "/h.vif", report = dir + "/h.json";
  const Result r = run("fit " + mesh + " -o " + model + " --tolerance 1e-2 --no-mesh-check --max-iterations 2 --report " + report);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("orientation with cavities (1 cavity)"), std::string::npos) << r.err;
  const std::string json = slurp(report);
  for(const char* key : {"\"orientation\": \"with cavities\"", "\"cavities\": 1", "\"orientation_handling\": \"nesting\"",
                         "\"parts\": [", "\"depth\": 1", "\"warnings\": []"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  const Result per = run("fit " + mesh + " -o " + model + " --tolerance 1e-2 --no-mesh-check --max-iterations 2 --orientation per-component --report " + report);
  ASSERT_EQ(per.status, 0) << per.err;
  EXPECT_NE(per.err.find("warning: closed shell 1"), std::string::npos) << per.err;
  EXPECT_NE(slurp(report).find("\"orientation_handling\": \"per-component\""), std::string::npos);
}

TEST_F(Cli, BadMeshesGetOneLineAndNoOutput)
{
  const std::string model = dir + "/m.vif";
  expect_clean_failure(run("fit " + dir + "/missing.off -o " + model), 1, "missing.off");
  expect_clean_failure(run("fit " + file("empty.off", "") + " -o " + model), 1, "empty");
  expect_clean_failure(run("fit " + file("flat.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n") + " -o " + model), 1, "flat");
  expect_clean_failure(run("fit " + file("nan.off", "OFF\n4 1 0\n0 0 0\n1 0 nan\n0 1 0\n0 0 1\n3 0 1 2\n") + " -o " + model), 1, "");
  expect_clean_failure(run("fit " + file("garbage.off", "this is not a mesh\n") + " -o " + model), 1, "garbage.off");
  EXPECT_FALSE(exists(model));
}

namespace {

// A top-level number of a report, NaN if absent or null.
double json_value(const std::string& json, const std::string& key)
{
  const nlohmann::json j = nlohmann::json::parse(json);
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// The value after `keyword ` on its own line of a .vif model.
double vif_value(const std::string& vif, const std::string& keyword)
{
  const std::size_t at = vif.find("\n" + keyword + " ");
  return at == std::string::npos ? std::nan("") : std::stod(vif.substr(at + keyword.size() + 2));
}

} // namespace

// A fit of minutes must not end in "cannot write": every output is checked first, and refused
// with one line before anything else happens (no oracle summary, no model, no report, no leftovers).
TEST_F(Cli, UnwritableOutputsAreRefusedBeforeAnyWork)
{
  const std::string mesh = off("torus.off", torus(1.0, 0.35, 32, 16));
  const std::string model = dir + "/t.vif", missing = dir + "/no/such/folder";
  const std::string fit = "fit " + mesh + " --tolerance 1e-2 ";
  const std::pair<std::string, std::string> cases[] = {
      {"-o " + missing + "/t.vif", missing + "/t.vif"},
      {"-o " + dir, dir},  // a folder
      {"-o " + model + " --report " + missing + "/t.json", missing + "/t.json"},
      {"-o " + model + " --mesh " + missing + "/t.off", missing + "/t.off"},
      {"-o " + model + " --montage " + missing + "/t.png", missing + "/t.png"},
      {"-o " + model + " --report " + mesh + "/t.json", mesh},  // a file where a folder should be
  };
  for(const auto& [args, named] : cases) {
    SCOPED_TRACE(args);
    expect_clean_failure(run(fit + args), 1, named);
    EXPECT_FALSE(exists(model));
  }
  // Nothing left in the folder but the input and the captured output.
  std::set<std::string> left;
  for(const auto& e : std::filesystem::directory_iterator(dir)) left.insert(e.path().filename().string());
  EXPECT_EQ(left, (std::set<std::string>{"stderr", "stdout", "torus.off"}));
  // A mesh's format comes from its extension: an unknown one is a usage error, caught as early.
  const Result bad_ext = run(fit + "-o " + model + " --mesh " + dir + "/t.mesh");
  EXPECT_EQ(bad_ext.status, 2) << bad_ext.err;
  EXPECT_NE(bad_ext.err.find("use .off, .obj, .ply or .stl"), std::string::npos) << bad_ext.err;
  EXPECT_FALSE(exists(model));
}

// Two unit spheres 1e5 apart: each is below the tolerance (1e-3 of the diagonal is 100), so the fit
// encloses nothing. That is an exit code of its own with a message that says what to try, the
// report written and saying so ("max_error": null, not a small number), and no mesh.
TEST_F(Cli, ResultThatEnclosesNothingExitsFourWithItsReport)
{
  Soup s = sphere(1.0, 12);
  const Soup far = sphere(1.0, 12, Kernel::Point_3(1e5, 0, 0));
  const std::size_t n = s.points.size();
  s.points.insert(s.points.end(), far.points.begin(), far.points.end());
  for(const auto& t : far.triangles) s.triangles.push_back({{t[0] + n, t[1] + n, t[2] + n}});
  const std::string mesh = off("two.off", s), report = dir + "/r.json", surface = dir + "/s.off";
  const Result r = run("fit " + mesh + " -o " + dir + "/m.vif --report " + report + " --mesh " + surface);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("encloses no volume"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--tolerance"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("max error"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(surface));
  const std::string json = slurp(report);
  EXPECT_NE(json.find("\"outcome\": \"empty\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"encloses_volume\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"max_error\": null"), std::string::npos) << json;
}

namespace {

// Runs `varimp args` in the background, sends it `signal` after `seconds` (`times` times, `apart`
// seconds apart), and returns its status.
int run_and_signal(const std::string& dir, const std::string& args, double seconds, const char* signal,
                   int times = 1, double apart = 0)
{
  const std::string status = dir + "/status";
  std::string kills;
  for(int k = 0; k < times; ++k)
    kills += (k > 0 && apart > 0 ? "sleep " + std::to_string(apart) + "; " : std::string()) + "kill -" + signal + " $pid; ";
  const std::string script = std::string(VARIMP_TOOL_PATH) + " " + args + " >'" + dir + "/stdout' 2>'" + dir +
                             "/stderr' </dev/null & pid=$!; sleep " + std::to_string(seconds) + "; " + kills +
                             "wait $pid; echo $? >'" + status + "'";
  if(std::system(script.c_str()) != 0) return -1;  // std::system runs it with sh
  return std::stoi(slurp(status));
}

} // namespace

// SIGINT (or SIGTERM) stops a fit within seconds: the best function so far is written with its
// report (outcome "interrupted", figures of the function written) and exit 130 (143); a fit
// interrupted before its first iteration writes only its report, saying so. One request delivered
// twice at once, as `timeout` delivers it (to the process, then to its group), is one request: the
// copy used to end the process before it wrote anything (in a third to a half of the runs, at once
// or 20 ms apart: benchmark/README.md).
TEST_F(Cli, SignalsStopTheFitAndKeepTheBestFunction)
{
  const std::string mesh = off("torus.off", torus(1.0, 0.2, 96, 32));
  const std::string model = dir + "/t.vif", report = dir + "/t.json";
  // At 2e-5 the fit runs for minutes; its first iterations take a fraction of a second.
  const std::string args = "fit " + mesh + " -o " + model + " --report " + report + " --tolerance 2e-5";
  struct Case
  {
    const char* signal;
    int code, times;
    double apart;
  };
  for(const Case& c : {Case{"INT", 130, 1, 0}, Case{"TERM", 143, 1, 0}, Case{"TERM", 143, 2, 0}, Case{"TERM", 143, 2, 0.02}}) {
    SCOPED_TRACE(std::string(c.signal) + " x" + std::to_string(c.times) + " " + std::to_string(c.apart) + " s apart");
    std::remove(model.c_str());
    std::remove(report.c_str());
    EXPECT_EQ(run_and_signal(dir, args, 4, c.signal, c.times, c.apart), c.code) << slurp(dir + "/stderr");
    const std::string json = slurp(report), vif = slurp(model);
    EXPECT_NE(json.find("\"outcome\": \"interrupted\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"stop_reason\": \"interrupted\""), std::string::npos) << json;
    ASSERT_FALSE(vif.empty());
    EXPECT_EQ(json_value(json, "centers"), vif_value(vif, "centers"));
    EXPECT_DOUBLE_EQ(json_value(json, "max_error"), vif_value(vif, "tolerance"));
    EXPECT_GT(json_value(json, "max_error"), 0);
    EXPECT_NE(slurp(dir + "/stderr").find("interrupted"), std::string::npos);
  }
  // A large input: the signal arrives while the mesh is read or its oracle built, before any
  // iteration (and after the handlers are in place: a background job of sh ignores SIGINT until then).
  const std::string big = off("big.off", torus(1.0, 0.2, 800, 400));
  std::remove(model.c_str());
  std::remove(report.c_str());
  EXPECT_EQ(run_and_signal(dir, "fit " + big + " -o " + model + " --report " + report, 1.5, "INT"), 130)
      << slurp(dir + "/stderr");
  EXPECT_FALSE(exists(model));
  const std::string json = slurp(report);
  EXPECT_NE(json.find("\"outcome\": \"interrupted\""), std::string::npos) << json;
  EXPECT_EQ(nlohmann::json::parse(json)["iterations"], nlohmann::json::array()) << json;
  EXPECT_NE(slurp(dir + "/stderr").find("before the first iteration"), std::string::npos) << slurp(dir + "/stderr");
}
