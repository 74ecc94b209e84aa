// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The iterative solver for the cubic RBF interpolation system (see Dense_cubic_rbf_solver.h), for
// constraint counts where a dense factor no longer fits or pays: memory O(N), time per iteration one
// matrix-vector product.
//
// Conjugate gradients on the constrained space V = { w : P^T w = 0 }, where the cubic kernel is
// positive definite: the iterates w stay in V, and a residual r = h - A w matters only modulo
// range(P) (the polynomial absorbs it), so the polynomial never enters the iteration and is fitted
// at the end. The products A p are direct sums (symmetric_cubic_product.h): exact, SIMD, each
// kernel value computed once for its two symmetric entries.
//
// Preconditioner: two-level overlapping Schwarz (domain decomposition in the manner of Beatson, Light
// & Billings 2000), additive over the subdomains, multiplicative with the coarse level (see
// precondition()). The points are split into cores of at most 128 by a median-split tree; each core
// is grown to a subdomain by its nearest points (the overlap), and the subdomain gets the local
// interpolant of the residual, i.e. the A-orthogonal projection onto the weights supported on it that
// satisfy its own side conditions. A coarse subdomain of well-spread points carries the smooth,
// global part of the error, which local solves alone would propagate only a subdomain per iteration.
// Each subdomain's map r_S -> w_S is a small symmetric matrix, G_S = Q2 (Q2^T A_SS Q2)^-1 Q2^T with
// Q2 a basis of null(P_S^T), stored once as a packed triangle (O(N) in all: a bounded number of
// entries per point).
// The local results are summed in a fixed order, so answers do not depend on the number of threads.
//
// Warm start: solve() starts from the previous weights (zero for new points), and subdomains built
// before keep their matrices (they remain valid subspaces); only cores that received new points get
// new subdomains, until kept and new together would exceed 1.5 times a fresh set.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ITERATIVE_CUBIC_RBF_SOLVER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ITERATIVE_CUBIC_RBF_SOLVER_H

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/median_split.h>
#include <CGAL/Variational_implicit_3/internal/Packed_symmetric_matrix.h>
#include <CGAL/Variational_implicit_3/internal/cancel_flag.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>
#include <CGAL/Variational_implicit_3/internal/symmetric_cubic_product.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <string>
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


class Iterative_cubic_rbf_solver
{
public:
  typedef Iterative_solver_parameters Parameters;

  struct Statistics
  {
    std::size_t iterations = 0;   ///< conjugate-gradient iterations of the last solve
    std::size_t rounds = 0;       ///< iterative-refinement rounds that improved the residual
    /// The rounding of f's sum at the worst constraint, eps sum_j |w_j| |x_i - x_j|^3: the solve
    /// stops within twice this, converged or not (normalized units).
    double rounding_floor = 0;
    std::size_t subdomains = 0;   ///< local subdomains in the preconditioner
    double max_residual = 0;      ///< max_i |h_i - f(x_i)| by direct summation, normalized units
    bool converged = false;       ///< max_residual <= tolerance
    bool rebuilt = false;         ///< the preconditioner was rebuilt from scratch for this solve
    double seconds_preconditioner = 0;  ///< building subdomain matrices
    double seconds_iterations = 0;      ///< the conjugate-gradient iterations
  };

  Iterative_cubic_rbf_solver() = default;
  explicit Iterative_cubic_rbf_solver(const Parameters& p) : param_(p) {}

  void add_constraints(const std::vector<std::array<double, 3>>& points, const std::vector<double>& values)
  {
    for(std::size_t i = 0; i < points.size(); ++i) {
      x_.push_back(points[i][0]);
      y_.push_back(points[i][1]);
      z_.push_back(points[i][2]);
      h_.push_back(values[i]);
    }
  }

  /// Starts the next solve from these weights (one per constraint added so far, or fewer: the rest
  /// start at zero), e.g. a dense solver's.
  void set_initial_weights(const std::vector<double>& w) { weights_ = w; }

  std::size_t size() const { return h_.size(); }

  /// Bytes the solver needs for `n` constraints: the subdomain matrices (packed triangles), the
  /// coarse one and its factorization's working copies, and a few vectors per point.
  static double bytes_for(std::size_t n, const Parameters& p = Parameters())
  {
    const double m = double(subdomain_count(n, p)), c = double(coarse_count(n, p));
    // A median split makes 2^ceil(log2(n / core)) cores; kept subdomains add up to half as many.
    const double blocks = std::exp2(std::ceil(std::log2((std::max)(1.0, double(n) / double(p.core_size)))));
    return 1.5 * blocks * (4.0 * m * (m + 1) + 8.0 * m) + 4.0 * c * (c + 1) + 2 * 8.0 * c * c +
           (120.0 + 8.0 * double(symmetric_product_stripes)) * double(n);
  }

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

  /// \throws Invalid_input_error if fewer than four constraints, or all coplanar.
  void solve()
  {
    const std::size_t N = size();
    if(N < 4) throw Invalid_input_error("at least 4 points are needed, got " + std::to_string(N));
    check_not_coplanar();
    stats_ = Statistics();
    const auto t_pre = Clock::now();
    if(N != preconditioned_) build_tree(16);  // for the subdomains' nearest points and the coarse points
    update_coarse();  // one large factorization: BLAS may use every core
    {
      // The rest runs in parallel over subdomains and constraints (TBB): BLAS calls inside those
      // tasks must not start threads of their own.
      const Single_threaded_blas blas;
      update_blocks();
      stats_.seconds_preconditioner = seconds_since(t_pre);
      stats_.subdomains = blocks_.size();
      const auto t_it = Clock::now();
      conjugate_gradients();
      stats_.seconds_iterations = seconds_since(t_it);
    }
    preconditioned_ = N;
  }

  const std::vector<double>& weights() const { return weights_; }
  const std::array<double, 4>& polynomial() const { return polynomial_; }
  const Statistics& statistics() const { return stats_; }
  const Parameters& parameters() const { return param_; }
  /// A flag polled at every iteration: once raised, solve() throws Interrupted_error (weights as before).
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_ = flag; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }

private:
  typedef std::chrono::steady_clock Clock;
  typedef std::array<double, 3> Vec3;
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  // One subdomain: its points and the symmetric map from their residuals to their weights (double:
  // the map is the inverse of an ill-conditioned matrix, and single precision was measured to stall
  // the iteration at relative residuals of 1e-3).
  struct Block
  {
    std::vector<std::size_t> index;
    Packed_symmetric_matrix G;
  };

  Vec3 point(std::size_t i) const { return {{x_[i], y_[i], z_[i]}}; }

  void check_not_coplanar() const
  {
    Eigen::MatrixXd P(Eigen::Index(size()), 4);
    for(std::size_t i = 0; i < size(); ++i) P.row(Eigen::Index(i)) << 1.0, x_[i], y_[i], z_[i];
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(P);
    qr.setThreshold(1e-12);
    if(qr.rank() < 4) throw Invalid_input_error("all points are coplanar");
  }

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
      stats_.rebuilt = true;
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

  void update_blocks()
  {
    if(size() == preconditioned_) return;
    // Old subdomains stay valid subspaces: only cores that received points get new ones.
    stats_.rebuilt = blocks_.empty();
    add_blocks(preconditioned_);
  }

  void update_coarse()
  {
    const std::size_t N = size();
    if(N == preconditioned_) return;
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

  // The coarse correction is applied multiplicatively around the additive local ones (a balanced
  // two-level preconditioner, symmetric positive definite like its parts):
  //
  //     M^-1 = C + (I - C A) L (I - A C),   C the coarse map, L the sum of local maps.
  //
  // It costs two products with the coarse points only (N x coarse terms), and cut the iterations
  // to about a third against adding C to L (measured: 55 -> 17 at 12k points, 86 -> 30 at 50k).
  void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
  {
    if(coarse_.index.empty()) {
      apply_local(r, z);
      project_onto_side_conditions(z);
      return;
    }
    const Eigen::VectorXd z1 = apply_coarse(r);
    Eigen::VectorXd r1 = r;
    subtract_coarse_product(z1, r1);
    apply_local(r1, z);
    const Eigen::VectorXd z3 = apply_coarse(product_at_coarse(z));
    z += scatter_coarse(z1 - z3);
    project_onto_side_conditions(z);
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
    const Cubic_centers_view view{x_.data(), y_.data(), z_.data(), w.data(), size()};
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

  // q = A p at every constraint, by direct summation (each root serving both A_ij and A_ji).
  void multiply(const Eigen::VectorXd& p, Eigen::VectorXd& q) const
  {
    q.resize(Eigen::Index(size()));
    symmetric_cubic_product(Cubic_centers_view{x_.data(), y_.data(), z_.data(), p.data(), size()}, q.data());
  }

  // Subtracts from r the linear polynomial closest to it in least squares (the part of a residual
  // the polynomial absorbs; keeping it would swamp the dot products with cancelling terms), adds that
  // polynomial to c, and returns the max of what is left.
  double remove_polynomial(Eigen::VectorXd& r, std::array<double, 4>& c) const
  {
    const Eigen::Index N = r.size();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for(Eigen::Index i = 0; i < N; ++i) rhs += r[i] * centred(std::size_t(i));
    const Eigen::Vector4d a = normal_.solve(rhs);
    double worst = 0;
    for(Eigen::Index i = 0; i < N; ++i) {
      r[i] -= a.dot(centred(std::size_t(i)));
      if(!std::isfinite(r[i])) return std::numeric_limits<double>::infinity();
      worst = (std::max)(worst, std::abs(r[i]));
    }
    // Back from centred coordinates: b + a.(x - mean) = (b - a.mean) + a.x.
    c[0] += a[0] - a[1] * mean_[0] - a[2] * mean_[1] - a[3] * mean_[2];
    for(int k = 1; k < 4; ++k) c[std::size_t(k)] += a[k];
    return worst;
  }

  Eigen::Vector4d centred(std::size_t i) const
  {
    return Eigen::Vector4d(1.0, x_[i] - mean_[0], y_[i] - mean_[1], z_[i] - mean_[2]);
  }

  void prepare_polynomial_fit()
  {
    const std::size_t N = size();
    mean_ = {{0, 0, 0}};
    for(std::size_t i = 0; i < N; ++i)
      for(int d = 0; d < 3; ++d) mean_[d] += point(i)[d] / double(N);
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    for(std::size_t i = 0; i < N; ++i) {
      M += centred(i) * centred(i).transpose();
    }
    normal_.compute(M);
  }

  // Conjugate gradients inside iterative refinement: each round solves A d = r for the true
  // residual r, from d = 0, to a few orders below |r|. Rounding in a CG recurrence is relative to
  // the size of its iterate, and fitted weights are large and cancel (|w| ~ 1e5 for values ~ 1e-2),
  // so a single run stalls near eps |A| |w| (measured: ~1e-7); refinement rounds start over from
  // corrections that are orders of magnitude smaller.
  void conjugate_gradients()
  {
    const std::size_t N = size();
    const Eigen::Index n = Eigen::Index(N);
    prepare_polynomial_fit();
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    for(std::size_t i = 0; i < (std::min)(N, weights_.size()); ++i) w[Eigen::Index(i)] = weights_[i];
    project_onto_side_conditions(w);
    const Eigen::Map<const Eigen::VectorXd> h(h_.data(), n);
    Eigen::VectorXd r, q, z, p, d;
    std::array<double, 4> c{{0, 0, 0, 0}}, dc;
    auto true_residual = [&] {
      multiply(w, q);
      r = h - q;
      c = {{0, 0, 0, 0}};
      return remove_polynomial(r, c);
    };
    const double goal = param_.tolerance * (std::max)(1.0, h.cwiseAbs().maxCoeff());
    double res = true_residual();
    std::size_t it = 0;
    for(int round = 0; round < 12 && res > goal && it < param_.max_iterations; ++round) {
      const double target = (std::max)(0.5 * goal, 1e-5 * res);
      d.setZero(n);
      precondition(r, z);
      p = z;
      double rz = r.dot(z), inner = res, best = res;
      std::size_t since_best = 0;
      while(it < param_.max_iterations && inner > target && since_best < 25) {
        throw_if_cancelled(cancel_);
        ++it;
        multiply(p, q);
        const double pq = p.dot(q);
        if(!(pq > 0)) break;  // positive definiteness lost to rounding
        const double alpha = rz / pq;
        d += alpha * p;
        r -= alpha * q;
        inner = remove_polynomial(r, dc);
        if(inner < 0.5 * best) { best = inner; since_best = 0; }
        else ++since_best;
        if(inner <= target) break;
        precondition(r, z);
        const double rz_new = r.dot(z);
        p = z + (rz_new / rz) * p;
        rz = rz_new;
      }
      const Eigen::VectorXd previous = w;
      const std::array<double, 4> previous_c = c;
      w += d;
      const double refined = true_residual();
      if(!(refined < res)) {  // no progress: keep the better iterate (and its polynomial and residual)
        w = previous;
        c = previous_c;
        break;
      }
      res = refined;
      ++stats_.rounds;
      // Within twice the rounding of the sum that measures it, the residual is noise: further
      // rounds cannot lower it (measured at 200k fitted-like points: a further round of 12
      // iterations gained nothing; the residual was 0.8 times this estimate).
      stats_.rounding_floor = rounding_floor(w, r);
      if(res <= 2 * stats_.rounding_floor) break;
    }
    stats_.max_residual = res;
    stats_.iterations = it;
    stats_.converged = res <= goal;
    weights_.assign(w.data(), w.data() + n);
    polynomial_ = c;
  }

  // eps sum_j |w_j| |x_i - x_j|^3 at the constraint i of the largest residual |r_i|: the rounding of
  // the sum that evaluates f there (fitted weights are large and cancel, ~1e9 in all at 200k).
  double rounding_floor(const Eigen::VectorXd& w, const Eigen::VectorXd& r) const
  {
    Eigen::Index worst = 0;
    r.cwiseAbs().maxCoeff(&worst);
    const Eigen::VectorXd magnitude = w.cwiseAbs();
    const Cubic_centers_view view{x_.data(), y_.data(), z_.data(), magnitude.data(), size()};
    const std::size_t i = std::size_t(worst);
    return std::numeric_limits<double>::epsilon() * cubic_sum(view, x_[i], y_[i], z_[i]);
  }

  // Removes the component of w outside V (warm starts from another solver's or an older solve's
  // weights, and preconditioned residuals, satisfy the side conditions only to rounding).
  void project_onto_side_conditions(Eigen::VectorXd& w) const
  {
    const std::size_t N = size();
    Eigen::Vector4d s = Eigen::Vector4d::Zero();
    for(std::size_t i = 0; i < N; ++i) s += w[Eigen::Index(i)] * centred(i);
    const Eigen::Vector4d a = normal_.solve(s);
    for(std::size_t i = 0; i < N; ++i) w[Eigen::Index(i)] -= a.dot(centred(i));
  }

  Parameters param_;
  const std::atomic<bool>* cancel_ = nullptr;
  std::vector<double> x_, y_, z_, h_;
  std::vector<Vec3> centroid_;
  Tree tree_;
  std::vector<Block> blocks_;
  Block coarse_;
  std::vector<double> coarse_x_, coarse_y_, coarse_z_;  // the coarse points, structure of arrays
  std::size_t preconditioned_ = 0;
  Vec3 mean_{{0, 0, 0}};
  Eigen::LDLT<Eigen::Matrix4d> normal_;
  std::vector<double> weights_;
  std::array<double, 4> polynomial_{{0, 0, 0, 0}};
  Statistics stats_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ITERATIVE_CUBIC_RBF_SOLVER_H
