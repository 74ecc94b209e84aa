// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One helper thread that runs the second half of a short computation while the caller runs the
// first. It is what lets a single-point evaluation use a second core: the meshers call the functor
// one point at a time, a few microseconds each (16,000 centres: 4.8 us with AVX-512). Hand-written
// because handing a task of that size to TBB and joining it costs about 0.9 us (tbb::parallel_invoke
// on 2 cores, measured: 1.13x at 8,000 centres, 1.34x at 16,000), this hand-over about 0.35 us
// (1.51x, 1.68x in the same run; later runs of the virtual machine saw up to 1 us).
//
// Protocol. A caller claims the worker (if another caller holds it, it runs both halves itself),
// posts the second half, runs the first, and then takes the second back if the worker has not
// started it: a worker that is asleep or not scheduled (both cores busy elsewhere) never makes a
// caller wait; only a half the worker has started is waited for, and it is microseconds long.
// The worker spins for 0.5 ms after each job (during meshing the next one follows within
// microseconds), then sleeps on a condition variable. Which half runs where never changes the
// arithmetic, so results do not depend on the worker.
// Used only when the machine has two or more cores, TBB's parallelism limit (varimp --threads,
// Thread_limit) allows two threads and the caller is not inside one of the package's parallel loops
// (parallel.h; `varimp eval` calls the functor from one); without TBB the package is serial, and so
// is this.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PAIR_WORKER_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PAIR_WORKER_H

#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Pair_worker
{
public:
  /// Runs `first()` and `second()` (each exactly once) and returns when both are done; `second`
  /// runs on the worker thread when it is free and allowed. Neither may throw (the worker would be
  /// left holding a job whose caller is gone).
  template <class First, class Second>
  static void run(const First& first, const Second& second)
  {
    Pair_worker* w = instance();
    if(w == nullptr || in_parallel_loop() || !allowed()) { first(); second(); return; }
    int expected = idle;
    if(!w->state_.compare_exchange_strong(expected, claimed)) { first(); second(); return; }
    w->job_ = &second;
    w->call_ = [](const void* f) { (*static_cast<const Second*>(f))(); };
    w->state_.store(posted);
    if(w->sleeping_.load()) {
      std::lock_guard<std::mutex> lock(w->mutex_);
      w->wake_.notify_one();
    }
    first();
    expected = posted;
    if(w->state_.compare_exchange_strong(expected, claimed)) {
      second();  // not started: take it back
    } else {
      while(w->state_.load() != done) pause();
    }
    w->state_.store(idle);
  }

private:
  enum State { idle, claimed, posted, running, done };

  // Leaked on purpose: the detached thread may still touch it while static objects are destroyed.
  static Pair_worker* instance()
  {
    static Pair_worker* const w = std::thread::hardware_concurrency() >= 2 ? new Pair_worker : nullptr;
    return w;
  }
  static bool allowed()
  {
#ifdef CGAL_LINKED_WITH_TBB
    return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) >= 2;
#else
    return false;
#endif
  }
  static void pause()
  {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
  }

  Pair_worker() { std::thread([this] { loop(); }).detach(); }

  void loop()
  {
    for(;;) {
      auto since = std::chrono::steady_clock::now();
      for(unsigned spins = 1; state_.load() != posted; ++spins) {
        pause();
        if(spins % 1024 == 0 && std::chrono::steady_clock::now() - since > std::chrono::microseconds(500)) {
          // Sleep until a caller posts; then spin again (a caller that took its job back before
          // this thread woke must not leave it asleep, paying a wake-up for every later call).
          std::unique_lock<std::mutex> lock(mutex_);
          sleeping_.store(true);
          if(state_.load() != posted) wake_.wait(lock);
          sleeping_.store(false);
          since = std::chrono::steady_clock::now();
        }
      }
      int expected = posted;
      if(!state_.compare_exchange_strong(expected, running)) continue;  // taken back
      call_(job_);
      state_.store(done);
    }
  }

  // Sequentially consistent throughout: the caller's "posted, then is it asleep?" and the worker's
  // "asleep, then is anything posted?" must not both miss each other.
  std::atomic<int> state_{idle};
  std::atomic<bool> sleeping_{false};
  const void* job_ = nullptr;
  void (*call_)(const void*) = nullptr;
  std::mutex mutex_;
  std::condition_variable wake_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_PAIR_WORKER_H
