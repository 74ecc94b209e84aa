// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Internal: the oracle's orientation of a cleaned soup by parts. A soup splits into closed shells
// (patches through two-face edges with no open edge, Soup_topology) and, per vertex-connected
// component, the faces in no closed shell. A closed shell's nesting depth is the number of other parts
// that contain it, decided by that part's generalized winding number at a few of the shell's vertices
// (|w| >= 1/2, so an open container counts), and only where the two do not intersect: the winding
// test first (some vertices in and some out is a crossing already), then exact triangle-triangle
// tests (CGAL's box intersection and Gt's do_intersect) on the pairs it calls nested. Triangles that
// share a vertex are not tested (touching at a vertex is not crossing), so a ball touching its
// cavity at one vertex is still nested. Only pairs whose boxes nest are looked at, found by CGAL's
// box intersection, so well-separated parts cost nothing.
//
// Cost: the winding numbers are exact sums over the container, or its own hierarchy when a container
// is asked often enough to pay for one; the exact tests touch only the triangles whose boxes overlap
// those of the other part. Both run only for pairs of parts whose boxes nest.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PART_NESTING_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PART_NESTING_H

#include <CGAL/Variational_implicit_3/Mesh_oracle_options.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>
#include <CGAL/Variational_implicit_3/internal/Oracle/Fast_winding_number.h>
#include <CGAL/Variational_implicit_3/internal/Soup_topology.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// The parts of a soup and how each faces.
struct Soup_parts
{
  std::vector<std::size_t> part;                 ///< per triangle
  std::vector<Part_orientation> info;            ///< per part
  std::vector<std::vector<std::size_t>> faces;   ///< per part: its triangles, ascending
  std::vector<CGAL::Bbox_3> box;                 ///< per part
  std::vector<double> scale;                     ///< per part: its box's diagonal
};

/// Parts numbered in the order of their first triangle: each closed patch, then per component the
/// triangles in no closed patch. Volumes (with each patch's minority faces turned back) about the
/// part's box centre.
inline Soup_parts split_into_parts(const std::vector<std::array<double, 3>>& xyz,
                                   const std::vector<std::array<std::size_t, 3>>& tris, const Soup_topology& T)
{
  Soup_parts S;
  const std::size_t nt = tris.size(), none = std::size_t(-1);
  std::vector<std::size_t> of_patch(T.number_of_patches, none), of_component(T.number_of_components, none);
  S.part.resize(nt);
  for(std::size_t t = 0; t < nt; ++t) {
    const bool closed = T.patch_closed[T.patch[t]] != 0;
    std::size_t& id = closed ? of_patch[T.patch[t]] : of_component[T.component[t]];
    if(id == none) {
      id = S.info.size();
      S.info.emplace_back();
      S.info.back().closed = closed;
      S.info.back().component = T.component[t];
      S.faces.emplace_back();
      S.box.emplace_back();
    }
    S.part[t] = id;
    S.faces[id].push_back(t);
    ++S.info[id].faces;
    for(std::size_t k = 0; k < 3; ++k) {
      const auto& p = xyz[tris[t][k]];
      S.box[id] += CGAL::Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
    }
  }
  S.scale.resize(S.info.size());
  for(std::size_t p = 0; p < S.info.size(); ++p) {
    const CGAL::Bbox_3& b = S.box[p];
    S.scale[p] = std::sqrt((b.xmax() - b.xmin()) * (b.xmax() - b.xmin()) + (b.ymax() - b.ymin()) * (b.ymax() - b.ymin()) +
                           (b.zmax() - b.zmin()) * (b.zmax() - b.zmin()));
  }
  for(std::size_t t = 0; t < nt; ++t) {
    const CGAL::Bbox_3& b = S.box[S.part[t]];
    const double o[3] = {0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax())};
    double v[3][3];
    for(std::size_t k = 0; k < 3; ++k)
      for(int d = 0; d < 3; ++d) v[k][d] = xyz[tris[t][k]][d] - o[d];
    const double det = v[0][0] * (v[1][1] * v[2][2] - v[1][2] * v[2][1]) - v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
                       v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
    S.info[S.part[t]].volume += T.consistent[t] * det / 6.0;
  }
  return S;
}

/// Which of the parts `shells` intersect part `container`: some triangle of the shell meets some
/// triangle of the container in more than a shared vertex or edge of the (welded) soup. One box
/// intersection for all of them, so that many shells in one large container cost about one pass.
template <class Gt>
std::vector<char> parts_intersect(const std::vector<typename Gt::Point_3>& P, const std::vector<std::array<std::size_t, 3>>& tris,
                                  const std::vector<std::size_t>& welded, const Soup_parts& S,
                                  const std::vector<std::size_t>& shells, std::size_t container)
{
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t> Box;
  std::vector<char> hit(shells.size(), 0);
  std::vector<std::size_t> slot(S.info.size(), std::size_t(-1));  // part -> its index in `shells`
  CGAL::Bbox_3 around;
  for(std::size_t k = 0; k < shells.size(); ++k) {
    slot[shells[k]] = k;
    around += S.box[shells[k]];
  }
  auto box_of = [&](std::size_t t) { return P[tris[t][0]].bbox() + P[tris[t][1]].bbox() + P[tris[t][2]].bbox(); };
  std::vector<Box> A, B;
  for(std::size_t s : shells)
    for(std::size_t t : S.faces[s]) {
      const CGAL::Bbox_3 bb = box_of(t);
      if(CGAL::do_overlap(bb, S.box[container])) A.emplace_back(bb, t);
    }
  for(std::size_t t : S.faces[container]) {
    const CGAL::Bbox_3 bb = box_of(t);
    if(CGAL::do_overlap(bb, around)) B.emplace_back(bb, t);
  }
  if(A.empty() || B.empty()) return hit;
  typename Gt::Do_intersect_3 do_intersect = Gt().do_intersect_3_object();
  CGAL::box_intersection_d(A.begin(), A.end(), B.begin(), B.end(), [&](const Box& x, const Box& y) {
    char& h = hit[slot[S.part[x.info()]]];
    if(h) return;
    const auto &s = tris[x.info()], &t = tris[y.info()];
    for(std::size_t i = 0; i < 3; ++i)
      for(std::size_t j = 0; j < 3; ++j)
        if(welded[s[i]] == welded[t[j]]) return;  // touching at a shared vertex (or edge)
    if(do_intersect(typename Gt::Triangle_3(P[s[0]], P[s[1]], P[s[2]]), typename Gt::Triangle_3(P[t[0]], P[t[1]], P[t[2]])))
      h = 1;
  });
  return hit;
}

/// Fills each closed shell's `depth` and `crossings` (see `Part_orientation`).
template <class Gt>
void measure_nesting(const std::vector<typename Gt::Point_3>& P, const std::vector<std::array<double, 3>>& xyz,
                     const std::vector<std::array<std::size_t, 3>>& tris, const Soup_topology& T, Soup_parts& S)
{
  const std::size_t np = S.info.size(), none = std::size_t(-1), shared = std::size_t(-2);
  if(np < 2) return;

  // Pairs (shell s, part c) with box(s) inside box(c), through CGAL's box intersection.
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t> Box;
  std::vector<Box> shells, all;
  for(std::size_t p = 0; p < np; ++p) {
    all.emplace_back(S.box[p], p);
    if(S.info[p].closed) shells.emplace_back(S.box[p], p);
  }
  if(shells.empty()) return;
  auto inside_box = [](const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) {
    return a.xmin() >= b.xmin() && a.ymin() >= b.ymin() && a.zmin() >= b.zmin() && a.xmax() <= b.xmax() &&
           a.ymax() <= b.ymax() && a.zmax() <= b.zmax();
  };
  std::vector<std::pair<std::size_t, std::size_t>> candidates;  // (container, shell)
  CGAL::box_intersection_d(shells.begin(), shells.end(), all.begin(), all.end(), [&](const Box& s, const Box& c) {
    if(s.info() != c.info() && inside_box(S.box[s.info()], S.box[c.info()])) candidates.emplace_back(c.info(), s.info());
  }, std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED, CGAL::Box_intersection_d::COMPLETE);
  if(candidates.empty()) return;
  std::sort(candidates.begin(), candidates.end());

  // Up to 8 vertices of each shell, spread over its faces, that no other part uses.
  std::vector<std::size_t> vertex_part(xyz.size(), none);
  for(std::size_t t = 0; t < tris.size(); ++t)
    for(std::size_t k = 0; k < 3; ++k) {
      std::size_t& v = vertex_part[T.welded[tris[t][k]]];
      v = (v == none || v == S.part[t]) ? S.part[t] : shared;
    }
  std::map<std::size_t, std::vector<std::size_t>> samples;
  for(const auto& c : candidates) {
    auto it = samples.find(c.second);
    if(it != samples.end()) continue;
    std::vector<std::size_t>& out = samples[c.second];
    const std::vector<std::size_t>& faces = S.faces[c.second];
    const std::size_t step = (std::max)(std::size_t(1), faces.size() / 8);
    for(std::size_t k = 0; k < faces.size() && out.size() < 8; k += step)
      for(std::size_t j = 0; j < 3; ++j) {
        const std::size_t v = tris[faces[k]][j];
        if(vertex_part[T.welded[v]] != shared) { out.push_back(v); break; }
      }
  }

  // The container's winding number at the samples: an exact sum, or its own hierarchy when asked
  // often enough to pay for one (a build costs about as much as 30 exact sums).
  for(std::size_t i = 0; i < candidates.size();) {
    const std::size_t c = candidates[i].first;
    std::size_t j = i, queries = 0;
    for(; j < candidates.size() && candidates[j].first == c; ++j) queries += samples[candidates[j].second].size();
    const std::vector<std::size_t>& faces = S.faces[c];
    Fast_winding_number fwn;
    const bool hierarchical = queries > 30;
    if(hierarchical) {
      std::vector<std::array<std::size_t, 3>> sub;
      std::vector<signed char> sign;
      for(std::size_t t : faces) { sub.push_back(tris[t]); sign.push_back(T.consistent[t]); }
      fwn.build(xyz, sub, sign);
    }
    auto winding = [&](const std::array<double, 3>& q) {
      double r, o = 0;
      if(hierarchical) {
        fwn.template evaluate<Fast_winding_number::ORIENTED>(q.data(), r, o);
        return o;
      }
      for(std::size_t t : faces)
        o += T.consistent[t] * triangle_solid_angle(xyz[tris[t][0]].data(), xyz[tris[t][1]].data(), xyz[tris[t][2]].data(), q.data());
      return o * Fast_winding_number::inv_4pi;
    };
    std::vector<std::size_t> inside;  // shells whose every sample is inside: nested unless they intersect
    for(; i < j; ++i) {
      const std::size_t s = candidates[i].second;
      const std::vector<std::size_t>& q = samples[s];
      if(q.empty()) continue;
      std::size_t in = 0;
      for(std::size_t v : q) in += std::abs(winding(xyz[v])) >= 0.5 ? 1 : 0;
      if(in == 0) continue;
      if(in < q.size()) ++S.info[s].crossings;
      else inside.push_back(s);
    }
    const std::vector<char> crossing = parts_intersect<Gt>(P, tris, T.welded, S, inside, c);
    for(std::size_t k = 0; k < inside.size(); ++k) ++(crossing[k] ? S.info[inside[k]].crossings : S.info[inside[k]].depth);
  }
}

/// Per-triangle orientation signs for `mode`, and each part's `turned` and `reason`.
inline std::vector<signed char> orientation_signs(Orientation_handling mode, const Soup_topology& T, Soup_parts& S)
{
  const std::size_t nt = S.part.size();
  std::vector<signed char> sign(nt, 1);
  if(mode == Orientation_handling::as_given) {
    for(Part_orientation& p : S.info) p.reason = "as given";
    return sign;
  }
  auto tiny = [](double scale) { return 1e-9 * scale * scale * scale; };
  double total = 0;
  for(double v : T.component_volume_fixed) total += v;
  for(std::size_t p = 0; p < S.info.size(); ++p) {
    Part_orientation& I = S.info[p];
    const std::size_t c = I.component;
    if(mode == Orientation_handling::global) {
      I.turned = total < 0;
      I.reason = I.turned ? "turned: the whole mesh encloses negative volume" : "as given: the whole mesh encloses positive volume";
    } else if(mode == Orientation_handling::per_component) {
      I.turned = T.component_volume_fixed[c] < -tiny(T.component_scale[c]);
      I.reason = I.turned ? "turned: its component encloses negative volume" : "as given: its component encloses non-negative volume";
    } else if(!I.closed || I.depth == 0) {
      I.turned = I.volume < -tiny(S.scale[p]);
      const std::string what = !I.closed ? "not a closed shell" : I.crossings ? "a closed shell that only crosses others" : "a closed shell inside no other part";
      I.reason = (I.turned ? "turned outward: " : "outward as given: ") + what;
    } else {
      const bool outward = I.depth % 2 == 0;
      I.turned = (outward ? I.volume < -tiny(S.scale[p]) : I.volume > tiny(S.scale[p]));
      I.reason = std::string(I.turned ? "turned " : "") + (outward ? "outward" : "inward") + (I.turned ? "" : " as given") +
                 ": inside " + std::to_string(I.depth) + " other part" + (I.depth > 1 ? "s" : "") +
                 (outward ? " (a solid in a cavity)" : " (a cavity)");
    }
  }
  for(std::size_t t = 0; t < nt; ++t) sign[t] = static_cast<signed char>(T.consistent[t] * (S.info[S.part[t]].turned ? -1 : 1));
  return sign;
}

/// What nesting adds to the facts of the input as given: the cavities, and "with cavities" for a
/// consistent input whose every part already faces as the nesting rule asks, some closed shell inward.
inline void describe_cavities(const std::vector<Part_orientation>& parts, Mesh_facts& facts)
{
  bool as_nesting_asks = facts.inconsistent_edges == 0 && facts.orientation != Mesh_orientation::undetermined;
  facts.cavities = 0;
  for(const Part_orientation& p : parts) {
    const bool inward = p.closed && p.depth % 2 == 1;
    facts.cavities += inward ? 1 : 0;
    if(inward ? !(p.volume < 0) : !(p.volume > 0)) as_nesting_asks = false;
  }
  if(as_nesting_asks && facts.cavities > 0) facts.orientation = Mesh_orientation::with_cavities;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PART_NESTING_H
