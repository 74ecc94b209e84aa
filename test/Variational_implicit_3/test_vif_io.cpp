// SPDX-License-Identifier: GPL-3.0-or-later
// The .vif format: exact round trip, and one clear error (with the line) for each kind of bad file.
#include "interpolant_test_data.h"

#include <CGAL/Variational_implicit_3/IO.h>

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

using namespace varimp_test;
namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Variational_implicit_function_3<K> Function;

namespace {

std::string to_vif(const VI::Cubic_rbf_model& m)
{
  std::ostringstream os;
  VI::write_VIF(os, m);
  return os.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

std::string read_error(const std::string& text)
{
  std::istringstream is(text);
  try {
    VI::read_VIF(is, "model.vif");
  } catch(const VI::IO_error& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(VifIO, RoundTripIsBitExact)
{
  const Constraints c = sphere_signed_distance(200, 1.234567, 0.01, {{1e3 / 3, -2.0 / 7, 5e-3}});
  const Function f(c.points, c.values);
  const std::string text = to_vif(f.model());
  std::istringstream is(text);
  const Function g(VI::read_VIF(is, "memory"));
  const auto& a = f.model();
  const auto& b = g.model();
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(same_bits(a.cx[i], b.cx[i]) && same_bits(a.cy[i], b.cy[i]) && same_bits(a.cz[i], b.cz[i]) &&
                same_bits(a.weights[i], b.weights[i])) << i;
  }
  for(int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(a.polynomial[k], b.polynomial[k]));
  for(int k = 0; k < 3; ++k) EXPECT_TRUE(same_bits(a.origin[k], b.origin[k]));
  EXPECT_TRUE(same_bits(a.scale, b.scale));
  EXPECT_EQ(a.inner_points, b.inner_points);
  // Hence the same function, bit for bit.
  for(const auto& p : c.points) ASSERT_TRUE(same_bits(f(p), g(p)));
  EXPECT_EQ(to_vif(b), text);
}

TEST(VifIO, FileRoundTrip)
{
  const Constraints c = smooth_function_samples(100, 2.0, {{0, 0, 0}});
  const Function f(c.points, c.values);
  const std::string path = ::testing::TempDir() + "/roundtrip.vif";
  VI::write_VIF(path, f);
  const Function g = VI::read_VIF(path);
  EXPECT_EQ(to_vif(g.model()), to_vif(f.model()));
  EXPECT_THROW(VI::read_VIF(path + ".missing"), VI::IO_error);
}

class VifBadInput : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const Constraints c = smooth_function_samples(10, 1.0, {{0, 0, 0}});
    text = to_vif(Function(c.points, c.values).model());
  }
  std::string replace_line(int line, const std::string& with) const
  {
    std::istringstream is(text);
    std::ostringstream os;
    std::string l;
    for(int i = 1; std::getline(is, l); ++i) os << (i == line ? with : l) << '\n';
    return os.str();
  }
  std::string text;
};

TEST_F(VifBadInput, UnknownVersion)
{
  const std::string e = read_error(replace_line(1, "VIF 2"));
  EXPECT_NE(e.find("model.vif:1"), std::string::npos) << e;
  EXPECT_NE(e.find("version"), std::string::npos) << e;
}

TEST_F(VifBadInput, NotAModel)
{
  EXPECT_NE(read_error("OFF\n3 1 0\n").find("not a .vif model"), std::string::npos);
  EXPECT_NE(read_error("").find("ends"), std::string::npos);
}

TEST_F(VifBadInput, Truncated)
{
  const std::string cut = text.substr(0, text.size() - 40);
  const std::string e = read_error(cut.substr(0, cut.find_last_of('\n') + 1));
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(VifBadInput, MalformedNumberNamesTheLine)
{
  const std::string e = read_error(replace_line(12, "0.1 0.2 zero 0.4"));
  EXPECT_NE(e.find("model.vif:12"), std::string::npos) << e;
  EXPECT_NE(e.find("'zero'"), std::string::npos) << e;
}

TEST_F(VifBadInput, NonFiniteNumber)
{
  const std::string e = read_error(replace_line(3, "scale inf"));
  EXPECT_NE(e.find("model.vif:3"), std::string::npos) << e;
  EXPECT_NE(read_error(replace_line(12, "0.1 0.2 nan 0.4")).find("finite"), std::string::npos);
}

TEST_F(VifBadInput, WrongFieldCountOrKeyword)
{
  EXPECT_NE(read_error(replace_line(4, "polynomial 1 2 3")).find("model.vif:4"), std::string::npos);
  EXPECT_NE(read_error(replace_line(2, "centre 1 2 3")).find("'origin'"), std::string::npos);
  EXPECT_NE(read_error(replace_line(12, "0.1 0.2 0.3")).find("model.vif:12"), std::string::npos);
}

TEST_F(VifBadInput, TrailingContent)
{
  EXPECT_NE(read_error(text + "1 2 3 4\n").find("unexpected content"), std::string::npos);
}

// Found by fuzz_model: the centre count was reserved as given, so a count no file could hold threw
// std::bad_alloc / std::length_error (an undocumented exception) instead of the truncation error.
TEST_F(VifBadInput, CountBeyondTheFileIsTruncationNotBadAlloc)
{
  const std::size_t at = text.find("\ncenters ") + 1, end = text.find('\n', at);
  ASSERT_NE(at, std::string::npos + 1);
  for(const char* count : {"centers 18446744073709551615", "centers 2000000000000"}) {
    std::string e;
    EXPECT_NO_THROW(e = read_error(text.substr(0, at) + count + text.substr(end))) << count;
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  }
}
