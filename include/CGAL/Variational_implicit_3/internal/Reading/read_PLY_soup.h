// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading the vertices and faces of a PLY file (ASCII, binary little- and big-endian) into a polygon
// soup. The package reads PLY itself because CGAL 5.5's PLY reader trusts the file: a property line
// before any element line calls back() on an empty vector (undefined behaviour, found by fuzzing), an
// element without properties loops over its count (up to 2^64: a hang), and a list's size is taken
// as given before a single entry is read (a 32-bit size of 0xffffffff: 16 GB). Here nothing is sized
// from the file's counts: every list and element is bounded by the bytes the file has left, and each
// error names the line (header) or the element and item (body).
//
// Kept as CGAL reads PLY: elements "vertex"/"vertices" with properties x, y, z of any numeric type,
// and "face"/"faces" with an integer list "vertex_indices" or "vertex_index"; every other element and
// property is skipped.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_READ_PLY_SOUP_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_READ_PLY_SOUP_H

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Ply_soup_reader
{
public:
  /// `in` is the file (opened in binary mode), `name` its name for messages, `size` its size in bytes.
  Ply_soup_reader(std::istream& in, std::string name, std::uintmax_t size) : in_(in), name_(std::move(name)), size_(size) {}

  /// Appends the vertices' x, y, z to `points` and the faces' index lists to `polygons`.
  /// \throws IO_error naming the line or the element and item that is wrong.
  void read(std::vector<std::array<double, 3>>& points, std::vector<std::vector<std::size_t>>& polygons)
  {
    read_header();
    for(const Element& e : elements_) {
      if(e.properties.empty()) continue;  // nothing to read, whatever its count
      const bool vertex = e.name == "vertex" || e.name == "vertices";
      const bool face = e.name == "face" || e.name == "faces";
      std::array<int, 3> xyz = {{-1, -1, -1}};
      int indices = -1;
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if(vertex && !p.list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z') xyz[p.name[0] - 'x'] = int(k);
        if(face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && indices < 0) indices = int(k);
      }
      if(vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
        fail("the element '" + e.name + "' has no x, y and z properties");
      if(face && indices < 0) fail("the element '" + e.name + "' has no list property 'vertex_indices'");
      for(std::uint64_t i = 0; i < e.count; ++i) {
        std::array<double, 3> point{{0, 0, 0}};
        for(std::size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          if(!p.list) {
            const double v = scalar(p.type, e, i);
            for(int a = 0; a < 3; ++a)
              if(vertex && xyz[a] == int(k)) point[a] = v;
            continue;
          }
          const bool keep = face && indices == int(k);
          if(keep) polygons.emplace_back();
          const std::uint64_t n = list_size(p, e, i);
          for(std::uint64_t j = 0; j < n; ++j) {
            const double v = scalar(p.type, e, i);
            if(!keep) continue;
            if(!(v >= 0 && v < 9007199254740992.0 && v == std::floor(v)))
              fail(where(e, i) + ": '" + number_text(v) + "' is not a vertex index");
            polygons.back().push_back(static_cast<std::size_t>(v));
          }
        }
        if(vertex) points.push_back(point);
      }
    }
  }

private:
  enum Type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };
  struct Property
  {
    std::string name;
    Type type = FLOAT32;       // of the value, or of the list's entries
    bool list = false;
    Type size_type = UINT8;    // of the list's size
  };
  struct Element
  {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };
  enum Format { ASCII, LITTLE_ENDIAN_BINARY, BIG_ENDIAN_BINARY };

  [[noreturn]] void fail(const std::string& what) const { throw IO_error("mesh file '" + name_ + "': " + what); }
  [[noreturn]] void fail_line(std::size_t line, const std::string& what) const
  {
    fail("line " + std::to_string(line) + ": " + what);
  }

  static bool parse_type(const std::string& s, Type& t)
  {
    static const char* const names[8][2] = {{"char", "int8"},   {"uchar", "uint8"},   {"short", "int16"},
                                            {"ushort", "uint16"}, {"int", "int32"},     {"uint", "uint32"},
                                            {"float", "float32"}, {"double", "float64"}};
    for(int k = 0; k < 8; ++k)
      if(s == names[k][0] || s == names[k][1]) { t = Type(k); return true; }
    return false;
  }
  static std::size_t bytes(Type t)
  {
    static const std::size_t b[8] = {1, 1, 2, 2, 4, 4, 4, 8};
    return b[t];
  }
  static std::string number_text(double v)
  {
    if(v == std::floor(v) && std::abs(v) < 1e18) return std::to_string(static_cast<long long>(v));
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }
  static std::string where(const Element& e, std::uint64_t i)
  {
    return "element '" + e.name + "' item " + std::to_string(i) + " of " + std::to_string(e.count);
  }

  void read_header()
  {
    std::string line;
    bool have_format = false;
    for(std::size_t number = 1;; ++number) {
      if(!std::getline(in_, line)) fail("the header ends without 'end_header' after line " + std::to_string(number - 1));
      if(!line.empty() && line.back() == '\r') line.pop_back();
      std::istringstream fields(line);
      std::string keyword;
      fields >> keyword;
      if(number == 1) {
        if(keyword != "ply") fail_line(1, "not a PLY file (the first line must be 'ply')");
        continue;
      }
      if(keyword == "format") {
        std::string f;
        fields >> f;
        if(f == "ascii") format_ = ASCII;
        else if(f == "binary_little_endian") format_ = LITTLE_ENDIAN_BINARY;
        else if(f == "binary_big_endian") format_ = BIG_ENDIAN_BINARY;
        else fail_line(number, "unknown format '" + f + "' (ascii, binary_little_endian or binary_big_endian)");
        have_format = true;
      } else if(keyword == "element") {
        Element e;
        std::string count;
        if(!(fields >> e.name >> count)) fail_line(number, "expected 'element <name> <count>'");
        const auto r = std::from_chars(count.data(), count.data() + count.size(), e.count);
        if(r.ec != std::errc() || r.ptr != count.data() + count.size())
          fail_line(number, "'" + count + "' is not a count of '" + e.name + "'");
        elements_.push_back(std::move(e));
      } else if(keyword == "property") {
        if(elements_.empty()) fail_line(number, "a property before any element");
        Property p;
        std::string type;
        if(!(fields >> type)) fail_line(number, "expected 'property <type> <name>'");
        if(type == "list") {
          std::string size_type, entry_type;
          if(!(fields >> size_type >> entry_type >> p.name))
            fail_line(number, "expected 'property list <size type> <entry type> <name>'");
          p.list = true;
          if(!parse_type(size_type, p.size_type) || p.size_type >= FLOAT32)
            fail_line(number, "the size type of a list must be an integer type, not '" + size_type + "'");
          if(!parse_type(entry_type, p.type)) fail_line(number, "unknown type '" + entry_type + "'");
        } else {
          if(!(fields >> p.name)) fail_line(number, "expected 'property <type> <name>'");
          if(!parse_type(type, p.type)) fail_line(number, "unknown type '" + type + "'");
        }
        elements_.back().properties.push_back(std::move(p));
      } else if(keyword == "end_header") {
        break;
      }
      // "comment", "obj_info" and anything else: ignored, as CGAL does
    }
    if(!have_format) fail("the header has no 'format' line");
  }

  // Bytes left in the file (an upper bound on what any list or element can still take).
  std::uintmax_t remaining()
  {
    const std::streamoff at = in_.tellg();
    return at < 0 || std::uintmax_t(at) >= size_ ? 0 : size_ - std::uintmax_t(at);
  }

  double scalar(Type t, const Element& e, std::uint64_t i)
  {
    if(format_ == ASCII) {
      std::string token;
      if(!(in_ >> token)) fail(where(e, i) + ": the file ends here (truncated, or a wrong count in the header?)");
      const char* begin = token.c_str();
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if(end == begin || *end != '\0') fail(where(e, i) + ": '" + token + "' is not a number");
      return v;
    }
    unsigned char b[8];
    const std::size_t n = bytes(t);
    if(!in_.read(reinterpret_cast<char*>(b), std::streamsize(n)))
      fail(where(e, i) + ": the file ends here (truncated, or a wrong count in the header?)");
    const std::uint16_t probe = 1;
    const bool little_endian_machine = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if((format_ == LITTLE_ENDIAN_BINARY) != little_endian_machine)
      for(std::size_t k = 0; k < n / 2; ++k) std::swap(b[k], b[n - 1 - k]);
    switch(t) {
      case INT8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case UINT8: return b[0];
      case INT16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case UINT16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case INT32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case UINT32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case FLOAT32: { float v; std::memcpy(&v, b, 4); return v; }
      default: { double v; std::memcpy(&v, b, 8); return v; }
    }
  }

  // A list's size, refused if its entries could not fit in the rest of the file (an ASCII entry
  // takes at least 2 bytes, a binary one its type's size).
  std::uint64_t list_size(const Property& p, const Element& e, std::uint64_t i)
  {
    const double v = scalar(p.size_type, e, i);
    if(!(v >= 0 && v == std::floor(v))) fail(where(e, i) + ": '" + number_text(v) + "' is not a list size");
    const double per_entry = format_ == ASCII ? 2.0 : double(bytes(p.type));
    // (short lists cannot do harm: their reading stops at the end of the file)
    if(v * per_entry > 4096 && v * per_entry > double(remaining()))
      fail(where(e, i) + ": a list of " + number_text(v) + " entries, more than the " + std::to_string(remaining()) +
           " bytes left in the file (truncated, or not a PLY file?)");
    return static_cast<std::uint64_t>(v);
  }

  std::istream& in_;
  std::string name_;
  std::uintmax_t size_;
  Format format_ = ASCII;
  std::vector<Element> elements_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_READ_PLY_SOUP_H
