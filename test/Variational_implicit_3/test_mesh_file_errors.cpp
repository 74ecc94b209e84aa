// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Hostile mesh files: read_triangle_soup answers each with a documented exception whose message names
// what to fix, never a crash or std::bad_alloc. Inputs the fuzzers found (fuzz/fuzz_mesh.cpp) are
// kept here, byte for byte.
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

std::string write_file(const std::string& name, const std::string& bytes)
{
  const std::string path = ::testing::TempDir() + "varimp_hostile_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The message of the IO_error reading `bytes` as the file `name` raises ("" if none).
std::string io_error(const std::string& name, const std::string& bytes)
{
  try {
    VI::read_triangle_soup<K>(write_file(name, bytes));
  } catch(const VI::IO_error& e) {
    return e.what();
  }
  return "";
}

const char* const tetrahedron_faces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

} // namespace

// CGAL's OFF reader resizes to the header's counts: std::bad_alloc, and (found by fuzz_mesh) an int
// overflow in its halfedge estimate, undefined behaviour, for counts past a billion.
TEST(HostileMeshFiles, OffHeaderCountBeyondTheFileNamesCountAndSize)
{
  const std::string text = "OFF\n4 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string e = io_error("huge_count.off", text);
  EXPECT_NE(e.find("2000000000 faces"), std::string::npos) << e;
  EXPECT_NE(e.find("5 lines (" + std::to_string(text.size()) + " bytes)"), std::string::npos) << e;
  EXPECT_NE(e.find("huge_count.off"), std::string::npos) << e;
  // vertices too, and a count beyond CGAL's int
  EXPECT_NE(io_error("huge_vertices.off", "OFF\n2000000000 1 0\n0 0 0\n").find("2000000000 vertices"), std::string::npos);
  EXPECT_NE(io_error("huge_digits.off", "OFF\n3 99999999999 0\n0 0 0\n").find("99999999999 faces"), std::string::npos);
  // found by fuzz_mesh: CGAL ends the keyword at any byte that is not alphanumeric
  const std::string e2 = io_error("keyword_end.off", std::string("OFF\xdd" "4 2000000000 0\n0 0 0\n1 0 0\n0 1 S0\n"));
  EXPECT_NE(e2.find("2000000000 faces"), std::string::npos) << e2;
  // a negative count in a binary header or after an n-dimensional one: CGAL reads it as a huge size
  EXPECT_NE(io_error("negative.off", "nOFF\n3 -5 1 0\n").find("negative"), std::string::npos);
}

TEST(HostileMeshFiles, BinaryOffHeaderCountBeyondTheFile)
{
  std::string text = "OFF BINARY\n";
  for(unsigned v : {4u, 0x7fffffffu, 0u})  // big-endian vertices, faces, edges
    for(int shift = 24; shift >= 0; shift -= 8) text.push_back(static_cast<char>((v >> shift) & 0xff));
  text += std::string(48, '\0');  // four vertices of three floats
  const std::string e = io_error("huge_count_binary.off", text);
  EXPECT_NE(e.find("2147483647 faces"), std::string::npos) << e;
  EXPECT_NE(e.find("binary"), std::string::npos) << e;
}

TEST(HostileMeshFiles, OffCountsThatFitAreLeftToTheReader)
{
  // comments, blank lines, a colour per vertex: the header check lets these through
  const auto soup = VI::read_triangle_soup<K>(write_file("commented.off",
      "# a tetrahedron\nCOFF\n\n# counts\n4 4 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n0 0 1 1 1 1 1\n" +
      std::string(tetrahedron_faces)));
  EXPECT_EQ(soup.facts.faces, 4u);
}

TEST(HostileMeshFiles, NonFiniteCoordinateInOffNamesTheLine)
{
  for(const char* bad : {"nan", "inf", "-Infinity", "1e999"}) {
    const std::string e = io_error("nan.off", "OFF\n# comment\n4 4 0\n0 0 0\n1 0 0\n\n0 1 0\n0 0 " + std::string(bad) +
                                                  "\n" + tetrahedron_faces);
    EXPECT_NE(e.find("line 8: non-finite coordinate '" + std::string(bad) + "'"), std::string::npos) << e;
  }
}

TEST(HostileMeshFiles, NonFiniteCoordinateInObjNamesTheLine)
{
  for(const char* bad : {"nan", "inf", "1e999"}) {
    const std::string e = io_error("nan.obj", "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 " + std::string(bad) +
                                                  "\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
    EXPECT_NE(e.find("line 4: non-finite coordinate '" + std::string(bad) + "'"), std::string::npos) << e;
  }
}
