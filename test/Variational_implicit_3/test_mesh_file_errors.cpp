// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Hostile mesh files: read_triangle_soup answers each with a documented exception whose message names
// what to fix, never a crash or std::bad_alloc. Inputs the fuzzers found (fuzz/fuzz_mesh.cpp) are
// kept here, byte for byte.
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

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

// A binary PLY tetrahedron: vertices as doubles, faces as a uchar-sized list of `index_type`, with
// the bytes in the given order; `extra_header` goes before end_header.
std::string binary_ply_tetrahedron(bool big_endian, const std::string& extra_header = "",
                                   std::uint32_t first_list_size = 3)
{
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                  "element face 4\nproperty list uint int vertex_indices\n" + extra_header + "end_header\n";
  auto put = [&](const void* p, std::size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    const std::uint16_t probe = 1;
    const bool swap = big_endian == (*reinterpret_cast<const unsigned char*>(&probe) == 1);
    for(std::size_t k = 0; k < n; ++k) s.push_back(static_cast<char>(b[swap ? n - 1 - k : k]));
  };
  const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for(const auto& p : v)
    for(double c : p) put(&c, 8);
  const std::int32_t f[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for(int i = 0; i < 4; ++i) {
    const std::uint32_t n = i == 0 ? first_list_size : 3;
    put(&n, 4);
    for(std::int32_t k : f[i]) put(&k, 4);
  }
  return s;
}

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

TEST(HostileMeshFiles, OffWithCommentsColoursAndHomogeneousCoordinatesReads)
{
  // comments, blank lines, a colour per vertex and per face
  const auto soup = VI::read_triangle_soup<K>(write_file("commented.off",
      "# a tetrahedron\nCOFF\n\n# counts\n4 4 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n0 0 1 1 1 1 1\n"
      "3 0 2 1 255 0 0\n3 0 1 3\n3 1 2 3 0 0 255\n3 0 3 2\n"));
  EXPECT_EQ(soup.facts.faces, 4u);
  EXPECT_EQ(soup.facts.orientation, VI::Mesh_orientation::outward);
  // x y z w: the tetrahedron at half size
  const auto half = VI::read_triangle_soup<K>(
      write_file("homogeneous.off", "4OFF\n4 4 0\n0 0 0 2\n1 0 0 2\n0 1 0 2\n0 0 1 2\n" + std::string(tetrahedron_faces)));
  EXPECT_NEAR(half.facts.signed_volume, 1.0 / 48, 1e-15);
}

// ASCII OFF is read by the package (internal/Reading/read_OFF_soup.h). Found by fuzz_mesh: a COFF vertex line
// with fewer entries than its colour made CGAL's scanner index an empty vector (undefined behaviour).
// The fuzzer's input, byte for byte.
TEST(HostileMeshFiles, OffColourLineTooShort)
{
  const std::string e = io_error("short_colour.off",
      "COFF\n3 1 0\nFF\n3 1 0\n0 0 0 1 0 1\n0 1 0 0 0 1 1\0323 0 1 2 20 0 0 1 0 1\n0 1 0 0 0 1 1\0323 0 1 2 255 0 0\n");
  EXPECT_NE(e.find("line 3: vertex 0: expected 3 coordinates, found 1"), std::string::npos) << e;
  // found by fuzz_mesh: counts that end the file ("010" without a newline) skipped every check
  const std::string end = io_error("counts_at_end.off", "COFF\n3 1 010");
  EXPECT_NE(end.find("3 vertices and 1 faces, but the file has 2 lines (12 bytes)"), std::string::npos) << end;
  EXPECT_NE(io_error("skel.off", "SKEL\n2 1\n0 0 0\n1 1 1\n2 0 1\n").find("SKEL"), std::string::npos);
  EXPECT_NE(io_error("short.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n# no faces\n").find("line 7: the file ends after 0 of the 1 faces"),
            std::string::npos);
  EXPECT_NE(io_error("face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n").find("line 6: face 0: 4 vertices announced, 3"),
            std::string::npos);
  EXPECT_NE(io_error("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n").find("line 6: '-1' is not a vertex index"),
            std::string::npos);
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

// PLY is read by the package (internal/Reading/read_PLY_soup.h): CGAL 5.5's reader trusts the file.
TEST(HostileMeshFiles, PlyReadsAsciiAndBothBinaryByteOrders)
{
  const std::string ascii = "ply\nformat ascii 1.0\ncomment a tetrahedron\nelement vertex 4\nproperty float x\n"
                            "property float y\nproperty float z\nproperty uchar red\nelement face 4\n"
                            "property list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n" +
                            std::string(tetrahedron_faces);
  for(const std::string& text : {ascii, binary_ply_tetrahedron(false), binary_ply_tetrahedron(true)}) {
    const auto soup = VI::read_triangle_soup<K>(write_file("tetrahedron.ply", text));
    EXPECT_EQ(soup.facts.faces, 4u);
    EXPECT_TRUE(soup.facts.closed);
    EXPECT_EQ(soup.facts.orientation, VI::Mesh_orientation::outward);
    EXPECT_NEAR(soup.facts.signed_volume, 1.0 / 6, 1e-12);
  }
}

// Found by fuzz_mesh: a property line before any element line made CGAL's reader call back() on an
// empty vector (undefined behaviour). The fuzzer's input, byte for byte.
TEST(HostileMeshFiles, PlyPropertyBeforeAnyElement)
{
  const char bytes[] =
      "ply\n"
      "format binary_little_endian 1.0\n"
      "eleme etvnrtex 4\n"
      "property double x\n"
      "property\240double y\n"
      "property double z\n"
      "element face 4\n"
      "property list uchar int vertex_indices\n"
      "end_he\000\000\003\000\000\000\000\001\000\000\000\003\000\000\000\003\001\000\000\000\000\000"
      "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
      "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\002\000\000\000\003"
      "\000\000\000\003\000\000\000\000\003\000\000\000\002\000\000\000";
  const std::string e = io_error("property_first.ply", std::string(bytes, sizeof bytes - 1));
  EXPECT_NE(e.find("line 4: a property before any element"), std::string::npos) << e;
}

TEST(HostileMeshFiles, PlyCountsAndListSizesAreBoundedByTheFile)
{
  // an element without properties is skipped whatever its count (CGAL looped over 2^64 - 1 items)
  const auto soup = VI::read_triangle_soup<K>(
      write_file("empty_element.ply", binary_ply_tetrahedron(false, "element nothing 18446744073709551615\n")));
  EXPECT_EQ(soup.facts.faces, 4u);
  // a list size beyond the file (CGAL resized to it first: 16 GB)
  std::string e = io_error("huge_list.ply", binary_ply_tetrahedron(false, "", 0xffffffffu));
  EXPECT_NE(e.find("element 'face' item 0 of 4: a list of 4294967295 entries"), std::string::npos) << e;
  // an element count beyond the file: the truncation names the item
  std::string text = binary_ply_tetrahedron(true);
  text.replace(text.find("element face 4"), 14, "element face 2000000000");
  e = io_error("huge_count.ply", text);
  EXPECT_NE(e.find("element 'face' item 4 of 2000000000: the file ends here"), std::string::npos) << e;
  // a list whose size is a float: undefined behaviour in CGAL's cast of it to a size
  text = binary_ply_tetrahedron(false);
  text.replace(text.find("list uint int"), 13, "list float int");
  e = io_error("float_size.ply", text);
  EXPECT_NE(e.find("line 8: the size type of a list must be an integer type, not 'float'"), std::string::npos) << e;
  EXPECT_NE(io_error("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n").find("end_header"), std::string::npos);
  EXPECT_NE(io_error("negative.ply", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n").find("line 3"),
            std::string::npos);
}

// Found by fuzz_mesh: a binary PLY vertex at x = -4.5e279 made the oracle's winding numbers NaN (the
// products of lengths overflow). Coordinates beyond 1e30 in magnitude are refused by the cleaning.
TEST(HostileMeshFiles, CoordinatesTooLargeForTheOracle)
{
  try {
    VI::read_triangle_soup<K>(write_file("huge.off", "OFF\n4 4 0\n-4.538015467766672e+279 0 0\n0 0 1\n0 1 0\n1 0 0\n" +
                                                         std::string(tetrahedron_faces)));
    ADD_FAILURE() << "no exception";
  } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 0 has a coordinate of magnitude 4.53802e+279"), std::string::npos) << e.what();
  }
  // just within the bound: read
  EXPECT_EQ(VI::read_triangle_soup<K>(write_file("large.off", "OFF\n4 4 0\n0 0 0\n1e30 0 0\n0 1e30 0\n0 0 1e30\n" +
                                                                  std::string(tetrahedron_faces))).facts.faces, 4u);
}
