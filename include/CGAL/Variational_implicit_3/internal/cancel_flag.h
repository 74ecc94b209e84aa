// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polling a caller's cancel flag inside long phases (fits, solves, meshing). A relaxed load is a
// plain read on every platform the package runs on: cheap enough to poll once per evaluation.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CANCEL_FLAG_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CANCEL_FLAG_H

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <atomic>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

inline bool is_cancelled(const std::atomic<bool>* flag)
{
  return flag != nullptr && flag->load(std::memory_order_relaxed);
}

/// \throws Interrupted_error once `flag` (if any) is raised.
inline void throw_if_cancelled(const std::atomic<bool>* flag)
{
  if(is_cancelled(flag)) throw Interrupted_error("interrupted");
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CANCEL_FLAG_H
