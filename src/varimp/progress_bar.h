// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// The fit's progress line on a terminal: the last iteration's figures, then the phase running now
// with its seconds. A ticker redraws it every half second, so that a phase that takes long (a mesh
// check, a solve past the dense limit) shows that it is alive.
#ifndef VARIMP_PROGRESS_BAR_H
#define VARIMP_PROGRESS_BAR_H

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace varimp {

class Progress_bar
{
  typedef std::chrono::steady_clock Clock;

public:
  /// Draws nothing unless `shown` (standard error is a terminal and the user did not ask for quiet).
  explicit Progress_bar(bool shown) : shown_(shown)
  {
    if(shown_) ticker_ = std::thread([this] { tick(); });
  }
  Progress_bar(const Progress_bar&) = delete;
  Progress_bar& operator=(const Progress_bar&) = delete;
  ~Progress_bar() { finish(); }

  /// A phase starts ("solve", "measure", "mesh check", ...).
  void phase(const char* name)
  {
    std::lock_guard<std::mutex> lock(m_);
    phase_ = name;
    since_ = Clock::now();
    draw();
  }

  /// An iteration ended: its figures, and no phase until the next one starts.
  void iteration(std::string figures)
  {
    std::lock_guard<std::mutex> lock(m_);
    figures_ = std::move(figures);
    phase_.clear();
    draw();
  }

  /// Prints `lines` (each ending in a newline) above the progress line, or as they are if there is
  /// none.
  void print(const std::string& lines)
  {
    std::lock_guard<std::mutex> lock(m_);
    if(drawn_ && !ended_) std::fprintf(stderr, "\r%-*s\r", int(width_), "");
    std::fputs(lines.c_str(), stderr);
    drawn_ = false;
    draw();
  }

  /// Stops the ticker and ends the line if one was drawn (once; what is printed next starts on a
  /// line of its own).
  void finish()
  {
    if(!shown_) return;
    {
      std::lock_guard<std::mutex> lock(m_);
      if(ended_) return;
      ended_ = true;
    }
    wake_.notify_all();
    if(ticker_.joinable()) ticker_.join();
    if(drawn_) std::fputc('\n', stderr);
  }

private:
  void tick()
  {
    std::unique_lock<std::mutex> lock(m_);
    while(!ended_) {
      wake_.wait_for(lock, std::chrono::milliseconds(500));
      if(!ended_) draw();
    }
  }

  // Under m_.
  void draw()
  {
    if(!shown_ || ended_) return;
    std::string shown;
    if(!phase_.empty()) {
      const long seconds = long(std::chrono::duration<double>(Clock::now() - since_).count());
      shown = "  [" + phase_ + (seconds > 0 ? " " + std::to_string(seconds) + " s" : std::string()) + "]";
    }
    const std::string line = figures_ + shown;
    width_ = (std::max)(width_, line.size() + 20);
    std::fprintf(stderr, "\r%s%-20s", line.c_str(), "");
    std::fflush(stderr);
    drawn_ = true;
  }

  const bool shown_;
  std::mutex m_;
  std::condition_variable wake_;
  bool ended_ = false, drawn_ = false;
  std::size_t width_ = 0;  // of the widest line drawn, to clear it
  std::string figures_ = "  starting", phase_ = "reading";
  Clock::time_point since_ = Clock::now();
  std::thread ticker_;
};

} // namespace varimp

#endif // VARIMP_PROGRESS_BAR_H
