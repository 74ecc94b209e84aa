// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The reading part (internal/Reading/): the package's own ASCII OFF and PLY readers
// (read_OFF_soup.h, read_PLY_soup.h) and the checks around CGAL's (this header), behind
// read_triangle_soup.h. It may use internal/ itself and the exceptions.
//
// Checks of a mesh file around CGAL's readers, for messages that name what to fix:
// - before: an OFF header's counts against what the file's bytes can hold. CGAL 5.5's OFF reader
//   resizes its arrays to the counts the header announces (a 2-billion face count: std::bad_alloc)
//   and computes a halfedge estimate in int (overflow, undefined behaviour, past a billion).
// - after CGAL's OBJ reader failed: the line of the first non-finite coordinate (nan, inf, 1e999);
//   the reader stops there without saying where. (ASCII OFF and PLY are read by the package, which
//   names the line itself: read_OFF_soup.h, read_PLY_soup.h.)

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MESH_FILE_CHECKS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MESH_FILE_CHECKS_H

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

// The lowercase extension of a file name ("" if none).
inline std::string file_extension(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.'), slash = filename.find_last_of("/\\");
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  std::string e = filename.substr(dot + 1);
  for(char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

inline std::size_t count_lines(const std::string& filename)
{
  std::ifstream in(filename, std::ios::binary);
  std::size_t lines = 0;
  char last = '\n';
  for(char c; in.get(c); last = c) lines += c == '\n' ? 1 : 0;
  return lines + (last != '\n' ? 1 : 0);
}

// The counts of an OFF header, read as CGAL 5.5's File_header_OFF reads them (same grammar, same
// stream operations), but in long long, so that counts CGAL would mishandle are seen as they are.
struct Off_header_counts
{
  bool off = false;          // OFF, not SKEL
  bool binary = false;
  bool homogeneous = false;  // the '4' prefix: x y z w
  long long dimension = 3;   // given after the 'n' prefix
  long long vertices = 0, faces = 0;
  std::uintmax_t end = 0;  // offset of the first byte after the counts
};

// as CGAL's skip_comment_OFF: whitespace and '#' comment lines
inline void skip_OFF_comments(std::istream& in)
{
  char c;
  while((in >> c) && c == '#')
    while(in.get(c) && c != '\n') {}
  if(in) in.putback(c);
}

// False if CGAL would refuse the header anyway (then its reader says so).
inline bool read_OFF_header_counts(std::istream& in, Off_header_counts& h)
{
  char c;
  while((in >> c) && c == '#')
    while(in.get(c) && c != '\n') {}
  if(!in) return false;
  std::string keyword(1, c);
  while(keyword.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c))) keyword.push_back(c);
  if(!in) return false;
  std::size_t j = 0;
  if(keyword.compare(0, 2, "ST") == 0) j += 2;
  if(j < keyword.size() && keyword[j] == 'C') ++j;
  if(j < keyword.size() && keyword[j] == 'N') ++j;
  h.homogeneous = j < keyword.size() && keyword[j] == '4';
  if(h.homogeneous) ++j;
  const bool n_dimensional = j < keyword.size() && keyword[j] == 'n';
  if(n_dimensional) ++j;
  const bool off = keyword.compare(j, std::string::npos, "OFF") == 0;
  if(!off && keyword.compare(j, std::string::npos, "SKEL") != 0) return false;
  h.off = off;
  skip_OFF_comments(in);
  if(!in.get(c)) return false;
  long long e = 0;
  if(std::isdigit(static_cast<unsigned char>(c))) {
    in.putback(c);
    if(n_dimensional && !(in >> h.dimension)) return false;
    if(!(in >> h.vertices >> h.faces) || (off && !(in >> e))) return false;
  } else {
    std::string word(1, c);
    while(word.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c))) word.push_back(c);
    if(word != "BINARY") return false;
    if(c != '\n')
      while(in.get(c) && c != '\n') {}
    h.binary = true;
    auto int32 = [&](long long& v) {
      unsigned char b[4];
      if(!in.read(reinterpret_cast<char*>(b), 4)) return false;
      v = static_cast<std::int32_t>((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
                                    (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
      return true;
    };
    if((n_dimensional && !int32(h.dimension)) || !int32(h.vertices) || !int32(h.faces) || (off && !int32(e))) return false;
  }
  // counts that end the file leave eofbit set, and tellg() then fails (found by fuzzing: the check
  // was skipped for "COFF\n3 1 0" without a newline, and CGAL's scanner read past its vectors)
  const bool at_end = in.eof();
  in.clear();
  if(at_end) in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  if(end < 0) return false;
  h.end = static_cast<std::uintmax_t>(end);
  return true;
}

// Throws IO_error if the OFF header of `filename` (of `file_size` bytes) announces counts CGAL's
// reader would act on wrongly: negative, more vertices or faces than the file can hold (an ASCII
// vertex takes at least 6 bytes, "0 0 0\n", a face 2, "0\n"; a binary one 12, three floats, and 4,
// its size), or more than CGAL's int arithmetic on them allows. Leaves any other header (not OFF,
// malformed) to CGAL's reader, which says it cannot read the file.
inline void check_OFF_counts(const std::string& filename, std::uintmax_t file_size)
{
  std::ifstream in(filename, std::ios::binary);
  Off_header_counts h;
  if(!read_OFF_header_counts(in, h)) return;
  const long long per_vertex = h.binary ? 12 : 6, per_face = h.binary ? 4 : 2;
  const std::uintmax_t room = file_size > h.end ? file_size - h.end : 0;
  const long double need = static_cast<long double>(h.vertices) * per_vertex + static_cast<long double>(h.faces) * per_face;
  const bool negative = h.vertices < 0 || h.faces < 0;
  // CGAL estimates the halfedges as int((vertices + faces + 10) * 2.1)
  const bool beyond_int = static_cast<long double>(h.vertices) + h.faces > INT_MAX / 3;
  if(!negative && need <= static_cast<long double>(room) && !beyond_int) return;
  std::ostringstream s;
  s << "mesh file '" << filename << "': the OFF header announces " << h.vertices << " vertices and " << h.faces
    << " faces";
  if(negative)
    s << ": a count cannot be negative";
  else if(need > static_cast<long double>(room))
    s << ", but the file has " << count_lines(filename) << " lines (" << file_size << " bytes), too few for them (a"
      << (h.binary ? " binary" : "n ASCII") << " vertex takes at least " << per_vertex << " bytes, a face " << per_face
      << "): a wrong header or a truncated file";
  else
    s << "; CGAL's OFF reader handles at most " << INT_MAX / 3 << " vertices and faces together";
  throw IO_error(s.str());
}

// Whether `t` reads as a number that is not finite ("nan", "-inf", "1e999"...).
inline bool is_non_finite_number(const std::string& t)
{
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);  // overflow gives inf
  return end != t.c_str() && *end == '\0' && !std::isfinite(v);
}

// The first line of an OBJ file with a non-finite vertex coordinate, as
// "line 7: non-finite coordinate 'nan'"; "" if there is none.
inline std::string find_non_finite_OBJ_coordinate(const std::string& filename)
{
  std::ifstream in(filename, std::ios::binary);
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string t;
    if(!(fields >> t) || t != "v") continue;
    while(fields >> t)
      if(is_non_finite_number(t)) return "line " + std::to_string(number) + ": non-finite coordinate '" + t + "'";
  }
  return std::string();
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MESH_FILE_CHECKS_H
