// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// varimp sign MESH POINTS.xyz: per point, the raw winding number (as the faces give it), the inside flag
// after orientation handling, and the unsigned distance, one line each. How the parts of the mesh were
// oriented goes to stderr, so that stdout keeps its format.
#include "cli.h"
#include "command.h"
#include "oracle_flags.h"

#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

std::vector<K::Point_3> read_points(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw VI::IO_error("cannot open points file '" + path + "'");
  std::vector<K::Point_3> points;
  std::string line;
  std::size_t number = 0;
  while(std::getline(in, line)) {
    ++number;
    std::size_t b = line.find_first_not_of(" \t\r");
    if(b == std::string::npos || line[b] == '#') continue;
    const char* s = line.c_str() + b;
    double v[3];
    char* end = nullptr;
    int k = 0;
    for(; k < 3; ++k) {
      v[k] = std::strtod(s, &end);
      if(end == s || !std::isfinite(v[k])) break;
      s = end;
    }
    while(k == 3 && (*s == ' ' || *s == '\t' || *s == '\r')) ++s;
    if(k < 3 || *s != '\0')
      throw VI::IO_error(path + ":" + std::to_string(number) + ": expected three finite numbers \"x y z\", got '" +
                         line + "'");
    points.emplace_back(v[0], v[1], v[2]);
  }
  if(in.bad()) throw VI::IO_error("error while reading points file '" + path + "'");
  return points;
}

void append(std::string& out, double x)
{
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

int run(const std::vector<std::string>& args)
{
  varimp::Arguments a(args, {{varimp::orientation_flag(), 1}}, {});
  const VI::Mesh_oracle_options options = varimp::oracle_options(a);
  a.expect_positional(2, "MESH POINTS.xyz");
  VI::Triangle_soup<K> soup;
  {
    // CGAL's readers print their own diagnostics on std::cerr; the tool prints one line of its own
    std::ostringstream swallowed;
    std::streambuf* saved = std::cerr.rdbuf(swallowed.rdbuf());
    try {
      soup = VI::read_triangle_soup<K>(a.positional()[0]);
    } catch(...) {
      std::cerr.rdbuf(saved);
      throw;
    }
    std::cerr.rdbuf(saved);
  }
  const std::vector<K::Point_3> points = read_points(a.positional()[1]);
  const VI::Mesh_oracle_3<> oracle(soup, options);
  varimp::print_orientation(std::cerr, oracle.parts());
  const auto answers = oracle.queries(points);
  std::string out;
  out.reserve(answers.size() * 48);
  for(const auto& r : answers) {
    append(out, r.winding_number);
    out += r.inside ? " 1 " : " 0 ";
    append(out, CGAL::to_double(r.distance));
    out += '\n';
    if(out.size() > (1u << 20)) { std::fwrite(out.data(), 1, out.size(), stdout); out.clear(); }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
  return 0;
}

static varimp::Register_command reg("sign", {std::string("  varimp sign MESH POINTS.xyz [--orientation MODE]   winding number, inside (0|1), distance per point\n") +
                                                varimp::orientation_help(), run});

} // namespace
