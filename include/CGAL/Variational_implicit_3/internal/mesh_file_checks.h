// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checks of a mesh file around CGAL's readers, for messages that name what to fix:
// - before: an OFF header's counts against what the file's bytes can hold. CGAL 5.5's OFF reader
//   resizes its arrays to the counts the header announces (a 2-billion face count: std::bad_alloc)
//   and computes a halfedge estimate in int (overflow, undefined behaviour, past a billion).
// - after a reader failed: the line of the first non-finite coordinate (nan, inf, 1e999) of an ASCII
//   OFF or OBJ file; CGAL's readers stop there without saying where.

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

// Whitespace-separated tokens of an OFF file, skipping '#' comments, with the line of each.
class Off_tokens
{
public:
  explicit Off_tokens(std::istream& in) : in_(in) {}

  // The next token, or "" at the end of the file.
  std::string next()
  {
    std::string t;
    for(int c; (c = in_.get()) != EOF;) {
      if(c == '#' && t.empty()) {
        while((c = in_.get()) != EOF && c != '\n') {}
        if(c == '\n') ++line_;
        continue;
      }
      if(std::isspace(c)) {
        if(c == '\n') { if(!t.empty()) { in_.unget(); break; } ++line_; }
        if(!t.empty()) break;
        continue;
      }
      t.push_back(static_cast<char>(c));
    }
    return t;
  }
  std::size_t line() const { return line_; }  // 1-based line of the last token read
  // Skips to the start of the next line (the binary OFF counts follow the keyword's line).
  void skip_line()
  {
    for(int c; (c = in_.get()) != EOF;)
      if(c == '\n') { ++line_; return; }
  }
  std::istream& stream() { return in_; }

private:
  std::istream& in_;
  std::size_t line_ = 1;
};

// A whole-token non-negative decimal integer (saturated at LLONG_MAX); false if the token is not one.
inline bool parse_count(const std::string& t, long long& v)
{
  if(t.empty() || t.find_first_not_of("0123456789") != std::string::npos) return false;
  v = t.size() > 18 ? LLONG_MAX : std::stoll(t);
  return true;
}

inline std::size_t count_lines(const std::string& filename)
{
  std::ifstream in(filename, std::ios::binary);
  std::size_t lines = 0;
  char last = '\n';
  for(char c; in.get(c); last = c) lines += c == '\n' ? 1 : 0;
  return lines + (last != '\n' ? 1 : 0);
}

// Throws IO_error if the OFF header of `filename` (of `file_size` bytes) announces more vertices or
// faces than the file can hold: an ASCII vertex takes at least 6 bytes ("0 0 0\n"), a face 2 ("0\n");
// a binary one 12 (three floats) and 4 (its size). Leaves anything else (not OFF, malformed header)
// to CGAL's reader, which says it cannot read the file.
inline void check_OFF_counts(const std::string& filename, std::uintmax_t file_size)
{
  std::ifstream in(filename, std::ios::binary);
  Off_tokens tokens(in);
  const std::string keyword = tokens.next();
  // [ST][C][N][4][n]OFF; 'n' adds a dimension before the counts
  if(keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0) return;
  const bool n_dimensional = keyword.find('n') != std::string::npos;
  long long vertices = 0, faces = 0;
  bool binary = false;
  std::streamoff counts_end = 0;
  {
    const std::streampos after_keyword = in.tellg();
    const std::size_t keyword_line = tokens.line();
    const std::string t = tokens.next();
    if(t == "BINARY" && tokens.line() == keyword_line) {
      binary = true;
      tokens.skip_line();
      auto int32 = [&](long long& v) {
        unsigned char b[4];
        if(!in.read(reinterpret_cast<char*>(b), 4)) return false;
        v = static_cast<std::int32_t>((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
                                      (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
        return true;
      };
      long long dim = 0;
      if((n_dimensional && !int32(dim)) || !int32(vertices) || !int32(faces)) return;
    } else {
      in.clear();
      in.seekg(after_keyword);
      long long dim = 0;
      if(n_dimensional && !parse_count(tokens.next(), dim)) return;
      if(!parse_count(tokens.next(), vertices) || !parse_count(tokens.next(), faces)) return;
    }
    counts_end = in.tellg();
    if(counts_end < 0) return;
  }
  if(vertices < 0 || faces < 0) return;  // CGAL refuses these itself
  const long long per_vertex = binary ? 12 : 6, per_face = binary ? 4 : 2;
  const std::uintmax_t room = file_size > std::uintmax_t(counts_end) ? file_size - std::uintmax_t(counts_end) : 0;
  // long double: the products of two 63-bit counts stay exact enough for a comparison
  const long double need = static_cast<long double>(vertices) * per_vertex + static_cast<long double>(faces) * per_face;
  const bool beyond_int = vertices + faces > INT_MAX / 3;  // CGAL counts in int (times 2.1 for halfedges)
  if(need <= static_cast<long double>(room) && !beyond_int) return;
  std::ostringstream s;
  s << "mesh file '" << filename << "': the OFF header announces " << vertices << " vertices and " << faces
    << " faces, but the file has " << count_lines(filename) << " lines (" << file_size << " bytes)";
  if(need > static_cast<long double>(room))
    s << ", too few for them (a" << (binary ? " binary" : "n ASCII") << " vertex takes at least " << per_vertex
      << " bytes, a face " << per_face << "): a wrong header or a truncated file";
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

// The first line of an ASCII OFF or OBJ file with a non-finite vertex coordinate, as
// "line 7: non-finite coordinate 'nan'"; "" if there is none or the format has no lines.
inline std::string find_non_finite_coordinate(const std::string& filename)
{
  const std::string ext = file_extension(filename);
  std::ifstream in(filename, std::ios::binary);
  if(ext == "obj") {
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
  if(ext != "off") return std::string();
  Off_tokens tokens(in);
  const std::string keyword = tokens.next();
  if(keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0) return std::string();
  const bool n_dimensional = keyword.find('n') != std::string::npos;
  long long dim = 3, vertices = 0, faces = 0, edges = 0;
  std::string t = tokens.next();
  if(t == "BINARY") return std::string();
  if(n_dimensional) { if(!parse_count(t, dim)) return std::string(); t = tokens.next(); }
  if(!parse_count(t, vertices) || !parse_count(tokens.next(), faces) || !parse_count(tokens.next(), edges))
    return std::string();
  // The vertex lines follow, one a vertex (coordinates, then optional normal, colour, texture
  // coordinates), blank and comment lines aside; the first getline ends the counts' line.
  std::string line;
  std::getline(in, line);
  for(std::size_t number = tokens.line(); vertices > 0 && std::getline(in, line);) {
    ++number;
    std::istringstream fields(line.substr(0, line.find('#')));
    bool any = false;
    for(std::string f; fields >> f; any = true)
      if(is_non_finite_number(f)) return "line " + std::to_string(number) + ": non-finite coordinate '" + f + "'";
    if(any) --vertices;
  }
  return std::string();
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MESH_FILE_CHECKS_H
