// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's exception types: one base, derived kinds for the causes a caller may want to tell apart.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_EXCEPTIONS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// The base of every exception the package throws. It derives from `std::runtime_error`, so
/// `what()` holds one human-readable line naming the problem.
class Error : public std::runtime_error
{
public:
  /// Builds the exception with its one-line message.
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// \ingroup PkgVariationalImplicit3Ref
/// Thrown when the input cannot define what was asked for: too few points, all points coplanar,
/// contradictory duplicates, non-finite numbers, a mesh without usable faces, a flat mesh.
class Invalid_input_error : public Error
{
public:
  /// Builds the exception with its one-line message.
  explicit Invalid_input_error(const std::string& message) : Error(message) {}
};

/// \ingroup PkgVariationalImplicit3Ref
/// Thrown when a file cannot be read or written, or its content is malformed; the message names the
/// file and, where there is one, the line.
class IO_error : public Error
{
public:
  /// Builds the exception with its one-line message.
  explicit IO_error(const std::string& message) : Error(message) {}
};

/// \ingroup PkgVariationalImplicit3Ref
/// Thrown when a computation would need more resources (memory) than allowed; the message gives the
/// estimate.
class Resource_error : public Error
{
public:
  /// Builds the exception with its one-line message.
  explicit Resource_error(const std::string& message) : Error(message) {}
};

/// \ingroup PkgVariationalImplicit3Ref
/// Thrown when a numerical method fails where no fallback exists (for instance a factorization that
/// breaks down on a numerically singular system).
class Numerical_error : public Error
{
public:
  /// Builds the exception with its one-line message.
  explicit Numerical_error(const std::string& message) : Error(message) {}
};

/// \ingroup PkgVariationalImplicit3Ref
/// Thrown when a computation is stopped through its cancel flag (`Fitting_options::cancel_flag()`,
/// `Surface_meshing_options::cancel_flag()`) before it has anything to return: a fit interrupted
/// before its first iteration finished, a meshing interrupted at any point.
class Interrupted_error : public Error
{
public:
  /// Builds the exception with its one-line message.
  explicit Interrupted_error(const std::string& message) : Error(message) {}
};

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_EXCEPTIONS_H
