// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The options and the report of make_variational_implicit().

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_FITTING_OPTIONS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_FITTING_OPTIONS_H

#include <CGAL/Variational_implicit_3/Cubic_rbf_model.h>
#include <CGAL/Variational_implicit_3/Mesh_oracle_options.h>
#include <CGAL/Variational_implicit_3/internal/dense_limit_for_memory.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// The figures of one iteration of the fit.
struct Fitting_iteration
{
  std::size_t iteration = 0;    ///< 1, 2, ...
  std::size_t centers = 0;      ///< centres of the function measured
  double max_error = 0;         ///< the larger of the two below: a two-sided (Hausdorff) estimate, relative to the diagonal
  double max_surface_error = 0; ///< input -> zero set: max over fresh surface samples of |f|/|∇f| (first-order distance; where it exceeds the tolerance and |∇f| < 0.7, at most the distance to a zero of f found on two lines from the sample)
  double max_zero_set_error = 0;///< zero set -> input: max distance to the mesh of zero-set points (grid-edge crossings, seed rays, and the vertices of the mesh check when it ran); NaN (null in a report) in an iteration that left the grid and the zero set out (while the samples fail and the grid's last measurement found nothing, three iterations in four)
  double mean_error = 0;        ///< mean of the same
  std::size_t sign_errors = 0;  ///< volume samples farther than the tolerance from the mesh where f has the wrong sign
  /// The distance to the input of the farthest of them, relative to the diagonal (0 if none): a fit
  /// that stops short keeps the function whose larger of this and `max_error` is the smallest.
  double farthest_sign_error = 0;
  std::size_t solver_iterations = 0;  ///< conjugate-gradient iterations of this iteration's solve (0: dense solve)
  double interpolation_residual = 0;  ///< max |value - f| at the constraints after the solve, relative to the diagonal
  bool mesh_checked = false;    ///< the zero set was meshed and every vertex measured (see `Fitting_options::mesh_check()`)
  /// On a mesh-checked iteration whose input has a topology to keep (see `Fitting_topology::kept`):
  /// whether the checked mesh has the input's Euler characteristic and components; empty otherwise.
  std::optional<bool> topology_kept;
  double seconds = 0;           ///< wall time since the fit started
};

/// \ingroup PkgVariationalImplicit3Ref
/// A place where the result is far from the input: where the tolerance was not met (thin walls,
/// sharp creases, a centre cap too low), for the user to look at.
struct Fitting_error_location
{
  std::array<double, 3> point{{0, 0, 0}};  ///< a point of the input surface (distance to the zero set) or of the zero set (distance to the input), user coordinates
  double error = 0;                        ///< that distance (first order on the input side, bounded where f is flat: `max_surface_error`), relative to the diagonal
};

/// \ingroup PkgVariationalImplicit3Ref
/// The topology of a fit's input and of its checked mesh (`Fitting_report::surface_points`), counted
/// after welding exactly coincident vertices. The mesh check measures distances only: a handle whose
/// vertices all lie near the input passes it, and this is where the report says so.
struct Fitting_topology
{
  long input_euler = 0;                 ///< the input's Euler characteristic, V - E + F
  std::size_t input_components = 0;     ///< the input's connected components
  std::size_t input_holes = 0;          ///< the input's boundary loops, each of which the result closes by a disc
  bool result_meshed = false;           ///< a checked mesh exists (the two figures below are its)
  long result_euler = 0;                ///< the checked mesh's Euler characteristic
  std::size_t result_components = 0;    ///< the checked mesh's connected components
  /// Whether both Euler characteristic and components agree, where the input has a topology to keep
  /// and a mesh was checked; empty otherwise. An input has one where it is manifold and every face
  /// separates its inside from its outside (the faces with the inside on both sides,
  /// `Fitting_report::inner_triangles`, at most 0.01% of its area: a few crossing faces leave the
  /// solid's topology the surface's); the sheets of a self-intersecting or overlapping input count
  /// as given, not as the solid they bound, except where a closed manifold's crossing sheets can be
  /// resolved (`union_euler`). A closed input's Euler characteristic is kept as it is;
  /// an open one's is kept as if a disc closed each hole (`input_euler + input_holes`): the result
  /// closes each hole by a cap, and a cap that is not a disc (a handle or a tunnel across the hole)
  /// is a wrong topology too. Where it has one, a checked mesh that does not keep it does not
  /// converge (see `Fitting_options::mesh_check()`).
  std::optional<bool> kept;
  /// Whether the input has a topology to keep (see `kept`), whether or not a mesh was checked.
  bool to_keep = false;
  /// Where the input is closed and manifold but its sheets cross (faces with the inside on both
  /// sides: legs through one another, knees that touch), the Euler characteristic of the surface of
  /// the solid they bound, which the result keeps in place of the input's: their union, cut along
  /// the crossings by CGAL's autorefinement, without the patches inside the solid. Empty where the
  /// sheets do not cross or the autorefinement cannot resolve them (triple crossings; the input
  /// then has no topology to keep).
  std::optional<long> union_euler;
  std::optional<std::size_t> union_components; ///< that surface's connected components (see `union_euler`)
  /// Whether a mesh of Euler characteristic `euler` and `components` components has the topology
  /// the input asks for where it has one to keep (see `kept`: with a disc over each hole, or the
  /// union's, `union_euler`).
  bool keeps(long euler, std::size_t components) const
  {
    if(union_euler) return euler == *union_euler && components == *union_components;
    return euler == input_euler + long(input_holes) && components == input_components;
  }
  /// Where the checked mesh's topology differs from the input's (when `kept` is false), up to 10
  /// points 2% of the diagonal apart, user coordinates: where f's sign was found wrong inside a part
  /// of the input thinner than the tolerance (a handle through a wall, a bridge across a gap), else
  /// vertices of the mesh whose normal lies across the input's there, else the places an earlier
  /// check of the fit found; empty if there are none.
  std::vector<std::array<double, 3>> places;
};

/// \ingroup PkgVariationalImplicit3Ref
/// What `make_variational_implicit()` did.
struct Fitting_report
{
  Mesh_facts input;                          ///< facts of the input mesh (as the oracle refines them: cavities)
  Orientation_handling orientation = Orientation_handling::nesting; ///< the oracle's orientation handling
  std::vector<Part_orientation> parts;       ///< how the oracle oriented each part of the input, and why
  std::vector<std::string> warnings;         ///< what the user should know about the input or the result, one sentence each
  double diagonal = 0;                       ///< the input's bounding-box diagonal (user units)
  std::vector<Fitting_iteration> iterations; ///< one entry per iteration
  std::size_t centers = 0;                   ///< centres of the result
  double max_error = 0;                      ///< the result's max error, relative to the diagonal
  double mean_error = 0;                     ///< the result's mean error, relative to the diagonal
  /// The largest distance from the input's samples and vertices to the returned mesh
  /// (`surface_points`, see `Fitting_options::mesh_check()`), relative to the diagonal; 0 without
  /// one. Of a converged fit, at most 1.25 tolerances (the mesh lies up to its facet distance from
  /// the zero set) but where the input bounds no solid, or no gap, a third of a tolerance across (a
  /// fold or a fin of no volume, a slit): there it may be larger, and `warnings` and `worst` say so
  /// and where.
  /// Of a fit that stopped short, part of `max_error`.
  double input_to_mesh = 0;
  std::size_t sign_errors = 0;               ///< the result's sign errors
  double farthest_sign_error = 0;            ///< the result's farthest sign error (see `Fitting_iteration`)
  bool converged = false;                    ///< max_error <= tolerance with no sign errors
  /// False when the result encloses no volume: no point just inside the input has f < 0, or its
  /// mesh check found no surface to mesh — typically every feature of the input lies below the
  /// tolerance or the offset. `max_error` is then infinite (no distance bounds the input's from an
  /// empty zero set).
  bool encloses_volume = true;
  std::string stop_reason;                   ///< "converged", "max_centers", "max_iterations", "time_budget", "callback", "no_admissible_constraints", "mesh_check_limit", "mesh_check_failed" (the mesher found no surface, failed, or made a mesh beyond the check's bound; `warnings` says which of the last two), "topology_differs" (the checked mesh is within the tolerance but its topology is not the input's, and nothing was found to add where it differs), "interrupted" (`Fitting_options::cancel_flag()`), "stalled" (no 10% gain in 6 iterations, above 3x the tolerance while the centres doubled, or with the largest error at one spot)
  std::vector<Fitting_error_location> worst;  ///< the result's largest errors (up to 10, apart), worst first
  std::size_t dropped_offsets = 0;           ///< off-surface constraints dropped (could not be placed even after shrinking)
  std::size_t thin_pairs = 0;                ///< pairs of constraints beside surface points where a wall or gap is too thin for an offset
  std::size_t thickened = 0;                 ///< of those, the pairs whose sheet was moved to make a wall thicker (`Fitting_options::thickening()`)
  double max_thickening = 0;                 ///< the farthest a sheet was moved, as a fraction of the diagonal (0: none)
  std::vector<std::array<double, 3>> thickened_places; ///< up to 10 places where a sheet was moved, at least 2% of the diagonal apart
  std::size_t inner_triangles = 0;           ///< input triangles with the inside on both sides (sheets within a self-intersecting or overlapping input), not followed
  bool lu_fallback = false;                  ///< the solver fell back from Cholesky to LU
  double seconds_oracle = 0;                 ///< building the oracle and querying it
  double seconds_solve = 0;                  ///< factorizations and solves
  double seconds_evaluate = 0;               ///< evaluating the function on candidates
  double seconds_mesh_check = 0;             ///< meshing the zero set for the mesh checks (their oracle queries are in seconds_oracle)
  std::size_t mesh_checks = 0;               ///< how often the zero set was meshed and checked
  /// The result's zero set as its mesh check extracted it (Surface_mesher at a quarter of the error
  /// measured before the check), user coordinates: the passing check of a converged fit, or the
  /// check of the function kept by one that stopped short; empty without a check. `varimp fit --mesh` writes
  /// it instead of meshing again.
  std::vector<std::array<double, 3>> surface_points;
  std::vector<std::array<std::size_t, 3>> surface_triangles; ///< the triangles of `surface_points`, oriented outward
  Fitting_topology topology;                 ///< Euler characteristic and components of the input and of `surface_points`
  double seconds_total = 0;                  ///< everything
};

/// \ingroup PkgVariationalImplicit3Ref
/// Options of `make_variational_implicit()`, with fluent setters:
/// `Fitting_options().tolerance(5e-4).max_centers(8000)`. Distances are relative to the input's
/// bounding-box diagonal.
class Fitting_options
{
public:
  /// Called after every iteration; return false to stop the fit (the best function so far is kept).
  typedef std::function<bool(const Fitting_iteration&)> Callback;

  /// Target maximum distance between the input surface and the zero set (default 1e-3).
  Fitting_options& tolerance(double t) { tolerance_ = t; return *this; }
  /// The most centres the fit may use (default 50,000). Memory peaks with the dense factor at
  /// `dense_limit()` (8 n^2 bytes, half of it touched: about 3 GB at 28,000); the iterative solve
  /// beyond needs about 0.55 GB at 50,000.
  Fitting_options& max_centers(std::size_t n) { max_centers_ = n; return *this; }
  /// Up to this many centres the fit solves densely (an extended Cholesky factor, 8 n^2 bytes);
  /// beyond, by preconditioned conjugate gradients in O(n) memory, each solve afresh. The default
  /// depends on the machine: the most centres whose factor, bounded by 12.8 n^2 bytes with the copy
  /// made while it grows, takes two fifths of the physical memory, between 16,000 and 32,000 (28,100
  /// on a 25 GB machine, 16,000 on 8 GB or less).
  Fitting_options& dense_limit(std::size_t n) { dense_limit_ = n; return *this; }
  /// The most iterations (default 60).
  Fitting_options& max_iterations(std::size_t n) { max_iterations_ = n; return *this; }
  /// Wall-time budget in seconds from the start of the fit; 0 (default) means none. Once the first
  /// iteration has a function, the budget stops whatever phase is under way (a solve, a
  /// measurement, a mesh check) at its next poll, and the fit returns its best finished iteration
  /// (`stop_reason` "time_budget"). The first iteration always finishes.
  Fitting_options& time_budget(double s) { time_budget_ = s; return *this; }
  /// Distance of the off-surface constraints from the surface (default 0.01).
  Fitting_options& offset(double d) { offset_ = d; return *this; }
  /// How far a sheet of the input may move to make a wall thinner than the tolerance easier to
  /// follow, as a fraction of the tolerance (default 0.4; 0 keeps every sheet where it is). Where a
  /// wall is too thin for an off-surface constraint, each of its sheets moves outward by up to this
  /// and up to half the wall's thickness, so that the function holds a thicker wall: an r^3 sum
  /// keeps a wall whole between its constraints only if the wall is not too thin for their spacing,
  /// and walls far thinner than the tolerance would need more centres than any cap. The moved sheet
  /// is measured as any other (its distance to the input is part of the reported error, which must
  /// still be within the tolerance to converge); the report counts the moves and gives places
  /// (`Fitting_report::thickened`). Gaps are left as wide as they are.
  Fitting_options& thickening(double f) { thickening_ = f; return *this; }
  /// The oracle's options (orientation handling, winding-number accuracy) when
  /// `make_variational_implicit()` builds the oracle from a mesh; the overload that takes an oracle
  /// uses that oracle's own. Default `Mesh_oracle_options()`.
  Fitting_options& oracle_options(const Mesh_oracle_options& o) { oracle_options_ = o; return *this; }
  /// Seed of the random sampling (default 0); the same seed gives the same result on the same number
  /// of threads. Another number of threads changes the dense factorization's rounding (OpenBLAS
  /// blocks its work by thread), and the loop's path follows from the first round on.
  Fitting_options& seed(unsigned long s) { seed_ = s; return *this; }
  /// Threads for TBB and OpenBLAS together; 0 (default) leaves both as they are.
  Fitting_options& threads(int n) { threads_ = n; return *this; }
  /// The per-iteration callback: called after every iteration with its figures, the last one
  /// included; returning false stops the fit ("callback"), except after the iteration that converged.
  Fitting_options& callback(Callback c) { callback_ = std::move(c); return *this; }
  /// Check convergence on the mesh users get (default true): when the samples say the fit is within
  /// the tolerance, mesh the zero set as `mesh_implicit_surface()` does by default and measure every
  /// vertex against the input; vertices farther than the tolerance become constraints and the fit
  /// goes on. Where the input has a topology to keep (`Fitting_topology::kept`), the mesh must also
  /// have its Euler characteristic and components: where it has not, points where f's sign is not
  /// the input's inside the input's parts thinner than the tolerance (beside the mesh's vertices
  /// whose normal lies across the input's, and midway between the sheets of such a part) become
  /// constraints with their exact signed distance (a handle through a thin wall gets its wall back).
  /// It finds what samples and the validation grid miss — thin tunnels under the surface,
  /// tips that run on past the input's — at the cost of one meshing per check (at most 8 checks; a
  /// fit still failing then stops with "mesh_check_limit"). A fit that stops short of the tolerance
  /// at a cap or a stall (not at the time budget or the callback) is meshed and measured once more,
  /// both ways (the mesh's vertices against the input, the input's samples against the mesh), so
  /// that its reported `max_error` is the mesh's; an earlier function whose check found less
  /// becomes the result instead.
  Fitting_options& mesh_check(bool b) { mesh_check_ = b; return *this; }

  /// Told the name of each phase of the fit as it starts: "solve", "measure", "mesh check" (a
  /// meshing of the zero set, seconds long) and "final mesh check" (of a fit that stopped short), so
  /// that a progress display stays alive between iterations. It must not throw.
  typedef std::function<void(const char* phase)> Phase_callback;
  /// Sets the phase callback (default none).
  Fitting_options& phase_callback(Phase_callback c) { phase_callback_ = std::move(c); return *this; }
  const Phase_callback& phase_callback() const { return phase_callback_; } ///< see the setter

  /// Receives each iteration's figures and its function as a complete model (bounding sphere, inner
  /// points, tolerance = that iteration's maximum error), e.g. to draw the fit's progress.
  typedef std::function<void(const Fitting_iteration&, const Cubic_rbf_model&)> Model_callback;
  /// Called after every iteration, before `callback()`, with that iteration's function (building it
  /// copies the centres: leave unset when not needed).
  Fitting_options& model_callback(Model_callback c) { model_callback_ = std::move(c); return *this; }
  const Model_callback& model_callback() const { return model_callback_; } ///< see the setter

  /// A flag that another thread, or a signal handler, raises to stop the fit (default none; the
  /// flag must outlive the fit). It is polled between the phases of every iteration and inside the
  /// long ones — the measurement's evaluations, the iterative solver's iterations, the mesh check's
  /// meshing — so the fit stops within about a second of it, with `stop_reason` "interrupted" and
  /// the best function of the iterations that finished (the figures and, if it was checked, the mesh
  /// in the report are that function's). A dense factorization (LAPACK) cannot be stopped midway:
  /// the stop then waits for it to end. Raised before the first iteration finished, the fit has no
  /// function to return: `make_variational_implicit()` throws `Interrupted_error`, and the report
  /// says "interrupted" with no iterations.
  Fitting_options& cancel_flag(const std::atomic<bool>* flag) { cancel_flag_ = flag; return *this; }
  const std::atomic<bool>* cancel_flag() const { return cancel_flag_; } ///< see the setter

  double tolerance() const { return tolerance_; }                ///< see the setter
  std::size_t max_centers() const { return max_centers_; }       ///< see the setter
  std::size_t dense_limit() const { return dense_limit_; }       ///< see the setter
  std::size_t max_iterations() const { return max_iterations_; } ///< see the setter
  double time_budget() const { return time_budget_; }            ///< see the setter
  double offset() const { return offset_; }                      ///< see the setter
  double thickening() const { return thickening_; }              ///< see the setter
  unsigned long seed() const { return seed_; }                   ///< see the setter
  int threads() const { return threads_; }                       ///< see the setter
  const Callback& callback() const { return callback_; }         ///< see the setter
  bool mesh_check() const { return mesh_check_; }                ///< see the setter
  const Mesh_oracle_options& oracle_options() const { return oracle_options_; } ///< see the setter

private:
  double tolerance_ = 1e-3;
  std::size_t max_centers_ = 50000;
  std::size_t dense_limit_ = internal::dense_limit_for_memory(internal::physical_memory_bytes());
  std::size_t max_iterations_ = 60;
  double time_budget_ = 0;
  double offset_ = 0.01;
  double thickening_ = 0.4;
  unsigned long seed_ = 0;
  int threads_ = 0;
  bool mesh_check_ = true;
  Mesh_oracle_options oracle_options_;
  Callback callback_;
  Phase_callback phase_callback_;
  Model_callback model_callback_;
  const std::atomic<bool>* cancel_flag_ = nullptr;
};

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_FITTING_OPTIONS_H
