// SPDX-License-Identifier: GPL-3.0-or-later
// Long work (a fit, a meshing) with the GIL released that still answers Ctrl-C.
#ifndef VARIMP_PYTHON_RUN_INTERRUPTIBLE_H
#define VARIMP_PYTHON_RUN_INTERRUPTIBLE_H

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <future>
#include <utility>

namespace varimp_python {

/// Runs `work()` on a thread of its own while the calling thread, the GIL released, wakes every
/// 50 ms to run Python's signal handlers: Python runs them only in the main thread and only while it
/// holds the GIL, so a call that kept the GIL for minutes would hold Ctrl-C back until it ended. When
/// a handler raises (KeyboardInterrupt for SIGINT), `cancel` is raised, the work ends at its next
/// poll (within about a second; a dense factorization runs to its end) and the handler's exception
/// is raised instead of the work's result. The work may take the GIL (a Python callback) while the
/// caller waits.
template <class Work>
auto run_interruptible(std::atomic<bool>& cancel, Work work) -> decltype(work())
{
  namespace py = pybind11;
  auto result = std::async(std::launch::async, std::move(work));
  for(;;) {
    std::future_status status;
    {
      py::gil_scoped_release release;
      status = result.wait_for(std::chrono::milliseconds(50));
    }
    if(status == std::future_status::ready) return result.get();
    if(PyErr_CheckSignals() != 0) {
      cancel.store(true);
      {
        py::gil_scoped_release release;
        result.wait();
      }
      try {
        result.get();  // the best function so far, or Interrupted_error: the signal's exception wins
      } catch(...) {
      }
      throw py::error_already_set();
    }
  }
}

} // namespace varimp_python

#endif
