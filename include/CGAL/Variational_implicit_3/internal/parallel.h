// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// internal/ itself holds only what every part uses: parallel loops (this header), the thread limit
// (thread_limit.h), the SIMD level (simd_level.h), the cancel flag (cancel_flag.h) and the one
// that also rises at a deadline (Deadline_flag.h), the hash grid of points (Point_hash_grid.h), the
// median split and the Morton order of point sets (median_split.h, morton_order.h) and the
// topology of a triangle soup (Soup_topology.h). Its headers include nothing of the parts.
//
// A parallel loop over an index range with TBB when the build has it, serial otherwise. Each index
// is processed exactly once and results must not depend on the order, so answers are the same for
// any number of threads. Inside its bodies `in_parallel_loop()` is true, which keeps single-point
// evaluations from also handing half of their work to the Pair_worker: the loop's threads already
// fill the cores.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PARALLEL_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PARALLEL_H

#include <cstddef>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/blocked_range.h>
#  include <tbb/parallel_for.h>
#  include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// True on a thread while it runs a body of `parallel_for_ranges()`.
inline bool& in_parallel_loop()
{
  static thread_local bool inside = false;
  return inside;
}

/// Calls `body(begin, end)` on disjoint sub-ranges covering [0, n); `grain` is the smallest chunk
/// worth a task.
template <class Body>
void parallel_for_ranges(std::size_t n, std::size_t grain, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(n > grain) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      struct Mark  // restores what it found (nested loops; a body that throws)
      {
        bool outer = in_parallel_loop();
        Mark() { in_parallel_loop() = true; }
        ~Mark() { in_parallel_loop() = outer; }
      } mark;
      body(r.begin(), r.end());
    });
    return;
  }
#else
  (void)grain;
#endif
  if(n > 0) body(std::size_t(0), n);
}

/// Runs `f()` so that the parallel loops inside it never take up tasks of an enclosing loop while
/// they wait: a thread that holds a lock or a once_flag in `f` (the far field's build, started by
/// one point of a batch evaluation) must not start a task that needs it again.
template <class F>
void run_isolated(const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::this_task_arena::isolate(f);
#else
  f();
#endif
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PARALLEL_H
