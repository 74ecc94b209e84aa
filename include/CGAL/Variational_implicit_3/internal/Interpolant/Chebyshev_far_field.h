// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fast evaluation of s(x) = sum_i w_i |x - c_i|^3 by interpolating, in each cell of an octree over
// the query region, the far field of the cell: the part of s due to centres outside the cell grown
// by its own width on every side. That part is smooth over the cell (its nearest centre is at least
// a cell width away) and, for fitted models, small: their weights are large and cancel (sum |w_i|
// ~ 1e8 for an O(1) sum), so an expansion about a cluster of *centres* (a multipole, a treecode)
// carries the cluster's large field and needs 1e-9...1e-12 relative accuracy, while the far field
// seen from a cell of *query points* near the surface is the total minus the cell's own
// neighbourhood, 1 to 100 in size. A tensor Chebyshev interpolant of degree 8 reaches 2-5e-9 of the
// diagonal on cells of 1/64 of the domain (measured on fitted fandisk, 15,109 centres), where a
// treecode at 1e-7 accepts no cluster at all. A call is then a leaf lookup, a Chebyshev sum over
// the leaf's coefficients and a direct SIMD sum over the leaf's neighbourhood (at most
// `leaf_centres`), whatever N.
//
// Building, top down: a child's far field at its Chebyshev nodes is its parent's interpolant there
// plus the centres in the parent's neighbourhood but not in the child's, summed directly. Each
// interpolant's error is estimated by the |coefficients| of its highest degree; the estimates add
// up along the path from the root. Large cells carry large far fields and get high degrees (up to
// 16), small ones low: the first child starts two degrees below its parent, its siblings where it
// ended, and each goes up until its own estimate is within an eighth of the bound. A cell whose
// accumulated estimate still exceeds the bound recomputes its far field from all its far centres;
// a leaf that still exceeds it (centres too dense to separate at the deepest level) sums everything
// directly. Leaves keep only the degrees they need. The coarse levels are built one cell after
// the other (their sums are long and run in parallel over the nodes); below them, each cell whose
// neighbourhood holds at most 16 leaves' worth of centres roots a subtree built as a task of its
// own, into arrays of its own, and the subtrees are put together in the order they were left, so
// the tree is the same on any number of threads. This is the downward pass of a
// kernel-independent fast multipole method (Fong and Darve's black-box FMM interpolates the same
// way) without its upward pass, whose compressed sources would bring the cancellation back: each
// centre is summed directly at the nodes of the cells around it, level by level, so a build costs
// about as much as a million direct evaluations.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHEBYSHEV_FAR_FIELD_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHEBYSHEV_FAR_FIELD_H

#include <CGAL/Variational_implicit_3/internal/Interpolant/chebyshev_contraction.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Chebyshev_far_field
{
public:
  static constexpr int max_degree = chebyshev_contraction_max_terms - 1;

  /// Options of the evaluator.
  struct Options
  {
    double error_bound = 1e-7;      ///< the target on |error| of values (the interpolant's gradient is
                                    ///< worse by about degree^2 / cell width: gradients sum directly)
    int leaf_degree = 6;            ///< the lowest degree a cell starts from (2..16)
    std::size_t leaf_centres = 512; ///< cells whose neighbourhood has at most this many centres are leaves
    int max_depth = 10;             ///< the deepest level of the octree (cells of 1/1024 of the domain)
  };

  /// Builds the octree over a cube holding the centres of `c` (copied) and the box [qlo, qhi] of
  /// the points that will be evaluated (others are summed directly).
  Chebyshev_far_field(const Cubic_centers_view& c, const std::array<double, 3>& qlo, const std::array<double, 3>& qhi,
                      const Options& o)
    : options_(o), x_(c.x, c.x + c.n), y_(c.y, c.y + c.n), z_(c.z, c.z + c.n), w_(c.w, c.w + c.n)
  {
    options_.leaf_degree = std::max(2, std::min(options_.leaf_degree, max_degree));
    std::array<double, 3> lo = qlo, hi = qhi;
    for(std::size_t i = 0; i < c.n; ++i) {
      const double q[3] = {c.x[i], c.y[i], c.z[i]};
      for(int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], q[a]); hi[a] = std::max(hi[a], q[a]); }
    }
    size_ = 0;
    for(int a = 0; a < 3; ++a) size_ = std::max(size_, hi[a] - lo[a]);
    size_ = size_ > 0 ? 1.01 * size_ : 1.0;
    for(int a = 0; a < 3; ++a) lo_[a] = (lo[a] + hi[a] - size_) / 2;
    for(int p = 1; p <= max_degree; ++p) to_coefficients_[p] = dct_matrix(p);
    std::vector<std::uint32_t> all(c.n);
    for(std::size_t i = 0; i < c.n; ++i) all[i] = std::uint32_t(i);
    // The coarse levels one cell after the other (their direct sums are long and run in parallel
    // over the nodes), then the subtrees below them in parallel, each into a part of its own.
    std::vector<Part> parts(1);
    std::vector<Subtree> subtrees;
    parts[0].nodes.push_back(Node{});
    build(parts[0], 0, lo_, size_, 0, all, Cell{1, std::vector<double>(8, 0.0), 0.0}, &subtrees);
    parts.resize(1 + subtrees.size());
    parallel_for_ranges(subtrees.size(), 1, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) {
        Subtree& t = subtrees[i];
        parts[i + 1].nodes.push_back(Node{});
        build(parts[i + 1], 0, t.lo, t.size, t.depth, t.near, t.field, nullptr);
        t.near = std::vector<std::uint32_t>();
        t.field.c = std::vector<double>();
      }
    });
    assemble(parts, subtrees);
  }

  // The leaves point into the evaluator's own arrays.
  Chebyshev_far_field(const Chebyshev_far_field&) = delete;
  Chebyshev_far_field& operator=(const Chebyshev_far_field&) = delete;

  std::size_t number_of_cells() const { return nodes_.size(); }
  std::size_t number_of_leaves() const { return leaves_.size(); }
  /// Leaves that sum every centre directly (their far field could not be brought within the bound).
  std::size_t number_of_direct_leaves() const { return direct_leaves_; }
  /// Cells whose far field was recomputed from all their far centres.
  std::size_t number_of_fresh_starts() const { return fresh_starts_; }
  /// The largest error estimate (summed along the path from the root) of any interpolating leaf.
  double largest_estimate() const { return largest_estimate_; }
  /// Bytes held (centres, coefficients, neighbourhoods, the tree).
  std::size_t memory() const
  {
    std::size_t doubles = 4 * x_.size();
    for(const Leaf_arrays& a : arrays_) doubles += a.coefficients.size() + 4 * a.near_x.size();
    return 8 * doubles + sizeof(Node) * nodes_.size() + sizeof(Leaf) * leaves_.size();
  }

  /// True if p lies in a cell that interpolates (not outside the octree, not a leaf summing directly).
  bool interpolates(double px, double py, double pz) const
  {
    const Leaf* L = locate(px, py, pz);
    return L != nullptr && !L->direct;
  }

  /// s(p).
  double value(double px, double py, double pz) const
  {
    const Leaf* L = locate(px, py, pz);
    if(L == nullptr || L->direct) return cubic_sum(all(), px, py, pz);
    std::array<double, max_degree + 1> T[3];
    const double q[3] = {px, py, pz};
    for(int a = 0; a < 3; ++a) chebyshev(L->degree, local(q[a], *L, a), T[a].data());
    return chebyshev_contraction(L->degree + 1, L->c, T[0].data(), T[1].data(), T[2].data()) +
           cubic_sum(L->near, px, py, pz);
  }

private:
  struct Node
  {
    std::int32_t child = -1;  // first of 8 consecutive children, -1 for a leaf
    std::int32_t leaf = -1;
  };
  struct Leaf
  {
    std::array<double, 3> lo;
    double size;
    int degree;
    bool direct;
    const double* c;          // (degree + 1)^3 coefficients
    Cubic_centers_view near;  // the neighbourhood, copied (contiguous for SIMD)
    // Where c and near are in the arrays of the part that built the leaf; the pointers are set
    // once every part is complete.
    std::size_t part, c_offset, near_begin, near_end;
  };
  // The arrays the leaves of one part point into.
  struct Leaf_arrays
  {
    std::vector<double> coefficients, near_x, near_y, near_z, near_w;
  };
  // What building a subtree produces: its cells (indices local to the part, its root first), its
  // leaves and their arrays, and its counts.
  struct Part
  {
    std::vector<Node> nodes;
    std::vector<Leaf> leaves;
    Leaf_arrays arrays;
    std::size_t direct_leaves = 0, fresh_starts = 0;
    double largest_estimate = 0;
  };
  // A cell's far field during the build: Chebyshev coefficients c[i][j][k], i, j, k <= degree.
  struct Cell
  {
    int degree;
    std::vector<double> c;
    double error;  // the estimates summed along the path from the root
  };
  typedef std::vector<double> Matrix;  // row-major
  // A cell left by the coarse levels' build for the parallel phase, with what its build needs.
  struct Subtree
  {
    std::int32_t node;
    std::array<double, 3> lo;
    double size;
    int depth;
    std::vector<std::uint32_t> near;
    Cell field;
  };

  Cubic_centers_view all() const { return {x_.data(), y_.data(), z_.data(), w_.data(), x_.size()}; }

  static double local(double x, const Leaf& L, int a)
  {
    return std::max(-1.0, std::min(1.0, 2 * (x - L.lo[a]) / L.size - 1));
  }

  const Leaf* locate(double px, double py, double pz) const
  {
    double lo[3] = {lo_[0], lo_[1], lo_[2]};
    const double q[3] = {px, py, pz};
    for(int a = 0; a < 3; ++a)
      if(!(q[a] >= lo[a] && q[a] <= lo[a] + size_)) return nullptr;  // outside, or not finite
    double s = size_;
    std::int32_t k = 0;
    while(nodes_[k].child >= 0) {
      s /= 2;
      int octant = 0;
      for(int a = 0; a < 3; ++a)
        if(q[a] >= lo[a] + s) { octant |= 1 << a; lo[a] += s; }
      k = nodes_[k].child + octant;
    }
    return &leaves_[nodes_[k].leaf];
  }

  // T_k(t), k = 0..p.
  static void chebyshev(int p, double t, double* T)
  {
    T[0] = 1;
    if(p >= 1) T[1] = t;
    for(int k = 1; k < p; ++k) T[k + 1] = 2 * t * T[k] - T[k - 1];
  }

  static double node(int p, int i) { return std::cos(M_PI * double(i) / p); }

  // Values at the nodes t_i = cos(pi i / p) -> Chebyshev coefficients (DCT-I), (p+1) x (p+1).
  static Matrix dct_matrix(int p)
  {
    const int n = p + 1;
    Matrix M(std::size_t(n) * n);
    for(int k = 0; k < n; ++k)
      for(int i = 0; i < n; ++i) {
        const double hi = (i == 0 || i == p) ? 0.5 : 1, hk = (k == 0 || k == p) ? 0.5 : 1;
        M[std::size_t(k) * n + i] = 2.0 / p * hi * hk * std::cos(M_PI * double(i) * k / p);
      }
    return M;
  }

  // Coefficients of degree P -> values at the nodes of degree p of the lower (h = 0) or upper half.
  static Matrix half_matrix(int P, int p, int h)
  {
    Matrix M(std::size_t(p + 1) * (P + 1));
    std::array<double, max_degree + 1> T;
    for(int i = 0; i <= p; ++i) {
      const double t = node(p, i);
      chebyshev(P, h == 0 ? (t - 1) / 2 : (t + 1) / 2, T.data());
      for(int k = 0; k <= P; ++k) M[std::size_t(i) * (P + 1) + k] = T[k];
    }
    return M;
  }

  // out[r0][r1][r2] = sum M0[r0][i] M1[r1][j] M2[r2][k] in[i][j][k]; in is m^3, each M r x m.
  static void tensor_apply(const Matrix& M0, const Matrix& M1, const Matrix& M2, std::size_t m,
                           const std::vector<double>& in, std::vector<double>& out)
  {
    const std::size_t r = M0.size() / m;
    std::vector<double> a(m * m * r), b(m * r * r);
    for(std::size_t ij = 0; ij < m * m; ++ij)  // axis 2
      for(std::size_t q = 0; q < r; ++q) {
        double s = 0;
        for(std::size_t k = 0; k < m; ++k) s += M2[q * m + k] * in[ij * m + k];
        a[ij * r + q] = s;
      }
    for(std::size_t i = 0; i < m; ++i)  // axis 1
      for(std::size_t q = 0; q < r; ++q)
        for(std::size_t k = 0; k < r; ++k) {
          double s = 0;
          for(std::size_t j = 0; j < m; ++j) s += M1[q * m + j] * a[(i * m + j) * r + k];
          b[(i * r + q) * r + k] = s;
        }
    out.assign(r * r * r, 0);
    for(std::size_t q = 0; q < r; ++q)  // axis 0
      for(std::size_t i = 0; i < m; ++i) {
        const double f = M0[q * m + i];
        for(std::size_t jk = 0; jk < r * r; ++jk) out[q * r * r + jk] += f * b[i * r * r + jk];
      }
  }

  // The part of the coefficients of degree above q in some axis (what truncating at q drops, and
  // for q = degree - 1 the estimate of the interpolant's error: the coefficients of a function
  // analytic around the cell decay geometrically, so what lies beyond the last degree is about
  // the size of the last).
  static double tail(const Cell& c, int q)
  {
    const int n = c.degree + 1;
    double e = 0;
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j)
        for(int k = 0; k < n; ++k)
          if(std::max(i, std::max(j, k)) > q) e += std::abs(c.c[(std::size_t(i) * n + j) * n + k]);
    return e;
  }

  // Adds to `values` (at the nodes of degree p of the cell lo + [0, s]^3) the sum over centres `ids`.
  void add_direct(const std::array<double, 3>& lo, double s, int p, const std::vector<std::uint32_t>& ids,
                  std::vector<double>& values) const
  {
    if(ids.empty()) return;
    std::vector<double> gx(ids.size()), gy(ids.size()), gz(ids.size()), gw(ids.size());
    for(std::size_t i = 0; i < ids.size(); ++i) {
      gx[i] = x_[ids[i]]; gy[i] = y_[ids[i]]; gz[i] = z_[ids[i]]; gw[i] = w_[ids[i]];
    }
    const Cubic_centers_view v{gx.data(), gy.data(), gz.data(), gw.data(), ids.size()};
    const int n = p + 1;
    std::array<double, max_degree + 1> xs;
    for(int a = 0; a < n; ++a) xs[a] = (node(p, a) + 1) / 2 * s;
    // The nodes in parallel where the work is worth a task (the coarse levels: thousands of centres).
    const std::size_t grain = std::max<std::size_t>(1, 200000 / ids.size());
    parallel_for_ranges(std::size_t(n) * n * n, grain, [&](std::size_t b, std::size_t e) {
      for(std::size_t ijk = b; ijk < e; ++ijk) {
        const std::size_t i = ijk / (std::size_t(n) * n), j = ijk / std::size_t(n) % std::size_t(n), k = ijk % std::size_t(n);
        values[ijk] += cubic_sum(v, lo[0] + xs[i], lo[1] + xs[j], lo[2] + xs[k]);
      }
    });
  }

  // Splits `from` into the centres of the cell's neighbourhood (lo + [0, s]^3 grown by s on every
  // side) and the others.
  void split_near(const std::array<double, 3>& lo, double s, const std::vector<std::uint32_t>& from,
                  std::vector<std::uint32_t>& near, std::vector<std::uint32_t>* far) const
  {
    for(std::uint32_t i : from) {
      const bool inside = x_[i] >= lo[0] - s && x_[i] <= lo[0] + 2 * s && y_[i] >= lo[1] - s &&
                          y_[i] <= lo[1] + 2 * s && z_[i] >= lo[2] - s && z_[i] <= lo[2] + 2 * s;
      if(inside) near.push_back(i);
      else if(far != nullptr) far->push_back(i);
    }
  }

  // The far field of child cell lo + [0, s]^3 (octant `octant` of `parent`) at degree p: the parent's
  // interpolant there plus the centres `added` (in the parent's neighbourhood, not in the child's).
  Cell child_field(const Cell& parent, int octant, const std::array<double, 3>& lo, double s, int p,
                   const std::vector<std::uint32_t>& added) const
  {
    const int P = parent.degree;
    std::vector<double> values;
    tensor_apply(half_matrix(P, p, octant & 1), half_matrix(P, p, (octant >> 1) & 1),
                 half_matrix(P, p, (octant >> 2) & 1), std::size_t(P + 1), parent.c, values);
    add_direct(lo, s, p, added, values);
    Cell c{p, {}, parent.error};
    tensor_apply(to_coefficients_[p], to_coefficients_[p], to_coefficients_[p], std::size_t(p + 1), values, c.c);
    c.error += tail(c, p - 1);
    return c;
  }

  // The far field of cell lo + [0, s]^3 from all its far centres, at degree p.
  Cell fresh_field(const std::array<double, 3>& lo, double s, int p) const
  {
    std::vector<std::uint32_t> everything(x_.size()), unused, far;
    for(std::size_t i = 0; i < x_.size(); ++i) everything[i] = std::uint32_t(i);
    split_near(lo, s, everything, unused, &far);
    std::vector<double> values(std::size_t(p + 1) * (p + 1) * (p + 1), 0.0);
    add_direct(lo, s, p, far, values);
    Cell c{p, {}, 0.0};
    tensor_apply(to_coefficients_[p], to_coefficients_[p], to_coefficients_[p], std::size_t(p + 1), values, c.c);
    c.error = tail(c, p - 1);
    return c;
  }

  // Cell `k` of `out` (lo + [0, s]^3 at `depth`) with its neighbourhood `near` and far field `field`.
  // With `subtrees`, children whose neighbourhoods are small enough for one task are left there
  // (their nodes allocated, not built).
  void build(Part& out, std::int32_t k, const std::array<double, 3>& lo, double s, int depth,
             const std::vector<std::uint32_t>& near, const Cell& field, std::vector<Subtree>* subtrees) const
  {
    const double bound = options_.error_bound;
    if(near.size() > options_.leaf_centres && depth < options_.max_depth) {
      const std::int32_t first = std::int32_t(out.nodes.size());
      out.nodes[k].child = first;
      out.nodes.resize(out.nodes.size() + 8);
      const double h = s / 2;
      int p = std::max(options_.leaf_degree, field.degree - 2);
      for(int octant = 0; octant < 8; ++octant) {
        const std::array<double, 3> clo = {lo[0] + ((octant & 1) ? h : 0), lo[1] + ((octant & 2) ? h : 0),
                                           lo[2] + ((octant & 4) ? h : 0)};
        std::vector<std::uint32_t> cnear, added;
        split_near(clo, h, near, cnear, &added);
        // The first child starts two degrees below its parent, the others where their elder sibling
        // ended; up until the cell's own estimate is an eighth of the bound.
        Cell c = child_field(field, octant, clo, h, p, added);
        while(c.error - field.error > bound / 8 && p < max_degree) {
          p = std::min(max_degree, p + 2);
          c = child_field(field, octant, clo, h, p, added);
        }
        if(c.error > bound) {  // too much inherited: start afresh from every far centre
          ++out.fresh_starts;
          c = fresh_field(clo, h, p);
        }
        if(subtrees != nullptr && cnear.size() <= subtree_leaves * options_.leaf_centres)
          subtrees->push_back(Subtree{first + octant, clo, h, depth + 1, std::move(cnear), std::move(c)});
        else
          build(out, first + octant, clo, h, depth + 1, cnear, c, subtrees);
      }
      return;
    }
    Leaf L;
    L.lo = lo;
    L.size = s;
    L.direct = field.error > bound;
    L.degree = 0;
    L.c_offset = out.arrays.coefficients.size();
    L.near_begin = out.arrays.near_x.size();
    if(!L.direct) {
      // Keep the degrees that matter: drop the highest while what they hold stays within the bound.
      int q = field.degree;
      while(q > 0 && field.error + tail(field, q - 1) <= bound) --q;
      const double error = field.error + (q < field.degree ? tail(field, q) : 0.0);
      L.degree = q;
      const int n = field.degree + 1;
      for(int i = 0; i <= q; ++i)
        for(int j = 0; j <= q; ++j)
          for(int kk = 0; kk <= q; ++kk) out.arrays.coefficients.push_back(field.c[(std::size_t(i) * n + j) * n + kk]);
      Leaf_arrays& a = out.arrays;
      for(std::uint32_t i : near) {
        a.near_x.push_back(x_[i]); a.near_y.push_back(y_[i]); a.near_z.push_back(z_[i]); a.near_w.push_back(w_[i]);
      }
      out.largest_estimate = std::max(out.largest_estimate, error);
    } else {
      ++out.direct_leaves;
    }
    L.near_end = out.arrays.near_x.size();
    out.nodes[k].leaf = std::int32_t(out.leaves.size());
    out.leaves.push_back(L);
  }

  // Puts the parts together: the subtrees' cells after the coarse levels', their leaves after
  // theirs, in the order the subtrees were left (so the tree is the same whatever the threads).
  void assemble(std::vector<Part>& parts, const std::vector<Subtree>& subtrees)
  {
    nodes_ = std::move(parts[0].nodes);
    for(std::size_t i = 0; i < parts.size(); ++i) {
      Part& part = parts[i];
      if(i > 0) {
        const std::int32_t base = std::int32_t(nodes_.size()) - 1, leaf_base = std::int32_t(leaves_.size());
        auto placed = [&](Node n) {  // a part's cell j >= 1 goes to base + j, its root to its node
          if(n.child >= 0) n.child += base;
          if(n.leaf >= 0) n.leaf += leaf_base;
          return n;
        };
        nodes_[subtrees[i - 1].node] = placed(part.nodes[0]);
        for(std::size_t j = 1; j < part.nodes.size(); ++j) nodes_.push_back(placed(part.nodes[j]));
      }
      for(Leaf& L : part.leaves) {
        L.part = i;
        leaves_.push_back(L);
      }
      arrays_.push_back(std::move(part.arrays));
      direct_leaves_ += part.direct_leaves;
      fresh_starts_ += part.fresh_starts;
      largest_estimate_ = std::max(largest_estimate_, part.largest_estimate);
      part = Part();
    }
    for(Leaf& L : leaves_) {
      const Leaf_arrays& a = arrays_[L.part];
      L.c = a.coefficients.data() + L.c_offset;
      L.near = Cubic_centers_view{a.near_x.data(), a.near_y.data(), a.near_z.data(), a.near_w.data(), a.near_x.size()}
                   .range(L.near_begin, L.near_end);
    }
  }

  // Subtrees whose root's neighbourhood holds at most this many leaves' worth of centres are
  // built as tasks of their own.
  static constexpr std::size_t subtree_leaves = 16;

  Options options_;
  std::array<double, 3> lo_;
  double size_;
  std::vector<double> x_, y_, z_, w_;
  std::array<Matrix, max_degree + 1> to_coefficients_;
  std::vector<Node> nodes_;
  std::vector<Leaf> leaves_;
  std::vector<Leaf_arrays> arrays_;  // one per part; the leaves point into them
  std::size_t direct_leaves_ = 0, fresh_starts_ = 0;
  double largest_estimate_ = 0;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CHEBYSHEV_FAR_FIELD_H
