// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A cancel flag that also rises at a deadline: what a fit under a time budget hands its solvers,
// its measurement and its mesher instead of the caller's flag, so that one long phase (an
// iterative solve past the dense limit, a mesh check) stops at the budget instead of running to
// its end (a plate one tolerance thick: 959 s under a budget of 240 s when the budget was only
// looked at between iterations). A watchdog thread raises it; the phases keep polling a plain
// flag, as they poll the caller's.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DEADLINE_FLAG_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DEADLINE_FLAG_H

#include <CGAL/Variational_implicit_3/internal/cancel_flag.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

class Deadline_flag
{
public:
  typedef std::chrono::steady_clock Clock;

  /// Forwards `caller` (may be null) and, once armed, rises at `deadline`. Without a deadline
  /// (`has_deadline` false) no thread starts and flag() is `caller` itself.
  Deadline_flag(const std::atomic<bool>* caller, bool has_deadline, Clock::time_point deadline)
    : caller_(caller), deadline_(deadline), has_deadline_(has_deadline)
  {
    if(has_deadline_) watchdog_ = std::thread([this] { watch(); });
  }
  Deadline_flag(const Deadline_flag&) = delete;
  Deadline_flag& operator=(const Deadline_flag&) = delete;
  ~Deadline_flag()
  {
    if(!watchdog_.joinable()) return;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    watchdog_.join();
  }

  /// The flag to poll: raised once the caller's is, or once the deadline has passed after arm().
  const std::atomic<bool>* flag() const { return has_deadline_ ? &raised_ : caller_; }

  /// From now on the deadline counts (before, only the caller's flag does: a fit's first
  /// iteration always finishes, so that a budget always leaves a function to return).
  void arm()
  {
    if(!has_deadline_) return;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      armed_ = true;
    }
    wake_.notify_one();
  }

  /// Whether the flag rose for the deadline, not for the caller.
  bool deadline_passed() const { return deadline_passed_.load() && !is_cancelled(caller_); }

private:
  // Wakes at the deadline, when armed or destroyed, and every few milliseconds to look at the
  // caller's flag if there is one (nobody notifies of that): a stop takes at most that long to
  // reach the phases.
  void watch()
  {
    static constexpr std::chrono::milliseconds caller_poll{10};
    std::unique_lock<std::mutex> lock(mutex_);
    while(!done_) {
      if(is_cancelled(caller_)) break;
      if(armed_ && Clock::now() >= deadline_) {
        deadline_passed_.store(true);
        break;
      }
      if(caller_ != nullptr) {
        Clock::time_point next = Clock::now() + caller_poll;
        if(armed_ && deadline_ < next) next = deadline_;
        wake_.wait_until(lock, next);
      } else if(armed_) {
        wake_.wait_until(lock, deadline_);
      } else {
        wake_.wait(lock);
      }
    }
    if(!done_) raised_.store(true);
  }

  const std::atomic<bool>* caller_;
  const Clock::time_point deadline_;
  const bool has_deadline_;
  std::atomic<bool> raised_{false}, deadline_passed_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool armed_ = false, done_ = false;
  std::thread watchdog_;  // last: it starts once everything it reads is built
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_DEADLINE_FLAG_H
