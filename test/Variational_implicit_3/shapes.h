// SPDX-License-Identifier: GPL-3.0-or-later
// Procedural meshes for tests that must run without the shared test meshes.
#ifndef VARIMP_TEST_SHAPES_H
#define VARIMP_TEST_SHAPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <array>
#include <cmath>
#include <map>

namespace varimp_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Variational_implicit_3::Triangle_soup<Kernel> Soup;

/// A closed torus (genus 1) around the z axis, outward, as a soup of nu x nv quads split in two.
inline Soup torus(double R, double r, int nu, int nv, const Kernel::Vector_3& shift = Kernel::Vector_3(0, 0, 0))
{
  Soup s;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      s.points.push_back(Kernel::Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                         r * std::sin(v)) + shift);
    }
  auto id = [&](int i, int j) { return std::size_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      s.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return s;
}

/// A closed UV sphere, outward.
inline Soup sphere(double radius, int n, const Kernel::Point_3& c = Kernel::Point_3(0, 0, 0))
{
  Soup s;
  s.points.push_back(c + Kernel::Vector_3(0, 0, -radius));
  for(int i = 1; i < n; ++i)
    for(int j = 0; j < 2 * n; ++j) {
      const double t = M_PI * i / n - M_PI / 2, p = M_PI * j / n;
      s.points.push_back(c + Kernel::Vector_3(radius * std::cos(t) * std::cos(p), radius * std::cos(t) * std::sin(p),
                                              radius * std::sin(t)));
    }
  s.points.push_back(c + Kernel::Vector_3(0, 0, radius));
  const std::size_t top = s.points.size() - 1;
  auto id = [&](int i, int j) { return std::size_t(1 + (i - 1) * 2 * n + (j + 2 * n) % (2 * n)); };
  for(int j = 0; j < 2 * n; ++j) {
    s.triangles.push_back({{0, id(1, j + 1), id(1, j)}});
    s.triangles.push_back({{top, id(n - 1, j), id(n - 1, j + 1)}});
  }
  for(int i = 1; i + 1 < n; ++i)
    for(int j = 0; j < 2 * n; ++j) {
      s.triangles.push_back({{id(i, j), id(i, j + 1), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i + 1, j)}});
    }
  return s;
}

/// An open tube around the z axis (a cylinder without its ends: two holes), radius r, height h,
/// n quads around and m along, split in two.
inline Soup open_tube(double r, double h, int n, int m)
{
  Soup s;
  for(int i = 0; i <= m; ++i)
    for(int j = 0; j < n; ++j) {
      const double a = 2 * M_PI * j / n;
      s.points.push_back(Kernel::Point_3(r * std::cos(a), r * std::sin(a), h * (double(i) / m - 0.5)));
    }
  auto id = [&](int i, int j) { return std::size_t(i * n + (j + n) % n); };
  for(int i = 0; i < m; ++i)
    for(int j = 0; j < n; ++j) {
      s.triangles.push_back({{id(i, j), id(i, j + 1), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i + 1, j)}});
    }
  return s;
}

/// Half an open tube: the part of a cylinder of radius r along the x axis (x in [0, length]) above
/// the plane z = 0, n quads around and m along, split in two, facing away from the axis: a roof, one
/// hole whose rim is its two lower edges and its two arched ends.
inline Soup half_tube(double r, double length, int n, int m)
{
  Soup s;
  for(int i = 0; i <= m; ++i)
    for(int j = 0; j <= n; ++j) {
      const double a = M_PI * j / n;
      s.points.push_back(Kernel::Point_3(length * i / m, r * std::cos(a), r * std::sin(a)));
    }
  auto id = [&](int i, int j) { return std::size_t(i * (n + 1) + j); };
  for(int i = 0; i < m; ++i)
    for(int j = 0; j < n; ++j) {
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i + 1, j)}});
      s.triangles.push_back({{id(i, j), id(i, j + 1), id(i + 1, j + 1)}});
    }
  return s;
}

/// A closed box [lo, hi], outward, n x n quads a face (split in two); its vertices are shared.
inline Soup box(const Kernel::Point_3& lo, const Kernel::Point_3& hi, int n)
{
  Soup s;
  std::map<std::array<double, 3>, std::size_t> index;
  auto vertex = [&](const std::array<double, 3>& p) {
    const auto [it, added] = index.emplace(p, s.points.size());
    if(added) s.points.push_back(Kernel::Point_3(p[0], p[1], p[2]));
    return it->second;
  };
  const std::array<double, 3> a{{lo.x(), lo.y(), lo.z()}}, b{{hi.x(), hi.y(), hi.z()}};
  // One face: axis k fixed at a[k] or b[k]; u and v the other two axes, in the order that makes the
  // quads face outward.
  auto face = [&](int k, bool high) {
    const int u = high ? (k + 1) % 3 : (k + 2) % 3, v = high ? (k + 2) % 3 : (k + 1) % 3;
    auto at = [&](int i, int j) {
      std::array<double, 3> p;
      p[k] = high ? b[k] : a[k];
      p[u] = a[u] + (b[u] - a[u]) * i / n;
      p[v] = a[v] + (b[v] - a[v]) * j / n;
      return vertex(p);
    };
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) {
        s.triangles.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}});
        s.triangles.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}});
      }
  };
  for(int k = 0; k < 3; ++k) {
    face(k, false);
    face(k, true);
  }
  return s;
}

/// `a` and `b` in one soup.
inline Soup merged(const Soup& a, const Soup& b)
{
  Soup s = a;
  const std::size_t offset = s.points.size();
  s.points.insert(s.points.end(), b.points.begin(), b.points.end());
  for(auto t : b.triangles) s.triangles.push_back({{t[0] + offset, t[1] + offset, t[2] + offset}});
  return s;
}

/// Every triangle reversed (inside-out).
inline Soup reversed(Soup s)
{
  for(auto& t : s.triangles) std::swap(t[1], t[2]);
  return s;
}

} // namespace varimp_test

#endif
