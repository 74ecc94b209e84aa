// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing the .vif model format: text, versioned, exact (every number is printed in its
// shortest form that reads back to the same double, so a round trip is bit-for-bit).
//
//   VIF 1
//   origin <x> <y> <z>                 normalization centre (user coordinates)
//   scale <s>                          normalization length (user units)
//   polynomial <b> <ax> <ay> <az>      in normalized coordinates
//   bounding_sphere <x> <y> <z> <r>    user coordinates
//   tolerance <t>                      the fit's reached error relative to the diagonal (0: none)
//   inner_points <K>                   then K lines "x y z" (user coordinates, f < 0 there)
//   centers <N>                        then N lines "x y z w" (normalized coordinates)

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_IO_H
#define CGAL_VARIATIONAL_IMPLICIT_3_IO_H

#include <CGAL/Variational_implicit_3/Cubic_rbf_model.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/interpolate_constraints.h>
#include <CGAL/Variational_implicit_function_3.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3IO
/// The .vif format version this build writes and reads.
constexpr int vif_version = 1;

namespace internal {

inline void write_exact(std::ostream& os, double v)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  os.write(buffer, result.ptr - buffer);
}

template <class Range>
void write_numbers(std::ostream& os, const char* keyword, const Range& values)
{
  if(keyword) os << keyword;
  bool first = keyword == nullptr;
  for(double v : values) {
    if(!first) os << ' ';
    first = false;
    write_exact(os, v);
  }
  os << '\n';
}

// Line-by-line reader that names the file and line in every error.
class Vif_reader
{
public:
  Vif_reader(std::istream& is, std::string name) : is_(is), name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& what) const
  {
    throw IO_error(name_ + (line_number_ > 0 ? ":" + std::to_string(line_number_) : std::string()) + ": " + what);
  }

  // The next line's fields; fails at the end of the file, saying what was expected.
  std::vector<std::string> next(const std::string& expected)
  {
    std::string line;
    if(!std::getline(is_, line)) {
      throw IO_error(name_ + ": the file ends after line " + std::to_string(line_number_) + " (truncated?); expected " + expected);
    }
    ++line_number_;
    if(!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream fields(line);
    std::vector<std::string> result;
    for(std::string f; fields >> f;) result.push_back(f);
    return result;
  }

  double number(const std::string& s) const
  {
    double v = 0;
    const char* end = s.data() + s.size();
    const auto r = std::from_chars(s.data(), end, v);
    if(r.ec != std::errc() || r.ptr != end) fail("'" + s + "' is not a number");
    if(!std::isfinite(v)) fail("'" + s + "' is not a finite number");
    return v;
  }

  std::size_t count(const std::string& s) const
  {
    std::size_t v = 0;
    const char* end = s.data() + s.size();
    const auto r = std::from_chars(s.data(), end, v);
    if(r.ec != std::errc() || r.ptr != end) fail("'" + s + "' is not a count");
    return v;
  }

  // A line "<keyword> n1 .. nk".
  std::vector<double> keyword_line(const std::string& keyword, std::size_t k)
  {
    const std::string expected = "'" + keyword + "' with " + std::to_string(k) + " number" + (k > 1 ? "s" : "");
    const std::vector<std::string> f = next(expected);
    if(f.empty() || f[0] != keyword || f.size() != k + 1) fail("expected " + expected);
    std::vector<double> v;
    for(std::size_t i = 1; i <= k; ++i) v.push_back(number(f[i]));
    return v;
  }

  std::size_t count_line(const std::string& keyword)
  {
    const std::vector<std::string> f = next("'" + keyword + " <count>'");
    if(f.size() != 2 || f[0] != keyword) fail("expected '" + keyword + " <count>'");
    return count(f[1]);
  }

  std::vector<double> numbers_line(std::size_t k, const std::string& what)
  {
    const std::vector<std::string> f = next(what);
    if(f.size() != k) fail("expected " + std::to_string(k) + " numbers (" + what + "), found " + std::to_string(f.size()));
    std::vector<double> v;
    for(const std::string& s : f) v.push_back(number(s));
    return v;
  }

  bool at_end()
  {
    std::string rest;
    while(std::getline(is_, rest)) {
      ++line_number_;
      if(rest.find_first_not_of(" \t\r") != std::string::npos) return false;
    }
    return true;
  }

private:
  std::istream& is_;
  std::string name_;
  std::size_t line_number_ = 0;
};

} // namespace internal

/// \ingroup PkgVariationalImplicit3IO
/// Writes `m` in the .vif format.
inline void write_VIF(std::ostream& os, const Cubic_rbf_model& m)
{
  using internal::write_numbers;
  os << "VIF " << vif_version << '\n';
  write_numbers(os, "origin", m.origin);
  write_numbers(os, "scale", std::array<double, 1>{{m.scale}});
  write_numbers(os, "polynomial", m.polynomial);
  write_numbers(os, "bounding_sphere", m.bounding_sphere);
  write_numbers(os, "tolerance", std::array<double, 1>{{m.tolerance}});
  os << "inner_points " << m.inner_points.size() << '\n';
  for(const auto& p : m.inner_points) write_numbers(os, nullptr, p);
  os << "centers " << m.size() << '\n';
  for(std::size_t i = 0; i < m.size(); ++i)
    write_numbers(os, nullptr, std::array<double, 4>{{m.cx[i], m.cy[i], m.cz[i], m.weights[i]}});
}

/// \ingroup PkgVariationalImplicit3IO
/// Reads a .vif model from `is`; `name` (the file's name) is used in error messages.
/// \throws IO_error naming the line for an unknown version, a malformed or missing line, a count
///         that does not match the lines that follow, or a non-finite number.
inline Cubic_rbf_model read_VIF(std::istream& is, const std::string& name = "<stream>")
{
  internal::Vif_reader r(is, name);
  const std::vector<std::string> header = r.next("the header 'VIF 1'");
  if(header.size() != 2 || header[0] != "VIF") r.fail("not a .vif model (the first line must be 'VIF <version>')");
  if(header[1] != std::to_string(vif_version))
    r.fail("unsupported .vif version '" + header[1] + "' (this build reads version " + std::to_string(vif_version) + ")");
  Cubic_rbf_model m;
  const auto origin = r.keyword_line("origin", 3);
  m.origin = {{origin[0], origin[1], origin[2]}};
  m.scale = r.keyword_line("scale", 1)[0];
  if(!(m.scale > 0)) r.fail("the scale must be positive");
  const auto poly = r.keyword_line("polynomial", 4);
  m.polynomial = {{poly[0], poly[1], poly[2], poly[3]}};
  const auto sphere = r.keyword_line("bounding_sphere", 4);
  m.bounding_sphere = {{sphere[0], sphere[1], sphere[2], sphere[3]}};
  if(!(m.bounding_sphere[3] > 0)) r.fail("the bounding sphere radius must be positive");
  m.tolerance = r.keyword_line("tolerance", 1)[0];
  const std::size_t k = r.count_line("inner_points");
  for(std::size_t i = 0; i < k; ++i) {
    const auto p = r.numbers_line(3, "inner point " + std::to_string(i + 1) + " of " + std::to_string(k));
    m.inner_points.push_back({{p[0], p[1], p[2]}});
  }
  const std::size_t n = r.count_line("centers");
  // The count is the file's word, not its size: reserve no more than a large model's centres, so
  // that a count beyond the lines that follow ends in the truncation error, not in std::bad_alloc.
  const std::size_t reserved = (std::min)(n, std::size_t(1) << 20);
  m.cx.reserve(reserved);
  m.cy.reserve(reserved);
  m.cz.reserve(reserved);
  m.weights.reserve(reserved);
  for(std::size_t i = 0; i < n; ++i) {
    const auto c = r.numbers_line(4, "centre " + std::to_string(i + 1) + " of " + std::to_string(n) + ": x y z w");
    m.cx.push_back(c[0]);
    m.cy.push_back(c[1]);
    m.cz.push_back(c[2]);
    m.weights.push_back(c[3]);
  }
  if(!r.at_end()) r.fail("unexpected content after the " + std::to_string(n) + " centres");
  return m;
}

/// \ingroup PkgVariationalImplicit3IO
/// Writes `f` to the file `path` in the .vif format.
/// \throws IO_error if the file cannot be written.
template <class Gt>
void write_VIF(const std::string& path, const Variational_implicit_function_3<Gt>& f)
{
  std::ofstream os(path, std::ios::binary);
  if(!os) throw IO_error("cannot open '" + path + "' for writing");
  write_VIF(os, f.model());
  os.flush();
  if(!os) throw IO_error("cannot write '" + path + "'");
}

/// \ingroup PkgVariationalImplicit3IO
/// Reads the function stored in the .vif file `path`.
/// \throws IO_error if the file cannot be opened or is malformed (the message names the line).
template <class Gt = Exact_predicates_inexact_constructions_kernel>
Variational_implicit_function_3<Gt> read_VIF(const std::string& path)
{
  std::ifstream is(path, std::ios::binary);
  if(!is) throw IO_error("cannot open '" + path + "'");
  return Variational_implicit_function_3<Gt>(read_VIF(is, path));
}

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_IO_H
