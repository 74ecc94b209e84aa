// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The iterative solver's preconditioner (Iterative_cubic_rbf_solver.h): two-level overlapping
// Schwarz (domain decomposition in the manner of Beatson, Light & Billings 2000), additive over the
// subdomains, multiplicative with the coarse level (see apply()). The points are split into cores of
// at most 128 by a median-split tree; each core is grown to a subdomain by its nearest points (the
// overlap), and the subdomain gets the local interpolant of the residual, i.e. the A-orthogonal
// projection onto the weights supported on it that satisfy its own side conditions. A coarse
// subdomain of well-spread points carries the smooth, global part of the error, which local solves
// alone would propagate only a subdomain per iteration. Each subdomain's map r_S -> w_S is a small
// symmetric matrix, G_S = Q2 (Q2^T A_SS Q2)^-1 Q2^T with Q2 a basis of null(P_S^T), stored once as a
// packed triangle (O(N) in all: a bounded number of entries per point).
// The local results are summed in a fixed order, so answers do not depend on the number of threads.
// Subdomains built before keep their matrices when points are added (they remain valid subspaces);
// only cores that received new points get new subdomains, until kept and new together would exceed
// 1.5 times a fresh set.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SCHWARZ_PRECONDITIONER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SCHWARZ_PRECONDITIONER_H

#include <CGAL/Variational_implicit_3/internal/Interpolant/Packed_symmetric_matrix.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/median_split.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// The iterative solver's settings.
struct Iterative_solver_parameters
  {
  /// max |h_i - f(x_i)| to reach, times max(1, max |h_i|) (normalized units: diagonal 1). Fitted
  /// weights are ~1e5 times the values, so rounding alone leaves residuals of 1e-9..1e-8, and more
  /// for 100k+ points (Statistics::rounding_floor: 1e-7 at 200k).
  double tolerance = 5e-8;
  std::size_t max_iterations = 400;  ///< conjugate-gradient iterations per solve
  std::size_t core_size = 128;       ///< points per subdomain core
  /// Points per subdomain, core and overlap. More overlap, fewer iterations (measured on a fitted
  /// 14k system: 116 iterations at 256, 46 at 384, 33 at 512), but memory grows with its square:
  /// above `large_problem` points the smaller size keeps 200k centres near 1.6 GB (at 200k, 384
  /// points were measured to save 5 of 78 iterations, for 2.3 times the subdomains' memory).
  std::size_t subdomain_size = 384;
  std::size_t large_problem_subdomain_size = 256;  ///< the subdomain size above `large_problem`
  std::size_t large_problem = 100000;
  std::size_t coarse_size = 2000;    ///< points of the coarse subdomain, at least (or all points)
  double coarse_fraction = 0.03;     ///< ... or this fraction of the points, if more,
  std::size_t max_coarse_size = 6000;  ///< ... but at most this many
};


class Schwarz_preconditioner
{
public:
  typedef Iterative_solver_parameters Parameters;

  explicit Schwarz_preconditioner(const Parameters& p = Parameters()) : param_(p) {}

  /// The subdomain size for n points.
  static std::size_t subdomain_count(std::size_t n, const Parameters& p)
  {
    return (std::min)(n, n > p.large_problem ? p.large_problem_subdomain_size : p.subdomain_size);
  }

  /// The coarse subdomain's size for n points.
  static std::size_t coarse_count(std::size_t n, const Parameters& p)
  {
    const std::size_t scaled = std::size_t(p.coarse_fraction * double(n));
    return (std::min)(n, (std::max)(p.coarse_size, (std::min)(scaled, p.max_coarse_size)));
  }

  /// The points to precondition for (the constraints, structure of arrays): the arrays must stay
  /// as they are until the next call.
  void set_points(const double* x, const double* y, const double* z, std::size_t n)
  {
    x_ = x;
    y_ = y;
    z_ = z;
    n_ = n;
  }

  /// The tree and the coarse subdomain for the points, unless they are the `before` points they
  /// were built for (one large factorization: BLAS may use every core).
  void update_coarse(std::size_t before)
  {
    const std::size_t N = size();
    if(N == before) return;
    build_tree(16);  // for the subdomains' nearest points and the coarse points
    coarse_ = Block();
    coarse_x_.clear();
    coarse_y_.clear();
    coarse_z_.clear();
    if(N <= param_.core_size) return;
    coarse_.index = coarse_points(coarse_count(N, param_));
    coarse_.G = Packed_symmetric_matrix(local_map(coarse_.index));
    for(std::size_t i : coarse_.index) {
      coarse_x_.push_back(x_[i]);
      coarse_y_.push_back(y_[i]);
      coarse_z_.push_back(z_[i]);
    }
  }

  /// The local subdomains for the points added after the first `before` (in parallel over the
  /// subdomains: BLAS calls must be single-threaded around it).
  void update_blocks(std::size_t before)
  {
    rebuilt_ = false;
    if(size() == before) return;
    // Old subdomains stay valid subspaces: only cores that received points get new ones.
    rebuilt_ = blocks_.empty();
    add_blocks(before);
  }

  std::size_t subdomains() const { return blocks_.size(); }
  /// The last update_blocks() built the subdomains from scratch.
  bool rebuilt() const { return rebuilt_; }

  // The coarse correction is applied multiplicatively around the additive local ones (a balanced
  // two-level preconditioner, symmetric positive definite like its parts):
  //
  //     M^-1 = C + (I - C A) L (I - A C),   C the coarse map, L the sum of local maps.
  //
  // It costs two products with the coarse points only (N x coarse terms), and cut the iterations
  // to about a third against adding C to L (measured: 55 -> 17 at 12k points, 86 -> 30 at 50k).
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
  {
    if(coarse_.index.empty()) {
      apply_local(r, z);
      return;
    }
    const Eigen::VectorXd z1 = apply_coarse(r);
    Eigen::VectorXd r1 = r;
    subtract_coarse_product(z1, r1);
    apply_local(r1, z);
    const Eigen::VectorXd z3 = apply_coarse(product_at_coarse(z));
    z += scatter_coarse(z1 - z3);
  }

  // C r as weights on the coarse points.
  Eigen::VectorXd apply_coarse(const Eigen::VectorXd& r) const
  {
    Eigen::VectorXd rc(Eigen::Index(coarse_.index.size()));
    for(std::size_t a = 0; a < coarse_.index.size(); ++a) rc[Eigen::Index(a)] = r[Eigen::Index(coarse_.index[a])];
    Eigen::VectorXd wc;
    coarse_.G.multiply(rc, wc);
    return wc;
  }

  Eigen::VectorXd scatter_coarse(const Eigen::VectorXd& wc) const
  {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(Eigen::Index(size()));
    for(std::size_t a = 0; a < coarse_.index.size(); ++a) z[Eigen::Index(coarse_.index[a])] = wc[Eigen::Index(a)];
    return z;
  }

  // r -= A (coarse weights wc), at every constraint.
  void subtract_coarse_product(const Eigen::VectorXd& wc, Eigen::VectorXd& r) const
  {
    const Cubic_centers_view view{coarse_x_.data(), coarse_y_.data(), coarse_z_.data(), wc.data(), std::size_t(wc.size())};
    parallel_for_ranges(size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) r[Eigen::Index(i)] -= cubic_sum(view, x_[i], y_[i], z_[i]);
    });
  }

  // (A w) at the coarse points only, as a full-length residual vector (zero elsewhere).
  Eigen::VectorXd product_at_coarse(const Eigen::VectorXd& w) const
  {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(Eigen::Index(size()));
    const Cubic_centers_view view{x_, y_, z_, w.data(), size()};
    parallel_for_ranges(coarse_.index.size(), 16, [&](std::size_t b, std::size_t e) {
      for(std::size_t a = b; a < e; ++a) {
        const std::size_t i = coarse_.index[a];
        q[Eigen::Index(i)] = cubic_sum(view, x_[i], y_[i], z_[i]);
      }
    });
    return q;
  }

  // z = L r: the sum of the local subdomains' weights, added in a fixed order.
  void apply_local(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
  {
    const std::size_t B = blocks_.size();
    std::vector<Eigen::VectorXd> local(B);
    parallel_for_ranges(B, 4, [&](std::size_t b, std::size_t e) {
      for(std::size_t k = b; k < e; ++k) {
        const Block& blk = blocks_[k];
        Eigen::VectorXd rs(Eigen::Index(blk.index.size()));
        for(std::size_t a = 0; a < blk.index.size(); ++a) rs[Eigen::Index(a)] = r[Eigen::Index(blk.index[a])];
        blk.G.multiply(rs, local[k]);
      }
    });
    z.setZero(r.size());
    for(std::size_t k = 0; k < B; ++k) {
      const Block& blk = blocks_[k];
      for(std::size_t a = 0; a < blk.index.size(); ++a) z[Eigen::Index(blk.index[a])] += local[k][Eigen::Index(a)];
    }
  }

private:
  typedef std::array<double, 3> Vec3;

  // One subdomain: its points and the symmetric map from their residuals to their weights (double:
  // the map is the inverse of an ill-conditioned matrix, and single precision was measured to stall
  // the iteration at relative residuals of 1e-3).
  struct Block
  {
    std::vector<std::size_t> index;
    Packed_symmetric_matrix G;
  };

  std::size_t size() const { return n_; }
  Vec3 point(std::size_t i) const { return {{x_[i], y_[i], z_[i]}}; }

  // G_S for the points `idx`: the weights of the local interpolant of residuals r_S are G_S r_S.
  Eigen::MatrixXd local_map(const std::vector<std::size_t>& idx) const
  {
    const Eigen::Index m = Eigen::Index(idx.size());
    Vec3 c{{0, 0, 0}};
    for(std::size_t i : idx)
      for(int d = 0; d < 3; ++d) c[d] += point(i)[d] / double(m);
    double radius = 0;
    for(std::size_t i : idx)
      radius = (std::max)(radius, std::abs(x_[i] - c[0]) + std::abs(y_[i] - c[1]) + std::abs(z_[i] - c[2]));
    if(!(radius > 0)) radius = 1;
    Eigen::MatrixXd P(m, 4), A(m, m);
    for(Eigen::Index a = 0; a < m; ++a) {
      const std::size_t i = idx[std::size_t(a)];
      P.row(a) << 1.0, (x_[i] - c[0]) / radius, (y_[i] - c[1]) / radius, (z_[i] - c[2]) / radius;
      for(Eigen::Index b = 0; b <= a; ++b) {
        const std::size_t j = idx[std::size_t(b)];
        const double dx = x_[i] - x_[j], dy = y_[i] - y_[j], dz = z_[i] - z_[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        A(a, b) = A(b, a) = r2 * std::sqrt(r2);
      }
    }
    // null(P_S^T) is spanned by the last columns of P_S's Householder Q (local points may be
    // coplanar, as on a flat face, so the polynomial's rank is detected, not assumed). In that basis
    // G = Q [0 0; 0 K^-1] Q^T with K the trailing block of Q^T A Q; the reflectors are applied
    // as such (O(m^2) each), never formed.
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(P);
    qr.setThreshold(1e-10);
    const Eigen::Index rank = qr.rank(), k = m - rank;
    A.applyOnTheLeft(qr.householderQ().adjoint());
    A.applyOnTheRight(qr.householderQ());
    // K^-1 is formed in G's corner and K factored in place, so that the coarse subdomain (thousands
    // of points) holds two m x m matrices at a time, not four.
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(m, m);
    auto Kinv = G.bottomRightCorner(k, k);
    Kinv.setIdentity();
    Eigen::Ref<Eigen::MatrixXd> K_in_A(A.bottomRightCorner(k, k));
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(K_in_A);
    if(llt.info() == Eigen::Success) {
      llt.solveInPlace(Kinv);
    } else {
      // Numerically coincident points: a pseudo-inverse that ignores the null directions. The
      // failed factorization overwrote K's lower triangle; its upper one is intact.
      Eigen::MatrixXd K = A.bottomRightCorner(k, k).selfadjointView<Eigen::Upper>();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
      const Eigen::VectorXd& ev = eig.eigenvalues();
      const double cut = 1e-13 * ev.cwiseAbs().maxCoeff();
      Eigen::VectorXd inv = Eigen::VectorXd::Zero(ev.size());
      for(Eigen::Index j = 0; j < ev.size(); ++j)
        if(ev[j] > cut) inv[j] = 1.0 / ev[j];
      Kinv = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
    }
    A.resize(0, 0);
    G.applyOnTheLeft(qr.householderQ());
    G.applyOnTheRight(qr.householderQ().adjoint());
    return G;
  }

  // A kd-tree of the points (the median-split order), for the subdomains' nearest points.
  struct Tree
  {
    struct Node
    {
      std::size_t begin, end, left = 0, right = 0;
      double lo[3], hi[3];
    };
    std::vector<std::size_t> order;
    std::vector<Node> nodes;
  };

  void build_tree(std::size_t leaf_size)
  {
    tree_ = Tree();
    centroid_.resize(size());
    for(std::size_t i = 0; i < size(); ++i) centroid_[i] = point(i);
    tree_.order.resize(size());
    for(std::size_t i = 0; i < size(); ++i) tree_.order[i] = i;
    build_node(0, size(), leaf_size);
  }

  std::size_t build_node(std::size_t begin, std::size_t end, std::size_t leaf_size)
  {
    const std::size_t id = tree_.nodes.size();
    tree_.nodes.push_back(typename Tree::Node());
    typename Tree::Node node;
    node.begin = begin;
    node.end = end;
    for(int d = 0; d < 3; ++d) { node.lo[d] = HUGE_VAL; node.hi[d] = -HUGE_VAL; }
    for(std::size_t k = begin; k < end; ++k)
      for(int d = 0; d < 3; ++d) {
        node.lo[d] = (std::min)(node.lo[d], centroid_[tree_.order[k]][d]);
        node.hi[d] = (std::max)(node.hi[d], centroid_[tree_.order[k]][d]);
      }
    if(end - begin > leaf_size) {
      const std::size_t mid = median_split(tree_.order, begin, end, centroid_);
      node.left = build_node(begin, mid, leaf_size);
      node.right = build_node(mid, end, leaf_size);
    }
    tree_.nodes[id] = node;
    return id;
  }

  // The k points nearest to q (ties by index), appended to `out` in no particular order.
  void nearest(const Vec3& q, std::size_t k, std::vector<std::size_t>& out) const
  {
    std::priority_queue<std::pair<double, std::size_t>> best;  // max-heap of the k best so far
    auto box_distance = [&](const typename Tree::Node& n) {
      double s = 0;
      for(int d = 0; d < 3; ++d) {
        const double e = (std::max)({n.lo[d] - q[d], 0.0, q[d] - n.hi[d]});
        s += e * e;
      }
      return s;
    };
    std::vector<std::size_t> stack{0};
    while(!stack.empty()) {
      const typename Tree::Node& n = tree_.nodes[stack.back()];
      stack.pop_back();
      if(best.size() == k && box_distance(n) > best.top().first) continue;
      if(n.left == 0) {
        for(std::size_t a = n.begin; a < n.end; ++a) {
          const std::size_t i = tree_.order[a];
          const double dx = x_[i] - q[0], dy = y_[i] - q[1], dz = z_[i] - q[2];
          const std::pair<double, std::size_t> e(dx * dx + dy * dy + dz * dz, i);
          if(best.size() < k) best.push(e);
          else if(e < best.top()) { best.pop(); best.push(e); }
        }
        continue;
      }
      // Visit the nearer child first (pushed last).
      const double dl = box_distance(tree_.nodes[n.left]), dr = box_distance(tree_.nodes[n.right]);
      if(dl < dr) { stack.push_back(n.right); stack.push_back(n.left); }
      else { stack.push_back(n.left); stack.push_back(n.right); }
    }
    while(!best.empty()) { out.push_back(best.top().second); best.pop(); }
  }

  // Subdomains whose cores hold points of [first, N): the cores are the leaves of a median-split
  // tree over all points (cores of the new points alone would be sparse and spread out); each grows
  // by its nearest points.
  void add_blocks(std::size_t first)
  {
    const std::size_t N = size();
    const std::size_t m = subdomain_count(N, param_);
    std::vector<std::size_t> order(N);
    for(std::size_t i = 0; i < N; ++i) order[i] = i;
    std::vector<std::pair<std::size_t, std::size_t>> all, cores;
    split_cores(order, 0, N, all);
    for(const auto& c : all)
      if(std::any_of(order.begin() + std::ptrdiff_t(c.first), order.begin() + std::ptrdiff_t(c.second),
                     [&](std::size_t i) { return i >= first; }))
        cores.push_back(c);
    if(!blocks_.empty() && 2 * (blocks_.size() + cores.size()) > 3 * all.size()) {
      // Kept and new subdomains together would exceed 1.5 times a fresh set: rebuild instead.
      blocks_.clear();
      cores = all;
      rebuilt_ = true;
    }
    std::vector<Block> fresh(cores.size());
    parallel_for_ranges(cores.size(), 1, [&](std::size_t b, std::size_t e) {
      for(std::size_t k = b; k < e; ++k) {
        std::vector<std::size_t> idx(order.begin() + std::ptrdiff_t(cores[k].first),
                                     order.begin() + std::ptrdiff_t(cores[k].second));
        Vec3 c{{0, 0, 0}};
        for(std::size_t i : idx)
          for(int d = 0; d < 3; ++d) c[d] += point(i)[d] / double(idx.size());
        nearest(c, m, idx);
        std::sort(idx.begin(), idx.end());
        idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
        fresh[k].G = Packed_symmetric_matrix(local_map(idx));
        fresh[k].index = std::move(idx);
      }
    });
    for(Block& b : fresh) blocks_.push_back(std::move(b));
  }

  void split_cores(std::vector<std::size_t>& order, std::size_t begin, std::size_t end,
                   std::vector<std::pair<std::size_t, std::size_t>>& cores)
  {
    if(end - begin <= param_.core_size) {
      if(end > begin) cores.emplace_back(begin, end);
      return;
    }
    const std::size_t mid = median_split(order, begin, end, centroid_);
    split_cores(order, begin, mid, cores);
    split_cores(order, mid, end, cores);
  }

  // Farthest-point sampling, deterministic (starts at the point farthest from the first).
  std::vector<std::size_t> spread_points(std::size_t count) const
  {
    const std::size_t N = size();
    std::vector<double> d(N, HUGE_VAL);
    std::vector<std::size_t> chosen;
    std::size_t next = 0;
    auto relax = [&](std::size_t s) {
      const Vec3 q = point(s);
      parallel_for_ranges(N, 4096, [&](std::size_t b, std::size_t e) {
        for(std::size_t i = b; i < e; ++i) {
          const double dx = x_[i] - q[0], dy = y_[i] - q[1], dz = z_[i] - q[2];
          d[i] = (std::min)(d[i], dx * dx + dy * dy + dz * dz);
        }
      });
    };
    relax(0);
    next = std::size_t(std::max_element(d.begin(), d.end()) - d.begin());
    std::fill(d.begin(), d.end(), HUGE_VAL);
    while(chosen.size() < count) {
      chosen.push_back(next);
      relax(next);
      next = std::size_t(std::max_element(d.begin(), d.end()) - d.begin());
      if(!(d[next] > 0)) break;
    }
    std::sort(chosen.begin(), chosen.end());
    return chosen;
  }

  // The coarse points: half spread evenly over space (farthest-point sampling), half in proportion
  // to density (a point of every k-th leaf of the tree, whose leaves hold equal counts), so that
  // tight clusters, where most constraints sit, get coarse points too.
  std::vector<std::size_t> coarse_points(std::size_t count) const
  {
    std::vector<std::size_t> chosen = spread_points(count / 2);
    std::vector<std::size_t> leaves;
    for(const auto& n : tree_.nodes)
      if(n.left == 0) leaves.push_back(tree_.order[n.begin]);
    const std::size_t want = count - chosen.size();
    const std::size_t stride = (std::max<std::size_t>)(1, (leaves.size() + want - 1) / (std::max<std::size_t>)(want, 1));
    for(std::size_t k = 0; k < leaves.size(); k += stride) chosen.push_back(leaves[k]);
    std::sort(chosen.begin(), chosen.end());
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    return chosen;
  }

  Parameters param_;
  const double *x_ = nullptr, *y_ = nullptr, *z_ = nullptr;
  std::size_t n_ = 0;
  std::vector<Vec3> centroid_;
  Tree tree_;
  std::vector<Block> blocks_;
  Block coarse_;
  std::vector<double> coarse_x_, coarse_y_, coarse_z_;  // the coarse points, structure of arrays
  bool rebuilt_ = false;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SCHWARZ_PRECONDITIONER_H
