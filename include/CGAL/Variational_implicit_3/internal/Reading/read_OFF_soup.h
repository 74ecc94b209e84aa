// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading the vertices and faces of an ASCII OFF file into a polygon soup. The package reads ASCII
// OFF itself because CGAL 5.5's scanner trusts the file: a COFF vertex line with fewer entries than
// its colour needs is read past the end of an empty vector (undefined behaviour, found by fuzzing), and
// out-of-range colour values are cast to unsigned char (undefined behaviour). Colours, normals and
// texture coordinates are not needed here: they are skipped, and every error names its line.
// Binary OFF stays with CGAL's reader (after check_OFF_counts(), mesh_file_checks.h).
//
// Grammar (as CGAL's): the header of mesh_file_checks.h (comments, [ST][C][N][4][n]OFF, counts), then
// one line a vertex (x y z, or x y z w with the '4' prefix, then anything), then one line a face
// (n i1 .. in, then anything, such as a colour); blank lines and '#' comments anywhere.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_READ_OFF_SOUP_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_READ_OFF_SOUP_H

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Reading/mesh_file_checks.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Reads the ASCII OFF file `filename` into `points` and `polygons`; returns false, reading nothing,
/// if it is not an ASCII OFF file (binary, or a header CGAL's reader would refuse: that reader then
/// says so). Call check_OFF_counts() first.
/// \throws IO_error naming the line that is wrong, or the end of a truncated file.
inline bool read_ASCII_OFF_soup(const std::string& filename, std::vector<std::array<double, 3>>& points,
                                std::vector<std::vector<std::size_t>>& polygons)
{
  std::ifstream in(filename, std::ios::binary);
  Off_header_counts h;
  if(!read_OFF_header_counts(in, h) || h.binary) return false;
  if(!h.off) throw IO_error("mesh file '" + filename + "': a SKEL file (points and polylines), not a mesh");
  if(h.dimension != 3)
    throw IO_error("mesh file '" + filename + "': an OFF file of dimension " + std::to_string(h.dimension) +
                   " (only 3 is read)");
  const std::size_t coordinates = h.homogeneous ? 4 : 3;
  auto fail = [&](std::size_t line, const std::string& what) -> void {
    throw IO_error("mesh file '" + filename + "': line " + std::to_string(line) + ": " + what);
  };
  // the line the counts end on; the rest of it is read (and ignored) as the first getline
  std::size_t number = 1;
  {
    std::ifstream again(filename, std::ios::binary);
    for(std::uintmax_t i = 0; i < h.end; ++i) number += again.get() == '\n' ? 1 : 0;
  }
  std::string line;
  std::getline(in, line);
  // The next line with content (comments removed), split in fields; false at the end of the file.
  std::vector<std::string> fields;
  auto next = [&]() {
    while(std::getline(in, line)) {
      ++number;
      std::istringstream s(line.substr(0, line.find('#')));
      fields.clear();
      for(std::string f; s >> f;) fields.push_back(f);
      if(!fields.empty()) return true;
    }
    return false;
  };
  for(long long v = 0; v < h.vertices; ++v) {
    if(!next())
      fail(number, "the file ends after " + std::to_string(v) + " of the " + std::to_string(h.vertices) +
                   " vertices the header announces (truncated?)");
    if(fields.size() < coordinates)
      fail(number, "vertex " + std::to_string(v) + ": expected " + std::to_string(coordinates) + " coordinates, found " +
                   std::to_string(fields.size()));
    double c[4] = {0, 0, 0, 1};
    for(std::size_t k = 0; k < coordinates; ++k) {
      char* end = nullptr;
      c[k] = std::strtod(fields[k].c_str(), &end);
      if(end == fields[k].c_str() || *end != '\0') fail(number, "'" + fields[k] + "' is not a number");
      if(!std::isfinite(c[k])) fail(number, "non-finite coordinate '" + fields[k] + "'");
    }
    if(h.homogeneous) {
      if(c[3] == 0) fail(number, "a homogeneous coordinate w = 0 (a point at infinity)");
      for(int k = 0; k < 3; ++k) c[k] /= c[3];
    }
    points.push_back({{c[0], c[1], c[2]}});
  }
  for(long long f = 0; f < h.faces; ++f) {
    if(!next())
      fail(number, "the file ends after " + std::to_string(f) + " of the " + std::to_string(h.faces) +
                   " faces the header announces (truncated?)");
    auto index = [&](const std::string& s) {
      std::size_t i = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), i);
      if(r.ec != std::errc() || r.ptr != s.data() + s.size()) fail(number, "'" + s + "' is not a vertex index");
      return i;
    };
    const std::size_t n = index(fields[0]);
    if(fields.size() - 1 < n)
      fail(number, "face " + std::to_string(f) + ": " + std::to_string(n) + " vertices announced, " +
                   std::to_string(fields.size() - 1) + " on the line");
    polygons.emplace_back();
    for(std::size_t k = 1; k <= n; ++k) polygons.back().push_back(index(fields[k]));
  }
  return true;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_READ_OFF_SOUP_H
