// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Samples of a triangle soup's surface for the fitting loop, in normalized coordinates: area-weighted
// random points with outward normals, the mesh vertices, points along sharp creases (where the
// error of a smooth fit concentrates) and along boundary edges (holes), and a well-spread subset by
// farthest-point sampling for the initial constraints.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SURFACE_SAMPLER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SURFACE_SAMPLER_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

typedef std::array<double, 3> Vec3;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec3 add_scaled(const Vec3& a, double s, const Vec3& b) { return {{a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double squared_distance(const Vec3& a, const Vec3& b)
{
  const Vec3 d = sub(a, b);
  return dot(d, d);
}

/// A point on the surface with the outward normal of its triangle.
struct Surface_sample
{
  Vec3 p;
  Vec3 n;
  std::size_t triangle = 0;  ///< the triangle it lies on
};

class Surface_sampler
{
public:
  struct Edge
  {
    std::size_t a, b, t;  ///< endpoints (indices into the points) and one incident triangle
  };

  /// `points` in normalized coordinates; `signs[t]` = +1 or -1 turns triangle t outward (the
  /// oracle's orientation handling). `separating[t]` = 0 marks a triangle with the same side of the
  /// solid on both of its faces (a sheet inside a self-intersecting or overlapping input, or a doubled
  /// face turned the other way): it bounds nothing, so it is never sampled. Empty: all separate.
  Surface_sampler(const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
                  const std::vector<signed char>& signs, const std::vector<char>& separating = {},
                  double crease_angle_degrees = 30.0)
    : points_(points), triangles_(triangles), separating_(separating)
  {
    const std::size_t T = triangles.size();
    if(separating_.empty()) separating_.assign(T, 1);
    normals_.resize(T);
    cumulative_area_.resize(T);
    double total = 0;
    for(std::size_t t = 0; t < T; ++t) {
      const auto& tri = triangles[t];
      Vec3 n = cross(sub(points[tri[1]], points[tri[0]]), sub(points[tri[2]], points[tri[0]]));
      const double len = norm(n);
      if(separating_[t]) total += 0.5 * len;  // a sheet that bounds nothing gets no samples
      cumulative_area_[t] = total;
      total_area_ += 0.5 * len;
      const double s = (len > 0 ? double(signs[t]) / len : 0.0);
      normals_[t] = {{n[0] * s, n[1] * s, n[2] * s}};
    }
    area_ = total;
    find_feature_edges(crease_angle_degrees);
  }

  double area() const { return area_; }  ///< of the separating triangles (those sampled)
  double total_area() const { return total_area_; }  ///< of every triangle
  const Vec3& normal(std::size_t t) const { return normals_[t]; }  ///< triangle t's outward unit normal (0 if degenerate)

  /// Triangles that bound the solid (see the constructor).
  std::size_t number_of_separating_triangles() const
  {
    return std::size_t(std::count(separating_.begin(), separating_.end(), char(1)));
  }

  /// `n` area-weighted random points.
  template <class Rng>
  std::vector<Surface_sample> random_samples(std::size_t n, Rng& rng) const
  {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Surface_sample> out;
    if(!(area_ > 0)) return out;
    out.reserve(n);
    for(std::size_t i = 0; i < n; ++i) {
      const double a = u(rng) * area_;
      std::size_t t = std::size_t(std::lower_bound(cumulative_area_.begin(), cumulative_area_.end(), a) - cumulative_area_.begin());
      t = (std::min)(t, triangles_.size() - 1);
      while(!separating_[t] && t > 0) --t;  // equal cumulative areas: the sampled triangle precedes
      out.push_back(random_point_on(t, rng));
    }
    return out;
  }

  /// Random points on `triangles`, about one per `spacing`^2 of each one's area (at least one), or
  /// proportionally fewer where that would exceed `limit` in all.
  template <class Rng>
  std::vector<Surface_sample> samples_on(const std::vector<std::size_t>& triangles, double spacing, std::size_t limit, Rng& rng) const
  {
    double area = 0;
    for(std::size_t t : triangles) area += triangle_area(t);
    const double per_area = (std::min)(1 / (spacing * spacing), double(limit) / (std::max)(area, 1e-300));
    std::vector<Surface_sample> out;
    for(std::size_t t : triangles)
      for(std::size_t k = 0, count = std::size_t(std::ceil(triangle_area(t) * per_area)); k < count; ++k)
        out.push_back(random_point_on(t, rng));
    return out;
  }

  /// Every mesh vertex (with the normal of one incident triangle), or `limit` random ones.
  template <class Rng>
  std::vector<Surface_sample> vertex_samples(std::size_t limit, Rng& rng) const
  {
    std::vector<Surface_sample> out;
    if(vertex_triangle_.size() <= limit) {
      for(std::size_t v = 0; v < vertex_triangle_.size(); ++v) out.push_back({points_[vertex_triangle_[v].first], normals_[vertex_triangle_[v].second], vertex_triangle_[v].second});
      return out;
    }
    std::uniform_int_distribution<std::size_t> pick(0, vertex_triangle_.size() - 1);
    for(std::size_t i = 0; i < limit; ++i) {
      const auto& vt = vertex_triangle_[pick(rng)];
      out.push_back({points_[vt.first], normals_[vt.second], vt.second});
    }
    return out;
  }

  /// `n` random points along sharp creases (dihedral angle above the threshold), length-weighted.
  template <class Rng>
  std::vector<Surface_sample> crease_samples(std::size_t n, Rng& rng) const
  {
    return edge_samples(creases_, crease_length_, n, rng);
  }

  /// Points along boundary edges (holes), spaced at most `spacing` apart.
  std::vector<Vec3> boundary_points(double spacing) const
  {
    std::vector<Vec3> out;
    for(const auto& e : boundary_) {
      const Vec3& a = points_[e.a];
      const Vec3& b = points_[e.b];
      const int k = (std::max)(1, int(std::ceil(std::sqrt(squared_distance(a, b)) / spacing)));
      for(int i = 0; i <= k; ++i) out.push_back(add_scaled(a, double(i) / k, sub(b, a)));
    }
    return out;
  }

  std::size_t number_of_crease_edges() const { return creases_.size(); }
  std::size_t number_of_boundary_edges() const { return boundary_.size(); }
  /// The edges of one triangle only (the holes' rims), their endpoints welded.
  const std::vector<Edge>& boundary_edges() const { return boundary_; }

  /// A well-spread subset of `candidates` of size `k`: farthest-point sampling from the first.
  static std::vector<Surface_sample> farthest_point_subset(const std::vector<Surface_sample>& candidates, std::size_t k)
  {
    std::vector<Surface_sample> out;
    if(candidates.empty()) return out;
    k = (std::min)(k, candidates.size());
    std::vector<double> d(candidates.size(), std::numeric_limits<double>::infinity());
    std::size_t next = 0;
    for(std::size_t i = 0; i < k; ++i) {
      out.push_back(candidates[next]);
      const Vec3 p = candidates[next].p;
      double best = -1;
      for(std::size_t j = 0; j < candidates.size(); ++j) {
        d[j] = (std::min)(d[j], squared_distance(candidates[j].p, p));
        if(d[j] > best) { best = d[j]; next = j; }
      }
    }
    return out;
  }

private:
  double triangle_area(std::size_t t) const
  {
    const auto& tri = triangles_[t];
    return 0.5 * norm(cross(sub(points_[tri[1]], points_[tri[0]]), sub(points_[tri[2]], points_[tri[0]])));
  }

  // A uniformly random point of triangle t.
  template <class Rng>
  Surface_sample random_point_on(std::size_t t, Rng& rng) const
  {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double r1 = u(rng), r2 = u(rng);
    if(r1 + r2 > 1) { r1 = 1 - r1; r2 = 1 - r2; }
    const auto& tri = triangles_[t];
    const Vec3& A = points_[tri[0]];
    return {add_scaled(add_scaled(A, r1, sub(points_[tri[1]], A)), r2, sub(points_[tri[2]], A)), normals_[t], t};
  }

  template <class Rng>
  std::vector<Surface_sample> edge_samples(const std::vector<Edge>& edges, const std::vector<double>& cumulative,
                                           std::size_t n, Rng& rng) const
  {
    std::vector<Surface_sample> out;
    if(edges.empty()) return out;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for(std::size_t i = 0; i < n; ++i) {
      std::size_t e = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * cumulative.back()) - cumulative.begin());
      e = (std::min)(e, edges.size() - 1);
      const Vec3& a = points_[edges[e].a];
      out.push_back({add_scaled(a, u(rng), sub(points_[edges[e].b], a)), normals_[edges[e].t], edges[e].t});
    }
    return out;
  }

  // Creases and boundaries from the welded edge-face incidences.
  void find_feature_edges(double crease_angle_degrees)
  {
    std::map<Vec3, std::size_t> weld;
    std::vector<std::size_t> id(points_.size());
    for(std::size_t v = 0; v < points_.size(); ++v) id[v] = weld.emplace(points_[v], v).first->second;
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> faces_of_edge;
    std::vector<char> seen(points_.size(), 0);
    for(std::size_t t = 0; t < triangles_.size(); ++t)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = id[triangles_[t][k]], b = id[triangles_[t][(k + 1) % 3]];
        faces_of_edge[std::minmax(a, b)].push_back(t);
        if(separating_[t] && !seen[a]) { seen[a] = 1; vertex_triangle_.emplace_back(a, t); }
      }
    const double cos_threshold = std::cos(crease_angle_degrees * M_PI / 180.0);
    for(const auto& [edge, faces] : faces_of_edge) {
      const double len = std::sqrt(squared_distance(points_[edge.first], points_[edge.second]));
      if(faces.size() == 1) {
        boundary_.push_back({edge.first, edge.second, faces[0]});
      } else if(faces.size() == 2 && separating_[faces[0]] && separating_[faces[1]] &&
                dot(normals_[faces[0]], normals_[faces[1]]) < cos_threshold) {
        creases_.push_back({edge.first, edge.second, faces[0]});
        crease_length_.push_back((crease_length_.empty() ? 0.0 : crease_length_.back()) + len);
      }
    }
  }

  const std::vector<Vec3>& points_;
  const std::vector<std::array<std::size_t, 3>>& triangles_;
  std::vector<char> separating_;
  std::vector<Vec3> normals_;
  std::vector<double> cumulative_area_;
  double area_ = 0, total_area_ = 0;
  std::vector<std::pair<std::size_t, std::size_t>> vertex_triangle_;
  std::vector<Edge> creases_, boundary_;
  std::vector<double> crease_length_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SURFACE_SAMPLER_H
