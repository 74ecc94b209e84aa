// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Internal: connectivity of a cleaned triangle soup after welding exactly-coincident vertices:
// edges (boundary, manifold, non-manifold), non-manifold vertices, boundary loops, connected
// components, per-face orientation consistency inside edge-connected patches, which patches are closed
// shells, per-component signed volumes. Everything is O(n log n) and deterministic (sorting, no hashing).

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SOUP_TOPOLOGY_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SOUP_TOPOLOGY_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Union-find with path halving; the smaller index becomes the root (deterministic).
class Union_find
{
public:
  explicit Union_find(std::size_t n = 0) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x) { parent_[x] = parent_[parent_[x]]; x = parent_[x]; }
    return x;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) return;
    if(a < b) parent_[b] = a; else parent_[a] = b;
  }
private:
  std::vector<std::size_t> parent_;
};

/// Welded vertex ids: exactly-coincident points get the id of the first of them (in index order).
/// `coords(i)` returns an `std::array<double,3>`. Returns the number of duplicates merged.
template <class Coords>
std::size_t weld_exact(std::size_t n, const Coords& coords, std::vector<std::size_t>& welded)
{
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::vector<std::array<double, 3>> c(n);
  for(std::size_t i = 0; i < n; ++i) c[i] = coords(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if(c[a] != c[b]) return c[a] < c[b];
    return a < b;
  });
  welded.assign(n, 0);
  std::size_t duplicates = 0;
  for(std::size_t k = 0; k < n;) {
    std::size_t e = k + 1;
    while(e < n && c[order[e]] == c[order[k]]) ++e;
    for(std::size_t j = k; j < e; ++j) welded[order[j]] = order[k]; // order[k] is the smallest index
    duplicates += e - k - 1;
    k = e;
  }
  return duplicates;
}

/// What the analysis finds; see `Mesh_facts` for the meaning of the counts.
struct Soup_topology
{
  std::vector<std::size_t> welded;           ///< per vertex: welded id (a vertex index)
  std::size_t duplicate_vertices = 0;
  std::vector<std::size_t> component;        ///< per triangle: component index in [0, number_of_components)
  std::size_t number_of_components = 0;
  std::vector<std::size_t> patch;            ///< per triangle: edge-connected patch (through manifold edges)
  std::size_t number_of_patches = 0;
  std::vector<char> patch_closed;            ///< per patch: a closed, orientable shell (every edge joins two of its faces)
  std::vector<signed char> consistent;       ///< per triangle: -1 if it disagrees with its patch's (area) majority
  std::size_t minority_faces = 0;            ///< triangles with consistent == -1
  std::vector<double> component_volume;      ///< as the faces give it, about the component's box centre
  std::vector<double> component_volume_fixed;///< after the minority faces are flipped
  std::vector<double> component_scale;       ///< diagonal of the component's bounding box
  std::size_t boundary_edges = 0, boundary_loops = 0, manifold_edges = 0, non_manifold_edges = 0;
  std::size_t inconsistent_edges = 0, non_manifold_vertices = 0, edges = 0, vertices = 0;

  /// V - E + F of the welded soup of `faces` triangles.
  long euler_characteristic(std::size_t faces) const { return long(vertices) - long(edges) + long(faces); }
};

/// Analyses triangles `tris` over points whose coordinates `coords(i)` gives.
template <class Coords>
Soup_topology analyze_soup(std::size_t number_of_points, const Coords& coords,
                           const std::vector<std::array<std::size_t, 3>>& tris)
{
  Soup_topology T;
  T.duplicate_vertices = weld_exact(number_of_points, coords, T.welded);
  const std::vector<std::size_t>& W = T.welded;
  const std::size_t nt = tris.size();

  // --- half-edge records sorted by undirected edge
  struct Rec { std::size_t a, b, t; unsigned char k; bool fwd; };
  std::vector<Rec> recs;
  recs.reserve(3 * nt);
  for(std::size_t t = 0; t < nt; ++t)
    for(unsigned char k = 0; k < 3; ++k) {
      std::size_t u = W[tris[t][k]], v = W[tris[t][(k + 1) % 3]];
      recs.push_back(u < v ? Rec{u, v, t, k, true} : Rec{v, u, t, k, false});
    }
  std::sort(recs.begin(), recs.end(), [](const Rec& x, const Rec& y) {
    if(x.a != y.a) return x.a < y.a;
    if(x.b != y.b) return x.b < y.b;
    return x.t < y.t;
  });

  // corner index 3t+k: the corner of triangle t at its k-th vertex
  auto corner_at = [&](std::size_t t, std::size_t w) -> std::size_t {
    for(std::size_t k = 0; k < 3; ++k) if(W[tris[t][k]] == w) return 3 * t + k;
    return 3 * t;
  };
  Union_find corners(3 * nt);
  Union_find boundary_uf(number_of_points);
  std::vector<char> on_boundary(number_of_points, 0);
  std::vector<char> on_nm_edge(number_of_points, 0);
  std::vector<std::size_t> adj_count(nt + 1, 0);
  std::vector<char> open_edge(nt, 0);  // per triangle: an edge that is a boundary or joins more than two faces
  struct Link { std::size_t s, t; bool same; };
  std::vector<Link> links;
  links.reserve(3 * nt / 2 + 1);
  for(std::size_t i = 0; i < recs.size();) {
    std::size_t j = i + 1;
    while(j < recs.size() && recs[j].a == recs[i].a && recs[j].b == recs[i].b) ++j;
    ++T.edges;
    const std::size_t m = j - i;
    if(m == 1) {
      ++T.boundary_edges;
      open_edge[recs[i].t] = 1;
      boundary_uf.unite(recs[i].a, recs[i].b);
      on_boundary[recs[i].a] = on_boundary[recs[i].b] = 1;
    } else if(m == 2) {
      ++T.manifold_edges;
      const Rec &x = recs[i], &y = recs[i + 1];
      const bool consistent = x.fwd != y.fwd;
      if(!consistent) ++T.inconsistent_edges;
      if(x.t != y.t) {
        links.push_back(Link{x.t, y.t, consistent});
        corners.unite(corner_at(x.t, x.a), corner_at(y.t, x.a));
        corners.unite(corner_at(x.t, x.b), corner_at(y.t, x.b));
      } else {
        open_edge[x.t] = 1;
      }
    } else {
      ++T.non_manifold_edges;
      for(std::size_t k = i; k < j; ++k) open_edge[recs[k].t] = 1;
      on_nm_edge[recs[i].a] = on_nm_edge[recs[i].b] = 1;
    }
    i = j;
  }

  // --- non-manifold vertices: more than one fan of corners around a (welded) vertex
  {
    std::vector<std::pair<std::size_t, std::size_t>> vr;
    vr.reserve(3 * nt);
    for(std::size_t t = 0; t < nt; ++t)
      for(std::size_t k = 0; k < 3; ++k) vr.emplace_back(W[tris[t][k]], corners.find(3 * t + k));
    std::sort(vr.begin(), vr.end());
    vr.erase(std::unique(vr.begin(), vr.end()), vr.end());
    for(std::size_t i = 0; i < vr.size();) {
      std::size_t j = i + 1;
      while(j < vr.size() && vr[j].first == vr[i].first) ++j;
      ++T.vertices;
      if(j - i > 1 && !on_nm_edge[vr[i].first]) ++T.non_manifold_vertices; // not merely on a non-manifold edge
      i = j;
    }
  }
  {
    std::vector<char> seen(number_of_points, 0);
    for(std::size_t v = 0; v < number_of_points; ++v)
      if(on_boundary[v]) {
        std::size_t r = boundary_uf.find(v);
        if(!seen[r]) { seen[r] = 1; ++T.boundary_loops; }
      }
  }

  // --- components: triangles connected through shared (welded) vertices
  {
    Union_find uf(number_of_points);
    for(const auto& t : tris) { uf.unite(W[t[0]], W[t[1]]); uf.unite(W[t[0]], W[t[2]]); }
    std::vector<std::size_t> id(number_of_points, std::size_t(-1));
    T.component.resize(nt);
    for(std::size_t t = 0; t < nt; ++t) {
      std::size_t r = uf.find(W[tris[t][0]]);
      if(id[r] == std::size_t(-1)) id[r] = T.number_of_components++;
      T.component[t] = id[r];
    }
  }

  // --- patches with consistent orientation propagated through manifold edges (BFS, deterministic)
  for(const Link& l : links) { ++adj_count[l.s + 1]; ++adj_count[l.t + 1]; }
  for(std::size_t t = 0; t < nt; ++t) adj_count[t + 1] += adj_count[t];
  std::vector<std::pair<std::size_t, bool>> adj(adj_count[nt]);
  {
    std::vector<std::size_t> fill(adj_count.begin(), adj_count.end() - 1);
    for(const Link& l : links) { adj[fill[l.s]++] = {l.t, l.same}; adj[fill[l.t]++] = {l.s, l.same}; }
  }
  std::vector<signed char> orient(nt, 0);
  T.patch.assign(nt, 0);
  std::vector<double> area_plus, area_minus;
  std::vector<std::size_t> queue;
  queue.reserve(nt);
  auto tri_area = [&](std::size_t t) {
    auto a = coords(tris[t][0]), b = coords(tris[t][1]), c = coords(tris[t][2]);
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  };
  for(std::size_t s = 0; s < nt; ++s) {
    if(orient[s] != 0) continue;
    const std::size_t p = T.number_of_patches++;
    area_plus.push_back(0); area_minus.push_back(0);
    orient[s] = 1;
    queue.clear();
    queue.push_back(s);
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const std::size_t t = queue[q];
      T.patch[t] = p;
      (orient[t] > 0 ? area_plus[p] : area_minus[p]) += tri_area(t);
      for(std::size_t e = adj_count[t]; e < adj_count[t + 1]; ++e) {
        const std::size_t n = adj[e].first;
        if(orient[n] != 0) continue;
        orient[n] = adj[e].second ? orient[t] : static_cast<signed char>(-orient[t]);
        queue.push_back(n);
      }
    }
  }
  // a closed shell: no open edge, and orientable (every link agrees with the propagated orientation)
  T.patch_closed.assign(T.number_of_patches, 1);
  for(std::size_t t = 0; t < nt; ++t)
    if(open_edge[t]) T.patch_closed[T.patch[t]] = 0;
  for(const Link& l : links)
    if((orient[l.s] == orient[l.t]) != l.same) T.patch_closed[T.patch[l.s]] = 0;
  T.consistent.resize(nt);
  for(std::size_t t = 0; t < nt; ++t) {
    const std::size_t p = T.patch[t];
    const signed char majority = area_plus[p] >= area_minus[p] ? 1 : -1;
    T.consistent[t] = static_cast<signed char>(orient[t] * majority);
    if(T.consistent[t] < 0) ++T.minority_faces;
  }

  // --- per component signed volumes about the component's bounding-box centre
  const std::size_t nc = T.number_of_components;
  std::vector<std::array<double, 6>> box(nc, {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL});
  for(std::size_t t = 0; t < nt; ++t)
    for(std::size_t k = 0; k < 3; ++k) {
      auto p = coords(tris[t][k]);
      auto& b = box[T.component[t]];
      for(int d = 0; d < 3; ++d) { b[d] = (std::min)(b[d], p[d]); b[d + 3] = (std::max)(b[d + 3], p[d]); }
    }
  T.component_volume.assign(nc, 0.0);
  T.component_volume_fixed.assign(nc, 0.0);
  T.component_scale.assign(nc, 0.0);
  for(std::size_t c = 0; c < nc; ++c) {
    double s = 0;
    for(int d = 0; d < 3; ++d) s += (box[c][d + 3] - box[c][d]) * (box[c][d + 3] - box[c][d]);
    T.component_scale[c] = std::sqrt(s);
  }
  for(std::size_t t = 0; t < nt; ++t) {
    const auto& b = box[T.component[t]];
    const double o[3] = {0.5 * (b[0] + b[3]), 0.5 * (b[1] + b[4]), 0.5 * (b[2] + b[5])};
    auto A = coords(tris[t][0]), B = coords(tris[t][1]), C = coords(tris[t][2]);
    double a[3], bb[3], c[3];
    for(int d = 0; d < 3; ++d) { a[d] = A[d] - o[d]; bb[d] = B[d] - o[d]; c[d] = C[d] - o[d]; }
    const double det = a[0] * (bb[1] * c[2] - bb[2] * c[1]) - a[1] * (bb[0] * c[2] - bb[2] * c[0]) +
                       a[2] * (bb[0] * c[1] - bb[1] * c[0]);
    T.component_volume[T.component[t]] += det / 6.0;
    T.component_volume_fixed[T.component[t]] += T.consistent[t] * det / 6.0;
  }
  return T;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SOUP_TOPOLOGY_H
