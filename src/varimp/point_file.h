// SPDX-License-Identifier: GPL-3.0-or-later
// Reading point files: rows of "x y z" (.xyz) or "x y z value" (.xyzv). Blank lines and lines
// starting with '#' are skipped; anything else that is not exactly the expected numbers is an
// error naming the file and line.
#ifndef VARIMP_POINT_FILE_H
#define VARIMP_POINT_FILE_H

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace varimp {

/// Rows of `columns` finite numbers each, read from `in`; `name` (the file's) is used in errors.
inline std::vector<std::vector<double>> read_rows(std::istream& in, const std::string& name, std::size_t columns)
{
  using CGAL::Variational_implicit_3::IO_error;
  std::vector<std::vector<double>> rows;
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if(first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> row;
    for(std::string f; fields >> f;) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if(*end != '\0' || end == f.c_str())
        throw IO_error(name + ":" + std::to_string(number) + ": '" + f + "' is not a number");
      if(!std::isfinite(v)) throw IO_error(name + ":" + std::to_string(number) + ": '" + f + "' is not finite");
      row.push_back(v);
    }
    if(row.size() != columns)
      throw IO_error(name + ":" + std::to_string(number) + ": expected " + std::to_string(columns) +
                     " numbers, found " + std::to_string(row.size()));
    rows.push_back(std::move(row));
  }
  if(in.bad()) throw IO_error("cannot read '" + name + "'");
  return rows;
}

/// Rows of `columns` finite numbers each, from the file `path`.
inline std::vector<std::vector<double>> read_rows(const std::string& path, std::size_t columns)
{
  std::ifstream in(path);
  if(!in) throw CGAL::Variational_implicit_3::IO_error("cannot open '" + path + "'");
  return read_rows(in, path, columns);
}

/// Points of an .xyz file.
template <class Point>
std::vector<Point> read_xyz(const std::string& path)
{
  std::vector<Point> points;
  for(const auto& r : read_rows(path, 3)) points.emplace_back(r[0], r[1], r[2]);
  return points;
}

/// A double in its shortest form that reads back exactly.
inline std::string exact(double v)
{
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

} // namespace varimp

#endif
