// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Caps TBB and OpenBLAS together for a scope. Both pools busy on the same cores oversubscribe them
// (measured: 1.5x slower on 2 cores), so one number governs both.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_THREAD_LIMIT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_THREAD_LIMIT_H

#include <memory>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

#ifdef CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
extern "C" {
void openblas_set_num_threads(int);
int openblas_get_num_threads(void);
}
#endif

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// While alive, at most `threads` threads run parallel work (0: no limit is set).
class Thread_limit
{
public:
  explicit Thread_limit(int threads)
  {
    if(threads <= 0) return;
#ifdef CGAL_LINKED_WITH_TBB
    control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                     std::size_t(threads));
#endif
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
    previous_blas_ = openblas_get_num_threads();
    openblas_set_num_threads(threads);
#endif
  }
  ~Thread_limit()
  {
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
    if(previous_blas_ > 0) openblas_set_num_threads(previous_blas_);
#endif
  }
  Thread_limit(const Thread_limit&) = delete;
  Thread_limit& operator=(const Thread_limit&) = delete;

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control_;
#endif
  int previous_blas_ = 0;
};

/// While alive, OpenBLAS uses one thread: for code that calls BLAS from inside parallel (TBB) tasks,
/// where BLAS threads of its own would oversubscribe the cores.
class Single_threaded_blas
{
public:
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
  Single_threaded_blas() : previous_(openblas_get_num_threads()) { openblas_set_num_threads(1); }
  ~Single_threaded_blas() { openblas_set_num_threads(previous_); }
#else
  Single_threaded_blas() {}
#endif
  Single_threaded_blas(const Single_threaded_blas&) = delete;
  Single_threaded_blas& operator=(const Single_threaded_blas&) = delete;
#ifdef CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
private:
  int previous_;
#endif
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_THREAD_LIMIT_H
