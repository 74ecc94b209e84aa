// SPDX-License-Identifier: GPL-3.0-or-later
// A GoogleTest fixture that drives the varimp tool as a user would: a scratch folder per test, the
// command's exit status, stdout and stderr, and input files written from text or procedural shapes.
#ifndef VARIMP_TEST_TOOL_TEST_H
#define VARIMP_TEST_TOOL_TEST_H

#include "shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace varimp_test {

struct Result
{
  int status;
  std::string out, err;
};

inline std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline bool exists(const std::string& path) { return bool(std::ifstream(path)); }

class Tool_test : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir = ::testing::TempDir() + "/varimp_" + ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() +
          "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    ASSERT_EQ(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  }

  Result run(const std::string& args) const
  {
    const std::string out = dir + "/stdout", err = dir + "/stderr";
    const std::string cmd = std::string(VARIMP_TOOL_PATH) + " " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
    const int raw = std::system(cmd.c_str());
    return Result{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  }

  std::string file(const std::string& name, const std::string& content) const
  {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << content;
    return path;
  }

  std::string off(const std::string& name, const Soup& s) const
  {
    std::ostringstream os;
    os.precision(17);
    os << "OFF\n" << s.points.size() << " " << s.triangles.size() << " 0\n";
    for(const auto& p : s.points) os << p.x() << " " << p.y() << " " << p.z() << "\n";
    for(const auto& t : s.triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return file(name, os.str());
  }

  // A failing command: the given status, the mention on stderr (exactly one line for status 1),
  // nothing on stdout.
  static void expect_clean_failure(const Result& r, int status, const std::string& mention)
  {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    if(status == 1) EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }

  std::string dir;
};

} // namespace varimp_test

#endif
